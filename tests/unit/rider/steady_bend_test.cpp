// A long steady bend at 0.8 of the grip at 30 m/s, ridden by the virtual rider on the full model
// (RK4, 200 Hz zero-order hold, as the batch runner rides it): a clothoid entry, then 14 s on
// the arc, flat and on an 8 deg adverse bank, mu 0.8, every shipped vehicle. A road rider rides
// that calmly: no tyre reaches the slide detector's band (99.5 % of its cap), and over the last
// 5 s the utilizations hold still (peak-to-peak below 0.01: a growing or undamped steer-roll
// mode would show) at the plant's own steady turn for the settled speed, path radius and chest
// lean (Newton on the model alone, tests/unit/model/steady_turn_equilibrium.hpp). The
// eigenvalues of such turns are in leaned_turn_stability_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

#include "sim/integrator/rk4_simulator.hpp"
#include "tests/unit/model/steady_turn_equilibrium.hpp"
#include "tests/unit/rider/closed_loop.hpp"

namespace lm = leanguard::model;
namespace lr = leanguard::rider;

namespace {

constexpr double kG = 9.80665;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

struct Bend {
  double peak_utilization = 0.0;
  double front_min = 1e9, front_max = -1e9, rear_min = 1e9, rear_max = -1e9;
  double front_mean = 0.0, rear_mean = 0.0;
  double speed_mps = 0.0, offset_m = 0.0, chest_rad = 0.0, radius_m = 0.0;
};

Bend ride(const std::string& vehicle, double u, double share, double mu, double bank_deg) {
  const double bank = bank_deg * kDeg;
  const double ay = share * mu * kG * std::cos(bank) - kG * std::sin(bank);
  const double radius = u * u / ay;
  const std::string m = std::to_string(mu);
  const std::string text =
      "name: bend\nstart: {x_m: 0.0, y_m: 0.0, heading_deg: 0.0}\ndefaults: {width_m: 3.5, mu_x: " +
      m + ", mu_y: " + m +
      ", speed_limit_kph: 250}\nsegments:\n  - {type: line, length_m: 60.0}\n" +
      "  - {type: clothoid, length_m: " + std::to_string(2.0 * u) +
      ", curvature_start_1pm: 0, curvature_end_1pm: " + std::to_string(1.0 / radius) +
      ", bank_start_deg: 0, bank_end_deg: " + std::to_string(bank_deg) + "}\n" +
      "  - {type: arc, curvature_1pm: " + std::to_string(1.0 / radius) +
      ", length_m: " + std::to_string(14.0 * u) + ", bank_deg: " + std::to_string(bank_deg) +
      "}\n  - {type: line, length_m: 200.0}\n";
  const auto road = std::make_shared<const leanguard::road::Road>(
      leanguard::road::parse_road_yaml(text, "bend.yaml"));
  lr::VirtualRider rider(lr::test::vehicle(vehicle), lr::test::default_rider(), road,
                         lr::Profile(u));
  const lm::DipModel model(rider.vehicle());
  lm::DipState s;
  s.x_m = 5.0;
  s.speed_mps = u;
  leanguard::integrator::Rk4Simulator sim(model, s, 0.0, 1e-3);
  rider.reset({}, 5.0);
  const double dt = 0.005;
  const int samples = 16 * 200;  // 1.8 s straight, 2 s clothoid, 12.2 s on the arc
  const int window = 5 * 200;    // the last 5 s
  Bend b;
  for (int k = 0; k < samples; ++k) {
    const lm::DipState now = sim.state();
    const lm::DipInputs in = rider.step(k * dt, now);
    const lm::DipEvaluation e = model.evaluate(now, in);
    b.peak_utilization = std::max({b.peak_utilization, e.front.utilization, e.rear.utilization});
    if (k >= samples - window) {
      b.front_min = std::min(b.front_min, e.front.utilization);
      b.front_max = std::max(b.front_max, e.front.utilization);
      b.rear_min = std::min(b.rear_min, e.rear.utilization);
      b.rear_max = std::max(b.rear_max, e.rear.utilization);
      b.front_mean += e.front.utilization / window;
      b.rear_mean += e.rear.utilization / window;
      b.speed_mps += now.speed_mps / window;
      b.offset_m += rider.last_lane().lateral_offset_m / window;
      b.chest_rad += now.chest_lean_rad / window;
      b.radius_m = 1.0 / rider.last_lane().lane.curvature_1pm;
    }
    sim.advance_to((k + 1) * dt, in);
    rider.advance(dt);
  }
  return b;
}

class LeanedSteadyBend : public ::testing::TestWithParam<std::string> {};

TEST_P(LeanedSteadyBend, EightyPercentOfTheGripAtThirtyMetresPerSecondIsRiddenCalmly) {
  const std::string name = GetParam();
  const double u = 30.0, share = 0.8, mu = 0.8;
  for (double bank_deg : {0.0, 8.0}) {
    const Bend b = ride(name, u, share, mu, bank_deg);
    const std::string where = name + ", bank " + std::to_string(bank_deg) + " deg";
    EXPECT_LT(b.peak_utilization, 0.995) << where;
    EXPECT_LT(b.front_max - b.front_min, 0.01) << where;
    EXPECT_LT(b.rear_max - b.rear_min, 0.01) << where;
    // The plant alone in the turn the closed loop settled on (left circle: O's path radius is
    // the lane's less the leftward offset).
    const lm::DipModel model(lr::test::vehicle(name));
    const auto exact = lm::test::steady_turn_equilibrium(
        model, b.speed_mps, b.radius_m - b.offset_m, false, b.chest_rad, mu, bank_deg * kDeg);
    ASSERT_LT(exact.residual, 1e-9) << where;
    const lm::DipEvaluation at = model.evaluate(exact.state, exact.inputs);
    EXPECT_NEAR(b.front_mean, at.front.utilization, 0.01) << where;
    EXPECT_NEAR(b.rear_mean, at.rear.utilization, 0.01) << where;
    std::cout << "[ " << where << ": peak utilization " << b.peak_utilization << "; last 5 s front "
              << b.front_min << "-" << b.front_max << ", rear " << b.rear_min << "-" << b.rear_max
              << "; plant's steady turn " << at.front.utilization << " / " << at.rear.utilization
              << " ]\n";
  }
}

INSTANTIATE_TEST_SUITE_P(ShippedVehicles, LeanedSteadyBend,
                         ::testing::Values("sport_tourer", "scooter", "paper"));

}  // namespace
