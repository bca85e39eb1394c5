#include "components/road/map_matcher.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace leanguard::road {
namespace {

constexpr double kFootTolerance_m = 1e-11;
// A point exactly abeam an end has a residual of rounding size there: it is on the road.
constexpr double kEndResidual_m = 1e-9;

bool positive_finite(double v) {
  return std::isfinite(v) && v > 0.0;
}

}  // namespace

MapMatcher::MapMatcher(std::shared_ptr<const Road> road, MatchConfig config)
    : road_(std::move(road)), config_(config) {
  if (!road_) throw std::invalid_argument("map matcher needs a road");
  if (!positive_finite(config_.search_back_m) || !positive_finite(config_.search_ahead_m) ||
      !positive_finite(config_.search_step_m) || !positive_finite(config_.max_heading_error_rad) ||
      !positive_finite(config_.max_lateral_offset_m) || !std::isfinite(config_.continuity_weight) ||
      config_.continuity_weight < 0.0) {
    throw std::invalid_argument("map matcher config values must be finite and positive");
  }
}

// (q - P(s)) . T(s): positive while the foot point lies ahead of s. Its zeros with a
// + to - sign change are the local minima of the distance from q to the reference line.
double MapMatcher::foot_residual(const Pose2& pose, double s_m) const {
  const CurvePoint p = road_->reference(s_m);
  return (pose.x_m - p.x_m) * std::cos(p.heading_rad) +
         (pose.y_m - p.y_m) * std::sin(p.heading_rad);
}

double MapMatcher::refine(const Pose2& pose, double lo, double hi) const {
  // Newton on the residual (derivative -(1 - k t)) kept inside the bracket, bisection when a
  // step leaves it or the point sits near the centre of curvature.
  double s = 0.5 * (lo + hi);
  for (int iteration = 0; iteration < 200; ++iteration) {
    const CurvePoint p = road_->reference(s);
    const double c = std::cos(p.heading_rad);
    const double sn = std::sin(p.heading_rad);
    const double dx = pose.x_m - p.x_m;
    const double dy = pose.y_m - p.y_m;
    const double g = dx * c + dy * sn;
    const double t = -dx * sn + dy * c;
    if (g > 0.0)
      lo = s;
    else
      hi = s;
    const double slope = 1.0 - p.curvature_1pm * t;
    double next = slope > 0.05 ? s + g / slope : 0.5 * (lo + hi);
    if (!(next >= lo && next <= hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - s) < kFootTolerance_m || hi - lo < kFootTolerance_m) return next;
    s = next;
  }
  return s;
}

MapMatcher::Candidate MapMatcher::describe(const Pose2& pose, double s_m,
                                           OffMapReason end_reason) const {
  const CurvePoint p = road_->reference(s_m);
  const CurvePoint lane = road_->lane(s_m);
  const double t =
      -(pose.x_m - p.x_m) * std::sin(p.heading_rad) + (pose.y_m - p.y_m) * std::cos(p.heading_rad);
  Candidate c;
  c.s_m = s_m;
  c.reference_offset_m = t;
  c.lateral_offset_m = t - road_->profiles().lane_offset_m.value(s_m);
  c.heading_error_rad = wrap_angle(pose.heading_rad - lane.heading_rad);
  c.end_reason = end_reason;
  if (end_reason != OffMapReason::kNone) {
    // Past an end the lateral distance alone understates how far away the vehicle is.
    c.lateral_offset_m =
        std::copysign(std::hypot(pose.x_m - lane.x_m, pose.y_m - lane.y_m), c.lateral_offset_m);
  }
  return c;
}

bool MapMatcher::search(const Pose2& pose, double s_from, double s_to, bool global,
                        Candidate& best) const {
  const double length = road_->length_m();
  const double span = std::max(0.0, s_to - s_from);
  const auto intervals =
      static_cast<std::size_t>(std::max(1.0, std::ceil(span / config_.search_step_m)));
  std::vector<double> grid(intervals + 1);
  std::vector<double> residual(intervals + 1);
  for (std::size_t i = 0; i <= intervals; ++i) {
    grid[i] = i == intervals
                  ? s_to
                  : s_from + span * static_cast<double>(i) / static_cast<double>(intervals);
    residual[i] = foot_residual(pose, grid[i]);
  }
  for (double* end : {&residual.front(), &residual.back()}) {
    if (std::abs(*end) <= kEndResidual_m) *end = 0.0;
  }
  std::vector<Candidate> candidates;
  const auto add = [&](double s, OffMapReason reason) {
    for (const auto& c : candidates) {
      if (std::abs(c.s_m - s) < 1e-9) return;
    }
    candidates.push_back(describe(pose, s, reason));
  };
  if (s_from <= 0.0 && residual.front() < -kEndResidual_m) add(0.0, OffMapReason::kBeforeStart);
  for (std::size_t i = 0; i < intervals; ++i) {
    const double g0 = residual[i];
    const double g1 = residual[i + 1];
    if (g0 >= 0.0 && g1 <= 0.0 && !(g0 == 0.0 && g1 == 0.0)) {
      if (g0 == 0.0)
        add(grid[i], OffMapReason::kNone);
      else if (g1 == 0.0)
        add(grid[i + 1], OffMapReason::kNone);
      else
        add(refine(pose, grid[i], grid[i + 1]), OffMapReason::kNone);
    }
  }
  if (s_to >= length && residual.back() > kEndResidual_m) add(length, OffMapReason::kBeyondEnd);

  bool found = false;
  double best_cost = 0.0;
  for (const auto& c : candidates) {
    if (std::abs(c.heading_error_rad) > config_.max_heading_error_rad) continue;
    const double continuity =
        global ? 0.0 : config_.continuity_weight * std::abs(c.s_m - last_s_m_);
    const double cost = std::abs(c.lateral_offset_m) + continuity;
    if (!found || cost < best_cost) {
      best = c;
      best_cost = cost;
      found = true;
    }
  }
  return found;
}

MatchResult MapMatcher::to_result(const Candidate& c, bool reacquired) {
  MatchResult r;
  r.s_m = c.s_m;
  r.lateral_offset_m = c.lateral_offset_m;
  r.reference_offset_m = c.reference_offset_m;
  r.heading_error_rad = c.heading_error_rad;
  r.reacquired = reacquired;
  tracking_ = true;
  last_s_m_ = c.s_m;
  if (c.end_reason != OffMapReason::kNone) {
    r.status = MatchStatus::kOffMap;
    r.reason = c.end_reason;
  } else if (std::abs(c.lateral_offset_m) > config_.max_lateral_offset_m) {
    r.status = MatchStatus::kOffMap;
    r.reason = OffMapReason::kTooFarLateral;
  } else {
    r.status = MatchStatus::kOnMap;
    r.reason = OffMapReason::kNone;
  }
  return r;
}

MatchResult MapMatcher::update(const Pose2& pose) {
  if (!std::isfinite(pose.x_m) || !std::isfinite(pose.y_m) || !std::isfinite(pose.heading_rad)) {
    MatchResult r;
    r.reason = OffMapReason::kInvalidInput;
    r.s_m = last_s_m_;
    return r;
  }
  Candidate best{};
  bool found = false;
  bool reacquired = false;
  if (tracking_) {
    const double from = std::max(0.0, last_s_m_ - config_.search_back_m);
    const double to = std::min(road_->length_m(), last_s_m_ + config_.search_ahead_m);
    found = search(pose, from, to, false, best);
    // A track that only finds the vehicle far off the lane may have been lost (a jump in the
    // input); a global search decides, but only a clearly better on-map match replaces it.
    if (found && std::abs(best.lateral_offset_m) > config_.max_lateral_offset_m) {
      Candidate global{};
      if (search(pose, 0.0, road_->length_m(), true, global) &&
          global.end_reason == OffMapReason::kNone &&
          std::abs(global.lateral_offset_m) <= config_.max_lateral_offset_m) {
        best = global;
        reacquired = true;
      }
    }
  }
  if (!found) {
    found = search(pose, 0.0, road_->length_m(), true, best);
    reacquired = true;
  }
  if (!found) {
    tracking_ = false;
    MatchResult r;
    r.reason = OffMapReason::kNoCandidate;
    r.s_m = last_s_m_;
    return r;
  }
  return to_result(best, reacquired);
}

}  // namespace leanguard::road
