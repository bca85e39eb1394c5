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
    case DropReason::kStaleSeq:
      return "stale seq";
    case DropReason::kImplausibleSeq:
      return "implausible seq jump";
  }
  return "?";
}

const char* find_invalid_field(const StateSample& state, DropReason* reason) {
  const fields::Invalid invalid = fields::find_invalid(fields::kVehicleStateFields, state);
  if (reason) {
    *reason = !invalid                                         ? DropReason::kNone
              : invalid.problem == fields::Problem::kNonFinite ? DropReason::kNonFinite
                                                               : DropReason::kOutOfRange;
  }
  return invalid.field;
}

RoadMapCore::RoadMapCore(std::shared_ptr<const road::Road> road, CoreConfig config)
    : road_(std::move(road)), config_(config), vehicles_(config_.vehicles) {
  if (!road_) throw std::invalid_argument("RoadMapCore needs a road");
  road::validate(config_.horizon);
  // Constructing one matcher validates the match configuration now, not at the first sample.
  road::MapMatcher probe(road_, config_.match);
  (void)probe;
}

bool RoadMapCore::horizon_due(const VehicleTrack& track, double s_m, double speed_mps) const {
  if (track.horizon_owed) return true;  // first match in this writer incarnation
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

StepResult RoadMapCore::process(const StateSample& state, std::int64_t now_ns) {
  StepResult result;
  result.invalid_field = find_invalid_field(state, &result.dropped);
  if (!result.accepted()) return result;

  const auto make_track = [&] { return VehicleTrack(road::MapMatcher(road_, config_.match)); };
  VehicleTrack& track = *vehicles_.use(state.vehicle_id, now_ns, make_track).track;
  const tracking::Freshness freshness = track.freshness.judge(state.incarnation, state.seq);
  if (!tracking::accepted(freshness)) {
    result.dropped = freshness == tracking::Freshness::kImplausible ? DropReason::kImplausibleSeq
                                                                    : DropReason::kStaleSeq;
    result.invalid_field = "source_seq";
    return result;
  }
  if (tracking::restarted(freshness)) {
    // A restarted writer may put the vehicle anywhere: match afresh, and give the new
    // incarnation a horizon of its own (horizon_seq keeps counting, so no consumer mistakes it
    // for an old one).
    track.matcher = road::MapMatcher(road_, config_.match);
    track.horizon_owed = true;
  }

  PositionResult& position = result.position;
  position.vehicle_id = state.vehicle_id;
  position.seq = state.seq;
  position.incarnation = state.incarnation;
  position.source_stamp = state.source_stamp;

  const road::MatchResult match = track.matcher.update({state.x_m, state.y_m, state.yaw_rad});
  if (match.status != road::MatchStatus::kOnMap) {
    position.status = fields::MatchStatus::kOffMap;
    position.off_map_reason = match.reason;
    position.horizon_seq = track.horizon_seq;
    return result;
  }

  if (horizon_due(track, match.s_m, state.speed_mps)) {
    HorizonResult horizon;
    horizon.vehicle_id = state.vehicle_id;
    horizon.seq = state.seq;
    track.horizon_owed = false;
    horizon.sim_time_s = state.source_stamp.sim_time_s;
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
  position.status = fields::MatchStatus::kOnMap;
  position.s_m = match.s_m;
  position.lateral_offset_m = match.lateral_offset_m;
  position.heading_error_rad = match.heading_error_rad;
  position.curvature_1pm = at.curvature_1pm;
  position.dcurvature_1pm2 = at.dcurvature_ds_1pm2;
  position.bank_rad = at.bank_rad;
  position.grade_rad = at.grade_rad;
  position.mu_x_map = at.mu_x;
  position.mu_y_map = at.mu_y;
  position.speed_limit_mps = at.speed_limit_mps;
  position.road_width_m = at.width_m;
  position.horizon_seq = track.horizon_seq;
  return result;
}

}  // namespace leanguard::road_map
