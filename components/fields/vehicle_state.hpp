#pragma once
// VehicleState (idl/VehicleState.idl) as the cores use it, and its field table: the one list of
// its fields. The plant (or a vehicle's state estimator) publishes it; road_map and
// risk_estimator read it and check it against the same rows, so a state one of them accepts the
// other accepts too.
//
// Adding a field: declare it in the IDL and in the struct below, and give it a row in the table,
// at its IDL position (tests/unit/fields checks the table against the IDL).

#include <cstdint>
#include <tuple>

#include "components/fields/field_table.hpp"
#include "components/fields/header.hpp"
#include "components/fields/validation_limits.hpp"

namespace leanguard::fields {

struct VehicleState {
  std::uint32_t vehicle_id = 0;
  std::uint64_t seq = 0;          // the state's own sequence number, echoed by every answer
  std::uint64_t incarnation = 0;  // header.source_incarnation: the seq's writer incarnation
  Stamp source_stamp;             // a state is its own source
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
  double speed_mps = 0.0;
  double lateral_speed_mps = 0.0;
  double yaw_rate_radps = 0.0;
  double ax_mps2 = 0.0;
  double ay_mps2 = 0.0;
  double roll_rad = 0.0;
  double roll_rate_radps = 0.0;
  double chest_lean_rad = 0.0;
  double chest_lean_rate_radps = 0.0;
  double steer_rad = 0.0;
};

inline constexpr auto kVehicleStateFields = [] {
  using S = VehicleState;
  constexpr ValidationLimits l = kLimits;
  return std::tuple_cat(
      vehicle_header_fields(&S::vehicle_id, &S::seq, &S::incarnation, &S::source_stamp),
      std::tuple{
          field(
              "x_m", &S::x_m, [](auto& m) -> decltype(auto) { return m.x_m(); },
              magnitude(l.max_abs_position_m)),
          field(
              "y_m", &S::y_m, [](auto& m) -> decltype(auto) { return m.y_m(); },
              magnitude(l.max_abs_position_m)),
          field(
              "yaw_rad", &S::yaw_rad, [](auto& m) -> decltype(auto) { return m.yaw_rad(); },
              magnitude(l.max_abs_yaw_rad)),
          field(
              "speed_mps", &S::speed_mps, [](auto& m) -> decltype(auto) { return m.speed_mps(); },
              magnitude(l.max_abs_speed_mps)),
          field(
              "lateral_speed_mps", &S::lateral_speed_mps,
              [](auto& m) -> decltype(auto) { return m.lateral_speed_mps(); },
              magnitude(l.max_abs_lateral_speed_mps)),
          field(
              "yaw_rate_radps", &S::yaw_rate_radps,
              [](auto& m) -> decltype(auto) { return m.yaw_rate_radps(); },
              magnitude(l.max_abs_yaw_rate_radps)),
          field(
              "ax_mps2", &S::ax_mps2, [](auto& m) -> decltype(auto) { return m.ax_mps2(); },
              magnitude(l.max_abs_accel_mps2)),
          field(
              "ay_mps2", &S::ay_mps2, [](auto& m) -> decltype(auto) { return m.ay_mps2(); },
              magnitude(l.max_abs_accel_mps2)),
          field(
              "roll_rad", &S::roll_rad, [](auto& m) -> decltype(auto) { return m.roll_rad(); },
              magnitude(l.max_abs_roll_rad)),
          field(
              "roll_rate_radps", &S::roll_rate_radps,
              [](auto& m) -> decltype(auto) { return m.roll_rate_radps(); },
              magnitude(l.max_abs_roll_rate_radps)),
          field(
              "chest_lean_rad", &S::chest_lean_rad,
              [](auto& m) -> decltype(auto) { return m.chest_lean_rad(); },
              magnitude(l.max_abs_chest_lean_rad)),
          field(
              "chest_lean_rate_radps", &S::chest_lean_rate_radps,
              [](auto& m) -> decltype(auto) { return m.chest_lean_rate_radps(); },
              magnitude(l.max_abs_chest_lean_rate_radps)),
          field(
              "steer_rad", &S::steer_rad, [](auto& m) -> decltype(auto) { return m.steer_rad(); },
              magnitude(l.max_abs_steer_rad)),
      });
}();

}  // namespace leanguard::fields
