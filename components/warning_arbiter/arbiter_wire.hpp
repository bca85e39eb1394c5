#pragma once
// Conversions between the arbiter library's value types and the wire types (RiskAssessment in,
// RiderWarning out), shared by the warning_arbiter node and the tools that test it, so that
// both sides convert alike. Header-only; include it inside namespace leanguard's users only.

#include <cstdint>
#include <optional>

#include "components/arbiter/arbiter.hpp"
#include "leanguard_idl/RiderWarning.h"
#include "leanguard_idl/RiskAssessment.h"

namespace leanguard::arbiter_wire {

// The library's enums are cast to and from the wire's: same order, checked here.
static_assert(static_cast<std::uint32_t>(arbiter::Level::kStrong) == msg::WARNING_STRONG);
static_assert(static_cast<std::uint32_t>(arbiter::Level::kUnavailable) == msg::WARNING_UNAVAILABLE);
static_assert(static_cast<std::uint32_t>(arbiter::Cause::kLongitudinalDemand) ==
              msg::CAUSE_LONGITUDINAL_DEMAND);
static_assert(static_cast<std::uint32_t>(arbiter::UnavailableReason::kInvalidInput) ==
              msg::REASON_INVALID_INPUT);
static_assert(static_cast<std::uint32_t>(arbiter::RiskStatus::kInvalidInput) ==
              msg::RISK_INVALID_INPUT);
static_assert(static_cast<std::uint32_t>(arbiter::HorizonStatus::kShort) == msg::HORIZON_SHORT);

// Nothing when an enum carries a value outside the IDL (a corrupted or foreign sample).
inline std::optional<arbiter::Assessment> to_assessment(const msg::RiskAssessment& in) {
  const auto status = static_cast<std::uint32_t>(in.status());
  const auto horizon = static_cast<std::uint32_t>(in.horizon_status());
  if (status > static_cast<std::uint32_t>(msg::RISK_INVALID_INPUT) ||
      horizon > static_cast<std::uint32_t>(msg::HORIZON_SHORT)) {
    return std::nullopt;
  }
  arbiter::Assessment a;
  a.vehicle_id = in.vehicle_id();
  a.seq = in.header().source_seq();
  a.sim_time_s = in.header().source_stamp().sim_time_s();
  a.status = static_cast<arbiter::RiskStatus>(status);
  a.horizon_status = static_cast<arbiter::HorizonStatus>(horizon);
  a.phi_equ_rad = in.phi_equ_rad();
  a.util_equ_front = in.util_equ_front();
  a.util_equ_rear = in.util_equ_rear();
  a.util_now_front = in.util_now_front();
  a.util_now_rear = in.util_now_rear();
  a.exceedance_ahead = in.exceedance_ahead();
  a.exceed_distance_m = in.exceed_distance_m();
  a.exceed_time_s = in.exceed_time_s();
  a.peak_util = in.peak_util();
  a.peak_distance_m = in.peak_distance_m();
  a.safe_speed_mps = in.safe_speed_mps();
  a.required_decel_mps2 = in.required_decel_mps2();
  a.s_m = in.s_m();
  a.speed_mps = in.speed_mps();
  a.ax_mps2 = in.ax_mps2();
  a.hazard_ahead = in.hazard_ahead();
  a.hazard_start_s_m = in.hazard_start_s_m();
  a.hazard_end_s_m = in.hazard_end_s_m();
  a.hazard_binding_s_m = in.hazard_binding_s_m();
  a.hazard_safe_speed_mps = in.hazard_safe_speed_mps();
  a.envelope_low_mps = in.envelope_low_mps();
  a.envelope_medium_mps = in.envelope_medium_mps();
  a.envelope_strong_mps = in.envelope_strong_mps();
  a.hazard_required_decel_mps2 = in.hazard_required_decel_mps2();
  return a;
}

inline void to_risk_assessment(const arbiter::Assessment& a, msg::RiskAssessment& out) {
  out.vehicle_id(a.vehicle_id);
  out.header().source_seq(a.seq);
  out.header().source_stamp().sim_time_s(a.sim_time_s);
  out.header().publish_stamp().sim_time_s(a.sim_time_s);
  out.status(static_cast<msg::RiskStatus>(a.status));
  out.horizon_status(static_cast<msg::HorizonStatus>(a.horizon_status));
  out.phi_equ_rad(a.phi_equ_rad);
  out.util_equ_front(a.util_equ_front);
  out.util_equ_rear(a.util_equ_rear);
  out.util_now_front(a.util_now_front);
  out.util_now_rear(a.util_now_rear);
  out.exceedance_ahead(a.exceedance_ahead);
  out.exceed_distance_m(a.exceed_distance_m);
  out.exceed_time_s(a.exceed_time_s);
  out.peak_util(a.peak_util);
  out.peak_distance_m(a.peak_distance_m);
  out.safe_speed_mps(a.safe_speed_mps);
  out.required_decel_mps2(a.required_decel_mps2);
  out.s_m(a.s_m);
  out.speed_mps(a.speed_mps);
  out.ax_mps2(a.ax_mps2);
  out.hazard_ahead(a.hazard_ahead);
  out.hazard_start_s_m(a.hazard_start_s_m);
  out.hazard_end_s_m(a.hazard_end_s_m);
  out.hazard_binding_s_m(a.hazard_binding_s_m);
  out.hazard_safe_speed_mps(a.hazard_safe_speed_mps);
  out.envelope_low_mps(a.envelope_low_mps);
  out.envelope_medium_mps(a.envelope_medium_mps);
  out.envelope_strong_mps(a.envelope_strong_mps);
  out.hazard_required_decel_mps2(a.hazard_required_decel_mps2);
}

// The decision's content; the caller fills the header (the assessment's provenance).
inline void to_rider_warning(const arbiter::Warning& w, bool heartbeat, msg::RiderWarning& out) {
  out.vehicle_id(w.vehicle_id);
  out.level(static_cast<msg::WarningLevel>(w.level));
  out.cause(static_cast<msg::WarningCause>(w.cause));
  out.unavailable_reason(static_cast<msg::UnavailableReason>(w.reason));
  out.recommended_speed_mps(w.recommended_speed_mps);
  out.binding_distance_m(w.binding_distance_m);
  out.time_to_binding_s(w.time_to_binding_s);
  out.level_since_s(w.level_since_s);
  out.level_changes(w.level_changes);
  out.heartbeat(heartbeat);
  out.has_recommendation(w.has_recommendation);
  out.hazard_start_s_m(w.hazard_start_s_m);
  out.hazard_end_s_m(w.hazard_end_s_m);
  out.hazard_distance_m(w.hazard_distance_m);
  out.hazard_end_distance_m(w.hazard_end_distance_m);
}

inline arbiter::Warning from_rider_warning(const msg::RiderWarning& in) {
  arbiter::Warning w;
  w.vehicle_id = in.vehicle_id();
  w.source_seq = in.header().source_seq();
  w.source_sim_time_s = in.header().source_stamp().sim_time_s();
  w.level = static_cast<arbiter::Level>(in.level());
  w.cause = static_cast<arbiter::Cause>(in.cause());
  w.reason = static_cast<arbiter::UnavailableReason>(in.unavailable_reason());
  w.recommended_speed_mps = in.recommended_speed_mps();
  w.binding_distance_m = in.binding_distance_m();
  w.time_to_binding_s = in.time_to_binding_s();
  w.level_since_s = in.level_since_s();
  w.level_changes = in.level_changes();
  w.has_recommendation = in.has_recommendation();
  w.hazard_start_s_m = in.hazard_start_s_m();
  w.hazard_end_s_m = in.hazard_end_s_m();
  w.hazard_distance_m = in.hazard_distance_m();
  w.hazard_end_distance_m = in.hazard_end_distance_m();
  return w;
}

}  // namespace leanguard::arbiter_wire
