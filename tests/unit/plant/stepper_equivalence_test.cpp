// The plant node's use of ScenarioStepper (evaluate, publish, feed a NONE warning, advance)
// must leave the trajectory bit for bit the batch run's: independent truth is run_scenario.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <string>

#include "components/plant/plant_core.hpp"
#include "sim/scenario/batch_run.hpp"
#include "sim/scenario/scenario_stepper.hpp"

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

}  // namespace
}  // namespace leanguard::plant
