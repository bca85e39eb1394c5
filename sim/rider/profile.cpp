#include "sim/rider/profile.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace leanguard::rider {

Profile::Profile(double constant) : points_{{0.0, constant}} {
  if (!std::isfinite(constant)) throw std::invalid_argument("profile value must be finite");
}

Profile::Profile(ProfileAxis axis, std::vector<ProfilePoint> points)
    : axis_(axis), points_(std::move(points)) {
  if (points_.empty()) throw std::invalid_argument("profile needs at least one point");
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (!std::isfinite(points_[i].at) || !std::isfinite(points_[i].value)) {
      throw std::invalid_argument("profile point " + std::to_string(i) + " is not finite");
    }
    if (i > 0 && !(points_[i].at > points_[i - 1].at)) {
      throw std::invalid_argument("profile point " + std::to_string(i) +
                                  " does not lie after the previous one");
    }
  }
}

namespace {

// Index of the piece [i, i+1] containing x, or points.size() when x is outside (constant).
std::size_t piece(const std::vector<ProfilePoint>& points, double x) {
  if (points.size() < 2 || x < points.front().at || x >= points.back().at) return points.size();
  const auto upper = std::upper_bound(points.begin(), points.end(), x,
                                      [](double v, const ProfilePoint& p) { return v < p.at; });
  return static_cast<std::size_t>(upper - points.begin()) - 1;
}

}  // namespace

double Profile::value(double t_s, double s_m) const {
  const double x = axis_ == ProfileAxis::kTime ? t_s : s_m;
  if (x <= points_.front().at) return points_.front().value;
  if (x >= points_.back().at) return points_.back().value;
  const std::size_t i = piece(points_, x);
  const ProfilePoint& a = points_[i];
  const ProfilePoint& b = points_[i + 1];
  return a.value + (b.value - a.value) * (x - a.at) / (b.at - a.at);
}

double Profile::slope(double t_s, double s_m) const {
  const double x = axis_ == ProfileAxis::kTime ? t_s : s_m;
  const std::size_t i = piece(points_, x);
  if (i >= points_.size()) return 0.0;
  return (points_[i + 1].value - points_[i].value) / (points_[i + 1].at - points_[i].at);
}

double Profile::rate(double t_s, double s_m, double speed_mps) const {
  const double d = slope(t_s, s_m);
  return axis_ == ProfileAxis::kTime ? d : d * speed_mps;
}

}  // namespace leanguard::rider
