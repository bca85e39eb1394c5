// Classification, the score's figures and floors on hand-built outcomes (counted by hand).
#include <gtest/gtest.h>

#include <cmath>

#include "harness/score/report.hpp"

namespace sc = leanguard::score;

namespace {

sc::Suite suite() {
  sc::Suite s;
  s.riders = {{"average", "a.yaml", ""}, {"late", "l.yaml", ""}};
  s.speed_ratios = {0.8, 1.2};
  return s;
}

sc::RunMetrics loss(double t) {
  sc::RunMetrics m;
  m.loss_of_control = true;
  m.loss_time_s = t;
  m.peak_utilization = 1.3;
  return m;
}

TEST(Score, ClassesLeadsAndSavedFractions) {
  sc::Suite s = suite();
  std::vector<sc::RideSpec> specs(5);
  for (std::size_t i = 0; i < specs.size(); ++i) {
    specs[i].index = i;
    specs[i].rider = i % 2 ? "late" : "average";
    specs[i].speed_mps = 20.0;
    specs[i].speed_ratio = 1.2;
    specs[i].true_hazard.envelope_at_start_mps = 30.0;
  }
  std::vector<sc::RideOutcome> rides(5);
  for (std::size_t i = 0; i < rides.size(); ++i) rides[i].spec = &specs[i];
  // 0: average, dangerous at 10 s, STRONG at 7 s (lead 3), saved.
  rides[0].open = loss(10.0);
  rides[0].open.first_strong_s = 7.0;
  rides[0].open.first_medium_s = 6.0;
  // 1: late, dangerous at 9 s, STRONG at 7.5 s (lead 1.5), not saved, warned.
  rides[1].open = loss(9.0);
  rides[1].open.first_strong_s = 7.5;
  rides[1].closed = loss(9.5);
  rides[1].closed.max_level = 3;
  rides[1].closed.level_changes = 4;  // NONE LOW MEDIUM STRONG MEDIUM, then the loss
  rides[1].closed.hazards_named = 1;
  // 2: average, dangerous at 2 s: no warning could save it.
  rides[2].open = loss(2.0);
  rides[2].closed = loss(2.0);
  // 3: late, safe (peak 0.5), LOW shown.
  rides[3].open.peak_utilization = 0.5;
  rides[3].open.max_level = 1;
  // 4: average, safe (peak 0.65), MEDIUM shown: a false alarm.
  rides[4].open.peak_utilization = 0.65;
  rides[4].open.max_level = 2;
  rides[4].closed.level_changes = 6;
  rides[4].closed.hazards_named = 2;

  EXPECT_TRUE(sc::dangerous(rides[0]) && sc::saved(rides[0]));
  EXPECT_TRUE(sc::dangerous(rides[1]) && !sc::saved(rides[1]));
  EXPECT_TRUE(sc::safe(rides[3]) && sc::safe(rides[4]));
  EXPECT_DOUBLE_EQ(sc::strong_lead_s(rides[0]), 3.0);
  EXPECT_DOUBLE_EQ(sc::medium_lead_s(rides[0]), 4.0);
  EXPECT_EQ(sc::not_saved_reason(rides[1], s.savability), "warned_but_lost");
  EXPECT_EQ(sc::not_saved_reason(rides[2], s.savability), "loss_before_min_time");
  EXPECT_DOUBLE_EQ(sc::changes_per_hazard(rides[4]), 3.0);

  const sc::Score score = sc::compute_score(s, rides);
  const auto value = [&](const char* m) { return score.find(m)->value; };
  EXPECT_EQ(value("dangerous_rides"), 3);
  EXPECT_EQ(value("safe_rides"), 2);
  EXPECT_EQ(value("late_losses"), 2);
  EXPECT_DOUBLE_EQ(value("strong_lead_met_fraction"), 0.5);
  EXPECT_DOUBLE_EQ(value("strong_lead_min_s"), 1.5);
  EXPECT_DOUBLE_EQ(value("saved_fraction_average"), 0.5);          // rides 0 and 2
  EXPECT_DOUBLE_EQ(value("saved_fraction_savable_average"), 1.0);  // ride 2 excluded
  EXPECT_DOUBLE_EQ(value("saved_fraction_late"), 0.0);
  EXPECT_DOUBLE_EQ(value("safe_false_alarm_rate"), 0.5);
  EXPECT_DOUBLE_EQ(value("safe_low_rate"), 1.0);
  EXPECT_DOUBLE_EQ(value("safe_low_rate_055"), 1.0);  // ride 3 only is calm
  EXPECT_DOUBLE_EQ(value("max_changes_per_hazard"), 4.0);
  EXPECT_DOUBLE_EQ(value("max_changes_per_hazard_kept"), 3.0);  // ride 1 ends in a loss

  // Floors: one passes, one fails, an unmeasured figure fails.
  std::vector<sc::Floor> floors = {{"saved_fraction_savable_average", 0.9, std::nullopt, "f:1:1"},
                                   {"safe_false_alarm_rate", std::nullopt, 0.1, "f:2:1"},
                                   {"no_such_metric", 0.0, std::nullopt, "f:3:1"}};
  const auto results = sc::check_floors(score, floors);
  EXPECT_TRUE(results[0].pass);
  EXPECT_FALSE(results[1].pass);
  EXPECT_FALSE(results[2].known);
  EXPECT_FALSE(results[2].pass);
}

// A loss where the map's grip is higher than the road's: when the slowest speed the map's advice
// asks for over the true hazard is above the true limiting speed there, no warning from that
// map could have saved the ride; when the advice is below it, the ride counts as savable.
TEST(Score, AMapThatOverstatesTheGripIsNamedAsTheReason) {
  sc::Suite s = suite();
  sc::RideSpec spec;
  spec.speed_mps = 20.0;
  spec.true_hazard.found = true;
  spec.true_hazard.min_safe_speed_mps = 15.0;      // the true grip carries 15 m/s
  spec.true_hazard.envelope_at_start_mps = 30.0;   // far enough at the start
  sc::RideOutcome r;
  r.spec = &spec;
  r.open = loss(12.0);
  r.closed = loss(14.0);
  r.closed.max_level = 1;
  spec.map_advice_speed_mps = 18.0;  // the map asks for 18 m/s at most
  EXPECT_EQ(sc::unsavable_reason(r, s.savability), "map_overstates_grip");
  EXPECT_EQ(sc::not_saved_reason(r, s.savability), "map_overstates_grip");
  spec.map_advice_speed_mps = 14.0;  // following the map's advice would have been enough
  EXPECT_EQ(sc::unsavable_reason(r, s.savability), "");
  EXPECT_EQ(sc::not_saved_reason(r, s.savability), "warned_but_lost");
}

TEST(Score, NoDangerousRideIsNotMeasuredAndFailsAFloor) {
  const sc::Score score = sc::compute_score(suite(), {});
  EXPECT_TRUE(std::isnan(score.find("saved_fraction_late")->value));
  const auto r = sc::check_floors(score, {{"saved_fraction_late", 0.0, std::nullopt, "f:1:1"}});
  EXPECT_FALSE(r[0].pass);
}

}  // namespace
