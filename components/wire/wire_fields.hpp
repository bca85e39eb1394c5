#pragma once
// The field tables (components/fields) on the generated types: every field of every wire type,
// in IDL order, under one flat name each (nested structs joined with '_': source_seq,
// front_utilization, ...), for CSV recording, trace merging and comparisons; the conversions
// between the generated types and the cores' structs. Enums are written as their IDL names.
//
// A visitor is called as visitor(name, value) with name a const std::string& and value a
// double, an integer, a bool or a std::string_view.

#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "components/fields/rider_command.hpp"
#include "components/fields/rider_warning.hpp"
#include "components/fields/risk_assessment.hpp"
#include "components/fields/road_horizon.hpp"
#include "components/fields/road_position.hpp"
#include "components/fields/vehicle_state.hpp"
#include "components/fields/wire_only.hpp"
#include "leanguard_idl/ComponentHealth.h"
#include "leanguard_idl/PlantTruth.h"
#include "leanguard_idl/RiderCommand.h"
#include "leanguard_idl/RiderWarning.h"
#include "leanguard_idl/RiskAssessment.h"
#include "leanguard_idl/RoadHorizon.h"
#include "leanguard_idl/RoadPosition.h"
#include "leanguard_idl/VehicleState.h"

namespace leanguard::wire {

std::string_view to_string(msg::MatchStatus value);
std::string_view to_string(msg::RiskStatus value);
std::string_view to_string(msg::HorizonStatus value);
std::string_view to_string(msg::WarningLevel value);
std::string_view to_string(msg::WarningCause value);
std::string_view to_string(msg::UnavailableReason value);
std::string_view to_string(msg::LossOfControl value);
std::string_view to_string(msg::HealthState value);

// The cores' enums are cast to and from the wire's: same order, checked here.
static_assert(static_cast<int>(fields::RiskStatus::kInvalidInput) == msg::RISK_INVALID_INPUT);
static_assert(static_cast<int>(fields::HorizonStatus::kShort) == msg::HORIZON_SHORT);
static_assert(static_cast<int>(fields::HorizonStatus::kMissing) == msg::HORIZON_MISSING);
static_assert(static_cast<int>(fields::WarningLevel::kUnavailable) == msg::WARNING_UNAVAILABLE);
static_assert(static_cast<int>(fields::WarningLevel::kStrong) == msg::WARNING_STRONG);
static_assert(static_cast<int>(fields::WarningCause::kLongitudinalDemand) ==
              msg::CAUSE_LONGITUDINAL_DEMAND);
static_assert(static_cast<int>(fields::UnavailableReason::kInvalidInput) ==
              msg::REASON_INVALID_INPUT);
static_assert(static_cast<int>(fields::MatchStatus::kNotInitialized) == msg::MATCH_NOT_INITIALIZED);

// Each generated type's table.
inline const auto& fields_of(const msg::VehicleState&) {
  return fields::kVehicleStateFields;
}
inline const auto& fields_of(const msg::RoadPosition&) {
  return fields::kRoadPositionFields;
}
inline const auto& fields_of(const msg::RoadHorizon&) {
  return fields::kRoadHorizonFields;
}
inline const auto& fields_of(const msg::HorizonSample&) {
  return fields::kHorizonSampleFields;
}
inline const auto& fields_of(const msg::RiskAssessment&) {
  return fields::kRiskAssessmentFields;
}
inline const auto& fields_of(const msg::RiderWarning&) {
  return fields::kRiderWarningFields;
}
inline const auto& fields_of(const msg::PlantTruth&) {
  return fields::kPlantTruthFields;
}
inline const auto& fields_of(const msg::RiderCommand&) {
  return fields::kRiderCommandFields;
}
inline const auto& fields_of(const msg::ComponentHealth&) {
  return fields::kComponentHealthFields;
}

// The conversions between the generated types and the cores' structs, every field of the table;
// a node sets the provenance it means after (e.g. an answer's source stamp, docs/system.md).
template <class Message, class Core>
void to_message(const Core& core, Message& out) {
  fields::to_wire(fields_of(out), core, out);
}
template <class Core, class Message>
Core from_message(const Message& in) {
  Core core;
  fields::from_wire(fields_of(in), in, core);
  return core;
}

// The source stamp of every answer to a state (road_map's position and horizon, risk_estimator's
// assessment): the state's publication stamp, with the simulation time the state carries.
inline fields::Stamp answer_source_stamp(const msg::VehicleState& state) {
  const msg::Stamp& published = state.header().publish_stamp();
  return {state.header().source_stamp().sim_time_s(), published.monotonic_ns(),
          published.realtime_ns()};
}

// A flat row's column name: prefix_name for a nested struct's member.
template <class Row>
std::string column_name(const Row& row) {
  std::string name(row.name);
  if (!row.prefix.empty()) name = std::string(row.prefix) + "_" + name;
  return name;
}

// The column names of a table's flat rows (its sequence excluded), in order.
template <class Table>
const std::vector<std::string>& column_names(const Table& table) {
  static const std::vector<std::string> names = [&] {
    std::vector<std::string> out;
    fields::for_each_field(table, [&](const auto& row) {
      if constexpr (!std::remove_cvref_t<decltype(row)>::is_sequence)
        out.push_back(column_name(row));
    });
    return out;
  }();
  return names;
}

// One value as the CSV carries it: an enum by its IDL name, a bounded string as its text.
template <class T>
auto csv_value(const T& value) {
  if constexpr (std::is_enum_v<T>) {
    return to_string(value);
  } else if constexpr (requires { value.c_str(); }) {
    return std::string_view(value.c_str());
  } else {
    return value;
  }
}

// visitor(name, value) for every flat row of the message's table, in order.
template <class Table, class Message, class V>
void visit_table(const Table& table, const Message& m, V&& v) {
  const std::vector<std::string>& names = column_names(table);
  std::size_t i = 0;
  fields::for_each_field(table, [&](const auto& row) {
    if constexpr (!std::remove_cvref_t<decltype(row)>::is_sequence)
      v(names[i++], csv_value(row.wire(m)));
  });
}

template <class Message, class V>
void visit_fields(const Message& m, V&& v) {
  visit_table(fields_of(m), m, v);
}

// A horizon is recorded one row per sample: its identity, then the sample's grid position and
// the sample's fields.
template <class V>
void visit_fields(const msg::RoadHorizon& h, std::size_t i, V&& v) {
  static const std::string sample = "sample", s_m = "s_m";
  visit_table(fields::kRoadHorizonFields, h, v);
  v(sample, static_cast<std::uint64_t>(i));
  v(s_m, static_cast<double>(h.first_index() + static_cast<std::int64_t>(i)) * h.ds_m());
  visit_table(fields::kHorizonSampleFields, h.samples()[i], v);
}

// The first field in which two samples differ, bit for bit (nullptr: none).
template <class Message>
const char* first_difference(const Message& a, const Message& b) {
  return fields::first_wire_difference(fields_of(a), a, b);
}

}  // namespace leanguard::wire
