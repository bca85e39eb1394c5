#pragma once
// Internal: exact evaluation of each geometry kind in its own local frame (start at the
// origin, heading 0 along +u). segment.cpp places the result at the start pose.

#include "components/road/curve_point.hpp"
#include "components/road/segment.hpp"

namespace leanguard::road::detail {

CurvePoint evaluate_spiral_local(const SpiralGeometry& g, double length_m, double s_m);

// Arc length of the poly3 graph from u = 0 to u.
double poly3_arc_length(const Poly3Geometry& g, double u);
// Inverse of poly3_arc_length on [0, u_max].
double poly3_u_at(const Poly3Geometry& g, double s_m, double u_hint, double u_max);
CurvePoint evaluate_poly3_local(const Poly3Geometry& g, double u);

CurvePoint evaluate_param_poly3_local(const ParamPoly3Geometry& g, double length_m, double s_m);
ParameterRate param_poly3_rate(const ParamPoly3Geometry& g, double length_m, double s_m);
// Smallest |d(position)/ds| over the segment, sampled; 0 means the curve stalls somewhere.
double param_poly3_min_speed(const ParamPoly3Geometry& g, double length_m);

}  // namespace leanguard::road::detail
