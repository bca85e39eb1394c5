#include "components/tools/recorded_ride.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>
#include <stdexcept>

#include "components/fields/vehicle_state.hpp"
#include "components/wire/csv_reader.hpp"
#include "components/wire/plant_trace.hpp"
#include "components/wire/wire_fields.hpp"

namespace leanguard::tools {
namespace {

using wire::CsvRow;

// trace.csv's column carrying VehicleState's column `name`; empty when trace.csv has none.
std::string trace_column_of(const std::string& name) {
  for (const wire::TraceColumn& c : wire::kTraceColumnTable) {
    if (c.from == wire::Recorded::kVehicleState && c.recorded == name) return std::string(c.name);
  }
  return "";
}

std::string same_column(const std::string& name) {
  return name;
}

// ay_mps2 = v_dot + u r for one vehicle's trace rows in time order (recorded_ride.hpp).
void derive_lateral_acceleration(std::vector<msg::VehicleState>& states) {
  const auto t = [&](std::size_t i) { return states[i].header().source_stamp().sim_time_s(); };
  const auto v = [&](std::size_t i) { return states[i].lateral_speed_mps(); };
  for (std::size_t i = 0; i < states.size(); ++i) {
    const std::size_t before = i > 0 ? i - 1 : i;
    const std::size_t after = i + 1 < states.size() ? i + 1 : i;
    const double dt_s = t(after) - t(before);
    const double v_dot_mps2 = dt_s > 0.0 ? (v(after) - v(before)) / dt_s : 0.0;
    states[i].ay_mps2(v_dot_mps2 + states[i].speed_mps() * states[i].yaw_rate_radps());
  }
}

std::string problem_text(const fields::Invalid& invalid) {
  if (invalid.problem == fields::Problem::kNonFinite) return "not a finite number";
  char text[160];
  std::snprintf(text, sizeof text, "%.17g is outside [%.17g, %.17g] (fields::ValidationLimits)",
                invalid.value, invalid.check.min, invalid.check.max);
  return text;
}

}  // namespace

RecordedRide read_recorded_ride(const std::string& path, std::optional<std::uint32_t> vehicle_id) {
  const wire::CsvTable table = wire::read_csv(path);
  RecordedRide ride;
  if (table.index.count("source_seq") && table.index.count("vehicle_id")) {
    ride.format = RecordedRide::Format::kVehicleStateCsv;
  } else if (table.index.count("t_s")) {
    ride.format = RecordedRide::Format::kTraceCsv;
  } else {
    throw std::runtime_error(path +
                             ":1: neither the recorder's vehicle_state.csv (no vehicle_id and "
                             "source_seq columns) nor a trace.csv (no t_s column)");
  }
  if (table.rows.empty()) throw std::runtime_error(path + ": no states (a header only)");
  const bool trace = ride.format == RecordedRide::Format::kTraceCsv;
  const auto column_of = trace ? trace_column_of : same_column;

  if (vehicle_id && !trace) {
    // Renaming applies to one vehicle's recording: two would merge into one vehicle's stream.
    std::set<std::uint32_t> recorded;
    for (std::size_t i = 0; i < table.rows.size(); ++i) {
      recorded.insert(CsvRow(table, i).as<std::uint32_t>("vehicle_id"));
    }
    if (recorded.size() > 1) {
      throw std::runtime_error(path + ": --vehicle-id renames one vehicle, and this file records " +
                               std::to_string(recorded.size()) + " vehicles");
    }
  }
  std::vector<std::size_t> lines;  // each state's line, for the checks below
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    const CsvRow row(table, i);
    msg::VehicleState state = wire::read_sample<msg::VehicleState>(row, column_of);
    if (trace) {
      state.vehicle_id(vehicle_id.value_or(1));
      state.header().source_seq(static_cast<std::uint64_t>(i + 1));
      state.header().publish_stamp().sim_time_s(state.header().source_stamp().sim_time_s());
    } else if (vehicle_id) {
      state.vehicle_id(*vehicle_id);
    }
    ride.states.push_back(state);
    lines.push_back(row.line());
  }
  if (trace) derive_lateral_acceleration(ride.states);

  // Per vehicle: the last state's seq, time and line.
  struct Last {
    std::uint64_t seq;
    double time_s;
    std::size_t line;
  };
  std::map<std::uint32_t, Last> last;
  const std::string seq_column = trace ? "(row)" : "source_seq";
  const std::string time_column = trace ? "t_s" : "source_sim_time_s";
  for (std::size_t i = 0; i < ride.states.size(); ++i) {
    const msg::VehicleState& s = ride.states[i];
    const std::string where = path + ":" + std::to_string(lines[i]) + ": ";
    const fields::Invalid invalid = fields::find_invalid(
        fields::kVehicleStateFields, wire::from_message<fields::VehicleState>(s));
    if (invalid) {
      const std::string column = column_of(invalid.field);
      throw std::runtime_error(
          where + (column.empty() ? std::string(invalid.field) + " (derived)" : column) + ": " +
          problem_text(invalid));
    }
    const double time_s = s.header().source_stamp().sim_time_s();
    const std::uint64_t seq = s.header().source_seq();
    const auto it = last.find(s.vehicle_id());
    if (it != last.end()) {
      if (seq <= it->second.seq) {
        throw std::runtime_error(where + seq_column + ": seq " + std::to_string(seq) +
                                 " of vehicle " + std::to_string(s.vehicle_id()) +
                                 " does not follow seq " + std::to_string(it->second.seq) +
                                 " (line " + std::to_string(it->second.line) +
                                 "): one vehicle's seqs must increase (a recording of two runs?)");
      }
      if (time_s < it->second.time_s) {
        throw std::runtime_error(
            where + time_column + ": " + wire::format_double(time_s) + " s of vehicle " +
            std::to_string(s.vehicle_id()) + " is before " +
            wire::format_double(it->second.time_s) + " s (line " + std::to_string(it->second.line) +
            ")" +
            (trace ? " (a trace of several vehicles? replay the recorder's vehicle_state.csv)"
                   : ""));
      }
    }
    last[s.vehicle_id()] = {seq, time_s, lines[i]};
  }
  for (const auto& [id, unused] : last) ride.vehicle_ids.push_back(id);
  std::stable_sort(ride.states.begin(), ride.states.end(),
                   [](const msg::VehicleState& a, const msg::VehicleState& b) {
                     return a.header().source_stamp().sim_time_s() <
                            b.header().source_stamp().sim_time_s();
                   });
  return ride;
}

}  // namespace leanguard::tools
