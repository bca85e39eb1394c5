#pragma once
// An independent numerical Lagrangian of docs/model.md sections 2-4, for testing the model: T and V
// are written directly from the body positions and angular velocities of docs/model.md section 2
// (vectors, cross products, inertia tensors; no mass matrix), differentiated with hyper-dual
// numbers, and the modified Lagrange equations of section 3 are assembled numerically. The
// generalized forces Q are coded again from sections 3-4, and their dependence on the
// acceleration (load transfer) is resolved by fixed-point iteration rather than in closed form.

#include <Eigen/Dense>
#include <array>
#include <cmath>

#include "components/vehicle/vehicle_parameters.hpp"
#include "sim/model/dip_inputs.hpp"
#include "sim/model/dip_state.hpp"
#include "tests/unit/model/hyper_dual.hpp"

namespace leanguard::model::testing {

inline constexpr double kG = 9.80665;

// z = (u, v, r, phi_dot, phi_r_dot, phi, phi_r)
template <class S>
using Z = std::array<S, 7>;

template <class S>
struct V3 {
  S x, y, z;
};

template <class S>
S dot(const V3<S>& a, const V3<S>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

// 1/2 w^T I w with I = [[xx, 0, -xz], [0, yy, 0], [-xz, 0, zz]].
template <class S>
S rotational(const InertiaTensor& in, const V3<S>& w) {
  return 0.5 * (in.xx_kgm2 * w.x * w.x + in.yy_kgm2 * w.y * w.y + in.zz_kgm2 * w.z * w.z) -
         in.xz_kgm2 * w.x * w.z;
}

// Velocity (u, v, 0) + (0, 0, r) x p + dp/dt of a point p in the yaw frame.
template <class S>
V3<S> point_velocity(const S& u, const S& v, const S& r, const V3<S>& p, const V3<S>& p_dot) {
  return {u - r * p.y + p_dot.x, v + r * p.x + p_dot.y, p_dot.z};
}

// Wheel spin part of T (docs/model.md section 4): 1/2 i_w (u/R_w)^2 + (i_w u/R_w) (body angular
// velocity along the axle, r sin(phi)).
template <class S>
S spin_energy(const VehicleParameters& p, const Z<S>& z) {
  S total = 0.0;
  for (const TyreParameters* t : {&p.front_tyre, &p.rear_tyre}) {
    const S spin = z[0] * (1.0 / t->rolling_radius_m);
    total = total + 0.5 * t->spin_inertia_kgm2 * spin * spin +
            t->spin_inertia_kgm2 * spin * (z[2] * sin(z[5]));
  }
  return total;
}

template <class S>
S kinetic_energy(const VehicleParameters& p, const Z<S>& z) {
  const S& u = z[0];
  const S& v = z[1];
  const S& r = z[2];
  const S& phi_dot = z[3];
  const S& phi = z[5];
  const S theta = z[5] + z[6];
  const S theta_dot = z[3] + z[4];
  const double h = p.main_body.cog_height_m;
  const double hc = p.chest.joint_height_m;
  const double lc = p.chest.cog_above_joint_m;
  // docs/model.md section 2: p1 = (0, -h sin(phi), h cos(phi)),
  //             p2 = (0, -(hc sin(phi) + lc sin(theta)), hc cos(phi) + lc cos(theta)).
  const V3<S> p1{0.0, -h * sin(phi), h * cos(phi)};
  const V3<S> p1_dot{0.0, -h * cos(phi) * phi_dot, -h * sin(phi) * phi_dot};
  const V3<S> p2{0.0, -(hc * sin(phi) + lc * sin(theta)), hc * cos(phi) + lc * cos(theta)};
  const V3<S> p2_dot{0.0, -(hc * cos(phi) * phi_dot + lc * cos(theta) * theta_dot),
                     -(hc * sin(phi) * phi_dot + lc * sin(theta) * theta_dot)};
  const V3<S> v1 = point_velocity(u, v, r, p1, p1_dot);
  const V3<S> v2 = point_velocity(u, v, r, p2, p2_dot);
  // Angular velocity in each body's rolled axes: (phi_i_dot, r sin(phi_i), r cos(phi_i)).
  const V3<S> w1{phi_dot, r * sin(phi), r * cos(phi)};
  const V3<S> w2{theta_dot, r * sin(theta), r * cos(theta)};
  return 0.5 * p.main_body.mass_kg * dot(v1, v1) + rotational(p.main_body.inertia, w1) +
         0.5 * p.chest.mass_kg * dot(v2, v2) + rotational(p.chest.inertia, w2) + spin_energy(p, z);
}

template <class S>
S potential_energy(const VehicleParameters& p, const S& phi, const S& phi_r, double bank) {
  const S theta = phi + phi_r;
  const double h = p.main_body.cog_height_m;
  const double hc = p.chest.joint_height_m;
  const double lc = p.chest.cog_above_joint_m;
  const S y1 = -h * sin(phi);
  const S z1 = h * cos(phi);
  const S y2 = -(hc * sin(phi) + lc * sin(theta));
  const S z2 = hc * cos(phi) + lc * cos(theta);
  return kG * (p.main_body.mass_kg * (y1 * std::sin(bank) + z1 * std::cos(bank)) +
               p.chest.mass_kg * (y2 * std::sin(bank) + z2 * std::cos(bank)));
}

inline Z<double> z_of(const DipState& s) {
  return {s.speed_mps,       s.lateral_speed_mps,     s.yaw_rate_radps,
          s.roll_rate_radps, s.chest_lean_rate_radps, s.roll_rad,
          s.chest_lean_rad};
}

struct Derivatives {
  double value = 0.0;
  Eigen::Matrix<double, 7, 1> gradient;
  Eigen::Matrix<double, 7, 7> hessian;
};

template <class F>
Derivatives differentiate(const F& function, const Z<double>& z) {
  Derivatives d;
  for (int i = 0; i < 7; ++i) {
    for (int j = 0; j < 7; ++j) {
      Z<HyperDual> x;
      for (int k = 0; k < 7; ++k) x[k] = HyperDual(z[k]);
      x[i].f1 = 1.0;
      x[j].f2 = 1.0;
      const HyperDual y = function(x);
      d.value = y.f;
      d.hessian(i, j) = y.f12;
      if (j == 0) d.gradient[i] = y.f1;
    }
  }
  return d;
}

// docs/model.md sections 3-4: Q for a given longitudinal acceleration ax = u_dot - r v.
inline Eigen::Matrix<double, 5, 1> reference_q(const VehicleParameters& p, const DipState& s,
                                               const DipInputs& in, double ax, bool tyres,
                                               bool resistance) {
  const double m = p.total_mass_kg();
  const double lf = p.front_contact_ahead_m;
  const double lr = p.rear_contact_behind_m;
  const double phi = s.roll_rad;
  const double hg =
      (p.main_body.mass_kg * p.main_body.cog_height_m * std::cos(phi) +
       p.chest.mass_kg * (p.chest.joint_height_m * std::cos(phi) +
                          p.chest.cog_above_joint_m * std::cos(phi + s.chest_lean_rad))) /
      m;
  const double fzf = m * (kG * std::cos(in.bank_rad) * lr - hg * ax) / (lf + lr);
  const double fzr = m * (kG * std::cos(in.bank_rad) * lf + hg * ax) / (lf + lr);
  const double fyf = tyres ? s.front_lateral_force_n : 0.0;
  const double fyr = tyres ? s.rear_lateral_force_n : 0.0;
  const double tf = p.front_tyre.crown_radius_m;
  const double tr = p.rear_tyre.crown_radius_m;
  const double mxf = tyres ? -tf * (fzf * std::sin(phi) - fyf * (1.0 - std::cos(phi))) : 0.0;
  const double mxr = tyres ? -tr * (fzr * std::sin(phi) - fyr * (1.0 - std::cos(phi))) : 0.0;
  const double mzf = -p.front_tyre.pneumatic_trail_m * fyf;
  const double mzr = -p.rear_tyre.pneumatic_trail_m * fyr;
  const double u = s.speed_mps;
  const double drag = resistance ? 0.5 * p.resistance.air_density_kgpm3 *
                                       p.resistance.drag_area_m2 * u * std::abs(u)
                                 : 0.0;
  // The model's documented smoothing of sign(u): tanh(u / 0.5 m/s).
  const double roll_res = resistance ? p.resistance.rolling_resistance_coeff * m * kG *
                                           std::cos(in.bank_rad) * std::tanh(u / 0.5)
                                     : 0.0;
  const double d = in.steer_rad;
  const double fxf = in.front_longitudinal_force_n;
  const double fxr = in.rear_longitudinal_force_n;
  Eigen::Matrix<double, 5, 1> q;
  q << fxf * std::cos(d) - fyf * std::sin(d) + fxr - drag - roll_res -
           m * kG * std::sin(in.grade_rad),
      fxf * std::sin(d) + fyf * std::cos(d) + fyr - m * kG * std::sin(in.bank_rad),
      lf * (fxf * std::sin(d) + fyf * std::cos(d)) - lr * fyr + mzf + mzr, mxf + mxr,
      in.rider_torque_nm;
  return q;
}

struct ReferenceResult {
  Eigen::Matrix<double, 5, 1> accelerations;
  Eigen::Matrix<double, 5, 5> mass;
  double kinetic = 0.0;
  double potential = 0.0;
};

// Accelerations from the modified Lagrange equations (docs/model.md section 3):
//   d/dt dT/du - r dT/dv = Qx,  d/dt dT/dv + r dT/du = Qy,  d/dt dT/dr - v dT/du + u dT/dv = Qpsi,
//   d/dt dT/dq_dot - dT/dq + dV/dq = Qq.
// literal_spin: the frame terms use all of dT/du; otherwise the spin part of dT/du (angular
// momentum of the wheels, not linear momentum) is left out of them.
inline ReferenceResult reference_accelerations(const VehicleParameters& p, const DipState& s,
                                               const DipInputs& in, bool tyres, bool resistance,
                                               bool literal_spin) {
  const Z<double> z = z_of(s);
  const Derivatives t =
      differentiate([&](const Z<HyperDual>& x) { return kinetic_energy(p, x); }, z);
  const Derivatives spin =
      differentiate([&](const Z<HyperDual>& x) { return spin_energy(p, x); }, z);
  const Derivatives v = differentiate(
      [&](const Z<HyperDual>& x) { return potential_energy(p, x[5], x[6], in.bank_rad); }, z);

  const double u = z[0], vv = z[1], r = z[2];
  const Eigen::Matrix<double, 5, 5> mass = t.hessian.topLeftCorner<5, 5>();
  // d/dt dT/dw_j = sum_k T_{w_j w_k} w_dot_k + sum_m T_{w_j q_m} q_dot_m.
  Eigen::Matrix<double, 5, 1> known = t.hessian.block<5, 2>(0, 5) * Eigen::Vector2d(z[3], z[4]);
  const double p_u = t.gradient[0] - (literal_spin ? 0.0 : spin.gradient[0]);
  const double p_v = t.gradient[1];
  known[0] += -r * p_v;
  known[1] += r * p_u;
  known[2] += -vv * p_u + u * p_v;
  known[3] += -t.gradient[5] + v.gradient[5];
  known[4] += -t.gradient[6] + v.gradient[6];

  const Eigen::PartialPivLU<Eigen::Matrix<double, 5, 5>> lu(mass);
  Eigen::Matrix<double, 5, 1> a = Eigen::Matrix<double, 5, 1>::Zero();
  double ax = 0.0;
  for (int iteration = 0; iteration < 100; ++iteration) {
    a = lu.solve(reference_q(p, s, in, ax, tyres, resistance) - known);
    const double next = a[0] - r * vv;
    const bool converged = std::abs(next - ax) <= 1e-15 * (1.0 + std::abs(next));
    ax = next;
    if (converged) break;
  }
  return {a, mass, t.value, v.value};
}

}  // namespace leanguard::model::testing
