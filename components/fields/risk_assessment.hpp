#pragma once
// RiskAssessment (idl/RiskAssessment.idl) as the cores use it, and its field table: the one list
// of its fields. risk_estimator fills it (docs/risk_estimator.md), the arbiter decides on it
// (docs/arbiter.md); the table converts it to and from the generated type, checks it, compares
// it and gives the recorder's columns and the trace's risk cells (components/wire).
//
// Adding a field: declare it in the IDL and in the struct below, and give it a row in the table,
// at its IDL position (tests/unit/fields checks the table against the IDL).

#include <cstdint>
#include <tuple>

#include "components/fields/field_table.hpp"
#include "components/fields/header.hpp"
#include "components/fields/validation_limits.hpp"

namespace leanguard::fields {

// Same order as the IDL's enums (components/wire checks it).
enum class RiskStatus { kOk, kNoAdmissibleLean, kInvalidInput };
enum class HorizonStatus { kOk, kMissing, kStale, kShort };

// The assessment of one VehicleState. risk_estimator sends only finite numbers (its caps,
// docs/risk_estimator.md); the arbiter accepts +infinity where the risk library documents it
// (exceed_time_s, safe_speed_mps, required_decel_mps2), from any other producer. With
// hazard_ahead false every hazard field and envelope is 0: no advice, never a sentinel.
struct RiskAssessment {
  std::uint32_t vehicle_id = 0;
  std::uint64_t seq = 0;          // header.source_seq: the VehicleState assessed
  std::uint64_t incarnation = 0;  // header.source_incarnation: the seq's writer incarnation
  Stamp source_stamp;             // that state's publication stamp, with its simulation time
  RiskStatus status = RiskStatus::kOk;
  HorizonStatus horizon_status = HorizonStatus::kOk;
  double mu_x_map = 0.0;
  double mu_y_map = 0.0;
  double phi_equ_rad = 0.0;
  double phi_min_rad = 0.0;
  double phi_max_rad = 0.0;
  double util_equ_front = 0.0;
  double util_equ_rear = 0.0;
  double util_now_front = 0.0;
  double util_now_rear = 0.0;
  double margin_rad = 0.0;
  bool exceedance_ahead = false;
  double exceed_distance_m = 0.0;
  double exceed_time_s = 0.0;
  double peak_util = 0.0;
  double peak_distance_m = 0.0;
  double safe_speed_mps = 0.0;
  double required_decel_mps2 = 0.0;
  double s_m = 0.0;
  double speed_mps = 0.0;
  bool hazard_ahead = false;
  double hazard_start_s_m = 0.0;
  double hazard_end_s_m = 0.0;
  double hazard_binding_s_m = 0.0;
  double hazard_safe_speed_mps = 0.0;  // the recommended speed (v_safe capped at the limit)
  double envelope_low_mps = 0.0;
  double envelope_medium_mps = 0.0;
  double envelope_strong_mps = 0.0;
  double hazard_required_decel_mps2 = 0.0;
  double ax_mps2 = 0.0;
};

namespace trace_when {
// The trace's empty-cell rules (components/wire/trace_columns.hpp), on the generated type.
inline constexpr auto exceedance = [](const auto& m) { return m.exceedance_ahead(); };
inline constexpr auto horizon_usable = [](const auto& m) {
  const auto status = static_cast<HorizonStatus>(m.horizon_status());
  return status == HorizonStatus::kOk || status == HorizonStatus::kShort;
};
inline constexpr auto hazard = [](const auto& m) { return m.hazard_ahead(); };
}  // namespace trace_when

inline constexpr auto kRiskAssessmentFields = [] {
  using A = RiskAssessment;
  constexpr ValidationLimits l = kLimits;
  const Check distance_ahead = between(0.0, l.max_distance_ahead_m);
  const Check utilization = between(0.0, l.max_utilization);
  const Check speed = between(0.0, l.max_abs_speed_mps);
  const Check s = magnitude(l.max_abs_s_m);
  const Check roll = magnitude(l.max_abs_roll_rad);
  return std::tuple_cat(
      vehicle_header_fields(&A::vehicle_id, &A::seq, &A::incarnation, &A::source_stamp),
      std::tuple{
          field(
              "status", &A::status, [](auto& m) -> decltype(auto) { return m.status(); },
              enumerator_of(3))
              .traced(10, "risk_status"),
          field(
              "horizon_status", &A::horizon_status,
              [](auto& m) -> decltype(auto) { return m.horizon_status(); }, enumerator_of(4)),
          field(
              "mu_x_map", &A::mu_x_map, [](auto& m) -> decltype(auto) { return m.mu_x_map(); },
              between(0.0, l.max_mu))
              .traced(0, "mu_x_map"),
          field(
              "mu_y_map", &A::mu_y_map, [](auto& m) -> decltype(auto) { return m.mu_y_map(); },
              between(0.0, l.max_mu))
              .traced(1, "mu_y_map"),
          field(
              "phi_equ_rad", &A::phi_equ_rad,
              [](auto& m) -> decltype(auto) { return m.phi_equ_rad(); }, roll)
              .traced(2, "phi_equ_rad"),
          field(
              "phi_min_rad", &A::phi_min_rad,
              [](auto& m) -> decltype(auto) { return m.phi_min_rad(); }, roll)
              .traced(3, "phi_min_rad"),
          field(
              "phi_max_rad", &A::phi_max_rad,
              [](auto& m) -> decltype(auto) { return m.phi_max_rad(); }, roll)
              .traced(4, "phi_max_rad"),
          field(
              "util_equ_front", &A::util_equ_front,
              [](auto& m) -> decltype(auto) { return m.util_equ_front(); }, utilization)
              .traced(5, "util_equ_front"),
          field(
              "util_equ_rear", &A::util_equ_rear,
              [](auto& m) -> decltype(auto) { return m.util_equ_rear(); }, utilization)
              .traced(6, "util_equ_rear"),
          field(
              "util_now_front", &A::util_now_front,
              [](auto& m) -> decltype(auto) { return m.util_now_front(); }, utilization)
              .traced(7, "util_now_front"),
          field(
              "util_now_rear", &A::util_now_rear,
              [](auto& m) -> decltype(auto) { return m.util_now_rear(); }, utilization)
              .traced(8, "util_now_rear"),
          // Measured roll and bounds within a half turn each.
          field(
              "margin_rad", &A::margin_rad,
              [](auto& m) -> decltype(auto) { return m.margin_rad(); },
              magnitude(2.0 * l.max_abs_roll_rad))
              .traced(9, "margin_rad"),
          field("exceedance_ahead", &A::exceedance_ahead,
                [](auto& m) -> decltype(auto) { return m.exceedance_ahead(); }),
          field(
              "exceed_distance_m", &A::exceed_distance_m,
              [](auto& m) -> decltype(auto) { return m.exceed_distance_m(); }, distance_ahead)
              .traced(11, "preview_exceed_distance_m", trace_when::exceedance),
          field(
              "exceed_time_s", &A::exceed_time_s,
              [](auto& m) -> decltype(auto) { return m.exceed_time_s(); },
              between(0.0, kInfinity).or_infinity())
              .traced(12, "preview_exceed_time_s", trace_when::exceedance),
          field(
              "peak_util", &A::peak_util, [](auto& m) -> decltype(auto) { return m.peak_util(); },
              utilization)
              .traced(13, "preview_peak_util", trace_when::horizon_usable),
          field(
              "peak_distance_m", &A::peak_distance_m,
              [](auto& m) -> decltype(auto) { return m.peak_distance_m(); }, distance_ahead),
          field(
              "safe_speed_mps", &A::safe_speed_mps,
              [](auto& m) -> decltype(auto) { return m.safe_speed_mps(); },
              between(0.0, kInfinity).or_infinity())
              .traced(14, "safe_speed_mps", trace_when::horizon_usable),
          field(
              "required_decel_mps2", &A::required_decel_mps2,
              [](auto& m) -> decltype(auto) { return m.required_decel_mps2(); },
              between(0.0, kInfinity).or_infinity())
              .traced(15, "required_decel_mps2", trace_when::horizon_usable),
          field(
              "s_m", &A::s_m, [](auto& m) -> decltype(auto) { return m.s_m(); }, s),
          field(
              "speed_mps", &A::speed_mps, [](auto& m) -> decltype(auto) { return m.speed_mps(); },
              speed),
          field("hazard_ahead", &A::hazard_ahead,
                [](auto& m) -> decltype(auto) { return m.hazard_ahead(); }),
          field(
              "hazard_start_s_m", &A::hazard_start_s_m,
              [](auto& m) -> decltype(auto) { return m.hazard_start_s_m(); }, s)
              .traced(16, "hazard_start_s_m", trace_when::hazard),
          field(
              "hazard_end_s_m", &A::hazard_end_s_m,
              [](auto& m) -> decltype(auto) { return m.hazard_end_s_m(); }, s)
              .traced(17, "hazard_end_s_m", trace_when::hazard),
          field(
              "hazard_binding_s_m", &A::hazard_binding_s_m,
              [](auto& m) -> decltype(auto) { return m.hazard_binding_s_m(); }, s)
              .traced(18, "hazard_binding_s_m", trace_when::hazard),
          field(
              "hazard_safe_speed_mps", &A::hazard_safe_speed_mps,
              [](auto& m) -> decltype(auto) { return m.hazard_safe_speed_mps(); }, speed)
              .traced(19, "hazard_safe_speed_mps", trace_when::hazard),
          field(
              "envelope_low_mps", &A::envelope_low_mps,
              [](auto& m) -> decltype(auto) { return m.envelope_low_mps(); }, speed)
              .traced(20, "envelope_low_mps", trace_when::hazard),
          field(
              "envelope_medium_mps", &A::envelope_medium_mps,
              [](auto& m) -> decltype(auto) { return m.envelope_medium_mps(); }, speed)
              .traced(21, "envelope_medium_mps", trace_when::hazard),
          field(
              "envelope_strong_mps", &A::envelope_strong_mps,
              [](auto& m) -> decltype(auto) { return m.envelope_strong_mps(); }, speed)
              .traced(22, "envelope_strong_mps", trace_when::hazard),
          field(
              "hazard_required_decel_mps2", &A::hazard_required_decel_mps2,
              [](auto& m) -> decltype(auto) { return m.hazard_required_decel_mps2(); },
              between(0.0, l.max_deceleration_mps2))
              .traced(23, "hazard_required_decel_mps2", trace_when::hazard),
          field(
              "ax_mps2", &A::ax_mps2, [](auto& m) -> decltype(auto) { return m.ax_mps2(); },
              magnitude(l.max_abs_accel_mps2)),
      });
}();

}  // namespace leanguard::fields
