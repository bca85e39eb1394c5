#pragma once
// RiderCommand (idl/RiderCommand.idl) as the plant takes it, and its field table: the one list of
// its fields. An external rider (a human in the loop, another controller) sends it; the plant
// checks it against these rows and drops a command that fails (docs/plant.md).
//
// Adding a field: declare it in the IDL and in the struct below, and give it a row in the table,
// at its IDL position (tests/unit/fields checks the table against the IDL).

#include <cstdint>
#include <limits>
#include <tuple>

#include "components/fields/field_table.hpp"
#include "components/fields/header.hpp"
#include "components/fields/validation_limits.hpp"

namespace leanguard::fields {

// Each channel overrides the virtual rider only while its flag is set and the command is fresh.
struct RiderCommand {
  std::uint32_t vehicle_id = 0;
  std::uint64_t seq = 0;          // the VehicleState this command reacts to (0: none)
  std::uint64_t incarnation = 0;  // header.source_incarnation: the seq's writer incarnation
  Stamp source_stamp;
  bool override_steer = false;
  bool override_longitudinal = false;
  bool override_chest = false;
  double steer_rad = 0.0;
  double longitudinal_accel_mps2 = 0.0;
  double chest_lean_cmd_rad = 0.0;
  double valid_for_s = 0.0;  // > 0: the plant falls back to the virtual rider this long after
};

inline constexpr auto kRiderCommandFields = [] {
  using C = RiderCommand;
  constexpr ValidationLimits l = kLimits;
  return std::tuple_cat(
      vehicle_header_fields(&C::vehicle_id, &C::seq, &C::incarnation, &C::source_stamp),
      std::tuple{
          field("override_steer", &C::override_steer,
                [](auto& m) -> decltype(auto) { return m.override_steer(); }),
          field("override_longitudinal", &C::override_longitudinal,
                [](auto& m) -> decltype(auto) { return m.override_longitudinal(); }),
          field("override_chest", &C::override_chest,
                [](auto& m) -> decltype(auto) { return m.override_chest(); }),
          field(
              "steer_rad", &C::steer_rad, [](auto& m) -> decltype(auto) { return m.steer_rad(); },
              magnitude(l.max_steer_command_rad)),
          field(
              "longitudinal_accel_mps2", &C::longitudinal_accel_mps2,
              [](auto& m) -> decltype(auto) { return m.longitudinal_accel_mps2(); },
              magnitude(l.max_accel_command_mps2)),
          field(
              "chest_lean_cmd_rad", &C::chest_lean_cmd_rad,
              [](auto& m) -> decltype(auto) { return m.chest_lean_cmd_rad(); },
              magnitude(l.max_chest_command_rad)),
          field(
              "valid_for_s", &C::valid_for_s,
              [](auto& m) -> decltype(auto) { return m.valid_for_s(); },
              between(std::numeric_limits<double>::denorm_min(), l.max_command_validity_s)),
      });
}();

}  // namespace leanguard::fields
