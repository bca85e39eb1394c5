// MODEL.md section 8: section 7 along the horizon at the speed predicted with ax held.
#include <algorithm>
#include <cmath>
#include <limits>

#include "components/risk/balance.hpp"
#include "components/risk/risk.hpp"
#include "components/risk/validation.hpp"

namespace leanguard::risk {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Steady utilization (ax = 0, chest still) at one point and speed; phi/rate warm-start the solve.
// The point's constants (sin/cos of chest and bank among them) are formed once; only r_dot
// depends on the speed.
struct SteadyProbe {
  const HorizonPoint* point;
  detail::PointConstants k;
  double phi = 0.0, rate = 0.0;

  SteadyProbe(const RiskVehicle& vehicle, const HorizonPoint& p, double chest_lean,
              const AssessmentOptions& options)
      : point(&p),
        k(detail::point_constants(vehicle, 0.0, 0.0, p.curvature_1pm, p.dcurvature_ds_1pm2,
                                  chest_lean, 0.0, p.bank_rad, p.mu_x, p.mu_y, options)) {}

  double utilization_at(double speed) {
    // As point_constants forms it, with ax = 0.
    k.yaw_acc = point->dcurvature_ds_1pm2 * speed * speed + point->curvature_1pm * 0.0;
    const detail::Equilibrium e = detail::solve_equilibrium(k, speed, point->curvature_1pm,
                                                            point->dcurvature_ds_1pm2, phi, rate);
    // No balancing roll: the speed cannot be held on this curve, reported as the cap (10).
    if (!e.found) return detail::utilization(detail::kMaxEllipse);
    phi = e.phi;
    rate = e.roll_rate;
    return detail::utilization(std::max(e.ef, e.er));
  }
};

// Brent's method (zeroin) for f(a) <= 0 < f(b); returns the root to tol.
template <class F>
double brent(F&& f, double a, double b, double fa, double fb, double tol) {
  double c = a, fc = fa, d = b - a, e = d;
  for (int iteration = 0; iteration < 100; ++iteration) {
    if ((fb > 0.0) == (fc > 0.0)) {
      c = a;
      fc = fa;
      d = e = b - a;
    }
    if (std::abs(fc) < std::abs(fb)) {
      a = b;
      b = c;
      c = a;
      fa = fb;
      fb = fc;
      fc = fa;
    }
    const double tol1 = 2.0 * 1e-16 * std::abs(b) + 0.5 * tol;
    const double m = 0.5 * (c - b);
    if (std::abs(m) <= tol1 || fb == 0.0) return b;
    if (std::abs(e) >= tol1 && std::abs(fa) > std::abs(fb)) {
      double p, q;
      const double s = fb / fa;
      if (a == c) {
        p = 2.0 * m * s;
        q = 1.0 - s;
      } else {
        const double qq = fa / fc, rr = fb / fc;
        p = s * (2.0 * m * qq * (qq - rr) - (b - a) * (rr - 1.0));
        q = (qq - 1.0) * (rr - 1.0) * (s - 1.0);
      }
      if (p > 0.0) {
        q = -q;
      } else {
        p = -p;
      }
      if (2.0 * p < std::min(3.0 * m * q - std::abs(tol1 * q), std::abs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = m;
        e = m;
      }
    } else {
      d = m;
      e = m;
    }
    a = b;
    fa = fb;
    b += std::abs(d) > tol1 ? d : (m > 0.0 ? tol1 : -tol1);
    fb = f(b);
  }
  return b;
}

}  // namespace

double safe_speed_mps(const RiskVehicle& vehicle, const HorizonPoint& point, double chest_lean_rad,
                      double target, double guess_mps, const AssessmentOptions& options) {
  if (!vehicle.valid() || !detail::is_valid(point) || !detail::is_valid(options) ||
      !detail::within(chest_lean_rad, detail::kMaxChestLean_rad) || !std::isfinite(target) ||
      target <= 0.0) {
    return 0.0;
  }
  SteadyProbe probe(vehicle, point, chest_lean_rad, options);
  probe.phi = detail::initial_roll(vehicle.constants(), 0.0, point.bank_rad, chest_lean_rad);
  auto f = [&](double speed) { return probe.utilization_at(speed) - target; };
  // Bracket the crossing nearest the guess: step up from an admissible speed, or down from an
  // inadmissible one (utilization grows with speed once the lean is set by the turn, but a bank
  // can make it non-monotonic at crawling speed, hence the search from the guess).
  double lo = std::clamp(std::isfinite(guess_mps) ? guess_mps : 1.0, 1.0, kMaxSafeSpeed_mps);
  double f_lo = f(lo);
  double hi = lo, f_hi = f_lo;
  if (f_lo <= 0.0) {
    while (f_hi <= 0.0) {
      if (hi >= kMaxSafeSpeed_mps) return kInfinity;
      lo = hi;
      f_lo = f_hi;
      hi = std::min(hi * 1.3, kMaxSafeSpeed_mps);
      f_hi = f(hi);
    }
  } else {
    while (f_lo > 0.0) {
      hi = lo;
      f_hi = f_lo;
      if (lo <= 0.0) return 0.0;
      lo = lo > 0.5 ? lo / 1.3 : 0.0;
      f_lo = f(lo);
    }
  }
  probe.phi = detail::initial_roll(vehicle.constants(), point.curvature_1pm * lo * lo,
                                   point.bank_rad, chest_lean_rad);
  return brent(f, lo, hi, f_lo, f_hi, 1e-7);
}

PreviewResult preview(const RiskVehicle& vehicle, const PreviewState& state,
                      std::span<const HorizonPoint> horizon, const AssessmentOptions& options) {
  PreviewResult out;
  if (!vehicle.valid() || !detail::is_valid(state) || !detail::is_valid(options)) return out;
  for (const HorizonPoint& h : horizon) {
    if (!detail::is_valid(h)) ++out.invalid_points;
  }
  if (out.invalid_points > 0) return out;  // a corrupt map sample: report, do not guess
  out.status = RiskStatus::kOk;
  out.safe_speed_mps = kInfinity;

  const double u0 = state.speed_mps;
  const double ax = state.longitudinal_acceleration_mps2;
  // The last three solved samples (index 0 newest): s, phi_equ, roll rate.
  double hist_s[3] = {0.0, 0.0, 0.0}, hist_phi[3] = {0.0, 0.0, 0.0}, hist_rate[3] = {0.0, 0.0, 0.0};
  int assessed_before = 0;
  double phi = 0.0;
  bool warm = false;
  const HorizonPoint* binding = nullptr;
  // The chest lean is held over the horizon and the bank changes only now and then: their
  // sin/cos are formed once per value instead of once per sample.
  const detail::SinCos chest = detail::SinCos::of(state.chest_lean_rad);
  detail::SinCos bank = detail::SinCos::of(0.0);
  for (const HorizonPoint& h : horizon) {
    const double distance = h.s_m - state.s_m;
    if (distance < 0.0) continue;  // behind the vehicle (the horizon starts at or behind it)
    const double u_sq = u0 * u0 + 2.0 * ax * distance;
    if (u_sq < 0.0) break;  // standstill before this sample with ax held: not reached
    const double u = std::sqrt(u_sq);
    // Once stopped the acceleration no longer acts; while moving it is held (MODEL.md section 8).
    const double ax_here = u > 0.0 ? ax : 0.0;
    bank.update(h.bank_rad);
    const detail::PointConstants k =
        detail::point_constants(vehicle, u, ax_here, h.curvature_1pm, h.dcurvature_ds_1pm2, chest,
                                0.0, bank, h.mu_x, h.mu_y, options);
    if (!warm) {
      phi = detail::initial_roll(vehicle.constants(), h.curvature_1pm * u_sq, h.bank_rad,
                                 state.chest_lean_rad);
      warm = true;
    }
    // Warm start: (phi_equ, p) extrapolated in s through the last three samples (Lagrange, so
    // uneven spacing is fine). On a clothoid with ax held phi_equ is about kappa u^2 / g, i.e.
    // quadratic in s, which a linear extrapolation misses by ~1e-4 rad per metre squared and
    // costs two extra balance evaluations per sample (a Newton step and a roll-rate update); the
    // quadratic one usually leaves both below the acceptance tolerances at the first evaluation.
    // Where the road's curvature jumps the start is off either way and Newton (with the
    // suspicion check) takes over.
    double phi_start = phi, rate_start = assessed_before > 0 ? hist_rate[0] : 0.0;
    const double x = h.s_m, x0 = hist_s[0], x1 = hist_s[1], x2 = hist_s[2];
    if (assessed_before >= 3 && x > x0 && x0 > x1 && x1 > x2) {
      const double l0 = (x - x1) * (x - x2) / ((x0 - x1) * (x0 - x2));
      const double l1 = (x - x0) * (x - x2) / ((x1 - x0) * (x1 - x2));
      const double l2 = (x - x0) * (x - x1) / ((x2 - x0) * (x2 - x1));
      phi_start = l0 * hist_phi[0] + l1 * hist_phi[1] + l2 * hist_phi[2];
      rate_start = l0 * hist_rate[0] + l1 * hist_rate[1] + l2 * hist_rate[2];
    } else if (assessed_before >= 2 && x > x0 && x0 > x1) {
      const double w = (x - x0) / (x0 - x1);
      phi_start = hist_phi[0] + w * (hist_phi[0] - hist_phi[1]);
      rate_start = hist_rate[0] + w * (hist_rate[0] - hist_rate[1]);
    }
    const detail::Equilibrium e = detail::solve_equilibrium(
        k, u, h.curvature_1pm, h.dcurvature_ds_1pm2, phi_start, rate_start);
    phi = e.phi;
    for (int i = 2; i > 0; --i) {
      hist_s[i] = hist_s[i - 1];
      hist_phi[i] = hist_phi[i - 1];
      hist_rate[i] = hist_rate[i - 1];
    }
    hist_s[0] = h.s_m;
    hist_phi[0] = e.phi;
    hist_rate[0] = e.roll_rate;
    ++assessed_before;
    ++out.points_assessed;
    // No balancing roll: the path cannot be followed at the predicted speed, reported as the cap
    // (10) rather than the utilization at an arbitrary roll.
    const double zeta = detail::utilization(e.found ? std::max(e.ef, e.er) : detail::kMaxEllipse);
    if (!out.exceedance_found && zeta >= 1.0) {
      out.exceedance_found = true;
      out.exceedance_s_m = h.s_m;
      out.exceedance_distance_m = distance;
      if (std::abs(ax) > 1e-9) {
        out.exceedance_time_s = (u - u0) / ax;  // exact for constant ax
      } else {
        out.exceedance_time_s = u0 > 0.0 ? distance / u0 : (distance > 0.0 ? kInfinity : 0.0);
      }
    }
    // Ties (a constant-curvature arc) keep the first sample: the nearest binding point.
    if (binding == nullptr || zeta > out.peak_utilization + 1e-9) {
      binding = &h;
      out.peak_utilization = zeta;
      out.peak_s_m = h.s_m;
      out.peak_distance_m = distance;
      out.peak_predicted_speed_mps = u;
    }
    if (u == 0.0) break;
  }
  if (binding == nullptr) return out;
  out.safe_speed_mps =
      safe_speed_mps(vehicle, *binding, state.chest_lean_rad, options.utilization_target,
                     std::max(out.peak_predicted_speed_mps, 1.0), options);
  if (std::isfinite(out.safe_speed_mps) && u0 > out.safe_speed_mps) {
    const double d = out.peak_distance_m;
    out.required_deceleration_mps2 =
        d > 1e-9 ? (u0 * u0 - out.safe_speed_mps * out.safe_speed_mps) / (2.0 * d) : kInfinity;
  }
  return out;
}

RiskAssessment assess(const RiskVehicle& vehicle, const OperatingPoint& point, double s_m,
                      std::span<const HorizonPoint> horizon, const AssessmentOptions& options) {
  RiskAssessment a;
  a.now = assess_roll(vehicle, point, options);
  if (a.now.status == RiskStatus::kInvalidInput) return a;
  PreviewState state;
  state.s_m = s_m;
  state.speed_mps = point.speed_mps;
  state.longitudinal_acceleration_mps2 = point.longitudinal_acceleration_mps2;
  state.chest_lean_rad = point.chest_lean_rad;
  a.ahead = preview(vehicle, state, horizon, options);
  return a;
}

}  // namespace leanguard::risk
