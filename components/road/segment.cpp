#include "components/road/segment.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "components/road/geometry_eval.hpp"

namespace leanguard::road {
namespace {

bool all_finite(std::initializer_list<double> values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

// Closed form; the chord form 2 sin(k s / 2) / k stays accurate as k s -> 0.
CurvePoint evaluate_arc_local(double curvature_1pm, double s_m) {
  const double half_turn = 0.5 * curvature_1pm * s_m;
  const double chord = curvature_1pm == 0.0 ? s_m : 2.0 * std::sin(half_turn) / curvature_1pm;
  return {chord * std::cos(half_turn), chord * std::sin(half_turn), 2.0 * half_turn, curvature_1pm,
          0.0};
}

CurvePoint place(const Pose2& start, const CurvePoint& local) {
  const double c = std::cos(start.heading_rad);
  const double s = std::sin(start.heading_rad);
  CurvePoint out = local;
  out.x_m = start.x_m + c * local.x_m - s * local.y_m;
  out.y_m = start.y_m + s * local.x_m + c * local.y_m;
  out.heading_rad = wrap_angle(start.heading_rad + local.heading_rad);
  return out;
}

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

}  // namespace

Segment::Segment(Pose2 start, double length_m, Geometry geometry)
    : start_(start), filed_start_(start), length_m_(length_m), geometry_(geometry) {
  if (!all_finite({start.x_m, start.y_m, start.heading_rad})) {
    throw std::invalid_argument("segment start pose must be finite");
  }
  if (!std::isfinite(length_m) || length_m <= 0.0) {
    throw std::invalid_argument("segment length must be finite and positive, got " +
                                std::to_string(length_m));
  }
  std::visit(Overloaded{
                 [](const LineGeometry&) {},
                 [](const ArcGeometry& g) {
                   if (!std::isfinite(g.curvature_1pm))
                     throw std::invalid_argument("arc curvature must be finite");
                 },
                 [](const SpiralGeometry& g) {
                   if (!all_finite({g.curvature_start_1pm, g.curvature_end_1pm}))
                     throw std::invalid_argument("spiral curvatures must be finite");
                 },
                 [this](const Poly3Geometry& g) {
                   if (!all_finite({g.a, g.b, g.c, g.d}))
                     throw std::invalid_argument("poly3 coefficients must be finite");
                   poly3_u_end_ = detail::poly3_u_at(g, length_m_, length_m_, length_m_);
                 },
                 [this](const ParamPoly3Geometry& g) {
                   if (!all_finite({g.au, g.bu, g.cu, g.du, g.av, g.bv, g.cv, g.dv}))
                     throw std::invalid_argument("paramPoly3 coefficients must be finite");
                   if (detail::param_poly3_min_speed(g, length_m_) < 1e-6)
                     throw std::invalid_argument(
                         "paramPoly3 has (nearly) zero speed somewhere: heading undefined");
                 },
             },
             geometry_);
}

Segment Segment::reversed() const {
  Segment out = *this;
  out.reversed_ = !reversed_;
  const CurvePoint far_end = evaluate(length_m_);
  out.start_ = {far_end.x_m, far_end.y_m, wrap_angle(far_end.heading_rad + std::numbers::pi)};
  return out;
}

CurvePoint Segment::evaluate(double s_local_m) const {
  const double s = std::clamp(s_local_m, 0.0, length_m_);
  if (!reversed_) return evaluate_as_filed(s);
  // Traced backwards: r(t) = c(L - t), so the heading turns by pi and the curvature
  // -k(L - t) changes sign, while its rate d/dt = k'(L - t) keeps it.
  CurvePoint p = evaluate_as_filed(length_m_ - s);
  p.heading_rad = wrap_angle(p.heading_rad + std::numbers::pi);
  p.curvature_1pm = -p.curvature_1pm;
  return p;
}

CurvePoint Segment::evaluate_as_filed(double s) const {
  const CurvePoint local = std::visit(
      Overloaded{
          [&](const LineGeometry&) {
            return CurvePoint{s, 0.0, 0.0, 0.0, 0.0};
          },
          [&](const ArcGeometry& g) { return evaluate_arc_local(g.curvature_1pm, s); },
          [&](const SpiralGeometry& g) { return detail::evaluate_spiral_local(g, length_m_, s); },
          [&](const Poly3Geometry& g) {
            const double hint = poly3_u_end_ * s / length_m_;
            return detail::evaluate_poly3_local(g, detail::poly3_u_at(g, s, hint, poly3_u_end_));
          },
          [&](const ParamPoly3Geometry& g) {
            return detail::evaluate_param_poly3_local(g, length_m_, s);
          },
      },
      geometry_);
  return place(filed_start_, local);
}

ParameterRate Segment::parameter_rate(double s_local_m) const {
  const auto* g = std::get_if<ParamPoly3Geometry>(&geometry_);
  if (!g) return {};
  const double s = std::clamp(s_local_m, 0.0, length_m_);
  if (!reversed_) return detail::param_poly3_rate(*g, length_m_, s);
  ParameterRate rate = detail::param_poly3_rate(*g, length_m_, length_m_ - s);
  rate.dspeed_ds_1pm = -rate.dspeed_ds_1pm;
  return rate;
}

Pose2 Segment::end_pose() const {
  const CurvePoint end = evaluate(length_m_);
  return {end.x_m, end.y_m, end.heading_rad};
}

const char* Segment::kind() const {
  return std::visit(Overloaded{
                        [](const LineGeometry&) { return "line"; },
                        [](const ArcGeometry&) { return "arc"; },
                        [](const SpiralGeometry&) { return "spiral"; },
                        [](const Poly3Geometry&) { return "poly3"; },
                        [](const ParamPoly3Geometry&) { return "paramPoly3"; },
                    },
                    geometry_);
}

}  // namespace leanguard::road
