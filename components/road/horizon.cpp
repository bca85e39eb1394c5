#include "components/road/horizon.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace leanguard::road {

void validate(const HorizonConfig& config) {
  if (!std::isfinite(config.ds_m) || config.ds_m <= 0.0)
    throw std::invalid_argument("horizon ds must be finite and > 0");
  if (!std::isfinite(config.length_m) || config.length_m <= 0.0)
    throw std::invalid_argument("horizon length must be finite and > 0");
  if (!std::isfinite(config.reach_reaction_time_s) || config.reach_reaction_time_s < 0.0)
    throw std::invalid_argument("horizon reach reaction time must be finite and >= 0");
  if (!std::isfinite(config.reach_deceleration_mps2) || config.reach_deceleration_mps2 < 0.0)
    throw std::invalid_argument("horizon reach deceleration must be finite and >= 0");
  const double needed = std::floor(config.length_m / config.ds_m) + 1.0;
  if (config.max_samples == 0 || needed > static_cast<double>(config.max_samples)) {
    throw std::invalid_argument(
        "horizon of " + std::to_string(config.length_m) + " m at ds " +
        std::to_string(config.ds_m) + " m needs " + std::to_string(static_cast<long long>(needed)) +
        " samples, more than the bound " + std::to_string(config.max_samples));
  }
}

HorizonSample horizon_sample(const Road& road, double s_m) {
  const CurvePoint lane = road.lane(s_m);
  const RoadSurface surface = road.surface(s_m);
  HorizonSample out;
  out.s_m = s_m;
  out.x_m = lane.x_m;
  out.y_m = lane.y_m;
  out.heading_rad = lane.heading_rad;
  out.curvature_1pm = lane.curvature_1pm;
  out.dcurvature_ds_1pm2 = lane.dcurvature_ds_1pm2;
  out.bank_rad = surface.bank_rad;
  out.grade_rad = surface.grade_rad;
  out.mu_x = surface.mu_x;
  out.mu_y = surface.mu_y;
  out.speed_limit_mps = surface.speed_limit_mps;
  out.width_m = surface.width_m;
  return out;
}

namespace {

double longest_m(const HorizonConfig& config) {
  return static_cast<double>(config.max_samples - 1) * config.ds_m;
}

bool reach_enabled(const HorizonConfig& config) {
  return config.reach_deceleration_mps2 > 0.0 && config.reach_reaction_time_s > 0.0;
}

double stopping_distance_m(const HorizonConfig& config, double speed_mps) {
  const double u = std::abs(speed_mps);
  if (!std::isfinite(u)) return longest_m(config);
  return u * config.reach_reaction_time_s + u * u / (2.0 * config.reach_deceleration_mps2);
}

}  // namespace

double required_reach_m(const HorizonConfig& config, double speed_mps) {
  const double half = 0.5 * config.length_m;
  if (!reach_enabled(config)) return half;
  const double reach = std::max(half, stopping_distance_m(config, speed_mps));
  return std::min(reach, std::max(half, longest_m(config) * 2.0 / 3.0));
}

double horizon_length_m(const HorizonConfig& config, double speed_mps) {
  if (!reach_enabled(config)) return config.length_m;
  const double length = std::max(config.length_m, 1.5 * required_reach_m(config, speed_mps));
  return std::min(length, std::max(config.length_m, longest_m(config)));
}

Horizon build_horizon(const Road& road, double s_m, const HorizonConfig& config) {
  validate(config);
  if (!std::isfinite(s_m) || !road.contains(s_m)) {
    throw std::out_of_range("horizon start s=" + std::to_string(s_m) + " m is not on road '" +
                            road.name() + "'");
  }
  Horizon horizon;
  horizon.ds_m = config.ds_m;
  horizon.first_index = static_cast<std::int64_t>(std::floor(std::max(0.0, s_m) / config.ds_m));
  const auto count = static_cast<std::int64_t>(std::floor(config.length_m / config.ds_m)) + 1;
  horizon.samples.reserve(static_cast<std::size_t>(count));
  for (std::int64_t i = 0; i < count; ++i) {
    // The same expression for every horizon: s depends on the grid index alone.
    const double s = static_cast<double>(horizon.first_index + i) * config.ds_m;
    if (s > road.length_m()) {
      horizon.reaches_road_end = true;
      break;
    }
    horizon.samples.push_back(horizon_sample(road, s));
  }
  return horizon;
}

}  // namespace leanguard::road
