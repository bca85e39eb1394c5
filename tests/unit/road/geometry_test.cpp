// Segment geometry against independent truth: closed forms for lines, arcs and parabolas,
// and, for clothoids, an adaptive Simpson integration of the heading written here.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "components/road/road.hpp"
#include "components/road/segment.hpp"

namespace leanguard::road {
namespace {

constexpr double kPi = std::numbers::pi;

double adaptive_simpson(const std::function<double(double)>& f, double a, double b, double fa,
                        double fm, double fb, double whole, double tolerance, int depth) {
  const double m = 0.5 * (a + b);
  const double lm = 0.5 * (a + m);
  const double rm = 0.5 * (m + b);
  const double flm = f(lm);
  const double frm = f(rm);
  const double left = (m - a) / 6.0 * (fa + 4.0 * flm + fm);
  const double right = (b - m) / 6.0 * (fm + 4.0 * frm + fb);
  if (depth <= 0 || std::abs(left + right - whole) <= 15.0 * tolerance) {
    return left + right + (left + right - whole) / 15.0;
  }
  return adaptive_simpson(f, a, m, fa, flm, fm, left, tolerance / 2.0, depth - 1) +
         adaptive_simpson(f, m, b, fm, frm, fb, right, tolerance / 2.0, depth - 1);
}

double integrate(const std::function<double(double)>& f, double a, double b) {
  const double fa = f(a);
  const double fb = f(b);
  const double fm = f(0.5 * (a + b));
  return adaptive_simpson(f, a, b, fa, fm, fb, (b - a) / 6.0 * (fa + 4.0 * fm + fb), 1e-12, 40);
}

TEST(Geometry, LineEndPoseIsClosedForm) {
  const Segment line({1.0, -2.0, 0.3}, 10.0, LineGeometry{});
  const CurvePoint end = line.evaluate(10.0);
  EXPECT_NEAR(end.x_m, 1.0 + 10.0 * std::cos(0.3), 1e-12);
  EXPECT_NEAR(end.y_m, -2.0 + 10.0 * std::sin(0.3), 1e-12);
  EXPECT_NEAR(end.heading_rad, 0.3, 1e-15);
  EXPECT_EQ(end.curvature_1pm, 0.0);
  EXPECT_EQ(end.dcurvature_ds_1pm2, 0.0);
}

TEST(Geometry, ArcEndPoseIsOnItsCircle) {
  for (const double curvature : {1.0 / 60.0, -1.0 / 15.0, 1e-7}) {
    const Pose2 start{5.0, 7.0, -0.4};
    const double length = 150.0;
    const Segment arc(start, length, ArcGeometry{curvature});
    // Centre of curvature, then the end point on the circle: a different formula from the
    // library's chord form.
    const double cx = start.x_m - std::sin(start.heading_rad) / curvature;
    const double cy = start.y_m + std::cos(start.heading_rad) / curvature;
    const double end_heading = start.heading_rad + curvature * length;
    const CurvePoint end = arc.evaluate(length);
    const double tolerance = 1e-9 * std::max(1.0, std::abs(1.0 / curvature) * 1e-6);
    EXPECT_NEAR(end.x_m, cx + std::sin(end_heading) / curvature, std::max(tolerance, 1e-9));
    EXPECT_NEAR(end.y_m, cy - std::cos(end_heading) / curvature, std::max(tolerance, 1e-9));
    EXPECT_NEAR(std::cos(end.heading_rad), std::cos(end_heading), 1e-12);
    EXPECT_NEAR(std::sin(end.heading_rad), std::sin(end_heading), 1e-12);
    EXPECT_DOUBLE_EQ(end.curvature_1pm, curvature);
    EXPECT_EQ(end.dcurvature_ds_1pm2, 0.0);
  }
}

TEST(Geometry, NearlyStraightArcMatchesALine) {
  // The chord form must not lose digits as the curvature tends to zero.
  const Segment arc({0.0, 0.0, 0.0}, 1000.0, ArcGeometry{1e-12});
  const CurvePoint end = arc.evaluate(1000.0);
  EXPECT_NEAR(end.x_m, 1000.0, 1e-9);
  EXPECT_NEAR(end.y_m, 0.5e-12 * 1000.0 * 1000.0, 1e-12);
}

struct SpiralCase {
  double k0, k1, length, heading0;
};

TEST(Geometry, ClothoidAgreesWithNumericalIntegrationTo1mmOver1km) {
  for (const SpiralCase c :
       {SpiralCase{0.0, 1.0 / 50.0, 1000.0, 0.0}, SpiralCase{-0.01, 0.02, 1000.0, 1.0},
        SpiralCase{1.0 / 15.0, 0.0, 60.0, -2.0}, SpiralCase{0.005, 0.005 + 1e-9, 1000.0, 0.5}}) {
    const Pose2 start{100.0, -50.0, c.heading0};
    const Segment spiral(start, c.length, SpiralGeometry{c.k0, c.k1});
    const double sharpness = (c.k1 - c.k0) / c.length;
    const auto heading = [&](double s) { return c.heading0 + c.k0 * s + 0.5 * sharpness * s * s; };
    for (const double s : {0.25 * c.length, 0.5 * c.length, c.length}) {
      const double x =
          start.x_m + integrate([&](double u) { return std::cos(heading(u)); }, 0.0, s);
      const double y =
          start.y_m + integrate([&](double u) { return std::sin(heading(u)); }, 0.0, s);
      const CurvePoint p = spiral.evaluate(s);
      EXPECT_NEAR(p.x_m, x, 1e-3) << "k0=" << c.k0 << " s=" << s;
      EXPECT_NEAR(p.y_m, y, 1e-3) << "k0=" << c.k0 << " s=" << s;
      // Far tighter than required: both are exact to rounding.
      EXPECT_NEAR(std::hypot(p.x_m - x, p.y_m - y), 0.0, 1e-7);
      EXPECT_NEAR(std::remainder(p.heading_rad - heading(s), 2.0 * kPi), 0.0, 1e-12);
      EXPECT_NEAR(p.curvature_1pm, c.k0 + sharpness * s, 1e-15);
      EXPECT_NEAR(p.dcurvature_ds_1pm2, sharpness, 1e-18);
    }
  }
}

// Arc length of the parabola v = c u^2 from 0 to u, in closed form.
double parabola_arc_length(double c, double u) {
  const double q = 2.0 * c * u;
  return (q * std::sqrt(1.0 + q * q) + std::asinh(q)) / (4.0 * c);
}

TEST(Geometry, Poly3ParabolaMatchesClosedForm) {
  const double c = 0.01;
  const double length = 80.0;
  const Pose2 start{2.0, 3.0, 0.7};
  const Segment poly(start, length, Poly3Geometry{0.0, 0.0, c, 0.0});
  // u at the end by bisection on the closed-form arc length.
  double lo = 0.0;
  double hi = length;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (parabola_arc_length(c, mid) < length ? lo : hi) = mid;
  }
  const double u = 0.5 * (lo + hi);
  const double v = c * u * u;
  const double slope = 2.0 * c * u;
  const CurvePoint end = poly.evaluate(length);
  EXPECT_NEAR(end.x_m, start.x_m + std::cos(0.7) * u - std::sin(0.7) * v, 1e-9);
  EXPECT_NEAR(end.y_m, start.y_m + std::sin(0.7) * u + std::cos(0.7) * v, 1e-9);
  EXPECT_NEAR(end.heading_rad, 0.7 + std::atan(slope), 1e-12);
  const double q = 1.0 + slope * slope;
  EXPECT_NEAR(end.curvature_1pm, 2.0 * c / std::pow(q, 1.5), 1e-14);
  EXPECT_NEAR(end.dcurvature_ds_1pm2, -24.0 * c * c * c * u / (q * q * q), 1e-15);
}

TEST(Geometry, ParamPoly3ParabolaMatchesClosedFormInBothRanges) {
  const double c = -0.02;
  const double length = 40.0;
  const Pose2 start{-1.0, 4.0, -0.2};
  const Segment by_arc(start, length,
                       ParamPoly3Geometry{0.0, 1.0, 0.0, 0.0, 0.0, 0.0, c, 0.0, false});
  const Segment by_unit(
      start, length,
      ParamPoly3Geometry{0.0, length, 0.0, 0.0, 0.0, 0.0, c * length * length, 0.0, true});
  for (const double s : {0.0, 13.0, length}) {
    const double u = s;  // p = s for arcLength
    const double v = c * u * u;
    const double slope = 2.0 * c * u;
    const double q = 1.0 + slope * slope;
    for (const Segment* seg : {&by_arc, &by_unit}) {
      const CurvePoint p = seg->evaluate(s);
      EXPECT_NEAR(p.x_m, start.x_m + std::cos(-0.2) * u - std::sin(-0.2) * v, 1e-10);
      EXPECT_NEAR(p.y_m, start.y_m + std::sin(-0.2) * u + std::cos(-0.2) * v, 1e-10);
      EXPECT_NEAR(p.heading_rad, -0.2 + std::atan(slope), 1e-12);
      EXPECT_NEAR(p.curvature_1pm, 2.0 * c / std::pow(q, 1.5), 1e-13);
      EXPECT_NEAR(p.dcurvature_ds_1pm2, -24.0 * c * c * c * u / (q * q * q), 1e-14);
    }
  }
}

TEST(Geometry, InvalidSegmentsAreRejected) {
  EXPECT_THROW(Segment({0, 0, 0}, -1.0, LineGeometry{}), std::invalid_argument);
  EXPECT_THROW(Segment({0, 0, 0}, 0.0, LineGeometry{}), std::invalid_argument);
  EXPECT_THROW(Segment({0, 0, 0}, std::nan(""), LineGeometry{}), std::invalid_argument);
  EXPECT_THROW(Segment({0, 0, 0}, 1.0, ArcGeometry{INFINITY}), std::invalid_argument);
  // u' = v' = 0 at p = 0: heading undefined there.
  EXPECT_THROW(Segment({0, 0, 0}, 1.0, ParamPoly3Geometry{0, 0, 1, 0, 0, 0, 0, 0, false}),
               std::invalid_argument);
}

// line, clothoid in, arc, clothoid out, line, reversed S: each placed at its predecessor's end.
Road tangent_continuous_road() {
  std::vector<Segment> segments;
  Pose2 pose{0.0, 0.0, 0.2};
  const auto add = [&](double length, Geometry g) {
    segments.emplace_back(pose, length, g);
    pose = segments.back().end_pose();
  };
  add(100.0, LineGeometry{});
  add(40.0, SpiralGeometry{0.0, 1.0 / 60.0});
  add(120.0, ArcGeometry{1.0 / 60.0});
  add(40.0, SpiralGeometry{1.0 / 60.0, -1.0 / 40.0});
  add(50.0, ArcGeometry{-1.0 / 40.0});
  add(30.0, SpiralGeometry{-1.0 / 40.0, 0.0});
  add(20.0, LineGeometry{});
  return Road("joints", std::move(segments), RoadProfiles{});
}

TEST(Geometry, JointsAreContinuousInPositionHeadingAndCurvature) {
  const Road road = tangent_continuous_road();
  for (std::size_t k = 1; k < road.segments().size(); ++k) {
    const double s = road.segment_start_s(k);
    const CurvePoint before = road.segments()[k - 1].evaluate(road.segments()[k - 1].length_m());
    const CurvePoint after = road.reference(s);
    EXPECT_LT(std::hypot(before.x_m - after.x_m, before.y_m - after.y_m), 1e-9) << "joint " << k;
    EXPECT_LT(std::abs(std::remainder(before.heading_rad - after.heading_rad, 2 * kPi)), 1e-9);
    EXPECT_NEAR(before.curvature_1pm, after.curvature_1pm, 1e-12) << "joint " << k;
    // And through the road's own s lookup on both sides of the joint.
    const CurvePoint l = road.reference(s - 1e-10);
    const CurvePoint r = road.reference(s + 1e-10);
    EXPECT_LT(std::hypot(l.x_m - r.x_m, l.y_m - r.y_m), 1e-9);
    EXPECT_LT(std::abs(std::remainder(l.heading_rad - r.heading_rad, 2 * kPi)), 1e-9);
  }
}

TEST(Geometry, RoadRejectsQueriesOffItsEnds) {
  const Road road = tangent_continuous_road();
  EXPECT_THROW(road.reference(-0.1), std::out_of_range);
  EXPECT_THROW(road.reference(road.length_m() + 0.1), std::out_of_range);
  EXPECT_NO_THROW(road.reference(road.length_m()));
  EXPECT_NEAR(road.length_m(), 400.0, 1e-12);
}

TEST(Geometry, LaneOffsetOnAnArcIsAConcentricCircle) {
  const double radius = 60.0;
  const double offset = -1.75;  // right of the reference line: the outside of a left bend
  RoadProfiles profiles;
  profiles.lane_offset_m = CubicProfile(offset);
  const Road road("lane", {Segment({0, 0, 0}, 100.0, ArcGeometry{1.0 / radius})}, profiles);
  const CurvePoint p = road.lane(50.0);
  const double angle = 50.0 / radius;
  EXPECT_NEAR(p.x_m, (radius - offset) * std::sin(angle), 1e-9);
  EXPECT_NEAR(p.y_m, radius - (radius - offset) * std::cos(angle), 1e-9);
  EXPECT_NEAR(p.heading_rad, angle, 1e-12);
  EXPECT_NEAR(p.curvature_1pm, 1.0 / (radius - offset), 1e-14);
  EXPECT_NEAR(p.dcurvature_ds_1pm2, 0.0, 1e-15);
  // An offset at the centre of curvature folds the lane: rejected.
  profiles.lane_offset_m = CubicProfile(radius);
  EXPECT_THROW(Road("bad", {Segment({0, 0, 0}, 10.0, ArcGeometry{1.0 / radius})}, profiles),
               std::invalid_argument);
}

TEST(Geometry, LaneCurvatureOfAWideningOffsetOnALineMatchesTheGraphFormula) {
  // On a straight reference the lane centre is the graph y = t(s), whose curvature and its
  // arc-length rate are known in closed form.
  RoadProfiles profiles;
  profiles.lane_offset_m = CubicProfile({{0.0, 1.0, 0.02, 0.001, -1e-5}});
  const Road road("widening", {Segment({0, 0, 0}, 60.0, LineGeometry{})}, profiles);
  for (const double s : {0.0, 20.0, 45.0}) {
    const double t1 = 0.02 + 0.002 * s - 3e-5 * s * s;
    const double t2 = 0.002 - 6e-5 * s;
    const double t3 = -6e-5;
    const double q = 1.0 + t1 * t1;
    const double kappa = t2 / std::pow(q, 1.5);
    const double dkappa_ds =
        (t3 / std::pow(q, 1.5) - 3.0 * t1 * t2 * t2 / std::pow(q, 2.5)) / std::sqrt(q);
    const CurvePoint p = road.lane(s);
    EXPECT_NEAR(p.curvature_1pm, kappa, 1e-14);
    EXPECT_NEAR(p.dcurvature_ds_1pm2, dkappa_ds, 1e-15);
    EXPECT_NEAR(p.heading_rad, std::atan(t1), 1e-14);
  }
}

}  // namespace
}  // namespace leanguard::road
