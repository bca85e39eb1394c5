#include "components/wire/trace_columns.hpp"

#include <cstdio>

#include "components/wire/wire_fields.hpp"

namespace leanguard::wire {

std::string format_double(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

const std::vector<std::string>& risk_column_names() {
  static const std::vector<std::string> names = {"mu_x_map",
                                                 "mu_y_map",
                                                 "phi_equ_rad",
                                                 "phi_min_rad",
                                                 "phi_max_rad",
                                                 "util_equ_front",
                                                 "util_equ_rear",
                                                 "util_now_front",
                                                 "util_now_rear",
                                                 "margin_rad",
                                                 "risk_status",
                                                 "preview_exceed_distance_m",
                                                 "preview_exceed_time_s",
                                                 "preview_peak_util",
                                                 "safe_speed_mps",
                                                 "required_decel_mps2",
                                                 "hazard_start_s_m",
                                                 "hazard_end_s_m",
                                                 "hazard_binding_s_m",
                                                 "hazard_safe_speed_mps",
                                                 "envelope_low_mps",
                                                 "envelope_medium_mps",
                                                 "envelope_strong_mps",
                                                 "hazard_required_decel_mps2"};
  return names;
}

std::vector<std::string> risk_cells(const msg::RiskAssessment& a) {
  const bool horizon_usable =
      a.horizon_status() == msg::HORIZON_OK || a.horizon_status() == msg::HORIZON_SHORT;
  const auto if_ahead = [&](double value) {
    return a.exceedance_ahead() ? format_double(value) : std::string();
  };
  const auto if_horizon = [&](double value) {
    return horizon_usable ? format_double(value) : std::string();
  };
  const auto if_hazard = [&](double value) {
    return a.hazard_ahead() ? format_double(value) : std::string();
  };
  return {format_double(a.mu_x_map()),        format_double(a.mu_y_map()),
          format_double(a.phi_equ_rad()),     format_double(a.phi_min_rad()),
          format_double(a.phi_max_rad()),     format_double(a.util_equ_front()),
          format_double(a.util_equ_rear()),   format_double(a.util_now_front()),
          format_double(a.util_now_rear()),   format_double(a.margin_rad()),
          std::string(to_string(a.status())), if_ahead(a.exceed_distance_m()),
          if_ahead(a.exceed_time_s()),        if_horizon(a.peak_util()),
          if_horizon(a.safe_speed_mps()),     if_horizon(a.required_decel_mps2()),
          if_hazard(a.hazard_start_s_m()),    if_hazard(a.hazard_end_s_m()),
          if_hazard(a.hazard_binding_s_m()),  if_hazard(a.hazard_safe_speed_mps()),
          if_hazard(a.envelope_low_mps()),    if_hazard(a.envelope_medium_mps()),
          if_hazard(a.envelope_strong_mps()), if_hazard(a.hazard_required_decel_mps2())};
}

const std::vector<std::string>& warning_column_names() {
  static const std::vector<std::string> names = {"warning_level",
                                                 "warning_cause",
                                                 "recommended_speed_mps",
                                                 "warning_hazard_start_s_m",
                                                 "warning_hazard_end_s_m",
                                                 "warning_hazard_distance_m",
                                                 "warning_hazard_end_distance_m"};
  return names;
}

std::vector<std::string> warning_cells(const msg::RiderWarning& w) {
  const auto if_advice = [&](double value) {
    return w.has_recommendation() ? format_double(value) : std::string();
  };
  return {std::string(to_string(w.level())),    std::string(to_string(w.cause())),
          if_advice(w.recommended_speed_mps()), if_advice(w.hazard_start_s_m()),
          if_advice(w.hazard_end_s_m()),        if_advice(w.hazard_distance_m()),
          if_advice(w.hazard_end_distance_m())};
}

}  // namespace leanguard::wire
