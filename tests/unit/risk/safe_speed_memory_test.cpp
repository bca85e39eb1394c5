// SafeSpeedMemory (risk.hpp): an advice that starts its safe-speed searches from the previous
// assessment's answers equals a fresh advice, sample after sample along a ride, and across
// everything that makes the hints wrong: another vehicle, other options, another road at the
// same s, a shifted s grid, a reset. The fresh advice is checked against brute force in
// risk_advice_tests; here each safe speed is also checked against its definition (the steady
// utilization of assess_roll at ax = 0 crosses the level's target there).
#include <gtest/gtest.h>

#include <cmath>
#include <span>
#include <vector>

#include "components/risk/risk.hpp"
#include "tests/unit/risk/risk_test_support.hpp"

namespace lr = leanguard::risk;

namespace {

// The safe-speed search's own tolerance (Brent to 1e-7 m/s) taken twice, once per search, with
// room for the flat utilization near some crossings: what a fresh and a hinted search may differ
// by.
constexpr double kSpeedTol_mps = 1e-6;

// A bend on a 1 m grid from s0: the curvature linear between the knots (distance into the bend,
// share of 1 / r_m): straight, clothoid, arc, clothoid, straight.
std::vector<lr::HorizonPoint> bend(double s0, double r_m, double mu, int n = 400) {
  constexpr double kKnots[][2] = {{0, 0}, {60, 0}, {120, 1}, {220, 1}, {280, 0}, {1e9, 0}};
  std::vector<lr::HorizonPoint> h(static_cast<std::size_t>(n));
  for (std::size_t k = 0; k < h.size(); ++k) {
    const double x = static_cast<double>(k);
    std::size_t j = 0;
    while (kKnots[j + 1][0] <= x) ++j;
    const double slope = (kKnots[j + 1][1] - kKnots[j][1]) / (kKnots[j + 1][0] - kKnots[j][0]);
    h[k].s_m = s0 + x;
    h[k].curvature_1pm = (kKnots[j][1] + slope * (x - kKnots[j][0])) / r_m;
    h[k].dcurvature_ds_1pm2 = slope / r_m;
    h[k].bank_rad = -0.02;
    h[k].mu_x = h[k].mu_y = mu;
  }
  return h;
}

lr::OperatingPoint state(double speed, double chest_lean) {
  lr::OperatingPoint p;
  p.speed_mps = speed;
  p.longitudinal_acceleration_mps2 = -0.5;
  p.chest_lean_rad = chest_lean;
  p.mu_x_max = p.mu_y_max = 0.7;
  return p;
}

void expect_same_advice(const lr::AdviceResult& fresh, const lr::AdviceResult& hinted,
                        const char* where) {
  ASSERT_EQ(fresh.status, hinted.status) << where;
  EXPECT_EQ(fresh.points_assessed, hinted.points_assessed) << where;
  EXPECT_EQ(fresh.hazard_points, hinted.hazard_points) << where;
  EXPECT_EQ(fresh.root_finds, hinted.root_finds) << where;
  EXPECT_EQ(fresh.hazard_count, hinted.hazard_count) << where;
  ASSERT_EQ(fresh.hazard_ahead, hinted.hazard_ahead) << where;
  EXPECT_EQ(fresh.hazard.start_s_m, hinted.hazard.start_s_m) << where;
  EXPECT_EQ(fresh.hazard.end_s_m, hinted.hazard.end_s_m) << where;
  EXPECT_EQ(fresh.hazard.binding_s_m, hinted.hazard.binding_s_m) << where;
  EXPECT_NEAR(fresh.hazard.v_safe_mps, hinted.hazard.v_safe_mps, kSpeedTol_mps) << where;
  EXPECT_NEAR(fresh.hazard.recommended_speed_mps, hinted.hazard.recommended_speed_mps,
              kSpeedTol_mps)
      << where;
  EXPECT_NEAR(fresh.envelope_low_mps, hinted.envelope_low_mps, kSpeedTol_mps) << where;
  EXPECT_NEAR(fresh.envelope_medium_mps, hinted.envelope_medium_mps, kSpeedTol_mps) << where;
  EXPECT_NEAR(fresh.envelope_strong_mps, hinted.envelope_strong_mps, kSpeedTol_mps) << where;
  const double d = fresh.required_deceleration_mps2;
  if (std::isfinite(d)) {
    EXPECT_NEAR(d, hinted.required_deceleration_mps2, 1e-5 * (1.0 + d)) << where;
  } else {
    EXPECT_EQ(d, hinted.required_deceleration_mps2) << where;
  }
}

// Steady utilization at the binding point and a speed, by assess_roll (the four-direction jet
// and the full root check: not the advice's probe).
double steady_utilization(const lr::RiskVehicle& v, const lr::HorizonPoint& h, double chest,
                          double speed) {
  lr::OperatingPoint q;
  q.speed_mps = speed;
  q.curvature_1pm = h.curvature_1pm;
  q.dcurvature_ds_1pm2 = h.dcurvature_ds_1pm2;
  q.bank_rad = h.bank_rad;
  q.mu_x_max = h.mu_x;
  q.mu_y_max = h.mu_y;
  q.chest_lean_rad = chest;
  return lr::assess_roll(v, q).utilization_equ.max();
}

std::span<const lr::HorizonPoint> ahead_of(const std::vector<lr::HorizonPoint>& h, double s_m,
                                           std::size_t n) {
  std::size_t first = 0;
  while (first < h.size() && h[first].s_m < s_m) ++first;
  return std::span<const lr::HorizonPoint>(h).subspan(first, std::min(n, h.size() - first));
}

}  // namespace

// Consecutive samples at 200 Hz into a bend: the speed falls, the chest lean sways, the window
// slides along the grid. Every hinted advice equals the fresh one, and the hinted searches did
// take their hints (the memory holds the window's binding points).
TEST(RiskSafeSpeedMemory, RideEqualsFreshAdviceSampleBySample) {
  const lr::RiskVehicle v(risk_test::vehicle("sport_tourer"));
  const std::vector<lr::HorizonPoint> road = bend(0.0, 80.0, 0.7, 700);
  const lr::AdviceOptions advice;
  lr::SafeSpeedMemory memory;
  double s = 0.0, u = 24.0;
  int hazards = 0;
  std::size_t root_finds = 0, from_hints = 0;
  for (int i = 0; i < 1500; ++i) {
    const double t = 0.005 * i;
    const lr::OperatingPoint p = state(u, 0.04 * std::sin(1.7 * t));
    const auto window = ahead_of(road, s, 200);
    const lr::AdviceResult fresh = lr::advise(v, p, s, window, {}, advice);
    const lr::AdviceResult hinted = lr::advise(v, p, s, window, {}, advice, &memory);
    expect_same_advice(fresh, hinted, ("sample " + std::to_string(i)).c_str());
    EXPECT_EQ(fresh.hinted_root_finds, 0u);
    root_finds += hinted.root_finds;
    from_hints += hinted.hinted_root_finds;
    if (hinted.hazard_ahead) {
      ++hazards;
      // The hinted v_safe is the crossing of the LOW target by the steady utilization.
      if (i % 100 == 0) {
        const lr::HorizonPoint* b = nullptr;
        for (const lr::HorizonPoint& h : window) {
          if (h.s_m == hinted.hazard.binding_s_m) b = &h;
        }
        ASSERT_NE(b, nullptr);
        const double vs = hinted.hazard.v_safe_mps, target = advice.low.hazard_utilization;
        EXPECT_NEAR(steady_utilization(v, *b, p.chest_lean_rad, vs), target, 2e-5) << i;
        EXPECT_GT(steady_utilization(v, *b, p.chest_lean_rad, vs * 1.01), target) << i;
        EXPECT_LT(steady_utilization(v, *b, p.chest_lean_rad, vs * 0.99), target) << i;
      }
    }
    s += u * 0.005;
    u -= 0.5 * 0.005;
  }
  EXPECT_GT(hazards, 500);  // the ride does meet the bend as a hazard
  // Almost every search after the first sample at a point started from its hint.
  EXPECT_GT(static_cast<double>(from_hints), 0.9 * static_cast<double>(root_finds));
  EXPECT_GT(memory.size(), 0u);
  EXPECT_LE(memory.size(), lr::SafeSpeedMemory::kCapacity);
}

// Hints that are wrong for the present inputs are only slow: another vehicle (the memory starts
// over), other levels, another road at the same s (a new map), an s grid shifted by half a
// metre, a jump back to the start, a reset.
TEST(RiskSafeSpeedMemory, WrongHintsStillGiveTheFreshAnswer) {
  const lr::RiskVehicle sport(risk_test::vehicle("sport_tourer"));
  const lr::RiskVehicle scooter(risk_test::vehicle("scooter"));
  const lr::AdviceOptions advice;
  lr::AdviceOptions harder;
  harder.low.hazard_utilization = 0.55;
  harder.medium.hazard_utilization = 0.75;
  struct Case {
    const char* name;
    const lr::RiskVehicle* vehicle;
    std::vector<lr::HorizonPoint> road;
    double s_m, speed_mps, chest_rad;
    const lr::AdviceOptions* advice;
    bool reset;
  };
  const std::vector<Case> cases = {
      {"warm up", &sport, bend(0.0, 80.0, 0.7), 40.0, 24.0, 0.0, &advice, false},
      {"same again", &sport, bend(0.0, 80.0, 0.7), 40.0, 24.0, 0.0, &advice, false},
      {"other vehicle", &scooter, bend(0.0, 80.0, 0.7), 40.0, 24.0, 0.0, &advice, false},
      {"back to the first", &sport, bend(0.0, 80.0, 0.7), 40.0, 24.0, 0.0, &advice, false},
      {"other levels", &sport, bend(0.0, 80.0, 0.7), 40.0, 24.0, 0.0, &harder, false},
      {"tighter road, same s", &sport, bend(0.0, 50.0, 0.7), 40.0, 24.0, 0.0, &advice, false},
      {"wetter road, same s", &sport, bend(0.0, 50.0, 0.4), 40.0, 24.0, 0.0, &advice, false},
      {"grid shifted 0.5 m", &sport, bend(0.5, 50.0, 0.4), 40.0, 24.0, 0.0, &advice, false},
      {"much slower", &sport, bend(0.5, 50.0, 0.4), 40.0, 14.0, 0.0, &advice, false},
      {"leaning in", &sport, bend(0.5, 50.0, 0.4), 40.0, 14.0, 0.3, &advice, false},
      {"back to the start", &sport, bend(0.0, 80.0, 0.7), 0.0, 30.0, 0.0, &advice, false},
      {"after a reset", &sport, bend(0.0, 80.0, 0.7), 0.0, 30.0, 0.0, &advice, true},
  };
  lr::SafeSpeedMemory memory;
  int with_hazard = 0;
  for (const Case& c : cases) {
    if (c.reset) {
      memory.clear();
      EXPECT_EQ(memory.size(), 0u);
    }
    const lr::OperatingPoint p = state(c.speed_mps, c.chest_rad);
    const auto window = ahead_of(c.road, c.s_m, 300);
    const lr::AdviceResult fresh = lr::advise(*c.vehicle, p, c.s_m, window, {}, *c.advice);
    const lr::AdviceResult hinted =
        lr::advise(*c.vehicle, p, c.s_m, window, {}, *c.advice, &memory);
    expect_same_advice(fresh, hinted, c.name);
    if (fresh.hazard_ahead) ++with_hazard;
  }
  EXPECT_GE(with_hazard, 10);  // the cases do exercise the root finds
}

// assess with a memory is assess: section 7 now and the preview are untouched (bit for bit), the
// advice as above.
TEST(RiskSafeSpeedMemory, AssessWithMemoryKeepsNowAndPreviewBitForBit) {
  const lr::RiskVehicle v(risk_test::vehicle("sport_tourer"));
  const std::vector<lr::HorizonPoint> road = bend(0.0, 80.0, 0.7);
  lr::SafeSpeedMemory memory;
  for (int i = 0; i < 40; ++i) {
    const double s = 30.0 + 0.11 * i;
    lr::OperatingPoint p = state(23.0 - 0.01 * i, 0.02 * std::sin(0.3 * i));
    p.measured_roll_rad = -0.05;
    const auto window = ahead_of(road, s, 300);
    const lr::RiskAssessment fresh = lr::assess(v, p, s, window, {}, {});
    const lr::RiskAssessment hinted = lr::assess(v, p, s, window, {}, {}, &memory);
    EXPECT_EQ(fresh.now.phi_equ_rad, hinted.now.phi_equ_rad);
    EXPECT_EQ(fresh.now.phi_min_rad, hinted.now.phi_min_rad);
    EXPECT_EQ(fresh.now.phi_max_rad, hinted.now.phi_max_rad);
    EXPECT_EQ(fresh.ahead.peak_utilization, hinted.ahead.peak_utilization);
    EXPECT_EQ(fresh.ahead.peak_s_m, hinted.ahead.peak_s_m);
    EXPECT_EQ(fresh.ahead.safe_speed_mps, hinted.ahead.safe_speed_mps);
    EXPECT_EQ(fresh.ahead.exceedance_found, hinted.ahead.exceedance_found);
    expect_same_advice(fresh.advice, hinted.advice, "assess");
  }
}

// A horizon longer than the memory: it stays at its capacity, and the points that share a slot
// still get the fresh answer.
TEST(RiskSafeSpeedMemory, StaysWithinItsCapacity) {
  const lr::RiskVehicle v(risk_test::vehicle("sport_tourer"));
  std::vector<lr::HorizonPoint> road;
  for (int b = 0; b < 8; ++b) {
    for (const lr::HorizonPoint& p : bend(400.0 * b, b % 2 ? 60.0 : 90.0, 0.7)) road.push_back(p);
  }
  lr::SafeSpeedMemory memory;
  for (int pass = 0; pass < 2; ++pass) {
    const lr::OperatingPoint p = state(26.0 - pass, 0.0);
    const lr::AdviceResult fresh = lr::advise(v, p, 0.0, road, {}, {});
    const lr::AdviceResult hinted = lr::advise(v, p, 0.0, road, {}, {}, &memory);
    expect_same_advice(fresh, hinted, pass == 0 ? "first pass" : "second pass");
    EXPECT_LE(memory.size(), lr::SafeSpeedMemory::kCapacity);
  }
}
