#pragma once
// One scenario in one process, no DDS: the virtual rider samples the plant at the output rate,
// holds its inputs over each interval (zero-order hold) and the plant integrates to the next
// sample. Every sample becomes a trace row (docs/scenarios.md lists the columns).

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "sim/integrator/loss_of_control.hpp"
#include "sim/scenario/scenario.hpp"

namespace leanguard::scenario {

// The fixed leading columns of trace.csv, in order (issue 4: later tools rely on them).
extern const std::vector<std::string> kTraceColumns;
// Extra columns after them.
extern const std::vector<std::string> kExtraTraceColumns;

struct TraceRow {
  double t_s = 0.0, x_m = 0.0, y_m = 0.0, yaw_rad = 0.0, s_m = 0.0, lateral_offset_m = 0.0;
  double speed_mps = 0.0, lateral_speed_mps = 0.0, yaw_rate_radps = 0.0, ax_mps2 = 0.0;
  double roll_rad = 0.0, roll_rate_radps = 0.0, chest_lean_rad = 0.0, chest_lean_rate_radps = 0.0;
  double steer_rad = 0.0, curvature_1pm = 0.0, dcurvature_1pm2 = 0.0, bank_rad = 0.0;
  double mu_x_true = 0.0, mu_y_true = 0.0, util_front = 0.0, util_rear = 0.0;
  std::string event;  // empty, or the kind of the first event in the interval ending here
  // extras
  double desired_roll_rad = 0.0, target_speed_mps = 0.0, front_force_n = 0.0;
  double rear_force_n = 0.0, rider_torque_nm = 0.0;
};

enum class Integrator { kCvode, kRk4 };

struct RunOptions {
  Integrator integrator = Integrator::kCvode;
  double rk4_max_step_s = 0.005;
  bool keep_rows = true;  // false: only the last row (benchmarks)
};

struct RunResult {
  std::vector<TraceRow> rows;
  std::optional<integrator::LossOfControlEvent> first_event;
  long samples = 0;
  integrator::IntegratorStatistics statistics;  // CVODE only
};

RunResult run_scenario(const Scenario& scenario, const RunOptions& options = {});

void write_trace_header(std::ostream& out);
void write_trace_row(std::ostream& out, const TraceRow& row);
// Writes DIR/trace.csv (creates DIR); throws std::runtime_error when it cannot.
void write_trace_csv(const std::string& directory, const std::vector<TraceRow>& rows);

}  // namespace leanguard::scenario
