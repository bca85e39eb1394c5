#include "harness/batch/batch_run.hpp"

#include "sim/scenario/scenario_stepper.hpp"

namespace leanguard::scenario {

RunResult run_scenario(const Scenario& sc, const RunOptions& options) {
  ScenarioStepper stepper(sc, options);
  RunResult result;
  for (;;) {
    if (options.keep_rows || stepper.index() == stepper.last_index()) {
      result.rows.push_back(stepper.row());
    }
    ++result.samples;
    if (stepper.done()) break;
    stepper.advance();
  }
  result.first_event = stepper.first_event();
  if (options.integrator == Integrator::kCvode) result.statistics = stepper.statistics();
  return result;
}

}  // namespace leanguard::scenario
