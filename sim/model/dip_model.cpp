#include "sim/model/dip_model.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <utility>

#include "sim/model/tyre_force.hpp"

namespace leanguard::model {
namespace {

// Rolling resistance changes sign with u through tanh(u / this): no force discontinuity at rest.
constexpr double kRollingResistanceSpeedScale_mps = 0.5;
// A brake is friction at the wheel: it opposes the motion and cannot drive the vehicle
// backwards. Its force fades as tanh(u / scale) near standstill, so braking at rest holds the
// vehicle at u = 0 (u_dot = -a tanh(u / scale) only decays u) instead of reversing it. Above
// about 1 m/s the factor is 1 to the last bit. Drive forces (> 0) are what starts the vehicle.
constexpr double kBrakeHoldSpeedScale_mps = 0.05;

double applied_longitudinal_force(double force_n, double speed_mps) {
  return force_n < 0.0 ? force_n * std::tanh(speed_mps / kBrakeHoldSpeedScale_mps) : force_n;
}

// Lateral offsets a_i (toward -y, i.e. to the right for positive roll) and heights b_i of the two
// CoGs above O, their first moments and the trigonometry they share (docs/model.md section 2:
// p_i = (0, -a_i, b_i)).
}  // namespace

namespace detail {
struct Pose {
  double s, c;                       // sin, cos of phi
  double st, ct;                     // of theta = phi + phi_r (absolute chest roll)
  double sr, cr;                     // of phi_r
  double a1, b1;                     // main body CoG
  double a2, b2;                     // chest CoG
  double first_moment_lateral_kgm;   // S = Mr a1 + Mc a2
  double first_moment_vertical_kgm;  // B = Mr b1 + Mc b2
};

struct MassMatrixTerms {
  Matrix5 mass;
  Matrix5 d_roll;   // dM/dphi
  Matrix5 d_chest;  // dM/dphi_r
};
}  // namespace detail

namespace {

using detail::MassMatrixTerms;
using detail::Pose;

Pose pose_of(const VehicleParameters& p, double roll_rad, double chest_lean_rad) {
  Pose q{};
  const double theta = roll_rad + chest_lean_rad;
  q.s = std::sin(roll_rad);
  q.c = std::cos(roll_rad);
  q.st = std::sin(theta);
  q.ct = std::cos(theta);
  q.sr = std::sin(chest_lean_rad);
  q.cr = std::cos(chest_lean_rad);
  const double h = p.main_body.cog_height_m;
  const double hc = p.chest.joint_height_m;
  const double lc = p.chest.cog_above_joint_m;
  q.a1 = h * q.s;
  q.b1 = h * q.c;
  q.a2 = hc * q.s + lc * q.st;
  q.b2 = hc * q.c + lc * q.ct;
  q.first_moment_lateral_kgm = p.main_body.mass_kg * q.a1 + p.chest.mass_kg * q.a2;
  q.first_moment_vertical_kgm = p.main_body.mass_kg * q.b1 + p.chest.mass_kg * q.b2;
  return q;
}

void set_symmetric(Matrix5& m, int i, int j, double value) {
  m(i, j) = value;
  m(j, i) = value;
}

// M = Hessian of T in w (T is a quadratic form in w), and its derivatives in phi and phi_r.
// Entry by entry from T = sum 1/2 m |(u + r a_i, v - a_i_dot, b_i_dot)|^2 + rotation + spin.
MassMatrixTerms mass_matrix_terms(const VehicleParameters& p, const Pose& q, double gyro,
                                  double spin_mass) {
  const double mr = p.main_body.mass_kg;
  const double mc = p.chest.mass_kg;
  const double h = p.main_body.cog_height_m;
  const double hc = p.chest.joint_height_m;
  const double lc = p.chest.cog_above_joint_m;
  const InertiaTensor& ir = p.main_body.inertia;
  const InertiaTensor& ic = p.chest.inertia;
  const double S = q.first_moment_lateral_kgm;
  const double B = q.first_moment_vertical_kgm;

  MassMatrixTerms t;
  t.mass.setZero();
  t.d_roll.setZero();
  t.d_chest.setZero();
  Matrix5& m = t.mass;
  m(kRowX, kRowX) = mr + mc + spin_mass;
  set_symmetric(m, kRowX, kRowYaw, S + gyro * q.s);
  m(kRowY, kRowY) = mr + mc;
  set_symmetric(m, kRowY, kRowRoll, -B);
  set_symmetric(m, kRowY, kRowChest, -mc * lc * q.ct);
  m(kRowYaw, kRowYaw) = mr * q.a1 * q.a1 + mc * q.a2 * q.a2 + ir.yy_kgm2 * q.s * q.s +
                        ir.zz_kgm2 * q.c * q.c + ic.yy_kgm2 * q.st * q.st +
                        ic.zz_kgm2 * q.ct * q.ct;
  set_symmetric(m, kRowYaw, kRowRoll, -ir.xz_kgm2 * q.c - ic.xz_kgm2 * q.ct);
  set_symmetric(m, kRowYaw, kRowChest, -ic.xz_kgm2 * q.ct);
  m(kRowRoll, kRowRoll) =
      mr * h * h + mc * (hc * hc + lc * lc + 2.0 * hc * lc * q.cr) + ir.xx_kgm2 + ic.xx_kgm2;
  set_symmetric(m, kRowRoll, kRowChest, mc * lc * (hc * q.cr + lc) + ic.xx_kgm2);
  m(kRowChest, kRowChest) = mc * lc * lc + ic.xx_kgm2;

  // d/dphi: a_i' = b_i, b_i' = -a_i, so S' = B and B' = -S.
  Matrix5& dr = t.d_roll;
  set_symmetric(dr, kRowX, kRowYaw, B + gyro * q.c);
  set_symmetric(dr, kRowY, kRowRoll, S);
  set_symmetric(dr, kRowY, kRowChest, mc * lc * q.st);
  dr(kRowYaw, kRowYaw) = 2.0 * (mr * q.a1 * q.b1 + mc * q.a2 * q.b2) +
                         2.0 * (ir.yy_kgm2 - ir.zz_kgm2) * q.s * q.c +
                         2.0 * (ic.yy_kgm2 - ic.zz_kgm2) * q.st * q.ct;
  set_symmetric(dr, kRowYaw, kRowRoll, ir.xz_kgm2 * q.s + ic.xz_kgm2 * q.st);
  set_symmetric(dr, kRowYaw, kRowChest, ic.xz_kgm2 * q.st);

  // d/dphi_r: only the chest moves: a2' = lc cos(theta), b2' = -lc sin(theta).
  Matrix5& dc = t.d_chest;
  set_symmetric(dc, kRowX, kRowYaw, mc * lc * q.ct);
  set_symmetric(dc, kRowY, kRowRoll, mc * lc * q.st);
  set_symmetric(dc, kRowY, kRowChest, mc * lc * q.st);
  dc(kRowYaw, kRowYaw) =
      2.0 * mc * q.a2 * lc * q.ct + 2.0 * (ic.yy_kgm2 - ic.zz_kgm2) * q.st * q.ct;
  set_symmetric(dc, kRowYaw, kRowRoll, ic.xz_kgm2 * q.st);
  set_symmetric(dc, kRowYaw, kRowChest, ic.xz_kgm2 * q.st);
  dc(kRowRoll, kRowRoll) = -2.0 * mc * hc * lc * q.sr;
  set_symmetric(dc, kRowRoll, kRowChest, -mc * lc * hc * q.sr);
  return t;
}

}  // namespace

DipModel::DipModel(VehicleParameters parameters, ModelOptions options)
    : parameters_(std::move(parameters)), options_(options) {
  require_valid(parameters_);
  for (const TyreParameters* tyre : {&parameters_.front_tyre, &parameters_.rear_tyre}) {
    gyro_coefficient_kgm_ += tyre->spin_inertia_kgm2 / tyre->rolling_radius_m;
    spin_mass_kg_ += tyre->spin_inertia_kgm2 / (tyre->rolling_radius_m * tyre->rolling_radius_m);
  }
}

Matrix5 DipModel::mass_matrix(const DipState& state) const {
  const Pose q = pose_of(parameters_, state.roll_rad, state.chest_lean_rad);
  return mass_matrix_terms(parameters_, q, gyro_coefficient_kgm_, spin_mass_kg_).mass;
}

Vector5 DipModel::bias_forces(const DipState& state, double bank_rad) const {
  const Pose q = pose_of(parameters_, state.roll_rad, state.chest_lean_rad);
  return bias_forces_at(q, mass_matrix_terms(parameters_, q, gyro_coefficient_kgm_, spin_mass_kg_),
                        state, bank_rad);
}

Vector5 DipModel::bias_forces_at(const Pose& q, const MassMatrixTerms& t, const DipState& state,
                                 double bank_rad) const {
  const Vector5 w = generalized_velocities(state);
  const double u = state.speed_mps;
  const double v = state.lateral_speed_mps;
  const double r = state.yaw_rate_radps;

  // d/dt (M w) = M w_dot + (dM/dphi phi_dot + dM/dphi_r phi_r_dot) w.
  const Matrix5 m_dot = t.d_roll * state.roll_rate_radps + t.d_chest * state.chest_lean_rate_radps;
  Vector5 h = m_dot * w;

  // Frame rotation terms of the modified Lagrange equations: -r p_v, +r p_u, -v p_u + u p_v.
  const Vector5 momentum = t.mass * w;
  double linear_momentum_x = momentum[kRowX];
  if (options_.wheel_spin == WheelSpinCoupling::kAngularMomentumOnly) {
    // dT_spin/du = i_w/R^2 u + i_w/R r sin(phi) is spin angular momentum, not linear momentum.
    linear_momentum_x -= spin_mass_kg_ * u + gyro_coefficient_kgm_ * r * q.s;
  }
  h[kRowX] -= r * momentum[kRowY];
  h[kRowY] += r * linear_momentum_x;
  h[kRowYaw] += -v * linear_momentum_x + u * momentum[kRowY];

  // -dT/dq = -1/2 w^T dM/dq w.
  h[kRowRoll] -= 0.5 * w.dot(t.d_roll * w);
  h[kRowChest] -= 0.5 * w.dot(t.d_chest * w);

  // +dV/dq with V = g sum m_i (y_i sin(phi_d) + z_i cos(phi_d)), y_i = -a_i, z_i = b_i.
  const double sd = std::sin(bank_rad);
  const double cd = std::cos(bank_rad);
  h[kRowRoll] -=
      kGravity_mps2 * (q.first_moment_vertical_kgm * sd + q.first_moment_lateral_kgm * cd);
  // sin(theta + phi_d) from the pose's theta terms.
  const double sin_true_chest = q.st * cd + q.ct * sd;
  h[kRowChest] -= kGravity_mps2 * parameters_.chest.mass_kg * parameters_.chest.cog_above_joint_m *
                  sin_true_chest;
  return h;
}

double DipModel::combined_cog_height_m(const DipState& state) const {
  const Pose q = pose_of(parameters_, state.roll_rad, state.chest_lean_rad);
  return q.first_moment_vertical_kgm / parameters_.total_mass_kg();
}

Eigen::Vector2d DipModel::normal_loads(const DipState& state, double bank_rad,
                                       double longitudinal_acceleration_mps2) const {
  return loads_at(pose_of(parameters_, state.roll_rad, state.chest_lean_rad), bank_rad,
                  longitudinal_acceleration_mps2);
}

Eigen::Vector2d DipModel::loads_at(const Pose& q, double bank_rad,
                                   double longitudinal_acceleration_mps2) const {
  const double mass = parameters_.total_mass_kg();
  const double wheelbase = parameters_.wheelbase_m();
  const double height = q.first_moment_vertical_kgm / mass;
  const double static_g = kGravity_mps2 * std::cos(bank_rad);
  const double transfer = height * longitudinal_acceleration_mps2;
  return {mass * (static_g * parameters_.rear_contact_behind_m - transfer) / wheelbase,
          mass * (static_g * parameters_.front_contact_ahead_m + transfer) / wheelbase};
}

TyreOutputs DipModel::tyre_outputs(const DipState& state, const DipInputs& inputs, bool front,
                                   double normal_load_n) const {
  const TyreParameters& tyre = front ? parameters_.front_tyre : parameters_.rear_tyre;
  const TyreAdhesion& adhesion = front ? inputs.front_adhesion : inputs.rear_adhesion;
  const double u = state.speed_mps;
  const double v = state.lateral_speed_mps;
  const double r = state.yaw_rate_radps;
  TyreOutputs out;
  out.normal_load_n = normal_load_n;
  out.longitudinal_force_n = applied_longitudinal_force(
      front ? inputs.front_longitudinal_force_n : inputs.rear_longitudinal_force_n, u);
  out.lateral_force_n = front ? state.front_lateral_force_n : state.rear_lateral_force_n;
  out.slip_angle_rad =
      front ? inputs.steer_rad - std::atan2(v + parameters_.front_contact_ahead_m * r, u)
            : -std::atan2(v - parameters_.rear_contact_behind_m * r, u);
  out.linear_lateral_force_n =
      linear_lateral_force(normal_load_n, out.slip_angle_rad, state.roll_rad,
                           tyre.cornering_stiffness_per_rad, tyre.camber_stiffness_per_rad);
  out.lateral_capacity_n = lateral_capacity(normal_load_n, out.longitudinal_force_n, adhesion);
  out.steady_lateral_force_n =
      saturate_lateral_force(out.linear_lateral_force_n, out.lateral_capacity_n);
  out.utilization =
      friction_utilization(normal_load_n, out.longitudinal_force_n, out.lateral_force_n, adhesion);
  if (options_.tyre_forces) {
    // The contact sits t sin(phi) toward the lean and t (1 - cos(phi)) below the roll axis.
    out.overturning_moment_nm =
        -tyre.crown_radius_m * (normal_load_n * std::sin(state.roll_rad) -
                                out.lateral_force_n * (1.0 - std::cos(state.roll_rad)));
    out.aligning_moment_nm = -tyre.pneumatic_trail_m * out.lateral_force_n;
  }
  return out;
}

Vector5 DipModel::generalized_forces(const DipState& state, const DipInputs& inputs,
                                     double longitudinal_acceleration_mps2) const {
  const Pose q = pose_of(parameters_, state.roll_rad, state.chest_lean_rad);
  return generalized_forces_at(q, state, inputs, longitudinal_acceleration_mps2);
}

Vector5 DipModel::generalized_forces_at(const Pose& q, const DipState& state,
                                        const DipInputs& inputs,
                                        double longitudinal_acceleration_mps2) const {
  const VehicleParameters& p = parameters_;
  const double mass = p.total_mass_kg();
  const Eigen::Vector2d loads = loads_at(q, inputs.bank_rad, longitudinal_acceleration_mps2);
  const double fxf = applied_longitudinal_force(inputs.front_longitudinal_force_n, state.speed_mps);
  const double fxr = applied_longitudinal_force(inputs.rear_longitudinal_force_n, state.speed_mps);
  double fyf = 0.0, fyr = 0.0, mx = 0.0, mz = 0.0;
  if (options_.tyre_forces) {
    fyf = state.front_lateral_force_n;
    fyr = state.rear_lateral_force_n;
    // The contact sits t sin(phi) toward the lean and t (1 - cos(phi)) below the roll axis.
    mx = -p.front_tyre.crown_radius_m * (loads[0] * q.s - fyf * (1.0 - q.c)) -
         p.rear_tyre.crown_radius_m * (loads[1] * q.s - fyr * (1.0 - q.c));
    mz = -p.front_tyre.pneumatic_trail_m * fyf - p.rear_tyre.pneumatic_trail_m * fyr;
  }
  const double cs = std::cos(inputs.steer_rad);
  const double sn = std::sin(inputs.steer_rad);
  const Eigen::Vector2d resistance = resistance_forces(state.speed_mps, inputs.bank_rad);
  const double front_lateral_n = fxf * sn + fyf * cs;
  Vector5 f;
  f[kRowX] = fxf * cs - fyf * sn + fxr - resistance[0] - resistance[1] -
             mass * kGravity_mps2 * std::sin(inputs.grade_rad);
  f[kRowY] = front_lateral_n + fyr - mass * kGravity_mps2 * std::sin(inputs.bank_rad);
  f[kRowYaw] = p.front_contact_ahead_m * front_lateral_n - p.rear_contact_behind_m * fyr + mz;
  f[kRowRoll] = mx;
  f[kRowChest] = inputs.rider_torque_nm;
  return f;
}

Eigen::Vector2d DipModel::resistance_forces(double speed_mps, double bank_rad) const {
  if (!options_.resistance) return Eigen::Vector2d::Zero();
  const ResistanceParameters& r = parameters_.resistance;
  return {0.5 * r.air_density_kgpm3 * r.drag_area_m2 * speed_mps * std::abs(speed_mps),
          r.rolling_resistance_coeff * parameters_.total_mass_kg() * kGravity_mps2 *
              std::cos(bank_rad) * std::tanh(speed_mps / kRollingResistanceSpeedScale_mps)};
}

Vector5 DipModel::right_hand_side(const DipState& state, const DipInputs& inputs,
                                  double longitudinal_acceleration_mps2) const {
  return generalized_forces(state, inputs, longitudinal_acceleration_mps2) -
         bias_forces(state, inputs.bank_rad);
}

DipEvaluation DipModel::evaluate(const DipState& state, const DipInputs& inputs) const {
  const double u = state.speed_mps;
  const double v = state.lateral_speed_mps;
  const double r = state.yaw_rate_radps;
  const Pose q = pose_of(parameters_, state.roll_rad, state.chest_lean_rad);
  const MassMatrixTerms terms =
      mass_matrix_terms(parameters_, q, gyro_coefficient_kgm_, spin_mass_kg_);
  const Eigen::LDLT<Matrix5> mass_ldlt(terms.mass);

  // Q is affine in ax (only through the loads in the overturning moments): Q = q0 + b ax with
  // ax = u_dot - r v. Solving M a0 = q0 - h and M d = b gives ax = (a0_u - r v) / (1 - d_u).
  const Vector5 h = bias_forces_at(q, terms, state, inputs.bank_rad);
  const Vector5 q0 = generalized_forces_at(q, state, inputs, 0.0);
  const Vector5 b = generalized_forces_at(q, state, inputs, 1.0) - q0;
  const Vector5 a0 = mass_ldlt.solve(q0 - h);
  double ax = a0[kRowX] - r * v;
  if (b.squaredNorm() > 0.0) {
    const Vector5 d = mass_ldlt.solve(b);
    const double denominator = 1.0 - d[kRowX];
    // |d_u| is tiny (crown radii differences times small couplings); guard the division anyway.
    if (std::abs(denominator) > 1e-9) ax /= denominator;
  }

  DipEvaluation e;
  e.longitudinal_acceleration_mps2 = ax;
  e.generalized_forces = q0 + b * ax;
  e.accelerations = mass_ldlt.solve(e.generalized_forces - h);
  e.lateral_acceleration_mps2 = e.accelerations[kRowY] + u * r;
  e.combined_cog_height_m = q.first_moment_vertical_kgm / parameters_.total_mass_kg();
  const Eigen::Vector2d loads = loads_at(q, inputs.bank_rad, ax);
  e.front = tyre_outputs(state, inputs, true, loads[0]);
  e.rear = tyre_outputs(state, inputs, false, loads[1]);
  const Eigen::Vector2d resistance = resistance_forces(u, inputs.bank_rad);
  e.drag_force_n = resistance[0];
  e.rolling_resistance_n = resistance[1];

  StateVector& dx = e.derivative;
  const double cy = std::cos(state.yaw_rad);
  const double sy = std::sin(state.yaw_rad);
  dx[kX] = u * cy - v * sy;
  dx[kY] = u * sy + v * cy;
  dx[kYaw] = r;
  dx[kRoll] = state.roll_rate_radps;
  dx[kChestLean] = state.chest_lean_rate_radps;
  dx.segment<5>(kSpeed) = e.accelerations;
  if (options_.tyre_forces) {
    // Relaxation (sigma / u) dFy/dt + Fy = Fy_ss, with |u| so that it stays a lag when reversing.
    dx[kFrontLateralForce] = std::abs(u) / parameters_.front_tyre.relaxation_length_m *
                             (e.front.steady_lateral_force_n - state.front_lateral_force_n);
    dx[kRearLateralForce] = std::abs(u) / parameters_.rear_tyre.relaxation_length_m *
                            (e.rear.steady_lateral_force_n - state.rear_lateral_force_n);
  } else {
    dx[kFrontLateralForce] = 0.0;
    dx[kRearLateralForce] = 0.0;
  }
  return e;
}

StateVector DipModel::derivative(const StateVector& x, const DipInputs& inputs) const {
  return evaluate(DipState::from_vector(x), inputs).derivative;
}

double DipModel::kinetic_energy(const DipState& state) const {
  const Vector5 w = generalized_velocities(state);
  return 0.5 * w.dot(mass_matrix(state) * w);
}

double DipModel::potential_energy(const DipState& state, double bank_rad) const {
  const Pose q = pose_of(parameters_, state.roll_rad, state.chest_lean_rad);
  return kGravity_mps2 * (-q.first_moment_lateral_kgm * std::sin(bank_rad) +
                          q.first_moment_vertical_kgm * std::cos(bank_rad));
}

}  // namespace leanguard::model
