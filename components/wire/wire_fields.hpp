#pragma once
// Every field of every wire type, in IDL order, under one flat name each (nested structs joined
// with '_': header_source_seq, front_utilization, ...). One visitor per type is the single list
// of fields that CSV recording, trace merging and comparisons all use, so a field added to the
// IDL is added here once. Enums are visited as their IDL names.
//
// A visitor is called as visitor(name, value) with value a double, an integer, a bool or a
// std::string_view.

#include <cstdint>
#include <string>
#include <string_view>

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

template <class V>
void visit_stamp(std::string_view prefix, const msg::Stamp& stamp, V&& v) {
  const std::string p(prefix);
  v(p + "_sim_time_s", stamp.sim_time_s());
  v(p + "_monotonic_ns", stamp.monotonic_ns());
  v(p + "_realtime_ns", stamp.realtime_ns());
}

template <class V>
void visit_header(const msg::SampleHeader& header, V&& v) {
  v(std::string("source_seq"), header.source_seq());
  visit_stamp("source", header.source_stamp(), v);
  visit_stamp("publish", header.publish_stamp(), v);
}

template <class V>
void visit_fields(const msg::VehicleState& s, V&& v) {
  v(std::string("vehicle_id"), s.vehicle_id());
  visit_header(s.header(), v);
  v(std::string("x_m"), s.x_m());
  v(std::string("y_m"), s.y_m());
  v(std::string("yaw_rad"), s.yaw_rad());
  v(std::string("speed_mps"), s.speed_mps());
  v(std::string("lateral_speed_mps"), s.lateral_speed_mps());
  v(std::string("yaw_rate_radps"), s.yaw_rate_radps());
  v(std::string("ax_mps2"), s.ax_mps2());
  v(std::string("ay_mps2"), s.ay_mps2());
  v(std::string("roll_rad"), s.roll_rad());
  v(std::string("roll_rate_radps"), s.roll_rate_radps());
  v(std::string("chest_lean_rad"), s.chest_lean_rad());
  v(std::string("chest_lean_rate_radps"), s.chest_lean_rate_radps());
  v(std::string("steer_rad"), s.steer_rad());
}

template <class V>
void visit_fields(const msg::RoadPosition& s, V&& v) {
  v(std::string("vehicle_id"), s.vehicle_id());
  visit_header(s.header(), v);
  v(std::string("status"), to_string(s.status()));
  v(std::string("s_m"), s.s_m());
  v(std::string("lateral_offset_m"), s.lateral_offset_m());
  v(std::string("heading_error_rad"), s.heading_error_rad());
  v(std::string("curvature_1pm"), s.curvature_1pm());
  v(std::string("dcurvature_1pm2"), s.dcurvature_1pm2());
  v(std::string("bank_rad"), s.bank_rad());
  v(std::string("grade_rad"), s.grade_rad());
  v(std::string("mu_x_map"), s.mu_x_map());
  v(std::string("mu_y_map"), s.mu_y_map());
  v(std::string("speed_limit_mps"), s.speed_limit_mps());
  v(std::string("road_width_m"), s.road_width_m());
  v(std::string("horizon_seq"), s.horizon_seq());
}

// A horizon is recorded one row per sample: its identity, then the sample's grid position.
template <class V>
void visit_fields(const msg::RoadHorizon& h, std::size_t i, V&& v) {
  v(std::string("vehicle_id"), h.vehicle_id());
  visit_header(h.header(), v);
  v(std::string("horizon_seq"), h.horizon_seq());
  v(std::string("first_index"), h.first_index());
  v(std::string("ds_m"), h.ds_m());
  v(std::string("road_length_m"), h.road_length_m());
  v(std::string("sample"), static_cast<std::uint64_t>(i));
  v(std::string("s_m"),
    static_cast<double>(h.first_index() + static_cast<std::int64_t>(i)) * h.ds_m());
  const msg::HorizonSample& p = h.samples()[i];
  v(std::string("curvature_1pm"), p.curvature_1pm());
  v(std::string("dcurvature_1pm2"), p.dcurvature_1pm2());
  v(std::string("bank_rad"), p.bank_rad());
  v(std::string("grade_rad"), p.grade_rad());
  v(std::string("mu_x_map"), p.mu_x_map());
  v(std::string("mu_y_map"), p.mu_y_map());
  v(std::string("speed_limit_mps"), p.speed_limit_mps());
  v(std::string("road_width_m"), p.road_width_m());
}

template <class V>
void visit_fields(const msg::RiskAssessment& s, V&& v) {
  v(std::string("vehicle_id"), s.vehicle_id());
  visit_header(s.header(), v);
  v(std::string("status"), to_string(s.status()));
  v(std::string("horizon_status"), to_string(s.horizon_status()));
  v(std::string("mu_x_map"), s.mu_x_map());
  v(std::string("mu_y_map"), s.mu_y_map());
  v(std::string("phi_equ_rad"), s.phi_equ_rad());
  v(std::string("phi_min_rad"), s.phi_min_rad());
  v(std::string("phi_max_rad"), s.phi_max_rad());
  v(std::string("util_equ_front"), s.util_equ_front());
  v(std::string("util_equ_rear"), s.util_equ_rear());
  v(std::string("util_now_front"), s.util_now_front());
  v(std::string("util_now_rear"), s.util_now_rear());
  v(std::string("margin_rad"), s.margin_rad());
  v(std::string("exceedance_ahead"), s.exceedance_ahead());
  v(std::string("exceed_distance_m"), s.exceed_distance_m());
  v(std::string("exceed_time_s"), s.exceed_time_s());
  v(std::string("peak_util"), s.peak_util());
  v(std::string("peak_distance_m"), s.peak_distance_m());
  v(std::string("safe_speed_mps"), s.safe_speed_mps());
  v(std::string("required_decel_mps2"), s.required_decel_mps2());
  v(std::string("s_m"), s.s_m());
  v(std::string("speed_mps"), s.speed_mps());
  v(std::string("hazard_ahead"), s.hazard_ahead());
  v(std::string("hazard_start_s_m"), s.hazard_start_s_m());
  v(std::string("hazard_end_s_m"), s.hazard_end_s_m());
  v(std::string("hazard_binding_s_m"), s.hazard_binding_s_m());
  v(std::string("hazard_safe_speed_mps"), s.hazard_safe_speed_mps());
  v(std::string("envelope_low_mps"), s.envelope_low_mps());
  v(std::string("envelope_medium_mps"), s.envelope_medium_mps());
  v(std::string("envelope_strong_mps"), s.envelope_strong_mps());
  v(std::string("hazard_required_decel_mps2"), s.hazard_required_decel_mps2());
  v(std::string("ax_mps2"), s.ax_mps2());
}

template <class V>
void visit_fields(const msg::RiderWarning& s, V&& v) {
  v(std::string("vehicle_id"), s.vehicle_id());
  visit_header(s.header(), v);
  v(std::string("level"), to_string(s.level()));
  v(std::string("cause"), to_string(s.cause()));
  v(std::string("unavailable_reason"), to_string(s.unavailable_reason()));
  v(std::string("recommended_speed_mps"), s.recommended_speed_mps());
  v(std::string("binding_distance_m"), s.binding_distance_m());
  v(std::string("time_to_binding_s"), s.time_to_binding_s());
  v(std::string("level_since_s"), s.level_since_s());
  v(std::string("level_changes"), s.level_changes());
  v(std::string("heartbeat"), s.heartbeat());
  v(std::string("has_recommendation"), s.has_recommendation());
  v(std::string("hazard_start_s_m"), s.hazard_start_s_m());
  v(std::string("hazard_end_s_m"), s.hazard_end_s_m());
  v(std::string("hazard_distance_m"), s.hazard_distance_m());
  v(std::string("hazard_end_distance_m"), s.hazard_end_distance_m());
}

template <class V>
void visit_tyre(std::string_view prefix, const msg::TyreTruth& t, V&& v) {
  const std::string p(prefix);
  v(p + "_vertical_load_n", t.vertical_load_n());
  v(p + "_lateral_force_n", t.lateral_force_n());
  v(p + "_longitudinal_force_n", t.longitudinal_force_n());
  v(p + "_slip_angle_rad", t.slip_angle_rad());
  v(p + "_mu_x_true", t.mu_x_true());
  v(p + "_mu_y_true", t.mu_y_true());
  v(p + "_utilization", t.utilization());
}

template <class V>
void visit_fields(const msg::PlantTruth& s, V&& v) {
  v(std::string("vehicle_id"), s.vehicle_id());
  visit_header(s.header(), v);
  visit_tyre("front", s.front(), v);
  visit_tyre("rear", s.rear(), v);
  v(std::string("first_event"), to_string(s.first_event()));
  v(std::string("first_event_time_s"), s.first_event_time_s());
}

template <class V>
void visit_fields(const msg::RiderCommand& s, V&& v) {
  v(std::string("vehicle_id"), s.vehicle_id());
  visit_header(s.header(), v);
  v(std::string("override_steer"), s.override_steer());
  v(std::string("override_longitudinal"), s.override_longitudinal());
  v(std::string("override_chest"), s.override_chest());
  v(std::string("steer_rad"), s.steer_rad());
  v(std::string("longitudinal_accel_mps2"), s.longitudinal_accel_mps2());
  v(std::string("chest_lean_cmd_rad"), s.chest_lean_cmd_rad());
  v(std::string("valid_for_s"), s.valid_for_s());
}

template <class V>
void visit_fields(const msg::ComponentHealth& s, V&& v) {
  v(std::string("component_name"), std::string_view(s.component_name().c_str()));
  v(std::string("instance_id"), s.instance_id());
  visit_header(s.header(), v);
  v(std::string("state"), to_string(s.state()));
  v(std::string("pid"), s.pid());
  v(std::string("host"), std::string_view(s.host().c_str()));
  v(std::string("uptime_s"), s.uptime_s());
  v(std::string("vehicles"), s.vehicles());
  v(std::string("samples_in"), s.samples_in());
  v(std::string("samples_out"), s.samples_out());
  v(std::string("samples_dropped"), s.samples_dropped());
  v(std::string("deadline_misses"), s.deadline_misses());
  v(std::string("latency_p50_us"), s.latency_p50_us());
  v(std::string("latency_p99_us"), s.latency_p99_us());
  v(std::string("latency_max_us"), s.latency_max_us());
  v(std::string("loop_jitter_p99_us"), s.loop_jitter_p99_us());
  v(std::string("loop_overruns"), s.loop_overruns());
  v(std::string("detail"), std::string_view(s.detail().c_str()));
}

}  // namespace leanguard::wire
