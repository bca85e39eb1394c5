#include "components/road/road.hpp"

#include "components/road/road_limits.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace leanguard::road {
namespace {

// Queries this close outside [0, length] are rounding of a caller's s arithmetic.
constexpr double kEndSlack_m = 1e-9;
// A lane this close to its centre of curvature would fold over itself.
constexpr double kMinLaneStretch = 0.05;

std::string at_s(double s_m) {
  std::ostringstream out;
  out << " at s=" << s_m << " m";
  return out.str();
}

}  // namespace

Road::Road(std::string name, std::vector<Segment> segments, RoadProfiles profiles)
    : name_(std::move(name)), segments_(std::move(segments)), profiles_(std::move(profiles)) {
  if (segments_.empty()) throw std::invalid_argument("a road needs at least one segment");
  if (segments_.size() > kRoadLimits.max_segments) {
    throw std::invalid_argument("a road has at most " + std::to_string(kRoadLimits.max_segments) +
                                " segments, found " + std::to_string(segments_.size()));
  }
  double s = 0.0;
  for (const auto& segment : segments_) {
    segment_starts_m_.push_back(s);
    s += segment.length_m();
    if (s > kRoadLimits.max_road_length_m) {
      std::ostringstream out;
      out << "the road reaches " << s << " m here, longer than the "
          << kRoadLimits.max_road_length_m << " m a road may be";
      throw InvalidRoad(out.str(), segment_starts_m_.back());
    }
  }
  length_m_ = s;
  check_profiles();
}

void Road::check_profiles() const {
  const RoadLimits& limits = kRoadLimits;
  // Cubic profiles: exact extremes over the road (ends and stationary points of each piece).
  const auto check_range = [&](const CubicProfile& profile, int order, double lo, double hi,
                               const std::string& what, double scale, const char* unit) {
    const CubicExtremes e = profile.extremes(0.0, length_m_, order);
    const auto describe = [&](double v) {
      std::ostringstream out;
      out << what << " " << v * scale << " " << unit << " is outside [" << lo * scale << ", "
          << hi * scale << "]";
      return out.str();
    };
    if (!(e.min >= lo)) throw InvalidRoad(describe(e.min) + at_s(e.s_at_min_m), e.s_at_min_m);
    if (!(e.max <= hi)) throw InvalidRoad(describe(e.max) + at_s(e.s_at_max_m), e.s_at_max_m);
  };
  const double bank = limits.max_abs_bank_rad;
  check_range(profiles_.bank_rad, 0, -bank, bank, "bank", 180.0 / std::numbers::pi, "deg");
  check_range(profiles_.elevation_m, 1, -limits.max_abs_grade, limits.max_abs_grade, "grade", 100.0,
              "%");
  check_range(profiles_.elevation_m, 0, -limits.max_abs_elevation_m, limits.max_abs_elevation_m,
              "elevation", 1.0, "m");
  check_range(profiles_.width_m, 0, -limits.closed_lane_width_m, limits.max_lane_width_m,
              "lane width", 1.0, "m");
  check_range(profiles_.lane_offset_m, 0, -limits.max_abs_lane_offset_m,
              limits.max_abs_lane_offset_m, "lane offset", 1.0, "m");
  const auto check_steps = [&](const StepProfile& profile, double hi, const std::string& what) {
    for (const auto& r : profile.records()) {
      const double s = std::clamp(r.s_m, 0.0, length_m_);
      if (r.s_m > length_m_) continue;
      if (!(r.value > 0.0 && r.value <= hi)) {
        std::ostringstream out;
        out << what << " " << r.value << " is outside (0, " << hi << "]" << at_s(s);
        throw InvalidRoad(out.str(), s);
      }
    }
  };
  check_steps(profiles_.mu_x, limits.max_mu, "adhesion mu_x");
  check_steps(profiles_.mu_y, limits.max_mu, "adhesion mu_y");
  check_steps(profiles_.speed_limit_mps, limits.max_speed_limit_mps, "speed limit (m/s)");

  // Curvature and the lane's distance from the centre of curvature: every record start, a 1 m
  // grid and every segment end; cubic pieces cannot hide a sign change between samples that
  // close on any realistic road.
  std::vector<double> samples;
  for (double s = 0.0; s < length_m_; s += 1.0) samples.push_back(s);
  samples.push_back(length_m_);
  for (double s0 : segment_starts_m_) samples.push_back(s0);
  for (const auto& r : profiles_.lane_offset_m.records())
    samples.push_back(std::clamp(r.s_m, 0.0, length_m_));
  std::sort(samples.begin(), samples.end());  // report the first bad place along the road
  for (double s : samples) {
    const CurvePoint ref = reference(s);
    if (!(std::abs(ref.curvature_1pm) <= limits.max_abs_curvature_1pm)) {
      std::ostringstream out;
      out << "curvature " << ref.curvature_1pm << " 1/m is beyond +-"
          << limits.max_abs_curvature_1pm << " 1/m" << at_s(s);
      throw InvalidRoad(out.str(), s);
    }
    const double stretch = 1.0 - ref.curvature_1pm * profiles_.lane_offset_m.value(s);
    if (stretch < kMinLaneStretch)
      throw InvalidRoad("lane offset reaches the centre of curvature" + at_s(s), s);
  }
}

std::size_t Road::segment_at(double s_m) const {
  const auto it = std::upper_bound(segment_starts_m_.begin(), segment_starts_m_.end(), s_m);
  if (it == segment_starts_m_.begin()) return 0;
  return static_cast<std::size_t>(it - segment_starts_m_.begin()) - 1;
}

bool Road::contains(double s_m) const {
  return s_m >= -kEndSlack_m && s_m <= length_m_ + kEndSlack_m;
}

CurvePoint Road::reference(double s_m) const {
  if (!contains(s_m)) {
    throw std::out_of_range("s=" + std::to_string(s_m) + " m is outside road '" + name_ + "' [0, " +
                            std::to_string(length_m_) + "]");
  }
  const std::size_t i = segment_at(s_m);
  return segments_[i].evaluate(s_m - segment_starts_m_[i]);
}

CurvePoint Road::lane(double s_m) const {
  const CurvePoint ref = reference(s_m);
  const CubicValue t = profiles_.lane_offset_m.evaluate(s_m);
  if (t.value == 0.0 && t.first == 0.0 && t.second == 0.0 && t.third == 0.0) return ref;
  const std::size_t i = segment_at(s_m);
  const ParameterRate rate = segments_[i].parameter_rate(s_m - segment_starts_m_[i]);
  // Offset curve P(s) = r(s) + t(s) N(s), s the road's s. With r' = sigma T, T' = sigma k N,
  // N' = -sigma k T (sigma = |r'|, 1 unless the segment is a paramPoly3):
  //   P' = u T + v N,  u = sigma (1 - k t),  v = t'.
  // Heading: the reference's plus atan2(v, u). Curvature: (P' x P'') / |P'|^3 with
  //   P' x P'' = u v' - v u' + sigma k (u^2 + v^2),
  // both exact. Its rate per metre of lane neglects k'' and sigma'' (non-zero only for poly3 and
  // paramPoly3 under a varying lane offset).
  const double sigma = rate.speed;
  const double sigma1 = rate.dspeed_ds_1pm;
  const double k = ref.curvature_1pm;
  const double k1 = sigma * ref.dcurvature_ds_1pm2;  // dk/ds along the road's s
  const double m = 1.0 - k * t.value;
  const double m1 = -(k1 * t.value + k * t.first);
  const double m2 = -(2.0 * k1 * t.first + k * t.second);
  const double u = sigma * m;
  const double u1 = sigma1 * m + sigma * m1;
  const double u2 = 2.0 * sigma1 * m1 + sigma * m2;
  const double v = t.first;
  const double v1 = t.second;
  const double v2 = t.third;
  const double b = u * u + v * v;
  const double b1 = 2.0 * (u * u1 + v * v1);
  const double a = u * v1 - v * u1 + sigma * k * b;
  const double a1 = u * v2 - v * u2 + (sigma1 * k + sigma * k1) * b + sigma * k * b1;
  const double nx = -std::sin(ref.heading_rad);
  const double ny = std::cos(ref.heading_rad);
  CurvePoint out;
  out.x_m = ref.x_m + t.value * nx;
  out.y_m = ref.y_m + t.value * ny;
  out.heading_rad = wrap_angle(ref.heading_rad + std::atan2(v, u));
  out.curvature_1pm = a / (b * std::sqrt(b));
  out.dcurvature_ds_1pm2 = (a1 * b - 1.5 * a * b1) / (b * b * b);
  return out;
}

RoadSurface Road::surface(double s_m) const {
  RoadSurface out;
  out.bank_rad = profiles_.bank_rad.value(s_m);
  const CubicValue z = profiles_.elevation_m.evaluate(s_m);
  out.elevation_m = z.value;
  out.grade_rad = std::atan(z.first);
  out.mu_x = profiles_.mu_x.value(s_m);
  out.mu_y = profiles_.mu_y.value(s_m);
  out.speed_limit_mps = profiles_.speed_limit_mps.value(s_m);
  // A closed lane's rounding (a few 1e-16 m below 0) is no width.
  out.width_m = std::max(0.0, profiles_.width_m.value(s_m));
  out.lane_offset_m = profiles_.lane_offset_m.value(s_m);
  return out;
}

Road reversed_road(const Road& road, std::string name) {
  std::vector<Segment> segments;
  segments.reserve(road.segments().size());
  for (auto it = road.segments().rbegin(); it != road.segments().rend(); ++it)
    segments.push_back(it->reversed());
  const double length = road.length_m();
  const RoadProfiles& p = road.profiles();
  RoadProfiles out;
  out.bank_rad = p.bank_rad.reflected(length, -1.0);
  out.elevation_m = p.elevation_m.reflected(length, 1.0);
  out.lane_offset_m = p.lane_offset_m.reflected(length, -1.0);
  out.width_m = p.width_m.reflected(length, 1.0);
  out.mu_x = p.mu_x.reflected(length);
  out.mu_y = p.mu_y.reflected(length);
  out.speed_limit_mps = p.speed_limit_mps.reflected(length);
  return Road(std::move(name), std::move(segments), std::move(out));
}

Road chain_roads(const std::vector<Road>& roads, std::string name, double max_gap_m,
                 double max_kink_rad) {
  if (roads.empty()) throw std::invalid_argument("a chain needs at least one road");
  std::vector<Segment> segments;
  RoadProfiles profiles = roads.front().profiles();
  double s_join = 0.0;
  for (std::size_t k = 0; k < roads.size(); ++k) {
    const Road& road = roads[k];
    if (k > 0) {
      // The driving line must be continuous; reference lines may meet only lane to lane (a
      // junction's connecting road starts at the lane it continues). Then, headings equal, the
      // reference line steps sideways only, and map matching's foot point stays continuous.
      const CurvePoint end = roads[k - 1].lane(roads[k - 1].length_m());
      const CurvePoint start = road.lane(0.0);
      const double gap = std::hypot(end.x_m - start.x_m, end.y_m - start.y_m);
      const double kink = std::abs(wrap_angle(end.heading_rad - start.heading_rad));
      if (gap > max_gap_m || kink > max_kink_rad) {
        throw std::invalid_argument(
            "road '" + road.name() + "''s lane does not start where road '" + roads[k - 1].name() +
            "''s ends (gap " + std::to_string(gap) + " m, kink " + std::to_string(kink) + " rad)");
      }
      const RoadProfiles& p = road.profiles();
      profiles.bank_rad = profiles.bank_rad.joined(p.bank_rad, s_join);
      profiles.elevation_m = profiles.elevation_m.joined(p.elevation_m, s_join);
      profiles.lane_offset_m = profiles.lane_offset_m.joined(p.lane_offset_m, s_join);
      profiles.width_m = profiles.width_m.joined(p.width_m, s_join);
      profiles.mu_x = profiles.mu_x.joined(p.mu_x, s_join);
      profiles.mu_y = profiles.mu_y.joined(p.mu_y, s_join);
      profiles.speed_limit_mps = profiles.speed_limit_mps.joined(p.speed_limit_mps, s_join);
    }
    segments.insert(segments.end(), road.segments().begin(), road.segments().end());
    s_join += road.length_m();
  }
  return Road(std::move(name), std::move(segments), std::move(profiles));
}

}  // namespace leanguard::road
