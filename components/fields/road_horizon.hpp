#pragma once
// RoadHorizon (idl/RoadHorizon.idl) as the cores use it, and its field table: the one list of
// its fields, the samples' with a table of their own. road_map cuts it (docs/road_map.md);
// risk_estimator reads it and checks it against these rows. Sample i lies at
// s = (first_index + i) * ds_m on the absolute grid.
//
// Adding a field: declare it in the IDL and in the struct below, and give it a row in the table,
// at its IDL position (tests/unit/fields checks the table against the IDL).

#include <cstdint>
#include <limits>
#include <tuple>
#include <vector>

#include "components/fields/field_table.hpp"
#include "components/fields/header.hpp"
#include "components/fields/road_quantities.hpp"
#include "components/fields/validation_limits.hpp"

namespace leanguard::fields {

// One sample of the grid: the map's quantities there.
using HorizonSample = RoadQuantities;

struct RoadHorizon {
  std::uint32_t vehicle_id = 0;
  std::uint64_t seq = 0;          // the VehicleState whose position triggered it
  std::uint64_t incarnation = 0;  // header.source_incarnation: the seq's writer incarnation
  Stamp source_stamp;
  std::uint64_t horizon_seq = 0;  // 1, 2, ... per vehicle
  std::int64_t first_index = 0;
  double ds_m = 1.0;
  double road_length_m = 0.0;
  std::vector<HorizonSample> samples;
};

inline constexpr const auto& kHorizonSampleFields = kRoadQuantityFields;

inline constexpr auto kRoadHorizonFields = [] {
  using R = RoadHorizon;
  constexpr ValidationLimits l = kLimits;
  return std::tuple_cat(
      vehicle_header_fields(&R::vehicle_id, &R::seq, &R::incarnation, &R::source_stamp),
      std::tuple{
          field(
              "horizon_seq", &R::horizon_seq,
              [](auto& m) -> decltype(auto) { return m.horizon_seq(); }, between(1.0, kInfinity)),
          // Checked with the grid's ends by the reader (risk_estimator).
          field("first_index", &R::first_index,
                [](auto& m) -> decltype(auto) { return m.first_index(); }),
          field(
              "ds_m", &R::ds_m, [](auto& m) -> decltype(auto) { return m.ds_m(); },
              between(std::numeric_limits<double>::denorm_min(), l.max_ds_m)),
          field(
              "road_length_m", &R::road_length_m,
              [](auto& m) -> decltype(auto) { return m.road_length_m(); }, between(0.0, kInfinity)),
          sequence(
              "samples", &R::samples, [](auto& m) -> decltype(auto) { return m.samples(); },
              kHorizonSampleFields, l.max_horizon_samples),
      });
}();

}  // namespace leanguard::fields
