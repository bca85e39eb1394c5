// Grip-respecting curvature steps (docs/rider.md "Gain schedule" and "Preview"): the rider
// enters a circle straight from a straight (a curvature step, no clothoid) whose steady turn asks
// half the road's grip (0.5 g on mu 1.0), and leaves it onto a straight again (the step back),
// for every shipped vehicle at 10-40 m/s. A rider whose countersteer transient on such an
// ordinary bend reaches the slide detector's band (a tyre at >= 99.5 % of its cap, docs/model.md
// section 5) is not a road rider. Road riders read the bend ahead as a whole and build the lean
// across the next second of road, so the transient stays well inside the grip: the peak is
// asserted below 0.8 (the steady turn asks 0.5) and the roll rate below 60 deg/s.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "sim/integrator/rk4_simulator.hpp"
#include "tests/unit/rider/closed_loop.hpp"

namespace lm = leanguard::model;
namespace lr = leanguard::rider;

namespace {

struct StepRide {
  double peak_utilization = 0.0;
  double peak_roll_rate_degps = 0.0;
};

// From 55 m before a 60 deg circle of lateral demand ay_g at speed u until 50 m after it.
StepRide ride_step(const std::string& v, double u, double ay_g) {
  const double R = u * u / (ay_g * 9.80665);
  const double arc_m = R * std::acos(-1.0) / 3.0;
  std::string text = "name: e\nstart: {x_m: 0.0, y_m: 0.0, heading_deg: 0.0}\ndefaults: {width_m: 3.5, mu_x: 1.0, mu_y: 1.0, speed_limit_kph: 250}\nsegments:\n  - {type: line, length_m: 60.0}\n  - {type: arc, radius_m: " + std::to_string(R) + ", direction: left, angle_deg: 60.0}\n  - {type: line, length_m: 200.0}\n";
  auto road = std::make_shared<const leanguard::road::Road>(leanguard::road::parse_road_yaml(text, "e.yaml"));
  lr::VirtualRider rider(lr::test::vehicle(v), lr::test::default_rider(), road, lr::Profile(u));
  lm::DipModel model(rider.vehicle());
  lm::DipState s; s.x_m = 5.0; s.speed_mps = u;
  leanguard::integrator::Rk4Simulator sim(model, s, 0.0, 1e-3);
  rider.reset({}, 5.0);
  StepRide out;
  const int steps = static_cast<int>(200.0 * (55.0 + arc_m + 50.0) / u);
  for (int k = 0; k < steps; ++k) {
    auto st = sim.state();
    auto in = rider.step(k*0.005, st);
    auto e = model.evaluate(st, in);
    out.peak_utilization = std::max({out.peak_utilization, e.front.utilization, e.rear.utilization});
    out.peak_roll_rate_degps =
        std::max(out.peak_roll_rate_degps, std::abs(st.roll_rate_radps) * 180.0 / std::acos(-1.0));
    sim.advance_to((k+1)*0.005, in);
    rider.advance(0.005);
  }
  return out;
}

class CurvatureStep : public ::testing::TestWithParam<std::string> {};

TEST_P(CurvatureStep, HalfTheGripEnteredAndLeftWellInsideTheGrip) {
  double worst = 0.0, worst_speed = 0.0, fastest_roll = 0.0;
  for (double u = 10.0; u <= 40.0 + 1e-9; u += 5.0) {
    const StepRide r = ride_step(GetParam(), u, 0.5);
    std::cout << "[ " << GetParam() << " " << u << " m/s: peak utilization " << r.peak_utilization
              << ", peak roll rate " << r.peak_roll_rate_degps << " deg/s ]\n";
    EXPECT_LT(r.peak_utilization, 0.8) << GetParam() << " at " << u << " m/s";
    EXPECT_LT(r.peak_roll_rate_degps, 60.0) << GetParam() << " at " << u << " m/s";
    if (r.peak_utilization > worst) {
      worst = r.peak_utilization;
      worst_speed = u;
    }
    fastest_roll = std::max(fastest_roll, r.peak_roll_rate_degps);
  }
  std::cout << "[ " << GetParam() << ": curvature steps in and out at 0.5 g on mu 1.0, highest peak "
            << worst << " at " << worst_speed << " m/s, fastest roll " << fastest_roll
            << " deg/s ]\n";
}

INSTANTIATE_TEST_SUITE_P(ShippedVehicles, CurvatureStep,
                         ::testing::Values("sport_tourer", "scooter", "paper"));

}  // namespace
