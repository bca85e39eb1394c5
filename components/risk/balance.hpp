#pragma once
// The quasi-static balance of docs/model.md section 7 at one candidate roll, shared by the point
// assessment and the preview (internal header). docs/risk.md derives every term from the
// plant's equations (docs/model.md sections 2-3) with v = 0, r = kappa u, phi_ddot =
// phi_r_ddot = 0: for a fixed roll the lateral, yaw and roll equations are linear in
// (a_y, Fyf, Fyr) and are solved in closed form.

#include <algorithm>
#include <cmath>

#include "components/risk/jet.hpp"
#include "components/risk/risk.hpp"

namespace leanguard::risk::detail {

inline constexpr double kG = model::kGravity_mps2;
// Search domain of every roll: beyond 80 deg the vehicle has capsized (docs/model.md section 5:
// 70).
inline constexpr double kRollLimit_rad = 1.3962634015954636;
// Largest reported E (zeta 10), as the plant's kMaxUtilization: a wheel without load.
inline constexpr double kMaxEllipse = 100.0;

// Everything of one operating point that does not depend on the roll.
struct PointConstants {
  const VehicleConstants* v = nullptr;
  double ax = 0.0;       // longitudinal acceleration
  double yaw_acc = 0.0;  // r_dot = dkappa/ds u^2 + kappa ax
  double chest_rate = 0.0;
  double sin_chest = 0.0, cos_chest = 1.0;
  double sin_bank = 0.0, cos_bank = 1.0;
  double mu_x = 1.0, mu_y = 1.0;
  bool literal_spin = false;
  bool brake_distribution = false;
  double front_share = 0.0;  // of M ax on the front (brake distribution)
};

// sin and cos of an angle that stays the same over many points (the chest lean over a whole
// preview, the bank along a stretch of road): computed once, reused bit for bit.
struct SinCos {
  double sin = 0.0, cos = 1.0, angle = 0.0;
  static SinCos of(double angle) { return {std::sin(angle), std::cos(angle), angle}; }
  // Recomputes only when the angle changed (same libm call, so the same numbers).
  void update(double new_angle) {
    if (new_angle != angle || std::signbit(new_angle) != std::signbit(angle)) *this = of(new_angle);
  }
};

inline PointConstants point_constants(const RiskVehicle& vehicle, double speed_mps, double ax,
                                      double curvature, double dcurvature_ds,
                                      const SinCos& chest_lean, double chest_rate,
                                      const SinCos& bank, double mu_x, double mu_y,
                                      const AssessmentOptions& options) {
  PointConstants k;
  k.v = &vehicle.constants();
  k.ax = ax;
  k.yaw_acc = dcurvature_ds * speed_mps * speed_mps + curvature * ax;
  k.chest_rate = chest_rate;
  k.sin_chest = chest_lean.sin;
  k.cos_chest = chest_lean.cos;
  k.sin_bank = bank.sin;
  k.cos_bank = bank.cos;
  k.mu_x = mu_x;
  k.mu_y = mu_y;
  k.literal_spin = options.wheel_spin == model::WheelSpinCoupling::kLiteralLagrangian;
  k.brake_distribution = options.split == LongitudinalSplit::kBrakeDistribution;
  // Driving goes to the rear, braking is shared: the plant's set_longitudinal_force rule.
  k.front_share = ax >= 0.0 ? 0.0 : std::clamp(options.front_brake_share, 0.0, 1.0);
  return k;
}

inline PointConstants point_constants(const RiskVehicle& vehicle, double speed_mps, double ax,
                                      double curvature, double dcurvature_ds, double chest_lean,
                                      double chest_rate, double bank, double mu_x, double mu_y,
                                      const AssessmentOptions& options) {
  return point_constants(vehicle, speed_mps, ax, curvature, dcurvature_ds, SinCos::of(chest_lean),
                         chest_rate, SinCos::of(bank), mu_x, mu_y, options);
}

template <class T>
struct Balance {
  T ay;        // lateral acceleration v_dot + u r at which the roll is held
  T fyf, fyr;  // lateral tyre forces
  T fzf, fzr;  // normal loads with load transfer
  T ef, er;    // friction-ellipse measures E (1 on the ellipse)
  T fy_sum;    // Fyf + Fyr
  double fxf = 0.0, fxr = 0.0;
  double long_f = 0.0, long_r = 0.0;  // longitudinal parts (mu_long / mu_x)^2 of E
  // Values of intermediate terms, kept so that ay_rate_partials can form d a_y / dr and
  // d a_y / du without carrying those directions through every term (they enter only a few).
  double sin_roll = 0.0, cos_roll = 1.0, first_moment = 0.0, j_roll = 0.0, j_chest = 0.0;
  double one_minus_cos = 0.0, denominator = 1.0;
};

template <class T>
T ellipse(const PointConstants& k, const T& fy, const T& fz, double fx, double& long_part) {
  // No friction ellipse without load: report the cap (as the plant's friction_utilization).
  if (!(value(fz) > 1e-9 * k.v->mass * kG)) {
    long_part = kMaxEllipse;
    return T{} + kMaxEllipse;
  }
  const T lat = fy / (fz * k.mu_y);
  if (k.brake_distribution) {
    const T lon = fx / (fz * k.mu_x);
    const T e = lat * lat + lon * lon;
    long_part = std::min(value(lon * lon), kMaxEllipse);
    return value(e) > kMaxEllipse ? T{} + kMaxEllipse : e;
  }
  const double lon = k.ax / (kG * k.mu_x);  // the paper's mu_long = ax / g
  long_part = std::min(lon * lon, kMaxEllipse);
  const T e = lat * lat + lon * lon;
  return value(e) > kMaxEllipse ? T{} + kMaxEllipse : e;
}

// The balance at roll phi with roll rate p, yaw rate r and speed u. r and u are separate
// arguments (r = kappa u) so that a jet can carry d/dr and d/du|r; sin_chest / cos_chest so
// that it can carry d/dphi_r. Rows (docs/risk.md section 2):
//   lateral: Fyf + Fyr              = M a_y + C_L
//   yaw:     lf' Fyf - lr' Fyr      = C_Y
//   roll:    -B a_y - (1 - c)(tf Fyf + tr Fyr) = D_R
//
// P, the type of p, r, u and the chest sin/cos, is T (all directions in one jet) or double (only
// phi carries a derivative). With P = double every jet operation that would have met a constant
// jet meets the plain double instead: the value and the phi derivative are the same numbers
// (the dropped terms are products with an exact zero), at a fraction of the work.
template <class T, class P = T>
Balance<T> balance(const PointConstants& k, const T& phi, const P& p, const P& r, const P& u,
                   const P& sr, const P& cr) {
  const VehicleConstants& v = *k.v;
  T s, c;
  sin_cos(phi, s, c);
  const T st = s * cr + c * sr;  // sin, cos of theta = phi + phi_r
  const T ct = c * cr - s * sr;
  const T a1 = v.h * s, b1 = v.h * c;
  const T a2 = v.hc * s + v.lc * st, b2 = v.hc * c + v.lc * ct;
  const T S = v.mr * a1 + v.mc * a2;  // lateral first moment
  const T B = v.mr * b1 + v.mc * b2;  // vertical first moment
  const T sc_chest = st * ct;
  const T j_roll = 2.0 * (v.mr * a1 * b1 + v.mc * a2 * b2) + 2.0 * (v.iry - v.irz) * s * c +
                   2.0 * (v.icy - v.icz) * sc_chest;                                 // dJ/dphi
  const T j_chest = 2.0 * v.mc * v.lc * a2 * ct + 2.0 * (v.icy - v.icz) * sc_chest;  // dJ/dphi_r
  const T J = v.mr * a1 * a1 + v.mc * a2 * a2 + v.iry * s * s + v.irz * c * c + v.icy * st * st +
              v.icz * ct * ct;
  const T x_yaw_roll = -v.irxz * c - v.icxz * ct;   // M_r,phi
  const T x_yaw_roll_d = v.irxz * s + v.icxz * st;  // dM_r,phi/dphi
  const double pr = k.chest_rate;
  const P q2 = 2.0 * p * pr + pr * pr;  // chest-rate products

  // Lateral: the leaned masses run on a smaller radius (S r^2), the roll and chest rates swing
  // them (S p^2, Mc lc sin(theta) q2), the bank pulls O down the slope.
  T c_lat = S * (r * r + p * p) + v.mc_lc * st * q2 + v.mass * kG * k.sin_bank;
  if (k.literal_spin) c_lat = c_lat + r * (v.spin_mass * u + v.gyro * r * s);
  // Yaw: S ax is the leaned CoG decelerating beside the contact line (docs/model.md section 7).
  const T c_yaw = (S + v.gyro * s) * k.ax + J * k.yaw_acc + v.gyro * c * u * p +
                  r * (j_roll * p + j_chest * pr) + x_yaw_roll_d * p * p + v.icxz * st * q2;
  Balance<T> out;
  out.fzf = (v.mass * kG * k.cos_bank * v.lr - B * k.ax) / v.wheelbase;
  out.fzr = (v.mass * kG * k.cos_bank * v.lf + B * k.ax) / v.wheelbase;
  // Roll: overturning moments of the loads (tyre width), yaw-acceleration product of inertia,
  // chest-rate Coriolis, gyroscopic G u r cos(phi), centrifugal r^2 dJ/dphi / 2, gravity.
  const T d_roll = -(v.tf * out.fzf + v.tr * out.fzr) * s - x_yaw_roll * k.yaw_acc +
                   v.mc_hc_lc * sr * q2 + v.gyro * c * u * r + 0.5 * j_roll * r * r +
                   kG * (B * k.sin_bank + S * k.cos_bank);
  const T one_minus_c = 1.0 - c;
  const T denominator = B + one_minus_c * (v.crown_weight * v.mass);
  out.ay =
      -(d_roll + one_minus_c * (v.crown_weight * c_lat + v.crown_difference * c_yaw)) / denominator;
  out.sin_roll = value(s);
  out.cos_roll = value(c);
  out.first_moment = value(S);
  out.j_roll = value(j_roll);
  out.j_chest = value(j_chest);
  out.one_minus_cos = value(one_minus_c);
  out.denominator = value(denominator);
  out.fy_sum = v.mass * out.ay + c_lat;
  out.fyf = (v.lr_arm * out.fy_sum + c_yaw) / v.arm_sum;
  out.fyr = (v.lf_arm * out.fy_sum - c_yaw) / v.arm_sum;
  const double fx_total = v.mass * k.ax;
  if (k.brake_distribution) {
    out.fxf = k.front_share * fx_total;
    out.fxr = fx_total - out.fxf;
  } else {
    out.fxf = value(out.fzf) * k.ax / kG;
    out.fxr = value(out.fzr) * k.ax / kG;
  }
  out.ef = ellipse(k, out.fyf, out.fzf, out.fxf, out.long_f);
  out.er = ellipse(k, out.fyr, out.fzr, out.fxr, out.long_r);
  return out;
}

// balance<Jet<1>, double> written out by hand for a still chest (chest_rate == 0, so every
// chest-rate product q2 vanishes): value and d/dphi of each term in plain doubles, using
// d(sin)/dphi = cos, dS/dphi = B, dB/dphi = -S, dJ/dphi = J_phi, d(dX/dphi)/dphi = -X. The
// preview evaluates it ~320 times per assessment, and the jet spent about a third of its work
// carrying derivatives through constants. Same formulas as balance() in another operation
// order: the numbers agree with it to rounding (risk_fast_path_tests), not to the bit.
inline Balance<Jet<1>> balance_still_chest(const PointConstants& k, double phi, double p, double r,
                                           double u) {
  using J1 = Jet<1>;
  auto jet = [](double value, double derivative) {
    J1 j;
    j.a = value;
    j.d[0] = derivative;
    return j;
  };
  const VehicleConstants& v = *k.v;
  const double sr = k.sin_chest, cr = k.cos_chest;
  const double s = std::sin(phi), c = std::cos(phi);
  const double st = s * cr + c * sr, ct = c * cr - s * sr;  // theta = phi + phi_r; d: ct, -st
  const double a1 = v.h * s, b1 = v.h * c;                  // d: b1, -a1
  const double a2 = v.hc * s + v.lc * st, b2 = v.hc * c + v.lc * ct;  // d: b2, -a2
  const double S = v.mr * a1 + v.mc * a2, B = v.mr * b1 + v.mc * b2;  // d: B, -S
  const double di = v.iry - v.irz, dc = v.icy - v.icz;
  const double sc = s * c, sc_chest = st * ct;
  const double d_sc = c * c - s * s, d_sc_chest = ct * ct - st * st;
  const double j_roll =
      2.0 * (v.mr * a1 * b1 + v.mc * a2 * b2) + 2.0 * di * sc + 2.0 * dc * sc_chest;
  const double j_roll_d = 2.0 * (v.mr * (b1 * b1 - a1 * a1) + v.mc * (b2 * b2 - a2 * a2)) +
                          2.0 * di * d_sc + 2.0 * dc * d_sc_chest;
  const double j_chest = 2.0 * v.mc * v.lc * a2 * ct + 2.0 * dc * sc_chest;
  const double J = v.mr * a1 * a1 + v.mc * a2 * a2 + v.iry * s * s + v.irz * c * c +
                   v.icy * st * st + v.icz * ct * ct;  // dJ/dphi = j_roll
  const double x = -v.irxz * c - v.icxz * ct;          // M_r,phi
  const double xd = v.irxz * s + v.icxz * st;          // its phi derivative; d(xd)/dphi = -x
  const double rr_pp = r * r + p * p;
  double c_lat = S * rr_pp + v.mass * kG * k.sin_bank;
  double c_lat_d = B * rr_pp;
  if (k.literal_spin) {
    c_lat += r * (v.spin_mass * u + v.gyro * r * s);
    c_lat_d += r * (v.gyro * r * c);
  }
  const double c_yaw =
      (S + v.gyro * s) * k.ax + J * k.yaw_acc + v.gyro * c * u * p + r * (j_roll * p) + xd * p * p;
  const double c_yaw_d = (B + v.gyro * c) * k.ax + j_roll * k.yaw_acc - v.gyro * s * u * p +
                         r * (j_roll_d * p) - x * p * p;
  const double load = v.mass * kG * k.cos_bank;
  const double fzf = (load * v.lr - B * k.ax) / v.wheelbase, fzf_d = S * k.ax / v.wheelbase;
  const double fzr = (load * v.lf + B * k.ax) / v.wheelbase, fzr_d = -fzf_d;
  const double overturn = v.tf * fzf + v.tr * fzr, overturn_d = v.tf * fzf_d + v.tr * fzr_d;
  const double d_roll = -overturn * s - x * k.yaw_acc + v.gyro * c * u * r + 0.5 * j_roll * r * r +
                        kG * (B * k.sin_bank + S * k.cos_bank);
  const double d_roll_d = -overturn_d * s - overturn * c - xd * k.yaw_acc - v.gyro * s * u * r +
                          0.5 * j_roll_d * r * r + kG * (-S * k.sin_bank + B * k.cos_bank);
  const double omc = 1.0 - c;  // d: s
  const double den = B + omc * (v.crown_weight * v.mass);
  const double den_d = -S + s * (v.crown_weight * v.mass);
  const double mix = v.crown_weight * c_lat + v.crown_difference * c_yaw;
  const double mix_d = v.crown_weight * c_lat_d + v.crown_difference * c_yaw_d;
  const double num = d_roll + omc * mix, num_d = d_roll_d + s * mix + omc * mix_d;
  const double ay = -num / den;
  const double ay_d = -(num_d + ay * den_d) / den;
  Balance<J1> out;
  out.ay = jet(ay, ay_d);
  out.fzf = jet(fzf, fzf_d);
  out.fzr = jet(fzr, fzr_d);
  out.sin_roll = s;
  out.cos_roll = c;
  out.first_moment = S;
  out.j_roll = j_roll;
  out.j_chest = j_chest;
  out.one_minus_cos = omc;
  out.denominator = den;
  const double fy_sum = v.mass * ay + c_lat, fy_sum_d = v.mass * ay_d + c_lat_d;
  out.fy_sum = jet(fy_sum, fy_sum_d);
  out.fyf =
      jet((v.lr_arm * fy_sum + c_yaw) / v.arm_sum, (v.lr_arm * fy_sum_d + c_yaw_d) / v.arm_sum);
  out.fyr =
      jet((v.lf_arm * fy_sum - c_yaw) / v.arm_sum, (v.lf_arm * fy_sum_d - c_yaw_d) / v.arm_sum);
  const double fx_total = v.mass * k.ax;
  if (k.brake_distribution) {
    out.fxf = k.front_share * fx_total;
    out.fxr = fx_total - out.fxf;
  } else {
    out.fxf = fzf * k.ax / kG;
    out.fxr = fzr * k.ax / kG;
  }
  out.ef = ellipse(k, out.fyf, out.fzf, out.fxf, out.long_f);
  out.er = ellipse(k, out.fyr, out.fzr, out.fxr, out.long_r);
  return out;
}

inline Balance<double> balance_at(const PointConstants& k, double phi, double p, double r,
                                  double u) {
  return balance<double>(k, phi, p, r, u, k.sin_chest, k.cos_chest);
}

// d a_y / dr and d a_y / du (at fixed r) of a balance evaluated with P = double, as the
// four-direction jet forms them: r and u enter only S r^2, the literal spin term, r dJ/dt,
// G u p cos(phi), G u r cos(phi) and r^2 dJ/dphi / 2, so only those terms' partials are formed,
// in the jet's operation order (the omitted ones are exact zeros): with balance<Jet<1>, double>
// they are the four-direction jet's to the bit, with balance_still_chest to rounding.
struct RatePartials {
  double d_r = 0.0, d_u = 0.0;
};
template <class T>
RatePartials ay_rate_partials(const PointConstants& k, const Balance<T>& b, double p, double r,
                              double u) {
  const VehicleConstants& v = *k.v;
  const double cos_gyro = b.cos_roll * v.gyro;
  // lateral row: S (r^2 + p^2) [+ r (m_w u + G r sin(phi))]
  double lat_r = b.first_moment * (r + r), lat_u = 0.0;
  if (k.literal_spin) {
    const double inner = v.spin_mass * u + v.gyro * r * b.sin_roll;
    lat_r = lat_r + (inner + r * (v.gyro * b.sin_roll));
    lat_u = r * v.spin_mass;
  }
  // yaw row: G cos(phi) u p + r (J_phi p + J_c phi_r_dot)
  const double yaw_r = b.j_roll * p + b.j_chest * k.chest_rate;
  const double yaw_u = cos_gyro * p;
  // roll row: G cos(phi) u r + 1/2 J_phi r^2
  const double half_j_r = b.j_roll * 0.5 * r;
  const double roll_r = cos_gyro * u + (half_j_r + half_j_r);
  const double roll_u = cos_gyro * r;
  const double inv = 1.0 / b.denominator;
  RatePartials out;
  out.d_r =
      -(roll_r + b.one_minus_cos * (lat_r * v.crown_weight + yaw_r * v.crown_difference)) * inv;
  out.d_u =
      -(roll_u + b.one_minus_cos * (lat_u * v.crown_weight + yaw_u * v.crown_difference)) * inv;
  return out;
}

// phi_equ with its self-consistent roll rate (paper eq. 3), see solve_equilibrium in risk.cpp.
struct Equilibrium {
  double phi = 0.0;
  double roll_rate = 0.0;
  double ef = 0.0, er = 0.0;
  double ay = 0.0;
  // False when no roll inside the search domain (|phi| <= 80 deg) balances kappa u^2 at the
  // self-consistent rate, or the rate coupling did not settle: phi is then the domain bound on
  // the demanded side and ef, er are those there (callers report it, never as a root).
  bool found = true;
};

// How much solve_equilibrium checks a Newton result before accepting it. kFull: always verify
// that it is the root of smallest |phi| on the demanded side (coarse scan from phi = 0), else
// solve by bracketing. kOnSuspicion: verify only when Newton did not converge, ended on a rising
// branch of F, or moved far from its (warm) start; the preview uses it, where every sample is
// warm-started from its verified neighbour and a full scan per sample would cost the budget.
enum class EquilibriumCheck { kFull, kOnSuspicion };

// Which jet solve_equilibrium uses. kFast: value and phi derivative from balance_still_chest,
// the r and u partials from ay_rate_partials; the numbers of kAllDirections to rounding (not to
// the bit: another operation order), and it needs chest_rate == 0 (it falls back otherwise).
// kAllDirections: one four-direction jet; assess_roll uses it, so that its results are those of
// the original formulation.
enum class EquilibriumJet { kFast, kAllDirections };

Equilibrium solve_equilibrium(const PointConstants& k, double speed, double curvature,
                              double dcurvature_ds, double phi_guess, double rate_guess,
                              EquilibriumJet jet = EquilibriumJet::kFast,
                              EquilibriumCheck check = EquilibriumCheck::kOnSuspicion);

double initial_roll(const VehicleConstants& v, double lateral_acceleration, double bank,
                    double chest_lean);

inline double utilization(double ellipse_value) {
  return std::sqrt(std::clamp(ellipse_value, 0.0, kMaxEllipse));
}

}  // namespace leanguard::risk::detail
