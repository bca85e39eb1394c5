// The start of a ride: the plant's state and its reported acceleration agree from the first
// sample on. ax_mps2 is the model's ax = u_dot - r v at the sample with the inputs held over
// the next interval, so u_dot_k = ax_k + r_k v_k is the right-hand derivative of the speed at
// t_k, and the speed's forward difference over [t_k, t_k+1] is the mean of u_dot there. Over
// one 5 ms period u_dot is monotone, so that mean lies between u_dot_k and the value at t_k+1:
// within |u_dot_k+1 - u_dot_k| of u_dot_k (an input jump at t_k+1 only loosens the bound),
// plus CVODE's error on the speed over one step, rtol |u| + atol, divided by the period. A reported
// ax of -4.97 m/s^2 beside a speed held exactly (the figure once read off too_fast_bend's trace,
// really -4.97e-17: round-off of a drive force that cancels drag exactly) would fail by 4.97.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>

#include "harness/batch/batch_run.hpp"

namespace ls = leanguard::scenario;

namespace {

std::string src(const std::string& p) {
  return std::string(LEANGUARD_TEST_SOURCE_DIR) + "/" + p;
}

double speed_rate(const leanguard::wire::TraceRow& r) {
  return r.ax_mps2 + r.yaw_rate_radps * r.lateral_speed_mps;
}

TEST(StartOfRide, SpeedDifferenceMatchesTheReportedAccelerationFromTheFirstSample) {
  for (const char* name : {"too_fast_bend", "default", "steady_circle_r60", "unmapped_wet_patch"}) {
    ls::Scenario sc = ls::load_scenario(src(std::string("config/scenarios/") + name + ".yaml"));
    sc.duration_s = 2.0;
    const ls::RunResult run = ls::run_scenario(sc);
    const double dt = 1.0 / sc.output_rate_hz;
    double worst = 0.0;
    for (std::size_t k = 0; k + 1 < run.rows.size(); ++k) {
      const double difference = (run.rows[k + 1].speed_mps - run.rows[k].speed_mps) / dt;
      const double rate = speed_rate(run.rows[k]);
      const double integration_mps =
          sc.relative_tolerance * std::abs(run.rows[k + 1].speed_mps) +
          1e-6 * sc.absolute_tolerance_scale;  // the speed's absolute tolerance
      const double bound = std::abs(speed_rate(run.rows[k + 1]) - rate) + integration_mps / dt;
      ASSERT_LE(std::abs(difference - rate), bound)
          << name << " at t = " << run.rows[k].t_s << " s: speed difference " << difference
          << " m/s^2, reported u_dot " << rate;
      worst = std::max(worst, std::abs(difference - rate));
    }
    std::cout << "[ " << name << ": first 2 s, |speed difference - u_dot| <= " << worst << " ]\n";
  }
}

// A straight start at the profile's speed: the rider's drive force is the model's own drag and
// rolling resistance, so nothing accelerates the vehicle (Newton: the forces cancel).
TEST(StartOfRide, SteadyStraightStartReportsNoAcceleration) {
  const ls::Scenario sc = ls::load_scenario(src("config/scenarios/too_fast_bend.yaml"));
  ls::Scenario shorter = sc;
  shorter.duration_s = 1.0;
  const ls::RunResult run = ls::run_scenario(shorter);
  for (const leanguard::wire::TraceRow& r : run.rows) {
    ASSERT_LT(std::abs(r.ax_mps2), 1e-9) << r.t_s;
    ASSERT_NEAR(r.speed_mps, sc.initial_speed_mps, 1e-9) << r.t_s;
  }
}

}  // namespace
