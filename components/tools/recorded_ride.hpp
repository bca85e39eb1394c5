#pragma once
// A recorded ride's VehicleStates, read back for replay (components/tools/replay_main.cpp) from
// either file LeanGuard writes:
//  - the recorder's vehicle_state.csv (VehicleState's field table's columns): every field as
//    recorded, any number of vehicles;
//  - a trace.csv (the batch runner's or trace_merge's, components/wire/plant_trace.hpp): one
//    vehicle, a row per state; the state's columns are those kTraceColumnTable takes from
//    VehicleState (t_s is source_sim_time_s), its seq the row's rank (1, 2, ... as the plant
//    numbers its states). trace.csv has no ay_mps2: it is v_dot + u r (idl/VehicleState.idl),
//    v_dot by central differences of lateral_speed_mps (one-sided at the ends). No LeanGuard node
//    reads ay_mps2; another consumer of a replayed trace should know it is derived.
// Nothing is published unless the whole file passes: every cell a number that formats back to
// its text (wire::read_sample), every field within its field-table bounds (the check road_map
// and risk_estimator apply to each state), per vehicle seq increasing and sim time not
// decreasing. Errors are std::runtime_error "file:line: column: what".

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "leanguard_idl/VehicleState.h"

namespace leanguard::tools {

struct RecordedRide {
  enum class Format { kVehicleStateCsv, kTraceCsv };
  Format format = Format::kVehicleStateCsv;
  // In publication order: by source_sim_time_s, rows of equal time in file order. The stamps'
  // wall clocks and the incarnation are the recording's; the replay sets its own.
  std::vector<msg::VehicleState> states;
  std::vector<std::uint32_t> vehicle_ids;  // ascending
};

// `vehicle_id`: publish every state as this vehicle (a trace.csv's are vehicle 1 without it); a
// vehicle_state.csv of several vehicles refuses it.
RecordedRide read_recorded_ride(const std::string& path, std::optional<std::uint32_t> vehicle_id);

}  // namespace leanguard::tools
