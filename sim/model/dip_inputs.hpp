#pragma once
// Everything the DIP model takes from outside its state: the rider's (or controller's) actions
// and the road at the contact. Held constant by the integrators over one output interval.

#include <algorithm>
#include <cmath>

namespace leanguard::model {

// True adhesion of the road at a contact (plant ground truth, docs/model.md section 4).
struct TyreAdhesion {
  double mu_x = 1.0;  // longitudinal friction coefficient
  double mu_y = 1.0;  // lateral friction coefficient
};

struct DipInputs {
  double steer_rad = 0.0;  // delta, kinematic steer angle at the ground, + left
  // Longitudinal tyre forces along each wheel's heading, + forward (drive), - braking. They are
  // the wheel torques divided by the rolling radius: with wheel spin the spin inertia takes its
  // share of them (see docs/model.md).
  double front_longitudinal_force_n = 0.0;
  double rear_longitudinal_force_n = 0.0;
  double rider_torque_nm = 0.0;  // Mrider, chest relative to main body, + rolls the chest right
  double bank_rad = 0.0;         // phi_d, road roll, < 0 left side low
  double grade_rad = 0.0;        // road pitch, > 0 uphill
  TyreAdhesion front_adhesion;
  TyreAdhesion rear_adhesion;
};

inline bool is_finite(const DipInputs& in) {
  return std::isfinite(in.steer_rad) && std::isfinite(in.front_longitudinal_force_n) &&
         std::isfinite(in.rear_longitudinal_force_n) && std::isfinite(in.rider_torque_nm) &&
         std::isfinite(in.bank_rad) && std::isfinite(in.grade_rad) &&
         std::isfinite(in.front_adhesion.mu_x) && std::isfinite(in.front_adhesion.mu_y) &&
         std::isfinite(in.rear_adhesion.mu_x) && std::isfinite(in.rear_adhesion.mu_y);
}

// Drive/brake split: driving goes to the rear wheel only, braking is shared with
// front_brake_share (0..1) on the front. Sets both longitudinal forces of `inputs`.
inline void set_longitudinal_force(DipInputs& inputs, double total_force_n,
                                   double front_brake_share) {
  const double share = std::clamp(front_brake_share, 0.0, 1.0);
  if (total_force_n >= 0.0) {
    inputs.front_longitudinal_force_n = 0.0;
    inputs.rear_longitudinal_force_n = total_force_n;
  } else {
    inputs.front_longitudinal_force_n = share * total_force_n;
    inputs.rear_longitudinal_force_n = (1.0 - share) * total_force_n;
  }
}

}  // namespace leanguard::model
