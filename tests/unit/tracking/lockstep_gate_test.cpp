// Lockstep's gate opens only once every vehicle's pending state has its own answer.
#include <gtest/gtest.h>

#include "components/common/tracking/lockstep_gate.hpp"

#include <cstdint>
#include <string>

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

TEST(LockstepGate, AFleetsPendingListNamesTheFirstEightAndCountsTheRest) {
  LockstepGate gate;
  for (std::uint32_t v = 1; v <= 1000; ++v) gate.expect(v, 6);
  const std::string text = gate.describe_pending();
  EXPECT_EQ(text.rfind("vehicle 1 seq 6, vehicle 2 seq 6, ", 0), 0u) << text;
  EXPECT_NE(text.find("vehicle 8 seq 6 and 992 more"), std::string::npos) << text;
  EXPECT_EQ(text.find("vehicle 9 "), std::string::npos) << text;
}
