// Lockstep's gate opens only once every vehicle's pending state has its own answer.
#include <gtest/gtest.h>

#include "components/common/tracking/lockstep_gate.hpp"

using leanguard::tracking::LockstepGate;

TEST(LockstepGate, SettlesOnlyTheExpectedSeqOfEachVehicle) {
  LockstepGate gate;
  EXPECT_TRUE(gate.open());
  gate.expect(1, 42);
  gate.expect(2, 42);
  EXPECT_FALSE(gate.open());
  EXPECT_EQ(gate.describe_pending(), "vehicle 1 seq 42, vehicle 2 seq 42");
  EXPECT_FALSE(gate.settle(1, 41));  // a heartbeat of the previous decision
  EXPECT_FALSE(gate.settle(3, 42));  // somebody else's vehicle
  EXPECT_TRUE(gate.settle(1, 42));
  EXPECT_FALSE(gate.settle(1, 42));  // settled once
  EXPECT_EQ(gate.describe_pending(), "vehicle 2 seq 42");
  EXPECT_TRUE(gate.settle(2, 42));
  EXPECT_TRUE(gate.open());
}
