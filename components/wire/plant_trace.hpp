#pragma once
// The plant's columns of trace.csv (docs/scenarios.md lists them): one row per output sample of
// the simulated world, written by the batch runner and rebuilt by trace_merge from a
// distributed run's recording. One table, kTraceColumnTable, names each column, its value in
// TraceRow and where trace_merge finds it in the recorder's CSVs, so writer and reader agree on
// names and order. The risk and warning columns that follow them are in trace_columns.hpp.

#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace leanguard::wire {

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

// The recorded topic a distributed run takes a column from (the recorder's file of it).
enum class Recorded { kNothing, kVehicleState, kRoadPosition, kPlantTruth };

struct TraceColumn {
  std::string_view name;
  double TraceRow::*value;  // nullptr: the event cell (TraceRow::event)
  Recorded from;
  std::string_view recorded;  // that file's column (the type's field table names it)
  bool extra;                 // after the fixed leading columns
};

inline constexpr TraceColumn kTraceColumnTable[] = {
    {"t_s", &TraceRow::t_s, Recorded::kVehicleState, "source_sim_time_s", false},
    {"x_m", &TraceRow::x_m, Recorded::kVehicleState, "x_m", false},
    {"y_m", &TraceRow::y_m, Recorded::kVehicleState, "y_m", false},
    {"yaw_rad", &TraceRow::yaw_rad, Recorded::kVehicleState, "yaw_rad", false},
    {"s_m", &TraceRow::s_m, Recorded::kRoadPosition, "s_m", false},
    {"lateral_offset_m", &TraceRow::lateral_offset_m, Recorded::kRoadPosition, "lateral_offset_m",
     false},
    {"speed_mps", &TraceRow::speed_mps, Recorded::kVehicleState, "speed_mps", false},
    {"lateral_speed_mps", &TraceRow::lateral_speed_mps, Recorded::kVehicleState,
     "lateral_speed_mps", false},
    {"yaw_rate_radps", &TraceRow::yaw_rate_radps, Recorded::kVehicleState, "yaw_rate_radps", false},
    {"ax_mps2", &TraceRow::ax_mps2, Recorded::kVehicleState, "ax_mps2", false},
    {"roll_rad", &TraceRow::roll_rad, Recorded::kVehicleState, "roll_rad", false},
    {"roll_rate_radps", &TraceRow::roll_rate_radps, Recorded::kVehicleState, "roll_rate_radps",
     false},
    {"chest_lean_rad", &TraceRow::chest_lean_rad, Recorded::kVehicleState, "chest_lean_rad", false},
    {"chest_lean_rate_radps", &TraceRow::chest_lean_rate_radps, Recorded::kVehicleState,
     "chest_lean_rate_radps", false},
    {"steer_rad", &TraceRow::steer_rad, Recorded::kVehicleState, "steer_rad", false},
    {"curvature_1pm", &TraceRow::curvature_1pm, Recorded::kRoadPosition, "curvature_1pm", false},
    {"dcurvature_1pm2", &TraceRow::dcurvature_1pm2, Recorded::kRoadPosition, "dcurvature_1pm2",
     false},
    {"bank_rad", &TraceRow::bank_rad, Recorded::kRoadPosition, "bank_rad", false},
    {"mu_x_true", &TraceRow::mu_x_true, Recorded::kPlantTruth, "front_mu_x_true", false},
    {"mu_y_true", &TraceRow::mu_y_true, Recorded::kPlantTruth, "front_mu_y_true", false},
    {"util_front", &TraceRow::util_front, Recorded::kPlantTruth, "front_utilization", false},
    {"util_rear", &TraceRow::util_rear, Recorded::kPlantTruth, "rear_utilization", false},
    // trace_merge writes the batch's event names from PlantTruth's first_event.
    {"event", nullptr, Recorded::kNothing, "", false},
    // The virtual rider's own quantities: no topic carries them.
    {"desired_roll_rad", &TraceRow::desired_roll_rad, Recorded::kNothing, "", true},
    {"target_speed_mps", &TraceRow::target_speed_mps, Recorded::kNothing, "", true},
    {"front_force_n", &TraceRow::front_force_n, Recorded::kPlantTruth, "front_longitudinal_force_n",
     true},
    {"rear_force_n", &TraceRow::rear_force_n, Recorded::kPlantTruth, "rear_longitudinal_force_n",
     true},
    {"rider_torque_nm", &TraceRow::rider_torque_nm, Recorded::kNothing, "", true},
};

// The fixed leading columns of trace.csv, in order (later tools rely on them).
extern const std::vector<std::string> kTraceColumns;
// Extra columns after them.
extern const std::vector<std::string> kExtraTraceColumns;

// The cells of kTraceColumns then kExtraTraceColumns, comma-separated, and a line end; doubles
// as %.17g, so traces can be compared byte for byte.
void write_trace_row(std::ostream& out, const TraceRow& row);

}  // namespace leanguard::wire
