#pragma once
// The plant's continuous state (docs/model.md sections 2 and 4): map-frame pose of O, the two roll
// coordinates, the five quasi-velocities/rates of the DIP and the two relaxed tyre forces.

#include <Eigen/Core>

namespace leanguard::model {

inline constexpr int kStateSize = 12;
using StateVector = Eigen::Matrix<double, kStateSize, 1>;

// Positions in StateVector. The five generalized velocities are contiguous (kSpeed..kChestLeanRate)
// in the order of the mass matrix rows: u, v, r, phi_dot, phi_r_dot.
enum StateIndex : int {
  kX = 0,
  kY,
  kYaw,
  kRoll,
  kChestLean,
  kSpeed,
  kLateralSpeed,
  kYawRate,
  kRollRate,
  kChestLeanRate,
  kFrontLateralForce,
  kRearLateralForce,
};

struct DipState {
  double x_m = 0.0;  // O in the map frame (x east/forward, y left)
  double y_m = 0.0;
  double yaw_rad = 0.0;            // psi, counter-clockwise
  double roll_rad = 0.0;           // phi from the road normal, > 0 leaning right
  double chest_lean_rad = 0.0;     // phi_r relative to the main body, same sign rule
  double speed_mps = 0.0;          // u, forward velocity of O in the yaw frame
  double lateral_speed_mps = 0.0;  // v, leftward velocity of O in the yaw frame
  double yaw_rate_radps = 0.0;     // r
  double roll_rate_radps = 0.0;    // phi_dot
  double chest_lean_rate_radps = 0.0;
  double front_lateral_force_n = 0.0;  // Fyf, in the front wheel's (steered) frame, + left
  double rear_lateral_force_n = 0.0;   // Fyr, + left

  StateVector to_vector() const {
    StateVector x;
    x << x_m, y_m, yaw_rad, roll_rad, chest_lean_rad, speed_mps, lateral_speed_mps, yaw_rate_radps,
        roll_rate_radps, chest_lean_rate_radps, front_lateral_force_n, rear_lateral_force_n;
    return x;
  }

  static DipState from_vector(const StateVector& x) {
    return {x[kX],
            x[kY],
            x[kYaw],
            x[kRoll],
            x[kChestLean],
            x[kSpeed],
            x[kLateralSpeed],
            x[kYawRate],
            x[kRollRate],
            x[kChestLeanRate],
            x[kFrontLateralForce],
            x[kRearLateralForce]};
  }
};

}  // namespace leanguard::model
