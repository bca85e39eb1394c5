#pragma once
// The lane centre's heading and curvature against a second derivation: finite differences of
// the lane positions the road computes (P = r + t N needs only the reference line's position and
// heading, not the closed forms under test). Fourth-order central differences with h = 5 cm are
// exact to ~1e-12 rad and ~1e-9 1/m here, far inside the 1e-8 rad and 1e-7 1/m required.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "components/road/road.hpp"

namespace leanguard::road::testing {

constexpr double kH = 0.05;
constexpr double kHeadingTol_rad = 1e-8;
constexpr double kCurvatureTol_1pm = 1e-7;

struct Checked {
  int points = 0;
  double worst_heading_rad = 0.0;
  double worst_curvature_1pm = 0.0;
};

// Every `step` m along the road, away from joints and lane-offset records (where the offset's
// derivatives jump and a difference quotient straddles two pieces).
// With check_rate, also the curvature's rate per metre of lane against differences of the
// curvature (exact only where k'' = 0 and s is arc length: lines, arcs, spirals).
inline Checked check_lane_against_positions(const Road& road, double step,
                                            bool check_rate = false) {
  std::vector<double> breaks{0.0, road.length_m()};
  for (std::size_t k = 0; k < road.segments().size(); ++k)
    breaks.push_back(road.segment_start_s(k));
  for (const auto& r : road.profiles().lane_offset_m.records()) breaks.push_back(r.s_m);
  Checked out;
  for (double s = 0.5 * step; s < road.length_m(); s += step) {
    const bool near_break = std::any_of(breaks.begin(), breaks.end(),
                                        [&](double b) { return std::abs(s - b) < 3.0 * kH; });
    if (near_break) continue;
    double x[5], y[5];
    for (int j = 0; j < 5; ++j) {
      const CurvePoint p = road.lane(s + (j - 2) * kH);
      x[j] = p.x_m;
      y[j] = p.y_m;
    }
    const auto d1 = [](const double* f) {
      return (f[0] - 8.0 * f[1] + 8.0 * f[3] - f[4]) / (12.0 * kH);
    };
    const auto d2 = [](const double* f) {
      return (-f[0] + 16.0 * f[1] - 30.0 * f[2] + 16.0 * f[3] - f[4]) / (12.0 * kH * kH);
    };
    const double x1 = d1(x), y1 = d1(y), x2 = d2(x), y2 = d2(y);
    const double heading = std::atan2(y1, x1);
    const double curvature = (x1 * y2 - y1 * x2) / std::pow(x1 * x1 + y1 * y1, 1.5);
    const CurvePoint lane = road.lane(s);
    const double heading_error = std::abs(std::remainder(lane.heading_rad - heading, 2.0 * M_PI));
    const double curvature_error = std::abs(lane.curvature_1pm - curvature);
    EXPECT_LT(heading_error, kHeadingTol_rad) << road.name() << " s=" << s;
    EXPECT_LT(curvature_error, kCurvatureTol_1pm) << road.name() << " s=" << s;
    if (check_rate) {
      double k[5];
      for (int j = 0; j < 5; ++j) k[j] = road.lane(s + (j - 2) * kH).curvature_1pm;
      const double rate = d1(k) / std::hypot(x1, y1);  // per metre of lane
      EXPECT_NEAR(lane.dcurvature_ds_1pm2, rate, 1e-9) << road.name() << " s=" << s;
    }
    out.worst_heading_rad = std::max(out.worst_heading_rad, heading_error);
    out.worst_curvature_1pm = std::max(out.worst_curvature_1pm, curvature_error);
    ++out.points;
  }
  return out;
}

}  // namespace leanguard::road::testing
