// OpenDRIVE poly3: a cubic graph v(u) in the start frame, parametrised by true arc length.
#include <algorithm>
#include <cmath>

#include "components/road/gauss_legendre.hpp"
#include "components/road/geometry_eval.hpp"

namespace leanguard::road::detail {
namespace {

double slope(const Poly3Geometry& g, double u) {
  return g.b + u * (2.0 * g.c + 3.0 * g.d * u);
}
double speed(const Poly3Geometry& g, double u) {
  const double v1 = slope(g, u);
  return std::sqrt(1.0 + v1 * v1);
}

}  // namespace

double poly3_arc_length(const Poly3Geometry& g, double u) {
  // Pieces of at most 2 m keep the analytic integrand's Gauss error at rounding level.
  const auto pieces = static_cast<std::size_t>(std::max(1.0, std::ceil(std::abs(u) / 2.0)));
  return quadrature::integrate([&](double t) { return speed(g, t); }, 0.0, u, pieces);
}

double poly3_u_at(const Poly3Geometry& g, double s_m, double u_hint, double u_max) {
  // arc length(u) is increasing with slope >= 1, so u lies in [0, min(s, u_max)] and a
  // safeguarded Newton iteration converges in a handful of steps.
  double lo = 0.0;
  double hi = std::min(s_m, u_max);
  double u = std::clamp(u_hint, lo, hi);
  for (int iteration = 0; iteration < 60; ++iteration) {
    const double residual = poly3_arc_length(g, u) - s_m;
    if (residual > 0.0)
      hi = u;
    else
      lo = u;
    double next = u - residual / speed(g, u);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - u) < 1e-13 * std::max(1.0, s_m)) return next;
    u = next;
  }
  return u;
}

CurvePoint evaluate_poly3_local(const Poly3Geometry& g, double u) {
  const double v = g.a + u * (g.b + u * (g.c + u * g.d));
  const double v1 = slope(g, u);
  const double v2 = 2.0 * g.c + 6.0 * g.d * u;
  const double v3 = 6.0 * g.d;
  const double q = 1.0 + v1 * v1;
  const double curvature = v2 / std::pow(q, 1.5);
  const double dcurvature_du = v3 / std::pow(q, 1.5) - 3.0 * v1 * v2 * v2 / std::pow(q, 2.5);
  return {u, v, std::atan(v1), curvature, dcurvature_du / std::sqrt(q)};
}

}  // namespace leanguard::road::detail
