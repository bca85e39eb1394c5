#pragma once
// Physical constants and modelling choices shared by the simulated world (sim/model) and the
// product's risk function (components/risk), so that both evaluate the same physics without the
// risk library depending on the simulation.

namespace leanguard::model {

// Standard gravity (ISO 80000-3); the road's gravity vector is tilted by bank and grade.
inline constexpr double kGravity_mps2 = 9.80665;

// How the wheels' spin momentum enters the equations (docs/model.md, "Wheel spin").
enum class WheelSpinCoupling {
  // Spin angular momentum kept out of the linear momentum: gyroscopic roll moment, its yaw
  // counterpart and the spin inertia in the x equation, nothing else. Physically right, default.
  kAngularMomentumOnly,
  // docs/model.md's T taken literally with the spin rate u / R_w substituted before
  // differentiating:
  // also puts r * dT_spin/du into the lateral and -v * dT_spin/du into the yaw equation.
  kLiteralLagrangian,
};

}  // namespace leanguard::model
