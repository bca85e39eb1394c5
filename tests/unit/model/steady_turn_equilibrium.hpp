#pragma once
// Steady turning as an equilibrium of the full model (docs/model.md sections 2-4), solved directly:
// on a circle of radius R (the path of O, left turn) at forward speed u, Newton's method finds
// roll phi, steer delta, lateral speed v, tyre forces Fyf and Fyr, the rear drive force and the
// chest unknown (its lean with Mrider = 0, or Mrider with the lean held) at which every
// derivative of the model's state vanishes, with r = sqrt(u^2 + v^2) / R (O's speed along its
// circle). Uses nothing of the virtual rider: the truth the closed loop is compared with
// (tests/unit/scenario) and the closed forms are checked against (tests/unit/model).

#include <Eigen/Dense>
#include <cmath>

#include "sim/model/dip_model.hpp"

namespace leanguard::model::test {

struct SteadyTurnEquilibrium {
  DipState state;
  DipInputs inputs;
  double residual = 0.0;  // max |derivative| (forces' rates in kN/s)
  int iterations = 0;
};

// chest_free: Mrider = 0 and phi_r unknown; otherwise phi_r = chest_lean_rad and Mrider unknown.
inline SteadyTurnEquilibrium steady_turn_equilibrium(const DipModel& model, double speed_mps,
                                                     double radius_m, bool chest_free,
                                                     double chest_lean_rad = 0.0, double mu = 1.2,
                                                     double bank_rad = 0.0) {
  using Vector7 = Eigen::Matrix<double, 7, 1>;
  auto assemble = [&](const Vector7& z, DipState& s, DipInputs& in) {
    s = DipState{};
    s.speed_mps = speed_mps;
    s.lateral_speed_mps = z[2];
    s.yaw_rate_radps = std::hypot(speed_mps, z[2]) / radius_m;
    s.roll_rad = z[0];
    s.front_lateral_force_n = z[3];
    s.rear_lateral_force_n = z[4];
    s.chest_lean_rad = chest_free ? z[6] : chest_lean_rad;
    in = DipInputs{};
    in.steer_rad = z[1];
    in.rear_longitudinal_force_n = z[5];
    in.rider_torque_nm = chest_free ? 0.0 : z[6];
    in.front_adhesion = in.rear_adhesion = {mu, mu};
    in.bank_rad = bank_rad;
  };
  auto residual = [&](const Vector7& z) {
    DipState s;
    DipInputs in;
    assemble(z, s, in);
    const StateVector dx = model.derivative(s.to_vector(), in);
    Vector7 f;
    f << dx[kSpeed], dx[kLateralSpeed], dx[kYawRate], dx[kRollRate], dx[kChestLeanRate],
        dx[kFrontLateralForce] / 1e3, dx[kRearLateralForce] / 1e3;
    return f;
  };
  const VehicleParameters& p = model.parameters();
  const double ay = speed_mps * speed_mps / radius_m;
  // Start: point-mass lean, kinematic steer, static split of the lateral force.
  Vector7 z;
  const double lateral_n = p.total_mass_kg() * ay;
  z << -std::atan(ay / kGravity_mps2), p.wheelbase_m() / radius_m, 0.0,
      lateral_n * p.rear_contact_behind_m / p.wheelbase_m(),
      lateral_n * p.front_contact_ahead_m / p.wheelbase_m(), 100.0, 0.0;
  const Vector7 scale = (Vector7() << 1e-2, 1e-3, 1e-2, 10.0, 10.0, 10.0, 1e-2).finished();
  SteadyTurnEquilibrium e;
  for (; e.iterations < 60; ++e.iterations) {
    const Vector7 f = residual(z);
    if (f.lpNorm<Eigen::Infinity>() < 1e-11) break;
    Eigen::Matrix<double, 7, 7> j;
    for (int k = 0; k < 7; ++k) {
      Vector7 a = z, b = z;
      const double h = 1e-6 * scale[k];
      a[k] += h;
      b[k] -= h;
      j.col(k) = (residual(a) - residual(b)) / (2.0 * h);
    }
    z -= j.fullPivLu().solve(f);
  }
  assemble(z, e.state, e.inputs);
  e.residual = residual(z).lpNorm<Eigen::Infinity>();
  return e;
}

}  // namespace leanguard::model::test
