#pragma once
// The road ahead as value-type samples on an absolute s grid (s = k * ds), the way ADASIS
// PROFILE messages carry it. Sample k depends only on (road, k, ds), never on where the
// vehicle was, so any two horizons agree bit for bit where they overlap.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "components/road/road.hpp"

namespace leanguard::road {

struct HorizonConfig {
  double ds_m = 1.0;
  double length_m = 300.0;  // the shortest horizon
  // Reach at speed: the road ahead of the vehicle that a horizon must always cover, the
  // distance a rider who reacts after reach_reaction_time_s and then brakes at
  // reach_deceleration_mps2 needs to stop. A warning can only name a hazard inside the
  // horizon, so this is at least what the gentlest warning level's envelope looks ahead
  // (docs/road_map.md). 0 (either): a fixed length_m, re-sent when half of it is used.
  // (The two reach fields follow max_samples below.)
  // Bound of the wire type's sequence (RoadHorizon in the IDL: 1024).
  std::size_t max_samples = 1024;
  double reach_reaction_time_s = 0.0;
  double reach_deceleration_mps2 = 0.0;
};

// Throws std::invalid_argument: ds or length not finite and positive, a reach value negative
// or not finite, or more than max_samples samples needed (floor(length / ds) + 1).
void validate(const HorizonConfig& config);

// The road that must stay ahead of a vehicle at speed_mps before a new horizon is due: half
// the fixed length, or the reach at speed, whichever is longer, within two thirds of the
// longest horizon the wire carries (so that a horizon is never due at every sample).
double required_reach_m(const HorizonConfig& config, double speed_mps);
// The length of a horizon built at speed_mps: length_m, or 1.5 times the reach when that is
// longer (a new one is then due after about a third of it), within the wire's bound.
double horizon_length_m(const HorizonConfig& config, double speed_mps);

struct HorizonSample {
  double s_m = 0.0;  // reference-line arc length, k * ds
  double x_m = 0.0;  // driving-lane centre
  double y_m = 0.0;
  double heading_rad = 0.0;
  double curvature_1pm = 0.0;  // of the driving-lane centre, > 0 left
  double dcurvature_ds_1pm2 = 0.0;
  double bank_rad = 0.0;   // docs/model.md phi_d sign
  double grade_rad = 0.0;  // > 0 uphill
  double mu_x = 0.0;
  double mu_y = 0.0;
  double speed_limit_mps = 0.0;
  double width_m = 0.0;  // driving-lane width
};

struct Horizon {
  double ds_m = 1.0;
  std::int64_t first_index = 0;  // samples[i].s_m == (first_index + i) * ds_m
  std::vector<HorizonSample> samples;
  bool reaches_road_end = false;  // the road ends before the configured length

  double s_begin_m() const { return samples.empty() ? 0.0 : samples.front().s_m; }
  double s_end_m() const { return samples.empty() ? 0.0 : samples.back().s_m; }
};

// Samples from the grid point at or behind s_m (so the vehicle's own position is covered) up
// to length ahead, cut at the road's end. Throws std::invalid_argument for an invalid config
// and std::out_of_range when s_m is not on the road.
Horizon build_horizon(const Road& road, double s_m, const HorizonConfig& config = {});

// One grid point, as build_horizon computes it.
HorizonSample horizon_sample(const Road& road, double s_m);

}  // namespace leanguard::road
