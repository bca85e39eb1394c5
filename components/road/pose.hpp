#pragma once
// A planar pose in the map frame (ISO 8855 / REP-103: x east-ish, y left, heading CCW from +x).

#include <cmath>
#include <numbers>

namespace leanguard::road {

struct Pose2 {
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_rad = 0.0;
};

// Maps any finite angle to (-pi, pi]; heading errors must never wrap the long way round.
inline double wrap_angle(double angle_rad) {
  double wrapped = std::remainder(angle_rad, 2.0 * std::numbers::pi);
  if (wrapped <= -std::numbers::pi) wrapped += 2.0 * std::numbers::pi;
  return wrapped;
}

}  // namespace leanguard::road
