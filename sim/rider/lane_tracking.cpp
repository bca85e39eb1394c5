#include "sim/rider/lane_tracking.hpp"

#include <algorithm>
#include <cmath>

#include "components/road/pose.hpp"

namespace leanguard::rider {

road::CurvePoint lane_point(const road::Road& road, double s_m) {
  const double length = road.length_m();
  if (s_m >= 0.0 && s_m <= length) return road.lane(s_m);
  const double end = s_m < 0.0 ? 0.0 : length;
  road::CurvePoint p = road.lane(end);
  const double ds = s_m - end;
  p.x_m += ds * std::cos(p.heading_rad);
  p.y_m += ds * std::sin(p.heading_rad);
  p.curvature_1pm = 0.0;
  p.dcurvature_ds_1pm2 = 0.0;
  return p;
}

road::RoadSurface surface_at(const road::Road& road, double s_m) {
  return road.surface(std::clamp(s_m, 0.0, road.length_m()));
}

LanePosition locate_on_lane(const road::Road& road, double x_m, double y_m, double yaw_rad,
                            double s_guess_m) {
  // Residual: the along-lane component of (p - c(s)); zero at the foot point. Its derivative
  // in s is -(1 - kappa e_y) times the lane's speed in s (1 without lane offset); the
  // lane-offset factor is taken from a finite difference of c(s), which also covers lanes
  // offset from the reference line.
  double s = s_guess_m;
  for (int iteration = 0; iteration < 8; ++iteration) {
    const road::CurvePoint c = lane_point(road, s);
    const double tx = std::cos(c.heading_rad), ty = std::sin(c.heading_rad);
    const double dx = x_m - c.x_m, dy = y_m - c.y_m;
    const double along = dx * tx + dy * ty;
    const double across = -dx * ty + dy * tx;
    constexpr double kProbe_m = 1e-3;
    const road::CurvePoint c2 = lane_point(road, s + kProbe_m);
    const double lane_speed = std::hypot(c2.x_m - c.x_m, c2.y_m - c.y_m) / kProbe_m;
    const double slope = lane_speed * (1.0 - c.curvature_1pm * across);
    const double step = along / std::max(slope, 1e-3);
    s += std::clamp(step, -20.0, 20.0);
    if (std::abs(step) < 1e-10) break;
  }
  LanePosition result;
  result.s_m = s;
  result.lane = lane_point(road, s);
  const double tx = std::cos(result.lane.heading_rad), ty = std::sin(result.lane.heading_rad);
  result.lateral_offset_m = -(x_m - result.lane.x_m) * ty + (y_m - result.lane.y_m) * tx;
  result.heading_error_rad = road::wrap_angle(yaw_rad - result.lane.heading_rad);
  return result;
}

model::TyreAdhesion true_adhesion_at(const road::Road& road, const TrueAdhesion& truth,
                                     double s_m) {
  const double s = std::clamp(s_m, 0.0, road.length_m());
  for (const AdhesionPatch& patch : truth.patches) {
    if (s >= patch.s_start_m && s < patch.s_end_m) return {patch.mu_x, patch.mu_y};
  }
  const road::RoadSurface mapped = road.surface(s);
  return {mapped.mu_x * truth.scale, mapped.mu_y * truth.scale};
}

model::DipInputs road_contact_inputs(const road::Road& road,
                                     const model::VehicleParameters& vehicle, double s_m,
                                     const TrueAdhesion& truth) {
  model::DipInputs in;
  const road::RoadSurface at_o = surface_at(road, s_m);
  in.bank_rad = at_o.bank_rad;
  in.grade_rad = at_o.grade_rad;
  in.front_adhesion = true_adhesion_at(road, truth, s_m + vehicle.front_contact_ahead_m);
  in.rear_adhesion = true_adhesion_at(road, truth, s_m - vehicle.rear_contact_behind_m);
  return in;
}

}  // namespace leanguard::rider
