#pragma once
// The 5-DOF double-inverted-pendulum vehicle-rider model of docs/model.md sections 2-4, full
// nonlinear. Generalized velocities w = (u, v, r, phi_dot, phi_r_dot); the equations of motion
// (modified Lagrange, docs/model.md section 3) are
//     M(q) w_dot = f(q, w, inputs) = Q(q, w, inputs, ax) - h(q, w)
// with h the velocity (Coriolis, gyroscopic, frame-rotation) and gravity terms. Q depends on the
// longitudinal acceleration ax through the load transfer in the overturning moments; evaluate()
// solves that loop exactly. docs/model.md has the derivation and the conventions.

#include <Eigen/Core>

#include "components/vehicle/vehicle_parameters.hpp"
#include "components/vehicle/vehicle_physics.hpp"
#include "sim/model/dip_inputs.hpp"
#include "sim/model/dip_state.hpp"

namespace leanguard::model {

using Vector5 = Eigen::Matrix<double, 5, 1>;
using Matrix5 = Eigen::Matrix<double, 5, 5>;

namespace detail {
struct Pose;             // trigonometry and CoG offsets of one (phi, phi_r)
struct MassMatrixTerms;  // M and its derivatives in phi and phi_r
}  // namespace detail

// Rows of M, f, Q and of the acceleration vector.
enum GeneralizedIndex : int { kRowX = 0, kRowY, kRowYaw, kRowRoll, kRowChest };

struct ModelOptions {
  bool tyre_forces = true;  // lateral tyre forces, overturning and aligning moments
  bool resistance = true;   // aerodynamic drag and rolling resistance
  WheelSpinCoupling wheel_spin = WheelSpinCoupling::kAngularMomentumOnly;
};

// What one tyre does at one instant (plant truth and risk scoring).
struct TyreOutputs {
  double normal_load_n = 0.0;           // Fz from load transfer (negative: wheel lifted)
  double longitudinal_force_n = 0.0;    // Fx (input)
  double lateral_force_n = 0.0;         // Fy (relaxed state)
  double steady_lateral_force_n = 0.0;  // Fy_ss, saturated
  double linear_lateral_force_n = 0.0;  // Fy_lin, before saturation
  double slip_angle_rad = 0.0;
  double lateral_capacity_n = 0.0;     // cap on the friction ellipse
  double utilization = 0.0;            // friction_utilization of (Fx, Fy): 1 on the ellipse
  double overturning_moment_nm = 0.0;  // Mx
  double aligning_moment_nm = 0.0;     // Mz
};

struct DipEvaluation {
  Vector5 accelerations = Vector5::Zero();      // u_dot, v_dot, r_dot, phi_ddot, phi_r_ddot
  double longitudinal_acceleration_mps2 = 0.0;  // ax = u_dot - r v
  double lateral_acceleration_mps2 = 0.0;       // v_dot + u r
  double combined_cog_height_m = 0.0;           // hG at the current lean
  double drag_force_n = 0.0;
  double rolling_resistance_n = 0.0;
  TyreOutputs front;
  TyreOutputs rear;
  Vector5 generalized_forces = Vector5::Zero();  // Q
  StateVector derivative = StateVector::Zero();  // time derivative of the whole state
};

class DipModel {
 public:
  // Throws std::invalid_argument when the parameters break a rule of find_parameter_problems.
  explicit DipModel(VehicleParameters parameters, ModelOptions options = {});

  const VehicleParameters& parameters() const { return parameters_; }
  const ModelOptions& options() const { return options_; }

  // M(phi, phi_r): symmetric positive definite.
  Matrix5 mass_matrix(const DipState& state) const;
  // h(q, w): everything of the left-hand sides but M w_dot (velocity terms, gravity with bank).
  Vector5 bias_forces(const DipState& state, double bank_rad) const;
  // Q for a given longitudinal acceleration ax (which sets the load transfer).
  Vector5 generalized_forces(const DipState& state, const DipInputs& inputs,
                             double longitudinal_acceleration_mps2) const;
  // f = Q - h for a given ax.
  Vector5 right_hand_side(const DipState& state, const DipInputs& inputs,
                          double longitudinal_acceleration_mps2) const;

  // Accelerations, tyre outputs and the state derivative, with the ax loop solved exactly.
  DipEvaluation evaluate(const DipState& state, const DipInputs& inputs) const;
  StateVector derivative(const StateVector& x, const DipInputs& inputs) const;

  // Fz front and rear (docs/model.md section 4, paper eq. 11), unclamped.
  Eigen::Vector2d normal_loads(const DipState& state, double bank_rad,
                               double longitudinal_acceleration_mps2) const;
  double combined_cog_height_m(const DipState& state) const;

  // T(q, w) including wheel spin, and V(q) with gravity tilted by the bank. O's own motion
  // against the bank's lateral gravity is a generalized force (Qy), not part of V.
  double kinetic_energy(const DipState& state) const;
  double potential_energy(const DipState& state, double bank_rad) const;

 private:
  TyreOutputs tyre_outputs(const DipState& state, const DipInputs& inputs, bool front,
                           double normal_load_n) const;
  Vector5 bias_forces_at(const detail::Pose& pose, const detail::MassMatrixTerms& terms,
                         const DipState& state, double bank_rad) const;
  Vector5 generalized_forces_at(const detail::Pose& pose, const DipState& state,
                                const DipInputs& inputs,
                                double longitudinal_acceleration_mps2) const;
  Eigen::Vector2d loads_at(const detail::Pose& pose, double bank_rad,
                           double longitudinal_acceleration_mps2) const;
  // Aerodynamic drag and rolling resistance (both >= 0 when moving forward).
  Eigen::Vector2d resistance_forces(double speed_mps, double bank_rad) const;

  VehicleParameters parameters_;
  ModelOptions options_;
  double gyro_coefficient_kgm_ = 0.0;  // sum i_w / R_w
  double spin_mass_kg_ = 0.0;          // sum i_w / R_w^2
};

// Generalized velocities w = (u, v, r, phi_dot, phi_r_dot) of a state.
inline Vector5 generalized_velocities(const DipState& s) {
  Vector5 w;
  w << s.speed_mps, s.lateral_speed_mps, s.yaw_rate_radps, s.roll_rate_radps,
      s.chest_lean_rate_radps;
  return w;
}

}  // namespace leanguard::model
