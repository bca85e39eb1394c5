#pragma once
// The field tables of the types no core reads (the plant writes PlantTruth from its simulation,
// every process its ComponentHealth from its counters; tools and tests read them): their rows
// have no core path; they give the recorder's columns and bit-for-bit comparisons.
//
// Adding a field: declare it in the IDL and give it a row here, at its IDL position
// (tests/unit/fields checks the tables against the IDL).

#include <tuple>

#include "components/fields/field_table.hpp"
#include "components/fields/header.hpp"

namespace leanguard::fields {

inline constexpr auto kTyreTruthFields = std::tuple{
    field("vertical_load_n", kWireOnly,
          [](auto& m) -> decltype(auto) { return m.vertical_load_n(); }),
    field("lateral_force_n", kWireOnly,
          [](auto& m) -> decltype(auto) { return m.lateral_force_n(); }),
    field("longitudinal_force_n", kWireOnly,
          [](auto& m) -> decltype(auto) { return m.longitudinal_force_n(); }),
    field("slip_angle_rad", kWireOnly,
          [](auto& m) -> decltype(auto) { return m.slip_angle_rad(); }),
    field("mu_x_true", kWireOnly, [](auto& m) -> decltype(auto) { return m.mu_x_true(); }),
    field("mu_y_true", kWireOnly, [](auto& m) -> decltype(auto) { return m.mu_y_true(); }),
    field("utilization", kWireOnly, [](auto& m) -> decltype(auto) { return m.utilization(); }),
};

inline constexpr auto kPlantTruthFields = std::tuple_cat(
    vehicle_header_fields(kWireOnly, kWireOnly, kWireOnly, kWireOnly),
    nested(
        "front", [](auto& m) -> decltype(auto) { return m.front(); }, kTyreTruthFields),
    nested(
        "rear", [](auto& m) -> decltype(auto) { return m.rear(); }, kTyreTruthFields),
    std::tuple{
        field("first_event", kWireOnly, [](auto& m) -> decltype(auto) { return m.first_event(); }),
        field("first_event_time_s", kWireOnly,
              [](auto& m) -> decltype(auto) { return m.first_event_time_s(); }),
    });

inline constexpr auto kComponentHealthFields = std::tuple_cat(
    std::tuple{
        field("contract_version", kWireOnly,
              [](auto& m) -> decltype(auto) { return m.contract_version(); }),
        field("contract_hash", kWireOnly,
              [](auto& m) -> decltype(auto) { return m.contract_hash(); }),
        field("component_name", kWireOnly,
              [](auto& m) -> decltype(auto) { return m.component_name(); }),
        field("instance_id", kWireOnly, [](auto& m) -> decltype(auto) { return m.instance_id(); }),
    },
    header_fields(kWireOnly, kWireOnly, kWireOnly),
    std::tuple{
        field("state", kWireOnly, [](auto& m) -> decltype(auto) { return m.state(); }),
        field("pid", kWireOnly, [](auto& m) -> decltype(auto) { return m.pid(); }),
        field("host", kWireOnly, [](auto& m) -> decltype(auto) { return m.host(); }),
        field("uptime_s", kWireOnly, [](auto& m) -> decltype(auto) { return m.uptime_s(); }),
        field("vehicles", kWireOnly, [](auto& m) -> decltype(auto) { return m.vehicles(); }),
        field("samples_in", kWireOnly, [](auto& m) -> decltype(auto) { return m.samples_in(); }),
        field("samples_out", kWireOnly, [](auto& m) -> decltype(auto) { return m.samples_out(); }),
        field("samples_dropped", kWireOnly,
              [](auto& m) -> decltype(auto) { return m.samples_dropped(); }),
        field("deadline_misses", kWireOnly,
              [](auto& m) -> decltype(auto) { return m.deadline_misses(); }),
        field("latency_p50_us", kWireOnly,
              [](auto& m) -> decltype(auto) { return m.latency_p50_us(); }),
        field("latency_p99_us", kWireOnly,
              [](auto& m) -> decltype(auto) { return m.latency_p99_us(); }),
        field("latency_max_us", kWireOnly,
              [](auto& m) -> decltype(auto) { return m.latency_max_us(); }),
        field("loop_jitter_p99_us", kWireOnly,
              [](auto& m) -> decltype(auto) { return m.loop_jitter_p99_us(); }),
        field("loop_overruns", kWireOnly,
              [](auto& m) -> decltype(auto) { return m.loop_overruns(); }),
        field("detail", kWireOnly, [](auto& m) -> decltype(auto) { return m.detail(); }),
    });

}  // namespace leanguard::fields
