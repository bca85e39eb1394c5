#pragma once
// One scenario in one process, no DDS and no assistance: the virtual rider samples the plant at
// the output rate, holds its inputs over each interval (zero-order hold) and the plant integrates
// to the next sample. Every sample becomes a trace row (docs/scenarios.md lists the columns).

#include <optional>
#include <vector>

#include "components/wire/plant_trace.hpp"
#include "sim/integrator/loss_of_control.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/scenario/scenario_stepper.hpp"

namespace leanguard::scenario {

struct RunResult {
  std::vector<wire::TraceRow> rows;
  std::optional<integrator::LossOfControlEvent> first_event;
  long samples = 0;
  integrator::IntegratorStatistics statistics;  // CVODE only
};

RunResult run_scenario(const Scenario& scenario, const RunOptions& options = {});

}  // namespace leanguard::scenario
