#pragma once
// One piece of a reference line, OpenDRIVE planView style: a start pose, a length, and a
// geometry evaluated exactly at any local arc length (no stepping, no tables).

#include <variant>

#include "components/road/curve_point.hpp"
#include "components/road/pose.hpp"

namespace leanguard::road {

struct LineGeometry {};

struct ArcGeometry {
  double curvature_1pm = 0.0;  // signed, > 0 left; 0 degenerates to a line
};

// Clothoid (Euler spiral): curvature varies linearly with arc length.
struct SpiralGeometry {
  double curvature_start_1pm = 0.0;
  double curvature_end_1pm = 0.0;
};

// OpenDRIVE poly3 (deprecated in 1.6 but still in files): v(u) = a + b u + c u^2 + d u^3 in the
// local frame of the start pose; s is the true arc length of that graph.
struct Poly3Geometry {
  double a = 0.0, b = 0.0, c = 0.0, d = 0.0;
};

// OpenDRIVE paramPoly3: u(p), v(p) cubics in the local frame. p = s - s0 (arcLength) or
// (s - s0) / length (normalized). As in OpenDRIVE, s maps to p linearly; curvature and its
// derivative are the true geometric ones of the curve at that p.
struct ParamPoly3Geometry {
  double au = 0.0, bu = 1.0, cu = 0.0, du = 0.0;
  double av = 0.0, bv = 0.0, cv = 0.0, dv = 0.0;
  bool normalized = true;
};

using Geometry =
    std::variant<LineGeometry, ArcGeometry, SpiralGeometry, Poly3Geometry, ParamPoly3Geometry>;

// How fast the curve is traced per unit of the road's s: |d position / ds| and its rate. 1 and 0
// wherever s is the true arc length; a paramPoly3 maps s to p linearly, so its true arc length
// runs faster or slower than s.
struct ParameterRate {
  double speed = 1.0;
  double dspeed_ds_1pm = 0.0;
};

class Segment {
 public:
  // Throws std::invalid_argument for a non-finite or non-positive length, non-finite
  // coefficients, or a paramPoly3 whose parametric speed vanishes (heading undefined).
  Segment(Pose2 start, double length_m, Geometry geometry);

  // The same curve traced from its end to its start (a road driven against its s): its
  // evaluate(s) is this one's evaluate(length - s) turned by pi, with the curvature's sign
  // flipped. Exact: the file's geometry is kept and evaluated at the mirrored arc length.
  Segment reversed() const;

  // Exact point at local arc length s_local_m, clamped to [0, length].
  CurvePoint evaluate(double s_local_m) const;
  ParameterRate parameter_rate(double s_local_m) const;

  // Where the segment starts in its driving direction (the file's start unless reversed).
  const Pose2& start() const { return start_; }
  bool is_reversed() const { return reversed_; }
  double length_m() const { return length_m_; }
  const Geometry& geometry() const { return geometry_; }
  Pose2 end_pose() const;
  // Name of the geometry kind as in OpenDRIVE ("line", "arc", "spiral", "poly3", "paramPoly3").
  const char* kind() const;

 private:
  CurvePoint evaluate_as_filed(double s_m) const;

  Pose2 start_;
  Pose2 filed_start_;  // the geometry's start pose as the file gives it
  bool reversed_ = false;
  double length_m_;
  Geometry geometry_;
  double poly3_u_end_ = 0.0;  // poly3 only: the u at which the graph's arc length is length_m
};

}  // namespace leanguard::road
