// The hazard-anchored advice (docs/risk.md, "Speed advice") against independent truth: the
// point-mass steady turn, the braking envelope's closed form, a brute-force scan of every
// horizon sample, and invariants (no dependence on ax, monotonic in reaction time and
// deceleration, stretches where an independent per-point test says v_safe < u).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "components/risk/risk.hpp"
#include "tests/unit/risk/risk_test_support.hpp"

namespace lr = leanguard::risk;
using risk_test::kG;

namespace {

lr::HorizonPoint flat(double s, double curvature, double mu, double limit = 0.0) {
  lr::HorizonPoint p;
  p.s_m = s;
  p.curvature_1pm = curvature;
  p.mu_x = p.mu_y = mu;
  p.speed_limit_mps = limit;
  return p;
}

// Straight up to circle_start, then a circle of the radius to the end.
std::vector<lr::HorizonPoint> straight_then_circle(double circle_start, double radius, double mu,
                                                   double length) {
  std::vector<lr::HorizonPoint> h;
  for (double s = 0.0; s <= length + 1e-9; s += 1.0)
    h.push_back(flat(s, s >= circle_start ? 1.0 / radius : 0.0, mu));
  return h;
}

lr::OperatingPoint upright(double speed, double mu) {
  lr::OperatingPoint p;
  p.speed_mps = speed;
  p.mu_x_max = p.mu_y_max = mu;
  return p;
}

// The envelope's definition solved for u by bisection (independent of the closed form): the
// largest u with u t + (u^2 - v^2) / (2 a) <= d, or v when u = v already needs more than d.
double envelope_by_bisection(double v, double d, double t, double a) {
  if (v * t + 0.0 > d) return v;
  double lo = v, hi = 200.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (mid * t + (mid * mid - v * v) / (2.0 * a) <= d ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

TEST(RiskAdvice, EnvelopeSpeedSolvesItsEquation) {
  for (double v : {5.0, 15.0, 25.0}) {
    for (double d : {0.0, 10.0, 60.0, 200.0}) {
      for (double t : {0.0, 1.0, 2.5}) {
        for (double a : {2.5, 5.0}) {
          EXPECT_NEAR(lr::envelope_speed_mps(v, d, t, a), envelope_by_bisection(v, d, t, a), 1e-9)
              << v << " " << d << " " << t << " " << a;
        }
      }
    }
  }
}

TEST(RiskAdvice, LeanAwareDecelerationFollowsTheFrictionEllipse) {
  // Upright the level's deceleration applies as long as the share of the grip allows it.
  EXPECT_EQ(lr::lean_aware_deceleration_mps2(3.5, 0.7, 1.0, 0.0), 3.5);
  // Leaned at lateral utilization 0.8 on mu 0.6: 0.7 g 0.6 sqrt(1 - 0.64) = 0.252 g.
  EXPECT_NEAR(lr::lean_aware_deceleration_mps2(5.0, 0.7, 0.6, 0.8), 0.7 * kG * 0.6 * 0.6, 1e-12);
  EXPECT_EQ(lr::lean_aware_deceleration_mps2(5.0, 0.7, 1.0, 1.0), 0.0);
}

// Point masses on a flat circle: utilization = a_y / (g mu), so the speed at utilization T is
// sqrt(T g R mu) (the leaned masses' r^2 terms shift it by < 0.3 % at R = 200 m).
TEST(RiskAdvice, SafeSpeedOnACircleIsThePointMassClosedForm) {
  const lr::RiskVehicle v(risk_test::point_mass_vehicle());
  const double radius = 200.0;
  for (double mu : {0.4, 0.8, 1.1}) {
    lr::AdviceOptions advice;
    const auto h = straight_then_circle(50.0, radius, mu, 150.0);
    const double u = 45.0;
    const lr::AdviceResult r = lr::advise(v, upright(u, mu), 0.0, h, {}, advice);
    ASSERT_EQ(r.status, lr::RiskStatus::kOk);
    ASSERT_TRUE(r.hazard_ahead);
    const double expected = std::sqrt(advice.low.hazard_utilization * kG * radius * mu);
    EXPECT_NEAR(r.hazard.v_safe_mps / expected, 1.0, 3e-3) << "mu " << mu;
    EXPECT_EQ(r.hazard.recommended_speed_mps, r.hazard.v_safe_mps);  // no limit mapped
    EXPECT_EQ(r.hazard.start_s_m, 50.0);
    EXPECT_EQ(r.hazard.end_s_m, 150.0);
    EXPECT_EQ(r.hazard.binding_s_m, 50.0);  // ties: the nearest
  }
}

// Straight then circle, vehicle upright on the straight: every circle sample has the same
// v_safe, so the envelope is the closed form at the circle's first sample.
TEST(RiskAdvice, EnvelopeOnStraightThenCircleIsTheClosedForm) {
  const lr::RiskVehicle v(risk_test::point_mass_vehicle());
  const double radius = 80.0, mu = 1.0, start = 120.0, s = 7.0, u = 30.0;
  const auto h = straight_then_circle(start, radius, mu, 160.0);
  lr::AdviceOptions advice;
  const lr::AdviceResult r = lr::advise(v, upright(u, mu), s, h, {}, advice);
  ASSERT_TRUE(r.hazard_ahead);
  const lr::EnvelopeLevel* levels[] = {&advice.low, &advice.medium, &advice.strong};
  const double got[] = {r.envelope_low_mps, r.envelope_medium_mps, r.envelope_strong_mps};
  for (int i = 0; i < 3; ++i) {
    const double vc = lr::safe_speed_mps(v, flat(start, 1.0 / radius, mu), 0.0,
                                         levels[i]->hazard_utilization, 1.0);
    ASSERT_LT(vc, u);
    // Upright on mu 1 no level's deceleration exceeds 0.7 g: the levels' own values apply.
    const double a = levels[i]->deceleration_mps2, t = levels[i]->reaction_time_s;
    const double expected = std::min(u, envelope_by_bisection(vc, start - s, t, a));
    EXPECT_NEAR(got[i], expected, 1e-6) << "level " << i;
  }
  // The required deceleration: (u^2 - v^2) / (2 (d - u t_medium)) to the binding point.
  const double vs = r.hazard.v_safe_mps;
  EXPECT_NEAR(r.required_deceleration_mps2,
              (u * u - vs * vs) / (2.0 * (start - s - u * advice.medium.reaction_time_s)), 1e-9);
}

// A horizon with a clothoid, a tighter arc, a wet patch and a speed limit: the fast path
// (pre-check, arc cache, only binding points solved) equals a brute-force solve of every
// sample, and the hazard stretches are where an independent per-point check (section 7 at the
// present speed, ax = 0) puts the utilization above the LOW level's target.
TEST(RiskAdvice, FastPathEqualsBruteForceOverEveryPoint) {
  const lr::RiskVehicle v(risk_test::vehicle("sport_tourer"));
  std::vector<lr::HorizonPoint> h;
  for (int k = 0; k <= 150; ++k) {
    const double s = 100.0 + k;
    double kappa = 0.0, dk = 0.0, mu = 1.0;
    if (s >= 130.0 && s < 170.0) {
      dk = 1.0 / (120.0 * 40.0);  // clothoid to R = 120 m
      kappa = (s - 130.0) * dk;
    } else if (s >= 170.0) {
      kappa = s < 200.0 ? 1.0 / 120.0 : 1.0 / 70.0;
    }
    if (s >= 215.0 && s < 225.0) mu = 0.5;  // wet patch inside the tighter arc
    lr::HorizonPoint p = flat(s, kappa, mu, 25.0);
    p.dcurvature_ds_1pm2 = dk;
    h.push_back(p);
  }
  lr::AdviceOptions advice;
  for (double u : {18.0, 24.0, 31.0}) {
    lr::OperatingPoint now = upright(u, 1.0);
    now.chest_lean_rad = 0.05;
    const lr::AdviceResult r = lr::advise(v, now, 100.0, h, {}, advice);
    ASSERT_EQ(r.status, lr::RiskStatus::kOk);
    const lr::EnvelopeLevel* levels[] = {&advice.low, &advice.medium, &advice.strong};
    double brute[3] = {u, u, u};
    double lowest = std::numeric_limits<double>::infinity();
    std::vector<bool> above_target;
    for (const lr::HorizonPoint& p : h) {
      // Independent: section 7 at this point at speed u, steady.
      lr::OperatingPoint q = upright(u, p.mu_x);
      q.curvature_1pm = p.curvature_1pm;
      q.dcurvature_ds_1pm2 = p.dcurvature_ds_1pm2;
      q.chest_lean_rad = now.chest_lean_rad;
      const lr::RollAssessment ra = lr::assess_roll(v, q);
      above_target.push_back(ra.utilization_equ.max() > advice.low.hazard_utilization);
      for (int i = 0; i < 3; ++i) {
        // Solved from a crawl upward: the first crossing, whatever the present speed.
        const double vs =
            lr::safe_speed_mps(v, p, now.chest_lean_rad, levels[i]->hazard_utilization, 1.0);
        if (i == 0 && vs < u) lowest = std::min(lowest, vs);
        const double a = std::min(levels[i]->deceleration_mps2,
                                  advice.ellipse_share * kG * 1.0 * std::min(1.0, p.mu_x));
        brute[i] = std::min(
            brute[i], std::isfinite(vs)
                          ? envelope_by_bisection(vs, p.s_m - 100.0, levels[i]->reaction_time_s, a)
                          : brute[i]);
      }
    }
    const bool any =
        std::any_of(above_target.begin(), above_target.end(), [](bool b) { return b; });
    ASSERT_EQ(r.hazard_ahead, any) << "u " << u;
    if (!any) continue;
    EXPECT_NEAR(r.envelope_low_mps, brute[0], 1e-5) << "u " << u;
    EXPECT_NEAR(r.envelope_medium_mps, brute[1], 1e-5) << "u " << u;
    EXPECT_NEAR(r.envelope_strong_mps, brute[2], 1e-5) << "u " << u;
    // The reported stretch is a maximal run of samples above the target.
    const auto index = [&](double s) { return static_cast<std::size_t>(s - 100.0); };
    const std::size_t a = index(r.hazard.start_s_m), b = index(r.hazard.end_s_m);
    for (std::size_t k = a; k <= b; ++k) EXPECT_TRUE(above_target[k]) << "s " << h[k].s_m;
    if (a > 0) {
      EXPECT_FALSE(above_target[a - 1]);
    }
    if (b + 1 < h.size()) {
      EXPECT_FALSE(above_target[b + 1]);
    }
    // With one stretch its binding v_safe is the lowest of all; the limit caps the advice.
    if (r.hazard_count == 1) {
      EXPECT_NEAR(r.hazard.v_safe_mps, lowest, 1e-6);
    }
    EXPECT_EQ(r.hazard.recommended_speed_mps, std::min(r.hazard.v_safe_mps, 25.0));
    EXPECT_LE(r.hazard.recommended_speed_mps, 25.0);
  }
}

TEST(RiskAdvice, DoesNotDependOnTheCurrentAcceleration) {
  const lr::RiskVehicle v(risk_test::vehicle("sport_tourer"));
  const auto h = straight_then_circle(60.0, 60.0, 0.8, 150.0);
  lr::OperatingPoint p = upright(27.0, 0.8);
  const lr::AdviceResult base = lr::advise(v, p, 0.0, h);
  ASSERT_TRUE(base.hazard_ahead);
  for (double ax : {-6.0, -2.0, 3.0}) {
    p.longitudinal_acceleration_mps2 = ax;
    const lr::AdviceResult r = lr::advise(v, p, 0.0, h);
    EXPECT_EQ(r.hazard.v_safe_mps, base.hazard.v_safe_mps);
    EXPECT_EQ(r.hazard.start_s_m, base.hazard.start_s_m);
    EXPECT_EQ(r.hazard.end_s_m, base.hazard.end_s_m);
    EXPECT_EQ(r.envelope_low_mps, base.envelope_low_mps);
    EXPECT_EQ(r.envelope_medium_mps, base.envelope_medium_mps);
    EXPECT_EQ(r.envelope_strong_mps, base.envelope_strong_mps);
    EXPECT_EQ(r.required_deceleration_mps2, base.required_deceleration_mps2);
  }
}

TEST(RiskAdvice, MoreReactionTimeOrSofterBrakingLowersTheEnvelope) {
  const lr::RiskVehicle v(risk_test::vehicle("sport_tourer"));
  const auto h = straight_then_circle(140.0, 60.0, 1.0, 150.0);
  const lr::OperatingPoint p = upright(40.0, 1.0);
  double previous = std::numeric_limits<double>::infinity();
  for (double t : {0.0, 0.5, 1.0, 2.0, 3.0}) {
    lr::AdviceOptions a;
    a.low.reaction_time_s = a.medium.reaction_time_s = a.strong.reaction_time_s = t;
    const double e = lr::advise(v, p, 0.0, h, {}, a).envelope_medium_mps;
    EXPECT_LT(e, previous) << "t_r " << t;
    previous = e;
  }
  previous = 0.0;
  for (double d : {1.0, 2.0, 3.5, 5.0}) {
    lr::AdviceOptions a;
    a.low.deceleration_mps2 = a.medium.deceleration_mps2 = a.strong.deceleration_mps2 = d;
    const double e = lr::advise(v, p, 0.0, h, {}, a).envelope_medium_mps;
    EXPECT_GT(e, previous) << "a_c " << d;
    previous = e;
  }
}

TEST(RiskAdvice, LeanedBrakingOnLowGripLowersTheEnvelope) {
  const lr::RiskVehicle v(risk_test::vehicle("sport_tourer"));
  // In a bend now (R 150 m) with a tighter one ahead, on mu 0.6.
  std::vector<lr::HorizonPoint> h;
  for (double s = 0.0; s <= 150.0; s += 1.0)
    h.push_back(flat(s, s < 50.0 ? 1 / 150.0 : 1 / 50.0, 0.6));
  lr::OperatingPoint leaned = upright(24.0, 0.6);
  leaned.curvature_1pm = 1.0 / 150.0;
  lr::OperatingPoint straight = upright(24.0, 0.6);
  const lr::AdviceResult in_bend = lr::advise(v, leaned, 0.0, h);
  const lr::AdviceResult upright_now = lr::advise(v, straight, 0.0, h);
  ASSERT_TRUE(in_bend.hazard_ahead);
  // Lateral utilization now 24^2 / 150 / (0.6 g) = 0.65: MEDIUM's 3.5 m/s^2 is capped at
  // 0.7 g 0.6 sqrt(1 - 0.65^2) = 3.13 m/s^2; upright the cap 0.7 g 0.6 = 4.12 m/s^2 does not bind.
  ASSERT_LT(upright_now.envelope_medium_mps, 24.0);
  EXPECT_LT(in_bend.envelope_medium_mps, upright_now.envelope_medium_mps);
}

TEST(RiskAdvice, NoHazardMeansNoAdviceAndZeros) {
  const lr::RiskVehicle v(risk_test::vehicle("sport_tourer"));
  const auto h = straight_then_circle(100.0, 300.0, 1.0, 150.0);
  const lr::AdviceResult r = lr::advise(v, upright(20.0, 1.0), 0.0, h);
  ASSERT_EQ(r.status, lr::RiskStatus::kOk);
  EXPECT_FALSE(r.hazard_ahead);
  EXPECT_EQ(r.hazard_count, 0u);
  EXPECT_EQ(r.envelope_low_mps, 0.0);
  EXPECT_EQ(r.envelope_medium_mps, 0.0);
  EXPECT_EQ(r.envelope_strong_mps, 0.0);
  EXPECT_EQ(r.required_deceleration_mps2, 0.0);
  EXPECT_EQ(r.hazard.recommended_speed_mps, 0.0);
  // The pre-check: no sample within the target needed a root find.
  EXPECT_EQ(r.root_finds, 0u);
}

TEST(RiskAdvice, OfTwoHazardsTheOneBindingTheMediumEnvelopeIsReported) {
  const lr::RiskVehicle v(risk_test::vehicle("sport_tourer"));
  // A mild bend near (R 100 m) and a hairpin (R 25 m) farther: at 30 m/s the hairpin needs
  // action first although it is farther.
  std::vector<lr::HorizonPoint> h;
  for (double s = 0.0; s <= 150.0; s += 1.0) {
    double k = 0.0;
    if (s >= 40.0 && s < 60.0) k = 1.0 / 100.0;
    if (s >= 120.0) k = 1.0 / 25.0;
    h.push_back(flat(s, k, 1.0));
  }
  const lr::AdviceResult r = lr::advise(v, upright(30.0, 1.0), 0.0, h);
  ASSERT_EQ(r.hazard_count, 2u);
  EXPECT_EQ(r.hazard.start_s_m, 120.0);
  EXPECT_EQ(r.hazard.end_s_m, 150.0);
}

TEST(RiskAdvice, BadOptionsAreReportedNotGuessed) {
  const lr::RiskVehicle v(risk_test::vehicle("sport_tourer"));
  const auto h = straight_then_circle(60.0, 60.0, 0.8, 150.0);
  lr::AdviceOptions a;
  a.medium.reaction_time_s = 3.0;  // above LOW's: not concentric
  EXPECT_EQ(lr::advise(v, upright(27.0, 0.8), 0.0, h, {}, a).status, lr::RiskStatus::kInvalidInput);
  a = {};
  a.ellipse_share = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(lr::advise(v, upright(27.0, 0.8), 0.0, h, {}, a).status, lr::RiskStatus::kInvalidInput);
  auto bad = h;
  bad[10].speed_limit_mps = -1.0;
  EXPECT_EQ(lr::advise(v, upright(27.0, 0.8), 0.0, bad).status, lr::RiskStatus::kInvalidInput);
}
