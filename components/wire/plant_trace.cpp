#include "components/wire/plant_trace.hpp"

#include <cstdio>

namespace leanguard::wire {

const std::vector<std::string> kTraceColumns = {"t_s",
                                                "x_m",
                                                "y_m",
                                                "yaw_rad",
                                                "s_m",
                                                "lateral_offset_m",
                                                "speed_mps",
                                                "lateral_speed_mps",
                                                "yaw_rate_radps",
                                                "ax_mps2",
                                                "roll_rad",
                                                "roll_rate_radps",
                                                "chest_lean_rad",
                                                "chest_lean_rate_radps",
                                                "steer_rad",
                                                "curvature_1pm",
                                                "dcurvature_1pm2",
                                                "bank_rad",
                                                "mu_x_true",
                                                "mu_y_true",
                                                "util_front",
                                                "util_rear",
                                                "event"};

const std::vector<std::string> kExtraTraceColumns = {
    "desired_roll_rad", "target_speed_mps", "front_force_n", "rear_force_n", "rider_torque_nm"};

void write_trace_row(std::ostream& out, const TraceRow& r) {
  // %.17g: every double round-trips, so traces can be compared byte for byte.
  const double leading[] = {r.t_s,
                            r.x_m,
                            r.y_m,
                            r.yaw_rad,
                            r.s_m,
                            r.lateral_offset_m,
                            r.speed_mps,
                            r.lateral_speed_mps,
                            r.yaw_rate_radps,
                            r.ax_mps2,
                            r.roll_rad,
                            r.roll_rate_radps,
                            r.chest_lean_rad,
                            r.chest_lean_rate_radps,
                            r.steer_rad,
                            r.curvature_1pm,
                            r.dcurvature_1pm2,
                            r.bank_rad,
                            r.mu_x_true,
                            r.mu_y_true,
                            r.util_front,
                            r.util_rear};
  char buffer[40];
  for (double v : leading) {
    std::snprintf(buffer, sizeof buffer, "%.17g,", v);
    out << buffer;
  }
  out << r.event;
  const double extra[] = {r.desired_roll_rad, r.target_speed_mps, r.front_force_n, r.rear_force_n,
                          r.rider_torque_nm};
  for (double v : extra) {
    std::snprintf(buffer, sizeof buffer, ",%.17g", v);
    out << buffer;
  }
  out << '\n';
}

}  // namespace leanguard::wire
