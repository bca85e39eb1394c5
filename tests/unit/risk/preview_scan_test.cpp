// The preview (docs/model.md section 8) against a brute-force evaluation of the same horizon
// written here: at every sample the predicted speed comes from the test's own kinematics, the roll
// rate of paper eq. 3 from finite differences of the test's own roots (a fixed point, since the
// rate enters the balance), phi_equ from a scan of a_y - kappa u^2 from phi = 0 outward on a 0.05
// deg grid with bisection (the first root on the demanded side), and the admissible interval
// from a scan of max(E_f, E_r) - 1. Only the balance at one roll (evaluate_roll, checked
// against the plant's equations by risk_plant_consistency_tests and risk_brute_force_tests)
// is the library's; its Newton/bracketing solve, warm starts, acceptance tolerances,
// extrapolation along s, speed prediction, exceedance and peak logic and the safe-speed search
// are not used. The safe speed is checked as what it is defined to be (the crossing of the
// target by the test's steady utilization), the required deceleration by its closed form.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "components/risk/risk.hpp"
#include "tests/unit/risk/risk_test_support.hpp"

namespace lr = leanguard::risk;
using risk_test::kDeg;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kRollLimit = 80.0 * kDeg;
constexpr double kGrid = 0.05 * kDeg;

// One horizon sample as a quasi-static operating point at speed u with ax held, chest held and
// still, and the yaw acceleration r_dot fixed (the partials of eq. 3 hold it).
struct Sample {
  lr::HorizonPoint h;
  double speed = 0.0, ax = 0.0, chest = 0.0;
};

lr::OperatingPoint point_of(const Sample& x, double kappa, double speed) {
  lr::OperatingPoint p;
  p.speed_mps = speed;
  p.longitudinal_acceleration_mps2 = x.ax;
  p.curvature_1pm = kappa;
  // r_dot = dkappa/ds u^2 + kappa ax of the unperturbed sample, whatever kappa and u are here.
  const double r_dot = x.h.dcurvature_ds_1pm2 * x.speed * x.speed + x.h.curvature_1pm * x.ax;
  p.dcurvature_ds_1pm2 = speed > 0.0 ? (r_dot - kappa * x.ax) / (speed * speed) : 0.0;
  p.chest_lean_rad = x.chest;
  p.bank_rad = x.h.bank_rad;
  p.mu_x_max = x.h.mu_x;
  p.mu_y_max = x.h.mu_y;
  return p;
}

struct Context {
  const lr::RiskVehicle* v;
  lr::AssessmentOptions o;
};

double residual(const Context& c, const lr::OperatingPoint& p, double phi, double rate) {
  return lr::evaluate_roll(*c.v, p, phi, rate, c.o).lateral_acceleration_mps2 -
         p.curvature_1pm * p.speed_mps * p.speed_mps;
}

// Bisection of the residual's sign change in [a, b] (sign of f0 at a).
double bisect(const Context& c, const lr::OperatingPoint& p, double rate, double a, double b,
              double f0) {
  for (int j = 0; j < 200 && std::abs(b - a) > 1e-15; ++j) {
    const double m = 0.5 * (a + b);
    if (residual(c, p, m, rate) * f0 > 0.0) {
      a = m;
    } else {
      b = m;
    }
  }
  return 0.5 * (a + b);
}

struct Root {
  bool found = false;
  double phi = 0.0;
};

// The first root on the demanded side: scan from 0 outward on the 0.05 deg grid.
Root first_root(const Context& c, const lr::OperatingPoint& p, double rate) {
  const double f0 = residual(c, p, 0.0, rate);
  if (f0 == 0.0) return {true, 0.0};
  const double direction = f0 > 0.0 ? 1.0 : -1.0;
  double inside = 0.0;
  for (int i = 1; i * kGrid <= kRollLimit + 1e-12; ++i) {
    const double x = direction * i * kGrid;
    if (residual(c, p, x, rate) * f0 <= 0.0) return {true, bisect(c, p, rate, inside, x, f0)};
    inside = x;
  }
  return {};
}

// The root next to phi (used for the finite differences, where kappa or u moved slightly):
// widen a bracket around phi until the residual changes sign, then bisect.
double nearby_root(const Context& c, const lr::OperatingPoint& p, double rate, double phi) {
  for (double w = 1e-6; w < 0.1; w *= 4.0) {
    const double fa = residual(c, p, phi - w, rate), fb = residual(c, p, phi + w, rate);
    if (fa * fb <= 0.0) return bisect(c, p, rate, phi - w, phi + w, fa);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

// phi_equ and the roll rate p of paper eq. 3 at one sample: p = dphi_equ/dkappa dkappa/ds u +
// dphi_equ/du ax (chest still), the partials by central differences of the root with p, r_dot
// and ax held; p enters the balance, so iterate to the fixed point.
struct Equilibrium {
  bool found = false;
  double phi = 0.0, rate = 0.0;
};

Equilibrium equilibrium(const Context& c, const Sample& x) {
  const double kappa = x.h.curvature_1pm, u = x.speed;
  const lr::OperatingPoint p = point_of(x, kappa, u);
  Equilibrium e;
  Root root = first_root(c, p, 0.0);
  if (!root.found) return e;
  double rate = 0.0, phi = root.phi;
  const double hk = 1e-6, hu = 1e-4;
  for (int iteration = 0; iteration < 50; ++iteration) {
    double d_kappa = 0.0, d_u = 0.0;
    if (x.h.dcurvature_ds_1pm2 != 0.0 && u > 0.0) {
      d_kappa = (nearby_root(c, point_of(x, kappa + hk, u), rate, phi) -
                 nearby_root(c, point_of(x, kappa - hk, u), rate, phi)) /
                (2.0 * hk);
    }
    if (x.ax != 0.0 && u > 0.0) {
      d_u = u > 2.0 * hu ? (nearby_root(c, point_of(x, kappa, u + hu), rate, phi) -
                            nearby_root(c, point_of(x, kappa, u - hu), rate, phi)) /
                               (2.0 * hu)
                         : (nearby_root(c, point_of(x, kappa, u + hu), rate, phi) - phi) / hu;
    }
    const double next = d_kappa * x.h.dcurvature_ds_1pm2 * u + d_u * x.ax;
    if (!std::isfinite(next)) return e;
    const bool settled = std::abs(next - rate) <= 1e-10 * (1.0 + std::abs(rate));
    rate = next;
    phi = nearby_root(c, p, rate, phi);
    if (!std::isfinite(phi)) return e;
    if (settled) break;
  }
  // Still the first root on the demanded side at the final rate?
  root = first_root(c, p, rate);
  if (!root.found) return e;
  e.found = true;
  e.phi = root.phi;
  e.rate = rate;
  return e;
}

double utilization_at(const Context& c, const lr::OperatingPoint& p, double phi, double rate) {
  const lr::RollEvaluation r = lr::evaluate_roll(*c.v, p, phi, rate, c.o);
  return std::sqrt(std::clamp(std::max(r.front_ellipse, r.rear_ellipse), 0.0, 100.0));
}

// Admissible interval by scan: the grid rolls with max(E_f, E_r) <= 1 connected to the grid
// roll of least utilization, ends refined by bisection. Empty: found = false.
struct Interval {
  bool found = false;
  double lo = 0.0, hi = 0.0;
};

Interval admissible_interval(const Context& c, const lr::OperatingPoint& p, double rate) {
  const double coarse = 0.25 * kDeg;
  const int n = static_cast<int>(2.0 * kRollLimit / coarse) + 1;
  std::vector<double> g(static_cast<std::size_t>(n));
  auto roll = [&](int i) { return -kRollLimit + i * coarse; };
  auto excess = [&](double phi) {
    const lr::RollEvaluation r = lr::evaluate_roll(*c.v, p, phi, rate, c.o);
    return std::max(r.front_ellipse, r.rear_ellipse) - 1.0;
  };
  int best = 0;
  for (int i = 0; i < n; ++i) {
    g[static_cast<std::size_t>(i)] = excess(roll(i));
    if (g[static_cast<std::size_t>(i)] < g[static_cast<std::size_t>(best)]) best = i;
  }
  Interval out;
  if (g[static_cast<std::size_t>(best)] > 0.0) return out;
  int lo = best, hi = best;
  while (hi + 1 < n && g[static_cast<std::size_t>(hi + 1)] <= 0.0) ++hi;
  while (lo > 0 && g[static_cast<std::size_t>(lo - 1)] <= 0.0) --lo;
  auto refine = [&](double inside, double outside) {
    for (int j = 0; j < 100 && std::abs(outside - inside) > 1e-13; ++j) {
      const double m = 0.5 * (inside + outside);
      (excess(m) <= 0.0 ? inside : outside) = m;
    }
    return 0.5 * (inside + outside);
  };
  out.found = true;
  out.lo = lo > 0 ? refine(roll(lo), roll(lo - 1)) : -kRollLimit;
  out.hi = hi + 1 < n ? refine(roll(hi), roll(hi + 1)) : kRollLimit;
  return out;
}

// The brute-force truth at one sample.
struct Truth {
  double distance = 0.0, speed = 0.0, utilization = 0.0;
  bool exceeded = false;  // phi_equ outside the admissible interval, or none of them exists
};

Truth truth_at(const Context& c, const Sample& x, double distance) {
  Truth t;
  t.distance = distance;
  t.speed = x.speed;
  const Equilibrium e = equilibrium(c, x);
  if (!e.found) {  // no lean follows the path: the library reports the cap
    t.utilization = 10.0;
    t.exceeded = true;
    return t;
  }
  const lr::OperatingPoint p = point_of(x, x.h.curvature_1pm, x.speed);
  t.utilization = utilization_at(c, p, e.phi, e.rate);
  const Interval in = admissible_interval(c, p, e.rate);
  t.exceeded = !in.found || !(e.phi > in.lo && e.phi < in.hi);
  return t;
}

// Steady utilization (ax = 0) at one point and speed, for the safe speed.
double steady_utilization(const Context& c, const lr::HorizonPoint& h, double chest, double speed) {
  Sample x{h, speed, 0.0, chest};
  const Equilibrium e = equilibrium(c, x);
  if (!e.found) return 10.0;
  return utilization_at(c, point_of(x, h.curvature_1pm, speed), e.phi, e.rate);
}

struct Horizon {
  std::vector<lr::HorizonPoint> points;
  lr::PreviewState state;
};

// Straights, clothoid ramps, arcs and curvature steps; bank and mu patches; even and uneven
// spacing; braking (sometimes to a stop inside the horizon), cruising, accelerating.
Horizon random_horizon(std::mt19937_64& rng, int index) {
  auto uni = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  Horizon out;
  lr::PreviewState& st = out.state;
  st.speed_mps = uni(4.0, 38.0);
  const int kind = index % 4;
  st.longitudinal_acceleration_mps2 = kind == 0   ? 0.0
                                      : kind == 1 ? uni(-4.0, -0.3)
                                      : kind == 2 ? uni(0.2, 2.5)
                                                  : uni(-1.0, 1.0);
  st.chest_lean_rad = uni(-0.15, 0.15);
  const double spacing = index % 3 == 0 ? 0.5 : (index % 3 == 1 ? 1.0 : 2.0);
  const bool uneven = index % 5 == 4;
  // Up to ~1.2 g of lateral demand at the entry speed: some bends exceed the grip.
  const double kappa_max = std::min(0.05, 12.0 / (st.speed_mps * st.speed_mps));
  double s = uni(-3.0, 0.0), kappa = 0.0, bank = 0.0, mu = uni(0.4, 1.1);
  st.s_m = s + uni(0.0, 2.0 * spacing);  // the first sample or two lie behind the vehicle
  constexpr std::size_t kSamples = 90;
  while (out.points.size() < kSamples) {
    const int segment = static_cast<int>(uni(0.0, 4.0));
    const double length = uni(8.0, 60.0);
    const double target = segment == 0 ? 0.0 : uni(-1.0, 1.0) * kappa_max;
    if (segment == 3) kappa = target;  // a step: dkappa/ds stays 0 at the samples
    const double slope = segment == 1 ? (target - kappa) / length : 0.0;
    if (uni(0.0, 1.0) < 0.3) bank = uni(-0.08, 0.08);
    if (uni(0.0, 1.0) < 0.3) mu = uni(0.4, 1.1);
    for (double x = 0.0; x < length && out.points.size() < kSamples;) {
      lr::HorizonPoint p;
      p.s_m = s;
      p.curvature_1pm = kappa;
      p.dcurvature_ds_1pm2 = slope;
      p.bank_rad = bank;
      p.mu_x = mu;
      p.mu_y = uni(0.0, 1.0) < 0.9 ? mu : mu * uni(0.8, 1.0);
      out.points.push_back(p);
      const double ds = uneven ? spacing * uni(0.4, 1.6) : spacing;
      kappa += slope * ds;
      s += ds;
      x += ds;
    }
    if (segment == 2) kappa = target;  // an arc
  }
  return out;
}

TEST(RiskPreviewScan, RandomHorizonsAgreeWithABruteForceScan) {
  std::mt19937_64 rng(20261215);
  const char* names[] = {"sport_tourer", "paper", "scooter"};
  std::vector<lr::RiskVehicle> vehicles;
  for (const char* name : names) vehicles.emplace_back(risk_test::vehicle(name));
  // Tolerances. phi_equ of the preview is accurate to ~1e-6 rad (docs/risk.md section 3.7: Newton
  // accepted at a step < 1e-5 rad, the roll rate to 3e-6 relative, which moves phi_equ by
  // < 0.05 rad per rad/s); the test's roots are bisected to 1e-15 rad and its rate comes from
  // central differences (truncation ~h^2 phi''' ~ 1e-10 relative, rounding 1e-15 / 1e-6 = 1e-9
  // rad/s). The utilization's slope is below ~20 per rad for utilizations up to the cap, so
  // 2e-5 covers both (measured worst printed below: ~1e-6).
  constexpr double kUtilTol = 2e-5;
  constexpr double kTimeTol = 1e-9;
  constexpr int kHorizons = 150;
  int horizons = 0, samples = 0, exceedances = 0, stops = 0, safe_checked = 0, safe_inf = 0;
  double worst_peak = 0.0, worst_safe = 0.0;
  for (int index = 0; index < kHorizons; ++index) {
    const lr::RiskVehicle& v = vehicles[static_cast<std::size_t>(index % 3)];
    ASSERT_TRUE(v.valid());
    Context c{&v, {}};
    if (index % 2 == 1) c.o.split = lr::LongitudinalSplit::kBrakeDistribution;
    if (index % 4 >= 2) c.o.wheel_spin = leanguard::model::WheelSpinCoupling::kLiteralLagrangian;
    c.o.utilization_target = index % 6 == 5 ? 0.8 : 1.0;
    const Horizon hz = random_horizon(rng, index);
    const lr::PreviewState& st = hz.state;
    const lr::PreviewResult r = lr::preview(v, st, hz.points, c.o);
    ASSERT_EQ(r.status, lr::RiskStatus::kOk) << index;
    ++horizons;

    // The test's own kinematics: u^2 = u0^2 + 2 ax d while it stays >= 0 (docs/model.md section 8),
    // time from d = u0 t + ax t^2 / 2 in the form that needs no division by ax.
    std::vector<Truth> truth;
    std::vector<const lr::HorizonPoint*> where;
    bool stopped = false;
    for (const lr::HorizonPoint& h : hz.points) {
      const double d = h.s_m - st.s_m;
      if (d < 0.0) continue;
      const double u_sq = st.speed_mps * st.speed_mps + 2.0 * st.longitudinal_acceleration_mps2 * d;
      if (u_sq < 0.0) {
        stopped = true;
        break;
      }
      const double u = std::sqrt(u_sq);
      truth.push_back(truth_at(
          c, Sample{h, u, u > 0.0 ? st.longitudinal_acceleration_mps2 : 0.0, st.chest_lean_rad},
          d));
      where.push_back(&h);
      if (u == 0.0) {
        stopped = true;
        break;
      }
    }
    if (stopped) ++stops;
    ASSERT_EQ(r.points_assessed, truth.size()) << index;
    samples += static_cast<int>(truth.size());
    ASSERT_FALSE(truth.empty());

    // First exceedance: every sample before the reported one is within the interval (beyond
    // the tolerance band around utilization 1), the reported one is outside it (or at 1 within
    // the band); none reported: none outside.
    auto clearly_exceeded = [&](const Truth& t) {
      return t.exceeded && t.utilization >= 1.0 + kUtilTol;
    };
    auto maybe_exceeded = [&](const Truth& t) {
      return t.exceeded || t.utilization >= 1.0 - kUtilTol;
    };
    std::size_t first = truth.size();
    if (r.exceedance_found) {
      for (std::size_t i = 0; i < truth.size(); ++i) {
        if (where[i]->s_m == r.exceedance_s_m) first = i;
      }
      ASSERT_LT(first, truth.size()) << index;
      EXPECT_TRUE(maybe_exceeded(truth[first]))
          << index << " sample " << first << " util " << truth[first].utilization;
      EXPECT_DOUBLE_EQ(r.exceedance_distance_m, truth[first].distance) << index;
      const double t_own = 2.0 * truth[first].distance / (st.speed_mps + truth[first].speed);
      EXPECT_NEAR(r.exceedance_time_s, t_own, kTimeTol * (1.0 + t_own)) << index;
      ++exceedances;
    }
    for (std::size_t i = 0; i < first && i < truth.size(); ++i) {
      EXPECT_FALSE(clearly_exceeded(truth[i]))
          << index << " sample " << i << " of " << truth.size() << " util " << truth[i].utilization
          << (r.exceedance_found ? " before the reported" : " none reported");
    }
    // Where the truth is far from the boundary, its two notions of exceedance (outside the
    // interval, utilization at phi_equ >= 1) agree.
    for (const Truth& t : truth) {
      if (std::abs(t.utilization - 1.0) > kUtilTol) {
        EXPECT_EQ(t.exceeded, t.utilization > 1.0) << index << " util " << t.utilization;
      }
    }

    // Peak utilization and the binding point: the highest, nearest of (near) ties.
    double peak = 0.0;
    for (const Truth& t : truth) peak = std::max(peak, t.utilization);
    std::size_t bind = truth.size();
    for (std::size_t i = 0; i < truth.size(); ++i) {
      if (where[i]->s_m == r.peak_s_m) bind = i;
    }
    ASSERT_LT(bind, truth.size()) << index;
    EXPECT_NEAR(r.peak_utilization, peak, kUtilTol) << index;
    worst_peak = std::max(worst_peak, std::abs(r.peak_utilization - peak));
    EXPECT_GE(truth[bind].utilization, peak - 2.0 * kUtilTol) << index;
    for (std::size_t i = 0; i < bind; ++i) {
      EXPECT_LT(truth[i].utilization, truth[bind].utilization + 2.0 * kUtilTol) << index;
    }
    EXPECT_DOUBLE_EQ(r.peak_distance_m, truth[bind].distance) << index;
    EXPECT_NEAR(r.peak_predicted_speed_mps, truth[bind].speed, 1e-12 * (1.0 + truth[bind].speed))
        << index;

    // Safe speed at the binding point: admissible (steady utilization <= target) up to it,
    // not beyond it; +inf: admissible up to 120 m/s. Checked on a grid between the predicted
    // speed and the answer (the search starts there) and at the crossing itself.
    const lr::HorizonPoint& b = *where[bind];
    const double target = c.o.utilization_target;
    const double guess = std::max(truth[bind].speed, 1.0);
    auto steady = [&](double speed) { return steady_utilization(c, b, st.chest_lean_rad, speed); };
    if (std::isinf(r.safe_speed_mps)) {
      ++safe_inf;
      for (double speed = guess; speed <= 120.0; speed += (120.0 - guess) / 8.0 + 1e-9) {
        EXPECT_LE(steady(speed), target + kUtilTol) << index << " at " << speed;
      }
      EXPECT_LE(steady(120.0), target + kUtilTol) << index;
    } else if (r.safe_speed_mps > 0.0) {
      ++safe_checked;
      const double vs = r.safe_speed_mps;
      const double at = steady(vs);
      EXPECT_NEAR(at, target, kUtilTol) << index << " safe " << vs;
      worst_safe = std::max(worst_safe, std::abs(at - target));
      EXPECT_GT(steady(vs * 1.01), target - kUtilTol) << index;
      EXPECT_LT(steady(vs * 0.99), target + kUtilTol) << index;
      const double a = std::min(guess, vs), z = std::max(guess, vs);
      for (int k = 1; k < 6; ++k) {
        const double speed = a + (z - a) * k / 6.0;
        if (std::abs(speed - vs) < 0.02 * vs) continue;
        // Between the search's start and the answer the steady utilization stays on one side.
        if (vs >= guess) {
          EXPECT_LE(steady(speed), target + kUtilTol) << index << " at " << speed;
        } else {
          EXPECT_GE(steady(speed), target - kUtilTol) << index << " at " << speed;
        }
      }
    }
    // Required deceleration: (u0^2 - u_safe^2) / (2 d) when faster than the safe speed, +inf at
    // the binding point itself, 0 otherwise.
    const double u0 = st.speed_mps, d = truth[bind].distance;
    double decel = 0.0;
    if (std::isfinite(r.safe_speed_mps) && u0 > r.safe_speed_mps) {
      decel = d > 1e-9 ? (u0 - r.safe_speed_mps) * (u0 + r.safe_speed_mps) / (2.0 * d) : kInf;
    }
    if (std::isinf(decel)) {
      EXPECT_TRUE(std::isinf(r.required_deceleration_mps2)) << index;
    } else {
      EXPECT_NEAR(r.required_deceleration_mps2, decel, 1e-9 * (1.0 + decel)) << index;
    }
  }
  EXPECT_EQ(horizons, kHorizons);
  // The random set must exercise what it claims to: exceedances, stops, finite and infinite
  // safe speeds.
  EXPECT_GE(exceedances, 10);
  EXPECT_GE(stops, 3);
  EXPECT_GE(safe_checked, 20);
  EXPECT_GE(safe_inf, 1);
  std::printf(
      "%d horizons, %d samples, %d with an exceedance, %d stopping early; %d finite safe speeds "
      "(%d +inf); worst |peak - scan| %.2e, worst |steady util at safe speed - target| %.2e\n",
      horizons, samples, exceedances, stops, safe_checked, safe_inf, worst_peak, worst_safe);
}

}  // namespace
