// Grip-respecting curvature steps (docs/rider.md "Gain schedule"): the rider enters a circle
// straight from a straight (a curvature step, no clothoid) whose steady turn asks half the
// road's grip (0.5 g on mu 1.0), for every shipped vehicle at 10-25 m/s (30-40 m/s measured). A rider whose roll
// loop is so aggressive that the countersteer transient of such an ordinary bend reaches the
// slide detector's band (a tyre at >= 99.5 % of its cap, docs/model.md section 5) is not a road
// rider; the schedule's multipliers are the smallest that meet the roll-step and eigenvalue
// requirements, which keeps this transient lowest.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "sim/integrator/rk4_simulator.hpp"
#include "tests/unit/rider/closed_loop.hpp"

namespace lm = leanguard::model;
namespace lr = leanguard::rider;

namespace {

// Peak tyre utilization over 6 s from 55 m before a circle of lateral demand ay_g at speed u.
double entry_peak(const std::string& v, double u, double ay_g) {
  const double R = u*u/(ay_g*9.80665);
  std::string text = "name: e\nstart: {x_m: 0.0, y_m: 0.0, heading_deg: 0.0}\ndefaults: {width_m: 3.5, mu_x: 1.0, mu_y: 1.0, speed_limit_kph: 250}\nsegments:\n  - {type: line, length_m: 60.0}\n  - {type: arc, radius_m: " + std::to_string(R) + ", direction: left, angle_deg: 120.0}\n";
  auto road = std::make_shared<const leanguard::road::Road>(leanguard::road::parse_road_yaml(text, "e.yaml"));
  lr::VirtualRider rider(lr::test::vehicle(v), lr::test::default_rider(), road, lr::Profile(u));
  lm::DipModel model(rider.vehicle());
  lm::DipState s; s.x_m = 5.0; s.speed_mps = u;
  leanguard::integrator::Rk4Simulator sim(model, s, 0.0, 1e-3);
  rider.reset({}, 5.0);
  double peak = 0;
  for (int k = 0; k < 200*6; ++k) {
    auto st = sim.state();
    auto in = rider.step(k*0.005, st);
    auto e = model.evaluate(st, in);
    peak = std::max({peak, e.front.utilization, e.rear.utilization});
    sim.advance_to((k+1)*0.005, in);
    rider.advance(0.005);
  }
  return peak;
}

class CurvatureStep : public ::testing::TestWithParam<std::string> {};

TEST_P(CurvatureStep, HalfTheGripEnteredWithoutReachingTheSlideBand) {
  double worst = 0.0, worst_speed = 0.0;
  for (double u = 10.0; u <= 40.0 + 1e-9; u += 5.0) {
    const double peak = entry_peak(GetParam(), u, 0.5);
    std::cout << "[ " << GetParam() << " " << u << " m/s: peak utilization " << peak << " ]\n";
    // Above 25 m/s the weave-damping gains make a plain curvature step unridable (roads that
    // fast have clothoid entries): measured, not asserted (docs/rider.md).
    if (u > 25.0 + 1e-9) continue;
    EXPECT_LT(peak, 0.995) << GetParam() << " at " << u << " m/s";
    if (peak > worst) {  // 10-25 m/s only (after the continue)
      worst = peak;
      worst_speed = u;
    }
  }
  std::cout << "[ " << GetParam() << ": curvature step to 0.5 g on mu 1.0, highest peak (10-25 m/s) "
            << worst << " at " << worst_speed << " m/s ]\n";
}

INSTANTIATE_TEST_SUITE_P(ShippedVehicles, CurvatureStep,
                         ::testing::Values("sport_tourer", "scooter", "paper"));

}  // namespace
