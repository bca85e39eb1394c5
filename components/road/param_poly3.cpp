// OpenDRIVE paramPoly3: u(p), v(p) cubics; s maps linearly to p as the standard prescribes.
#include <algorithm>
#include <cmath>
#include <limits>

#include "components/road/geometry_eval.hpp"

namespace leanguard::road::detail {
namespace {

struct Derivatives {
  double u, v, u1, v1, u2, v2, u3, v3;
};

Derivatives at(const ParamPoly3Geometry& g, double p) {
  return {g.au + p * (g.bu + p * (g.cu + p * g.du)),
          g.av + p * (g.bv + p * (g.cv + p * g.dv)),
          g.bu + p * (2.0 * g.cu + 3.0 * g.du * p),
          g.bv + p * (2.0 * g.cv + 3.0 * g.dv * p),
          2.0 * g.cu + 6.0 * g.du * p,
          2.0 * g.cv + 6.0 * g.dv * p,
          6.0 * g.du,
          6.0 * g.dv};
}

double p_of(const ParamPoly3Geometry& g, double length_m, double s_m) {
  return g.normalized ? s_m / length_m : s_m;
}

}  // namespace

CurvePoint evaluate_param_poly3_local(const ParamPoly3Geometry& g, double length_m, double s_m) {
  const Derivatives d = at(g, p_of(g, length_m, s_m));
  const double speed_sq = d.u1 * d.u1 + d.v1 * d.v1;
  const double speed = std::sqrt(speed_sq);
  const double cross = d.u1 * d.v2 - d.v1 * d.u2;
  const double dcross = d.u1 * d.v3 - d.v1 * d.u3;
  const double dspeed_sq = 2.0 * (d.u1 * d.u2 + d.v1 * d.v2);
  const double curvature = cross / (speed_sq * speed);
  // Curvature is a geometric property; its rate is per metre actually travelled along the curve.
  const double dcurvature_dp =
      dcross / (speed_sq * speed) - 1.5 * cross * dspeed_sq / (speed_sq * speed_sq * speed);
  return {d.u, d.v, std::atan2(d.v1, d.u1), curvature, dcurvature_dp / speed};
}

ParameterRate param_poly3_rate(const ParamPoly3Geometry& g, double length_m, double s_m) {
  const Derivatives d = at(g, p_of(g, length_m, s_m));
  const double dp_ds = g.normalized ? 1.0 / length_m : 1.0;
  const double speed_p = std::hypot(d.u1, d.v1);  // |d position / dp|
  return {speed_p * dp_ds, (d.u1 * d.u2 + d.v1 * d.v2) / speed_p * dp_ds * dp_ds};
}

double param_poly3_min_speed(const ParamPoly3Geometry& g, double length_m) {
  constexpr int kSamples = 256;
  const double dp_ds = g.normalized ? 1.0 / length_m : 1.0;
  double min_speed = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= kSamples; ++i) {
    const double s = length_m * static_cast<double>(i) / kSamples;
    const Derivatives d = at(g, p_of(g, length_m, s));
    min_speed = std::min(min_speed, std::hypot(d.u1, d.v1) * dp_ds);
  }
  return min_speed;
}

}  // namespace leanguard::road::detail
