// docs/model.md section 8: section 7 along the horizon at the speed predicted with ax held.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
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

namespace {

// safe_speed_mps started next to its answer: the crossing is bracketed by hint -/+ a width
// (1e-8 relative, a few times Brent's tolerance: the hint's secant in the chest lean usually
// lands that close on the bench's ride; widened 16-fold while the utilization keeps one sign
// across it) and solved by Brent to the same tolerance. The bracket stays within [1, guess],
// where the full search looks for the crossing below the present speed; when it does not form,
// the full search answers.
struct HintedSearch {
  SafeSpeedMemory::Hint found;
  bool bracketed_at_hint = false;  // false: the full search answered
};

HintedSearch safe_speed_from_hint(const RiskVehicle& vehicle, const HorizonPoint& point,
                                  double chest_lean_rad, double target, double guess_mps,
                                  const SafeSpeedMemory::Hint& hint,
                                  const AssessmentOptions& options) {
  SteadyProbe probe(vehicle, point, chest_lean_rad, options);
  probe.phi = hint.roll_rad;
  probe.rate = hint.roll_rate_radps;
  const double hint_mps = hint.safe_speed_mps;
  auto f = [&](double speed) { return probe.utilization_at(speed) - target; };
  double width = 1e-8 * hint_mps;
  for (int widening = 0; widening < 6; ++widening, width *= 16.0) {
    const double lo = hint_mps - width, hi = std::min(hint_mps + width, guess_mps);
    if (!(lo >= 1.0 && hi > lo)) break;
    const double f_lo = f(lo);
    if (f_lo > 0.0) continue;
    const double f_hi = f(hi);
    if (f_hi <= 0.0) continue;
    const double found = brent(f, lo, hi, f_lo, f_hi, 1e-7);
    return {{found, probe.phi, probe.rate, chest_lean_rad}, true};
  }
  const double found = safe_speed_mps(vehicle, point, chest_lean_rad, target, guess_mps, options);
  // The full search's last roll is not at hand: the next start is the point mass's.
  return {{found,
           detail::initial_roll(vehicle.constants(), point.curvature_1pm * found * found,
                                point.bank_rad, chest_lean_rad),
           0.0, chest_lean_rad},
          false};
}

}  // namespace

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
    // Once stopped the acceleration no longer acts; while moving it is held (docs/model.md section
    // 8).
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

double envelope_speed_mps(double v_mps, double distance_m, double reaction_time_s,
                          double deceleration_mps2) {
  const double a = deceleration_mps2, t = reaction_time_s;
  const double d = std::max(distance_m, 0.0);
  // The positive root of u^2 + 2 a t u - (v^2 + 2 a d) = 0.
  const double u = -a * t + std::sqrt(a * a * t * t + v_mps * v_mps + 2.0 * a * d);
  return std::max(u, v_mps);
}

double advice_reach_m(const AdviceOptions& advice, double speed_mps) {
  const double u = std::abs(speed_mps);
  const EnvelopeLevel& low = advice.low;
  return u * low.reaction_time_s + u * u / (2.0 * low.deceleration_mps2);
}

double lean_aware_deceleration_mps2(double deceleration_mps2, double ellipse_share, double mu_x,
                                    double lateral_utilization) {
  const double l = std::clamp(lateral_utilization, 0.0, 1.0);
  return std::min(deceleration_mps2, ellipse_share * detail::kG * mu_x * std::sqrt(1.0 - l * l));
}

namespace {

bool valid_level(const EnvelopeLevel& l) {
  return std::isfinite(l.reaction_time_s) && l.reaction_time_s >= 0.0 &&
         l.reaction_time_s <= 100.0 && std::isfinite(l.deceleration_mps2) &&
         l.deceleration_mps2 > 0.0 && l.deceleration_mps2 <= detail::kMaxAcceleration_mps2 &&
         std::isfinite(l.hazard_utilization) && l.hazard_utilization > 0.0 &&
         l.hazard_utilization <= 10.0;
}

bool concentric(const EnvelopeLevel& weaker, const EnvelopeLevel& stronger) {
  return stronger.reaction_time_s <= weaker.reaction_time_s &&
         stronger.deceleration_mps2 >= weaker.deceleration_mps2 &&
         stronger.hazard_utilization >= weaker.hazard_utilization;
}

bool valid_advice(const AdviceOptions& a) {
  return valid_level(a.low) && valid_level(a.medium) && valid_level(a.strong) &&
         concentric(a.low, a.medium) && concentric(a.medium, a.strong) &&
         std::isfinite(a.ellipse_share) && a.ellipse_share > 0.0 && a.ellipse_share <= 1.0;
}

// Two samples with the same road (a constant arc) have the same v_safe.
bool same_road(const HorizonPoint& a, const HorizonPoint& b) {
  return a.curvature_1pm == b.curvature_1pm && a.dcurvature_ds_1pm2 == b.dcurvature_ds_1pm2 &&
         a.bank_rad == b.bank_rad && a.mu_x == b.mu_x && a.mu_y == b.mu_y;
}

// A cheap first pre-check: the point-mass steady demand at speed u, with the bank taken at its
// worst (adding g |sin b| to the lateral demand and lowering the normal load by a_y |sin b|),
// is below kPointMassShare of the target. The full model's steady utilization differs from the
// point mass's by the leaned masses' r^2 terms, the tyre width, wheel spin and the chest (a few
// per cent, docs/model.md section 7): a sample this far inside cannot bind and is not solved.
constexpr double kPointMassShare = 0.7;

bool far_within_target(const HorizonPoint& h, double u, double target) {
  const double lateral = std::abs(h.curvature_1pm) * u * u;
  double demand = lateral, normal = detail::kG;
  if (h.bank_rad != 0.0) {
    const double sb = std::abs(std::sin(h.bank_rad));
    demand += detail::kG * sb;
    normal = detail::kG * std::cos(h.bank_rad) - lateral * sb;
  }
  return normal > 0.0 && demand < kPointMassShare * target * h.mu_y * normal;
}

// v_safe of one sample at each level's hazard utilization; binds[i]: below the speed.
struct PointSafeSpeeds {
  double v[3] = {0.0, 0.0, 0.0};
  bool binds[3] = {false, false, false};
};

// One hazard stretch (at the LOW level's utilization) and its lowest envelope per level.
struct Stretch {
  Hazard hazard;
  double limit_mps = kInfinity;
  double envelope[3] = {kInfinity, kInfinity, kInfinity};
  // Ordering for the report: the MEDIUM envelope first, the LOW one for ties (and when no
  // point of either stretch binds MEDIUM).
  bool binds_earlier_than(const Stretch& other) const {
    if (envelope[1] != other.envelope[1]) return envelope[1] < other.envelope[1];
    return envelope[0] < other.envelope[0];
  }
};

}  // namespace

AdviceResult advise(const RiskVehicle& vehicle, const OperatingPoint& point, double s_m,
                    std::span<const HorizonPoint> horizon, const AssessmentOptions& options,
                    const AdviceOptions& advice, SafeSpeedMemory* memory) {
  AdviceResult out;
  if (!vehicle.valid() || !detail::is_valid(point) || !std::isfinite(s_m) ||
      !detail::is_valid(options) || !valid_advice(advice)) {
    return out;
  }
  for (const HorizonPoint& h : horizon) {
    if (!detail::is_valid(h)) return out;
  }
  out.status = RiskStatus::kOk;
  if (memory) memory->bind(vehicle, options, advice);
  const double u = point.speed_mps;
  // Lateral utilization of the present state (point mass: kappa u^2 against g mu_y).
  const double lateral_now = std::abs(point.curvature_1pm) * u * u / (detail::kG * point.mu_y_max);
  const EnvelopeLevel* levels[3] = {&advice.low, &advice.medium, &advice.strong};
  double envelope[3] = {kInfinity, kInfinity, kInfinity};
  bool in_stretch = false;
  Stretch current, reported;
  bool have_reported = false;
  const HorizonPoint* previous = nullptr;
  PointSafeSpeeds speeds;
  bool warm = false;
  double warm_phi = 0.0, warm_rate = 0.0;
  const auto close_stretch = [&] {
    if (!in_stretch) return;
    in_stretch = false;
    ++out.hazard_count;
    if (!have_reported || current.binds_earlier_than(reported)) {
      reported = current;
      have_reported = true;
    }
  };
  for (const HorizonPoint& h : horizon) {
    const double distance = h.s_m - s_m;
    if (distance < 0.0) continue;
    ++out.points_assessed;
    if (previous == nullptr || !same_road(*previous, h)) {
      speeds = PointSafeSpeeds{};
      if (far_within_target(h, u, advice.low.hazard_utilization)) {
        previous = &h;
        close_stretch();
        continue;
      }
      // Pre-check: within a level's utilization at the present speed, that level's v_safe is
      // at least u and the point cannot bind it; only the others need the root find (seeded
      // at u, it finds the crossing below u). Utilization targets rise from LOW to STRONG.
      SteadyProbe probe(vehicle, h, point.chest_lean_rad, options);
      // Warm start from the previous probed sample (the road changes little from one to the
      // next), else from the point-mass roll.
      if (warm) {
        probe.phi = warm_phi;
        probe.rate = warm_rate;
      } else {
        probe.phi = detail::initial_roll(vehicle.constants(), h.curvature_1pm * u * u, h.bank_rad,
                                         point.chest_lean_rad);
      }
      const double zeta = u > 0.0 ? probe.utilization_at(u) : 0.0;
      warm = u > 0.0;
      warm_phi = probe.phi;
      warm_rate = probe.rate;
      for (int i = 0; i < 3; ++i) {
        const double target = levels[i]->hazard_utilization;
        if (!(zeta > target)) break;
        if (i > 0 && target == levels[i - 1]->hazard_utilization) {
          speeds.v[i] = speeds.v[i - 1];
        } else {
          ++out.root_finds;
          if (memory) {
            // No hint (0): the full search, through the same fallback.
            const HintedSearch search =
                safe_speed_from_hint(vehicle, h, point.chest_lean_rad, target, u,
                                     memory->hint(h, target, point.chest_lean_rad), options);
            speeds.v[i] = search.found.safe_speed_mps;
            if (search.bracketed_at_hint) ++out.hinted_root_finds;
            memory->remember(h, target, search.found);
          } else {
            speeds.v[i] = safe_speed_mps(vehicle, h, point.chest_lean_rad, target, u, options);
          }
        }
        speeds.binds[i] = speeds.v[i] < u;
      }
    }
    previous = &h;
    if (!speeds.binds[0]) {
      close_stretch();
      continue;
    }
    ++out.hazard_points;
    const double v_low = speeds.v[0];
    if (!in_stretch) {
      in_stretch = true;
      current = Stretch{};
      current.hazard = Hazard{h.s_m, h.s_m, h.s_m, v_low, v_low};
    }
    current.hazard.end_s_m = h.s_m;
    if (v_low < current.hazard.v_safe_mps) {
      current.hazard.v_safe_mps = v_low;
      current.hazard.binding_s_m = h.s_m;
    }
    if (h.speed_limit_mps > 0.0) current.limit_mps = std::min(current.limit_mps, h.speed_limit_mps);
    // The braking happens between here and the point, starting at the present lean and on
    // the lower of the two adhesions; it is over at the point (v_safe is a steady speed), so
    // the point's own lateral demand does not limit it.
    const double mu_x = std::min(point.mu_x_max, h.mu_x);
    for (int i = 0; i < 3; ++i) {
      if (!speeds.binds[i]) break;
      const double v = speeds.v[i];
      const double a = lean_aware_deceleration_mps2(levels[i]->deceleration_mps2,
                                                    advice.ellipse_share, mu_x, lateral_now);
      const double e = envelope_speed_mps(v, distance, levels[i]->reaction_time_s, a);
      envelope[i] = std::min(envelope[i], e);
      current.envelope[i] = std::min(current.envelope[i], e);
    }
  }
  close_stretch();
  if (!have_reported) return out;
  out.hazard_ahead = true;
  out.hazard = reported.hazard;
  out.hazard.recommended_speed_mps = std::min(reported.hazard.v_safe_mps, reported.limit_mps);
  // Points that do not bind a level have envelopes at or above u, so min(u, min over binding
  // points) is min(u, the envelope over every point) without solving the rest.
  out.envelope_low_mps = std::min(u, envelope[0]);
  out.envelope_medium_mps = std::min(u, envelope[1]);
  out.envelope_strong_mps = std::min(u, envelope[2]);
  const double v = out.hazard.v_safe_mps;
  const double room = out.hazard.binding_s_m - s_m - u * advice.medium.reaction_time_s;
  out.required_deceleration_mps2 = room > 0.0 ? (u * u - v * v) / (2.0 * room) : kInfinity;
  return out;
}

namespace {

// The slot of a point: its s alone (the road is compared on lookup), so that a point keeps its
// slot while the window slides over it.
std::size_t hash_s(double s_m) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &s_m, sizeof bits);
  bits ^= bits >> 33;
  bits *= 0xff51afd7ed558ccdULL;
  bits ^= bits >> 33;
  return static_cast<std::size_t>(bits);
}

bool same_point(const HorizonPoint& a, const HorizonPoint& b) {
  return a.s_m == b.s_m && same_road(a, b);
}

int level_of(const double (&targets)[3], double target) {
  for (int i = 0; i < 3; ++i) {
    if (targets[i] == target) return i;
  }
  return -1;
}

}  // namespace

std::size_t SafeSpeedMemory::slot(const HorizonPoint& point) {
  return hash_s(point.s_m) % kCapacity;
}

SafeSpeedMemory::Hint SafeSpeedMemory::hint(const HorizonPoint& point, double target,
                                            double chest_lean_rad) const {
  const Entry& e = entries_[slot(point)];
  if (!e.used || !same_point(e.point, point)) return {};
  const int i = level_of(e.target, target);
  if (i < 0) return {};
  Hint h = e.last[i];
  const Hint& b = e.before[i];
  const double step = h.chest_lean_rad - b.chest_lean_rad,
               ahead = chest_lean_rad - h.chest_lean_rad;
  // Only between close samples (a secant over a few sample steps, not an extrapolation far out).
  if (h.safe_speed_mps > 0.0 && b.safe_speed_mps > 0.0 && step != 0.0 &&
      std::abs(ahead) <= 4.0 * std::abs(step)) {
    const double w = ahead / step;
    h.safe_speed_mps += w * (h.safe_speed_mps - b.safe_speed_mps);
    h.roll_rad += w * (h.roll_rad - b.roll_rad);
    h.roll_rate_radps += w * (h.roll_rate_radps - b.roll_rate_radps);
  }
  return h;
}

void SafeSpeedMemory::remember(const HorizonPoint& point, double target, const Hint& found) {
  Entry& e = entries_[slot(point)];
  if (!e.used || !same_point(e.point, point)) e = Entry{true, point, {}, {}, {}};
  int i = level_of(e.target, target);
  if (i < 0) i = level_of(e.target, 0.0);
  if (i < 0) return;  // three levels at most
  e.target[i] = target;
  // Hints are finite speeds in the search's range only: +inf (no crossing) or 0 (even a crawl
  // exceeds the target) give no bracket to start from.
  const bool usable = std::isfinite(found.safe_speed_mps) && found.safe_speed_mps >= 1.0 &&
                      std::isfinite(found.roll_rad) && std::isfinite(found.roll_rate_radps);
  e.before[i] = usable ? e.last[i] : Hint{};
  e.last[i] = usable ? found : Hint{};
}

void SafeSpeedMemory::bind(const RiskVehicle& vehicle, const AssessmentOptions& options,
                           const AdviceOptions& advice) {
  const auto same_level = [](const EnvelopeLevel& a, const EnvelopeLevel& b) {
    return a.hazard_utilization == b.hazard_utilization;
  };
  const bool same = vehicle_ == &vehicle && options_.split == options.split &&
                    options_.front_brake_share == options.front_brake_share &&
                    options_.wheel_spin == options.wheel_spin &&
                    options_.utilization_target == options.utilization_target &&
                    same_level(advice_.low, advice.low) &&
                    same_level(advice_.medium, advice.medium) &&
                    same_level(advice_.strong, advice.strong);
  if (same) return;
  clear();
  vehicle_ = &vehicle;
  options_ = options;
  advice_ = advice;
}

void SafeSpeedMemory::clear() {
  std::fill(entries_.begin(), entries_.end(), Entry{});
  vehicle_ = nullptr;
}

std::size_t SafeSpeedMemory::size() const {
  return static_cast<std::size_t>(
      std::count_if(entries_.begin(), entries_.end(), [](const Entry& e) { return e.used; }));
}

RiskAssessment assess(const RiskVehicle& vehicle, const OperatingPoint& point, double s_m,
                      std::span<const HorizonPoint> horizon, const AssessmentOptions& options,
                      const AdviceOptions& advice, SafeSpeedMemory* memory) {
  RiskAssessment a;
  a.now = assess_roll(vehicle, point, options);
  if (a.now.status == RiskStatus::kInvalidInput) return a;
  PreviewState state;
  state.s_m = s_m;
  state.speed_mps = point.speed_mps;
  state.longitudinal_acceleration_mps2 = point.longitudinal_acceleration_mps2;
  state.chest_lean_rad = point.chest_lean_rad;
  a.ahead = preview(vehicle, state, horizon, options);
  a.advice = advise(vehicle, point, s_m, horizon, options, advice, memory);
  return a;
}

}  // namespace leanguard::risk
