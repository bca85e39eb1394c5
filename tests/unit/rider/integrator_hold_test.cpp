// Bumpless transfer: while an external rider drives a channel, the virtual rider's integrator
// of that channel must not wind up on an error it is not acting on; the other keeps running,
// and the hold lasts one interval only.
#include <gtest/gtest.h>

#include "tests/unit/rider/closed_loop.hpp"

namespace lm = leanguard::model;
namespace lr = leanguard::rider;
namespace lrt = leanguard::rider::test;

namespace {

// 0.1 m/s below the profile speed (inside the acceleration limit, so not clamped) and 0.5 m off the
// lane centre: both integrators have an error.
lm::DipState off_target_state() {
  lm::DipState s;
  s.speed_mps = 19.9;
  s.y_m = 0.5;
  return s;
}

lr::VirtualRider rider_at_20mps() {
  return lr::VirtualRider(lrt::vehicle("sport_tourer"), lrt::default_rider(), lrt::straight_road(),
                          lr::Profile(20.0));
}

TEST(IntegratorHold, HeldChannelStaysFrozenForOneIntervalTheOtherIntegrates) {
  lr::VirtualRider rider = rider_at_20mps();
  rider.reset({}, 0.0);
  const double dt = 0.005;

  rider.step(0.0, off_target_state());
  rider.hold_integrators({true, false});
  rider.advance(dt);
  EXPECT_EQ(rider.rider_state().speed_error_integral_m, 0.0);
  const double offset_after_one = rider.rider_state().offset_integral_ms;
  EXPECT_NE(offset_after_one, 0.0);  // the path integrator ran on the 0.5 m offset

  // The hold was for that interval only: the speed integral now grows by (u_ref - u) dt.
  rider.step(dt, off_target_state());
  rider.advance(dt);
  EXPECT_NEAR(rider.rider_state().speed_error_integral_m, (20.0 - 19.9) * dt, 1e-12);

  rider.step(2 * dt, off_target_state());
  rider.hold_integrators({false, true});
  const double speed_before = rider.rider_state().speed_error_integral_m;
  const double offset_before = rider.rider_state().offset_integral_ms;
  rider.advance(dt);
  EXPECT_EQ(rider.rider_state().offset_integral_ms, offset_before);
  EXPECT_NEAR(rider.rider_state().speed_error_integral_m - speed_before, (20.0 - 19.9) * dt, 1e-12);
}

}  // namespace
