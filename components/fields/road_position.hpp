#pragma once
// RoadPosition (idl/RoadPosition.idl) as the cores use it, and its field table: the one list of
// its fields. road_map answers every state with one (docs/road_map.md); risk_estimator reads it
// and checks it against these rows.
//
// Adding a field: declare it in the IDL and in the struct below, and give it a row in the table,
// at its IDL position (tests/unit/fields checks the table against the IDL).

#include <cstdint>
#include <tuple>

#include "components/fields/field_table.hpp"
#include "components/fields/header.hpp"
#include "components/fields/road_quantities.hpp"
#include "components/fields/validation_limits.hpp"

namespace leanguard::fields {

// Same order as the IDL's MatchStatus.
enum class MatchStatus { kOnMap, kOffMap, kNotInitialized };

// The map's quantities at the matched s (RoadQuantities). Off the map every road field is zero:
// a consumer must never mistake a guess for the map.
struct RoadPosition : RoadQuantities {
  std::uint32_t vehicle_id = 0;
  std::uint64_t seq = 0;          // the VehicleState matched
  std::uint64_t incarnation = 0;  // header.source_incarnation: the seq's writer incarnation
  Stamp source_stamp;             // that state's publication stamp, with its simulation time
  MatchStatus status = MatchStatus::kOnMap;
  double s_m = 0.0;
  double lateral_offset_m = 0.0;
  double heading_error_rad = 0.0;
  std::uint64_t horizon_seq = 0;  // the horizon valid at this position (0: none yet)
};

inline constexpr auto kRoadPositionFields = [] {
  using P = RoadPosition;
  constexpr ValidationLimits l = kLimits;
  return std::tuple_cat(
      vehicle_header_fields(&P::vehicle_id, &P::seq, &P::incarnation, &P::source_stamp),
      std::tuple{
          field(
              "status", &P::status, [](auto& m) -> decltype(auto) { return m.status(); },
              enumerator_of(3)),
          field(
              "s_m", &P::s_m, [](auto& m) -> decltype(auto) { return m.s_m(); },
              magnitude(l.max_abs_s_m)),
          field(
              "lateral_offset_m", &P::lateral_offset_m,
              [](auto& m) -> decltype(auto) { return m.lateral_offset_m(); },
              magnitude(l.max_abs_position_m)),
          field(
              "heading_error_rad", &P::heading_error_rad,
              [](auto& m) -> decltype(auto) { return m.heading_error_rad(); },
              magnitude(l.max_abs_yaw_rad)),
      },
      kRoadQuantityFields,
      std::tuple{
          field("horizon_seq", &P::horizon_seq,
                [](auto& m) -> decltype(auto) { return m.horizon_seq(); }),
      });
}();

}  // namespace leanguard::fields
