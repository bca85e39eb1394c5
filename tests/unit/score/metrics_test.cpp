// Run metrics on hand-built sample sequences whose answers are counted by hand: level changes,
// first times, hazards named, brake-release cycles (and what is not one), recommended speeds
// above the limit.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "harness/score/metrics.hpp"

namespace sc = leanguard::score;

namespace {

// 100 Hz samples at a constant 20 m/s, limit 25 m/s, every sample decided NONE.
std::vector<sc::Sample> ride(double seconds) {
  std::vector<sc::Sample> out;
  for (int i = 0; i <= static_cast<int>(seconds * 100); ++i) {
    sc::Sample s;
    s.t_s = i * 0.01;
    s.s_m = 20.0 * s.t_s;
    s.speed_mps = 20.0;
    s.speed_limit_mps = 25.0;
    s.has_warning = true;
    out.push_back(s);
  }
  return out;
}

void set(std::vector<sc::Sample>& v, double t0, double t1, auto&& f) {
  for (sc::Sample& s : v) {
    if (s.t_s >= t0 - 1e-9 && s.t_s < t1 - 1e-9) f(s);
  }
}

TEST(RunMetrics, LevelChangesAndFirstTimes) {
  auto v = ride(10.0);
  set(v, 2.0, 3.0, [](sc::Sample& s) { s.level = 1; });
  set(v, 3.0, 4.0, [](sc::Sample& s) { s.level = 3; });
  set(v, 4.0, 5.0, [](sc::Sample& s) { s.level = 2; });
  // NONE -> LOW -> STRONG -> MEDIUM -> NONE: four changes.
  const sc::RunMetrics m = sc::run_metrics(v, 20.0);
  EXPECT_EQ(m.level_changes, 4);
  EXPECT_EQ(m.max_level, 3);
  EXPECT_NEAR(m.first_low_s, 2.0, 1e-9);
  EXPECT_NEAR(m.first_medium_s, 3.0, 1e-9);  // STRONG counts as "MEDIUM or above"
  EXPECT_NEAR(m.first_strong_s, 3.0, 1e-9);
  EXPECT_EQ(m.brake_release_cycles, 0);
  EXPECT_EQ(m.recommended_above_limit, 0);
}

TEST(RunMetrics, UndecidedSamplesChangeNothing) {
  auto v = ride(4.0);
  set(v, 1.0, 2.0, [](sc::Sample& s) { s.level = 2; });
  set(v, 1.5, 1.6, [](sc::Sample& s) {
    s.has_warning = false;
    s.level = 0;
  });
  EXPECT_EQ(sc::run_metrics(v, 20.0).level_changes, 2);
}

TEST(RunMetrics, HazardsNamedOneMetreApart) {
  auto v = ride(6.0);
  set(v, 1.0, 2.0, [](sc::Sample& s) {
    s.level = 1;
    s.has_recommendation = true;
    s.hazard_start_s_m = 150.0;
  });
  set(v, 2.0, 3.0, [](sc::Sample& s) {
    s.level = 2;
    s.has_recommendation = true;
    s.hazard_start_s_m = 150.4;
  });
  set(v, 3.0, 4.0, [](sc::Sample& s) {
    s.level = 2;
    s.has_recommendation = true;
    s.hazard_start_s_m = 260.0;
  });
  EXPECT_EQ(sc::run_metrics(v, 20.0).hazards_named, 2);
}

TEST(RunMetrics, HazardlessEpisodesCountAsHazards) {
  auto v = ride(10.0);
  // Three warning episodes: the first and the last name no hazard, the second does.
  set(v, 1.0, 2.0, [](sc::Sample& s) { s.level = 1; });
  set(v, 3.0, 4.0, [](sc::Sample& s) {
    s.level = 1;
    s.has_recommendation = true;
    s.hazard_start_s_m = 100.0;
  });
  set(v, 4.0, 5.0, [](sc::Sample& s) { s.level = 2; });  // still the named episode
  set(v, 9.0, 10.1, [](sc::Sample& s) { s.level = 2; });  // runs to the end of the ride
  const sc::RunMetrics m = sc::run_metrics(v, 20.0);
  EXPECT_EQ(m.hazards_named, 1);
  EXPECT_EQ(m.episodes_without_hazard, 2);
  EXPECT_EQ(m.level_changes, 6);
}

TEST(RunMetrics, BrakeReleaseCycles) {
  auto v = ride(20.0);
  const auto brake = [](sc::Sample& s) {
    s.ax_mps2 = -3.0;
    s.speed_mps = 15.0;
  };
  const auto accel = [](sc::Sample& s) {
    s.ax_mps2 = 2.0;
    s.speed_mps = 15.0;
  };
  const auto slow = [](sc::Sample& s) { s.speed_mps = 15.0; };
  // Below the profile from 1 s to 9 s: brake, accelerate, brake, accelerate, brake: two cycles.
  set(v, 1.0, 9.0, slow);
  set(v, 1.0, 2.0, brake);
  set(v, 2.0, 3.0, accel);
  set(v, 4.0, 5.0, brake);
  set(v, 5.0, 6.0, accel);
  set(v, 7.0, 8.0, brake);
  // Back at the profile from 9 s: then brake, accelerate and brake again only after the profile's
  // speed was reached in between (12-13 s): no cycle.
  set(v, 10.0, 11.0, brake);
  set(v, 11.0, 12.0, accel);
  set(v, 13.0, 14.0, brake);
  // Braking and accelerating out once is a reaction, not a cycle.
  set(v, 14.0, 16.0, slow);
  set(v, 14.0, 15.0, accel);
  // Ripple shorter than hold_s (0.2 s) is no stretch.
  set(v, 16.0, 18.0, slow);
  set(v, 16.0, 16.1, accel);
  set(v, 16.1, 16.2, brake);
  set(v, 16.2, 16.3, accel);
  set(v, 16.3, 16.4, brake);
  EXPECT_EQ(sc::run_metrics(v, 20.0).brake_release_cycles, 2);
  // The same with the speed held below the profile throughout: the braking at 13 s closes a
  // third (released at 11-12 s; 10 s follows 7-8 s with no release between).
  set(v, 0.0, 20.1, slow);
  EXPECT_EQ(sc::run_metrics(v, 20.0).brake_release_cycles, 3);
  // Accelerating at the profile's speed is not a release.
  set(v, 0.0, 20.1, [](sc::Sample& s) { s.speed_mps = 20.0; });
  EXPECT_EQ(sc::run_metrics(v, 20.0).brake_release_cycles, 0);
}

TEST(RunMetrics, RecommendedAboveLimitAndPeaks) {
  auto v = ride(3.0);
  set(v, 1.0, 1.5, [](sc::Sample& s) {
    s.level = 1;
    s.recommended_speed_mps = 33.3;
  });  // a sentinel leak
  set(v, 1.5, 2.0, [](sc::Sample& s) {
    s.level = 1;
    s.recommended_speed_mps = 24.0;
  });
  set(v, 2.0, 2.01, [](sc::Sample& s) {
    s.utilization = 0.91;
    s.speed_mps = 12.0;
  });
  const sc::RunMetrics m = sc::run_metrics(v, 20.0);
  EXPECT_EQ(m.recommended_above_limit, 50);
  EXPECT_NEAR(m.max_recommended_over_limit_mps, 8.3, 1e-9);
  EXPECT_DOUBLE_EQ(m.peak_utilization, 0.91);
  EXPECT_DOUBLE_EQ(m.min_speed_mps, 12.0);
}

}  // namespace
