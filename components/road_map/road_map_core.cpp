#include "components/road_map/road_map_core.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace leanguard::road_map {

const char* to_string(DropReason reason) {
  switch (reason) {
    case DropReason::kNone:
      return "none";
    case DropReason::kNonFinite:
      return "non-finite value";
    case DropReason::kOutOfRange:
      return "impossible value";
    case DropReason::kTooManyVehicles:
      return "too many vehicles";
  }
  return "?";
}

const char* find_invalid_field(const StateSample& state, const ValidationLimits& limits,
                               DropReason* reason) {
  struct Check {
    const char* name;
    double value;
    double max_abs;
  };
  const Check checks[] = {
      {"sim_time_s", state.sim_time_s, HUGE_VAL},
      {"x_m", state.x_m, limits.max_abs_position_m},
      {"y_m", state.y_m, limits.max_abs_position_m},
      {"yaw_rad", state.yaw_rad, limits.max_abs_yaw_rad},
      {"speed_mps", state.speed_mps, limits.max_abs_speed_mps},
      {"lateral_speed_mps", state.lateral_speed_mps, limits.max_abs_lateral_speed_mps},
      {"yaw_rate_radps", state.yaw_rate_radps, limits.max_abs_yaw_rate_radps},
      {"ax_mps2", state.ax_mps2, limits.max_abs_accel_mps2},
      {"ay_mps2", state.ay_mps2, limits.max_abs_accel_mps2},
      {"roll_rad", state.roll_rad, limits.max_abs_roll_rad},
      {"roll_rate_radps", state.roll_rate_radps, limits.max_abs_roll_rate_radps},
      {"chest_lean_rad", state.chest_lean_rad, limits.max_abs_chest_lean_rad},
      {"chest_lean_rate_radps", state.chest_lean_rate_radps, limits.max_abs_chest_lean_rate_radps},
      {"steer_rad", state.steer_rad, limits.max_abs_steer_rad},
  };
  // Every field is checked for finiteness first: a NaN anywhere makes the whole sample suspect,
  // even in a field the map itself does not use.
  for (const Check& c : checks) {
    if (!std::isfinite(c.value)) {
      if (reason) *reason = DropReason::kNonFinite;
      return c.name;
    }
  }
  for (const Check& c : checks) {
    if (std::fabs(c.value) > c.max_abs) {
      if (reason) *reason = DropReason::kOutOfRange;
      return c.name;
    }
  }
  if (reason) *reason = DropReason::kNone;
  return nullptr;
}

RoadMapCore::RoadMapCore(std::shared_ptr<const road::Road> road, CoreConfig config)
    : road_(std::move(road)), config_(config) {
  if (!road_) throw std::invalid_argument("RoadMapCore needs a road");
  road::validate(config_.horizon);
  // Constructing one matcher validates the match configuration now, not at the first sample.
  road::MapMatcher probe(road_, config_.match);
  (void)probe;
}

bool RoadMapCore::horizon_due(const VehicleTrack& track, double s_m, double speed_mps) const {
  if (track.horizon_seq == 0) return true;  // first match
  // Not covered (the track was reacquired elsewhere, or s went back past the grid start).
  if (s_m < track.horizon_begin_m || s_m > track.horizon_end_m) return true;
  // A horizon cut at the road's end already holds everything there is ahead; resending a
  // shorter copy would carry no new sample.
  if (track.horizon_reaches_end) return false;
  if (s_m >= track.horizon_begin_m + 0.5 * (track.horizon_end_m - track.horizon_begin_m))
    return true;
  // At speed the road left ahead must still cover the reach (faster than half the horizon).
  return track.horizon_end_m - s_m < road::required_reach_m(config_.horizon, speed_mps);
}

StepResult RoadMapCore::process(const StateSample& state) {
  StepResult result;
  result.invalid_field = find_invalid_field(state, config_.limits, &result.dropped);
  if (!result.accepted()) return result;

  auto it = vehicles_.find(state.vehicle_id);
  if (it == vehicles_.end()) {
    if (vehicles_.size() >= config_.max_vehicles) {
      result.dropped = DropReason::kTooManyVehicles;
      result.invalid_field = "vehicle_id";
      return result;
    }
    it = vehicles_.emplace(state.vehicle_id, VehicleTrack(road::MapMatcher(road_, config_.match)))
             .first;
  }
  VehicleTrack& track = it->second;

  PositionResult& position = result.position;
  position.vehicle_id = state.vehicle_id;
  position.seq = state.seq;
  position.sim_time_s = state.sim_time_s;

  const road::MatchResult match = track.matcher.update({state.x_m, state.y_m, state.yaw_rad});
  if (match.status != road::MatchStatus::kOnMap) {
    position.on_map = false;
    position.off_map_reason = match.reason;
    position.horizon_seq = track.horizon_seq;
    return result;
  }

  if (horizon_due(track, match.s_m, state.speed_mps)) {
    HorizonResult horizon;
    horizon.vehicle_id = state.vehicle_id;
    horizon.seq = state.seq;
    horizon.sim_time_s = state.sim_time_s;
    horizon.horizon_seq = ++track.horizon_seq;
    horizon.road_length_m = road_->length_m();
    road::HorizonConfig at_speed = config_.horizon;
    at_speed.length_m = road::horizon_length_m(config_.horizon, state.speed_mps);
    horizon.horizon = road::build_horizon(*road_, match.s_m, at_speed);
    track.horizon_begin_m = horizon.horizon.s_begin_m();
    track.horizon_end_m = horizon.horizon.s_end_m();
    track.horizon_reaches_end = horizon.horizon.reaches_road_end;
    result.horizon = std::move(horizon);
  }

  // The same evaluation the horizon uses, so a position and a horizon sample at the same s
  // carry the same bits.
  const road::HorizonSample at = road::horizon_sample(*road_, match.s_m);
  position.on_map = true;
  position.s_m = match.s_m;
  position.lateral_offset_m = match.lateral_offset_m;
  position.heading_error_rad = match.heading_error_rad;
  position.curvature_1pm = at.curvature_1pm;
  position.dcurvature_ds_1pm2 = at.dcurvature_ds_1pm2;
  position.bank_rad = at.bank_rad;
  position.grade_rad = at.grade_rad;
  position.mu_x = at.mu_x;
  position.mu_y = at.mu_y;
  position.speed_limit_mps = at.speed_limit_mps;
  position.width_m = at.width_m;
  position.horizon_seq = track.horizon_seq;
  return result;
}

}  // namespace leanguard::road_map
