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

}  // namespace
}  // namespace leanguard::health
