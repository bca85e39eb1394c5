#pragma once
// The physical ranges every road value lies in, whichever file it comes from (LeanGuard YAML or
// OpenDRIVE; docs/road.md, "Accepted values"). The loaders check each record against them and
// report the record; Road's constructor checks the finished road against them once more, so a
// road built in code obeys the same ranges. They lie inside the bus bounds (fields::kLimits),
// so every horizon sample of a loaded road passes the receivers' checks.

#include <cstddef>
#include <numbers>

#include "components/fields/validation_limits.hpp"

namespace leanguard::road {

struct RoadLimits {
  // Steeper than any paved track (the steepest banked ovals are about 35 deg).
  double max_abs_bank_rad = 60.0 * std::numbers::pi / 180.0;
  // Rise over run: steeper than any public road a motorcycle is ridden on (about 20 %).
  double max_abs_grade = 0.30;
  double max_mu = 2.0;  // adhesion lies in (0, max_mu]
  // A lane width lies in [0, max]; 0 only where a lane opens or closes. A width within
  // closed_lane_width_m of 0 is 0: the rounding of a closing lane's cubic (-9e-16 m in files).
  double max_lane_width_m = 50.0;
  double closed_lane_width_m = 1e-9;
  // Lane centre from the reference line: a multi-lane carriageway's outermost lane.
  double max_abs_lane_offset_m = 100.0;
  double max_speed_limit_mps = 400.0 / 3.6;  // a speed limit lies in (0, max]
  // A 1 m radius: tighter than any ridable bend, loose enough for test tracks.
  double max_abs_curvature_1pm = 1.0;
  double max_abs_elevation_m = 1.0e4;
  double max_abs_coordinate_m = fields::kLimits.max_abs_position_m;
  double max_abs_heading_rad = 1.0e3;  // files may carry unwrapped headings
  // Bounds on what one road (or chain) may hold, so a mistaken or hostile file cannot make the
  // loader's sampling of the road run out of memory or time: 100 km, and far more segments than
  // a surveyed road of that length carries (one every 10 m).
  double max_road_length_m = 1.0e5;
  std::size_t max_segments = 20000;
};

inline constexpr RoadLimits kRoadLimits{};

static_assert(kRoadLimits.max_abs_bank_rad <= fields::kLimits.max_abs_bank_rad);
static_assert(kRoadLimits.max_mu <= fields::kLimits.max_mu);
static_assert(kRoadLimits.max_lane_width_m <= fields::kLimits.max_road_width_m);
static_assert(kRoadLimits.max_speed_limit_mps <= fields::kLimits.max_abs_speed_mps);
static_assert(kRoadLimits.max_road_length_m <= fields::kLimits.max_abs_s_m);

}  // namespace leanguard::road
