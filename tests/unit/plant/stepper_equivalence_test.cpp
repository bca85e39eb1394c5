// The plant node's use of ScenarioStepper (evaluate, publish, feed a NONE warning, advance)
// must leave the trajectory bit for bit the batch run's: independent truth is run_scenario.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <string>

#include "components/plant/plant_core.hpp"
#include "sim/scenario/batch_run.hpp"
#include "sim/scenario/scenario_stepper.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/integrator/loss_of_control.hpp"

namespace leanguard::plant {
namespace {

const std::string kDir = std::string(LEANGUARD_TEST_SOURCE_DIR) + "/config/scenarios/";

bool same(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

TEST(StepperEquivalence, PlantCallPatternEqualsBatchRun) {
  const scenario::Scenario sc = scenario::load_scenario(kDir + "too_fast_bend.yaml");
  const scenario::RunResult batch = scenario::run_scenario(sc);
  scenario::ScenarioStepper stepper(sc);
  std::size_t k = 0;
  for (;; ++k) {
    ASSERT_LT(k, batch.rows.size());
    (void)stepper.evaluation();
    const scenario::TraceRow row = stepper.row();
    const scenario::TraceRow& want = batch.rows[k];
    ASSERT_TRUE(same(row.t_s, want.t_s)) << k;
    ASSERT_TRUE(same(row.x_m, want.x_m)) << "x at sample " << k;
    ASSERT_TRUE(same(row.roll_rad, want.roll_rad)) << "roll at sample " << k;
    ASSERT_TRUE(same(row.steer_rad, want.steer_rad)) << "steer at sample " << k;
    ASSERT_EQ(row.event, want.event) << k;
    stepper.set_warning(rider_warning(WarningSample{}));
    if (stepper.done()) break;
    stepper.advance();
  }
  EXPECT_EQ(k + 1, batch.rows.size());
  ASSERT_TRUE(stepper.first_event().has_value());
  EXPECT_EQ(stepper.first_event()->time_s, batch.first_event->time_s);
}

// Standstill: an external rider that keeps braking (-3 m/s^2) after the vehicle has stopped.
// A brake is friction: it brings the speed to zero and holds it there, never reversing it, and
// a vehicle held at rest is no loss of control.
TEST(Standstill, BrakingAtRestHoldsTheVehicleWithoutAnEvent) {
  scenario::Scenario sc =
      scenario::load_scenario(std::string(LEANGUARD_TEST_SOURCE_DIR) +
                              "/tests/data/plant_override/ride.yaml");
  sc.initial_speed_mps = 3.0;
  sc.speed_profile_mps = rider::Profile(3.0);
  sc.duration_s = 6.0;
  scenario::ScenarioStepper stepper(sc);
  const rider::RiderParameters& rp = stepper.rider().parameters();
  ExternalRider external(sc.vehicle, rp.chest, rp.speed.front_brake_share, rp.roll.max_steer_rad);
  CommandSample brake;
  brake.vehicle_id = 1;
  brake.override_longitudinal = true;
  brake.longitudinal_accel_mps2 = -3.0;
  brake.valid_for_s = 1.0;
  double lowest = 1e9, x_at_5s = 0.0;
  while (true) {
    external.accept(brake, stepper.time_s());
    stepper.set_inputs(external.apply(stepper.inputs(), stepper.state(), stepper.time_s()));
    lowest = std::min(lowest, stepper.state().speed_mps);
    if (std::abs(stepper.time_s() - 5.0) < 1e-9) x_at_5s = stepper.state().x_m;
    if (stepper.done()) break;
    stepper.advance();
  }
  // 3 m/s at 3 m/s^2: at rest after about 1 s, then held for 5 s.
  EXPECT_GE(lowest, 0.0);
  EXPECT_LT(stepper.state().speed_mps, 1e-6);
  EXPECT_LT(std::abs(stepper.state().x_m - x_at_5s), 1e-6);  // not creeping either way
  EXPECT_FALSE(stepper.first_event().has_value())
      << integrator::kind_name(stepper.first_event()->kind) << " at " << stepper.first_event()->time_s;
  EXPECT_NEAR(stepper.time_s(), 6.0, 1e-9);
}

}  // namespace
}  // namespace leanguard::plant
