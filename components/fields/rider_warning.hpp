#pragma once
// RiderWarning (idl/RiderWarning.idl) as the cores use it, and its field table: the one list of
// its fields. The arbiter decides it (docs/arbiter.md); the table converts it to and from the
// generated type, checks it (the plant drops a warning that fails), compares it and gives the
// recorder's columns and the trace's warning cells (components/wire).
//
// Adding a field: declare it in the IDL and in the struct below, and give it a row in the table,
// at its IDL position (tests/unit/fields checks the table against the IDL).

#include <cstdint>
#include <tuple>

#include "components/fields/field_table.hpp"
#include "components/fields/header.hpp"
#include "components/fields/validation_limits.hpp"

namespace leanguard::fields {

// Same order as the IDL's enums (components/wire checks it): NONE < LOW < MEDIUM < STRONG;
// UNAVAILABLE is outside the scale.
enum class WarningLevel { kNone, kLow, kMedium, kStrong, kUnavailable };
enum class WarningCause { kNone, kCurrentLean, kCurveAhead, kLongitudinalDemand };
enum class UnavailableReason { kNone, kRiskMissing, kStateMissing, kHorizonMissing, kInvalidInput };

// What the rider is told for one vehicle. The header's provenance is the assessment decided on
// (seq 0: none yet); `heartbeat` is the publisher's, not the decision's.
struct RiderWarning {
  std::uint32_t vehicle_id = 0;
  std::uint64_t seq = 0;          // header.source_seq: the VehicleState behind the decision
  std::uint64_t incarnation = 0;  // header.source_incarnation: the seq's writer incarnation
  Stamp source_stamp;
  WarningLevel level = WarningLevel::kNone;
  WarningCause cause = WarningCause::kNone;
  // Non-NONE with level UNAVAILABLE: why. Non-NONE (HORIZON_MISSING) with another level: the
  // preview is unavailable and the level comes from the current state alone.
  UnavailableReason reason = UnavailableReason::kNone;
  double recommended_speed_mps = 0.0;  // the hazard's safe speed; 0 without a recommendation
  double binding_distance_m = 0.0;  // to the hazard's binding point (else the exceedance); 0: none
  double time_to_binding_s = 0.0;   // at the current speed; 0: none
  double level_since_s = 0.0;       // simulation time at which the level began
  std::uint32_t level_changes = 0;
  // The hazard the warning names, held until the vehicle is past its end.
  bool has_recommendation = false;
  double hazard_start_s_m = 0.0;
  double hazard_end_s_m = 0.0;
  double hazard_distance_m = 0.0;      // to its start, 0 inside it
  double hazard_end_distance_m = 0.0;  // to its end
};

namespace trace_when {
// The trace shows advice only when the warning recommends (never a number the rider is not
// told).
inline constexpr auto advice = [](const auto& m) { return m.has_recommendation(); };
}  // namespace trace_when

inline constexpr auto kRiderWarningFields = [] {
  using W = RiderWarning;
  constexpr ValidationLimits l = kLimits;
  const Check ahead = between(0.0, l.max_advice_distance_m);
  return std::tuple_cat(
      vehicle_header_fields(&W::vehicle_id, &W::seq, &W::incarnation, &W::source_stamp),
      std::tuple{
          field(
              "level", &W::level, [](auto& m) -> decltype(auto) { return m.level(); },
              enumerator_of(5))
              .traced(0, "warning_level"),
          field(
              "cause", &W::cause, [](auto& m) -> decltype(auto) { return m.cause(); },
              enumerator_of(4))
              .traced(1, "warning_cause"),
          field(
              "unavailable_reason", &W::reason,
              [](auto& m) -> decltype(auto) { return m.unavailable_reason(); }, enumerator_of(5)),
          field(
              "recommended_speed_mps", &W::recommended_speed_mps,
              [](auto& m) -> decltype(auto) { return m.recommended_speed_mps(); },
              between(0.0, l.max_abs_speed_mps))
              .traced(2, "recommended_speed_mps", trace_when::advice),
          field(
              "binding_distance_m", &W::binding_distance_m,
              [](auto& m) -> decltype(auto) { return m.binding_distance_m(); }, ahead),
          field(
              "time_to_binding_s", &W::time_to_binding_s,
              [](auto& m) -> decltype(auto) { return m.time_to_binding_s(); },
              between(0.0, l.max_advice_time_s)),
          field(
              "level_since_s", &W::level_since_s,
              [](auto& m) -> decltype(auto) { return m.level_since_s(); },
              between(0.0, l.max_sim_time_s)),
          field("level_changes", &W::level_changes,
                [](auto& m) -> decltype(auto) { return m.level_changes(); }),
          field("heartbeat", kWireOnly, [](auto& m) -> decltype(auto) { return m.heartbeat(); }),
          field("has_recommendation", &W::has_recommendation,
                [](auto& m) -> decltype(auto) { return m.has_recommendation(); }),
          field(
              "hazard_start_s_m", &W::hazard_start_s_m,
              [](auto& m) -> decltype(auto) { return m.hazard_start_s_m(); },
              magnitude(l.max_abs_s_m))
              .traced(3, "warning_hazard_start_s_m", trace_when::advice),
          field(
              "hazard_end_s_m", &W::hazard_end_s_m,
              [](auto& m) -> decltype(auto) { return m.hazard_end_s_m(); },
              magnitude(l.max_abs_s_m))
              .traced(4, "warning_hazard_end_s_m", trace_when::advice),
          field(
              "hazard_distance_m", &W::hazard_distance_m,
              [](auto& m) -> decltype(auto) { return m.hazard_distance_m(); }, ahead)
              .traced(5, "warning_hazard_distance_m", trace_when::advice),
          field(
              "hazard_end_distance_m", &W::hazard_end_distance_m,
              [](auto& m) -> decltype(auto) { return m.hazard_end_distance_m(); }, ahead)
              .traced(6, "warning_hazard_end_distance_m", trace_when::advice),
      });
}();

}  // namespace leanguard::fields
