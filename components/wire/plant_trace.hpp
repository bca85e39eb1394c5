#pragma once
// The plant's columns of trace.csv (docs/scenarios.md lists them): one row per output sample of
// the simulated world, written by the batch runner and read back by trace_merge, which must
// agree on names and order. The risk and warning columns that follow them are in
// trace_columns.hpp.

#include <ostream>
#include <string>
#include <vector>

namespace leanguard::wire {

// The fixed leading columns of trace.csv, in order (later tools rely on them).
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

// The cells of kTraceColumns then kExtraTraceColumns, comma-separated, and a line end.
void write_trace_row(std::ostream& out, const TraceRow& row);

}  // namespace leanguard::wire
