// HealthCounters' state observer: told of each change of state, not of a new detail alone, and
// never again once removed.
#include <gtest/gtest.h>

#include "components/common/health/health_counters.hpp"

namespace leanguard::health {
namespace {

TEST(HealthCounters, ObserverHearsEachChangeOfStateOnly) {
  HealthCounters counters;
  int calls = 0;
  counters.on_state_change([&] { ++calls; });
  counters.set_state(ProcessState::kStarting, "same state as at construction");
  EXPECT_EQ(calls, 0);
  counters.set_state(ProcessState::kRunning, "a");
  EXPECT_EQ(calls, 1);
  counters.set_state(ProcessState::kRunning, "b");
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(counters.detail(), "b");
  counters.set_state(ProcessState::kDegraded);
  counters.set_state(ProcessState::kRunning);
  EXPECT_EQ(calls, 3);
  counters.on_state_change({});
  counters.set_state(ProcessState::kStopping);
  EXPECT_EQ(calls, 3);
  EXPECT_EQ(counters.state(), ProcessState::kStopping);
}

TEST(HealthCounters, AnyDegradedCauseMakesRunningDegradedUntilTheLastClears) {
  HealthCounters counters;
  int calls = 0;
  counters.on_state_change([&] { ++calls; });
  counters.set_degraded_cause("drops", "dropping bad samples");
  EXPECT_EQ(counters.state(), ProcessState::kStarting);  // starting is what the process does
  counters.set_state(ProcessState::kRunning, "serving");
  EXPECT_EQ(counters.state(), ProcessState::kDegraded);
  EXPECT_EQ(counters.detail(), "dropping bad samples");
  EXPECT_EQ(calls, 1);
  counters.set_degraded_cause("lost road_map", "road_map (pid 7) LOST");
  EXPECT_EQ(counters.detail(), "dropping bad samples; road_map (pid 7) LOST");
  counters.set_degraded_cause("drops", "dropping 3 bad samples");  // replaced in its place
  EXPECT_EQ(counters.detail(), "dropping 3 bad samples; road_map (pid 7) LOST");
  EXPECT_EQ(calls, 1);  // a new detail alone is not a change of state
  counters.clear_degraded_cause("drops");
  EXPECT_TRUE(counters.has_degraded_cause("lost road_map"));
  EXPECT_FALSE(counters.has_degraded_cause("drops"));
  EXPECT_EQ(counters.state(), ProcessState::kDegraded);
  EXPECT_EQ(counters.detail(), "road_map (pid 7) LOST");
  counters.clear_degraded_cause("not set");  // nothing to clear
  counters.clear_degraded_cause("lost road_map");
  EXPECT_EQ(counters.state(), ProcessState::kRunning);
  EXPECT_EQ(counters.detail(), "serving");
  EXPECT_EQ(calls, 2);
}

TEST(HealthCounters, StoppingEndsEveryCause) {
  HealthCounters counters;
  counters.set_state(ProcessState::kRunning, "serving");
  counters.set_degraded_cause("drops", "dropping bad samples");
  counters.set_state(ProcessState::kStopping, "signal 15");
  EXPECT_EQ(counters.state(), ProcessState::kStopping);
  EXPECT_EQ(counters.detail(), "signal 15");
  counters.set_degraded_cause("drops", "a drop while stopping");
  EXPECT_EQ(counters.state(), ProcessState::kStopping);
  EXPECT_FALSE(counters.has_degraded_cause("drops"));
}

}  // namespace
}  // namespace leanguard::health
