#include "components/road/road_yaml.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "components/road/road_limits.hpp"

namespace leanguard::road {
namespace {

using config::Bounds;
using config::YamlMap;

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr double kKphToMps = 1.0 / 3.6;

// The ranges of kRoadLimits in this format's units.
const RoadLimits& kL = kRoadLimits;
const Bounds kCurvature = Bounds::closed(-kL.max_abs_curvature_1pm, kL.max_abs_curvature_1pm);
const Bounds kRadius = {1.0 / kL.max_abs_curvature_1pm, std::numeric_limits<double>::infinity(),
                        true, true};
const Bounds kBank =
    Bounds::closed(-kL.max_abs_bank_rad * kRadToDeg, kL.max_abs_bank_rad* kRadToDeg);
const Bounds kGrade = Bounds::closed(-std::atan(kL.max_abs_grade) * kRadToDeg,
                                     std::atan(kL.max_abs_grade) * kRadToDeg);
const Bounds kWidth = {0.0, kL.max_lane_width_m, false, true};
const Bounds kLaneOffset = Bounds::closed(-kL.max_abs_lane_offset_m, kL.max_abs_lane_offset_m);
const Bounds kMu = {0.0, kL.max_mu, false, true};
const Bounds kSpeedMps = {0.0, kL.max_speed_limit_mps, false, true};
const Bounds kSpeedKph = {0.0, kL.max_speed_limit_mps / kKphToMps, false, true};
const Bounds kLength = {0.0, kL.max_road_length_m, false, true};
const Bounds kCoordinate = Bounds::closed(-kL.max_abs_coordinate_m, kL.max_abs_coordinate_m);
const std::vector<std::string> kDirections = {"left", "right"};

struct Defaults {
  double width_m = 3.5;
  double mu_x = 0.8;
  double mu_y = 0.8;
  double speed_limit_mps = 100.0 * kKphToMps;
  double lane_offset_m = 0.0;
};

// Exactly one of two alternative keys, or neither when optional.
bool check_exclusive(const YamlMap& map, const char* a, const char* b, bool required) {
  const bool has_a = map.has(a);
  const bool has_b = map.has(b);
  if (has_a && has_b) map.fail_at(b, std::string("give either ") + a + " or " + b + ", not both");
  if (required && !has_a && !has_b)
    map.fail(std::string("one of ") + a + " or " + b + " is required");
  return has_a || has_b;
}

std::optional<double> read_speed_limit(YamlMap& map) {
  if (!check_exclusive(map, "speed_limit_mps", "speed_limit_kph", false)) {
    map.optional_double("speed_limit_mps", 0.0);
    map.optional_double("speed_limit_kph", 0.0);
    return std::nullopt;
  }
  if (map.has("speed_limit_mps")) return map.required_double("speed_limit_mps", kSpeedMps);
  return map.required_double("speed_limit_kph", kSpeedKph) * kKphToMps;
}

// Signed curvature from `<curvature_key>` or `<radius_key>` plus the map's direction.
std::optional<double> read_curvature(YamlMap& map, const char* curvature_key,
                                     const char* radius_key, bool required, bool& used_radius) {
  if (!check_exclusive(map, curvature_key, radius_key, required)) {
    map.optional_double(curvature_key, 0.0);
    map.optional_double(radius_key, 0.0);
    return std::nullopt;
  }
  if (map.has(curvature_key)) return map.required_double(curvature_key, kCurvature);
  const double radius = map.required_double(radius_key, kRadius);
  used_radius = true;
  if (!map.has("direction")) map.fail_at("direction", std::string("required with ") + radius_key);
  const std::string direction = map.required_choice("direction", kDirections);
  return direction == "left" ? 1.0 / radius : -1.0 / radius;
}

Defaults read_defaults(YamlMap& doc) {
  Defaults d;
  auto map = doc.optional_map("defaults");
  if (!map) return d;
  d.width_m = map->optional_double("width_m", d.width_m, kWidth);
  d.mu_x = map->optional_double("mu_x", d.mu_x, kMu);
  d.mu_y = map->optional_double("mu_y", d.mu_y, kMu);
  if (auto limit = read_speed_limit(*map)) d.speed_limit_mps = *limit;
  d.lane_offset_m = map->optional_double("lane_offset_m", d.lane_offset_m, kLaneOffset);
  map->finish();
  return d;
}

Pose2 read_start(YamlMap& doc) {
  auto map = doc.optional_map("start");
  if (!map) return {};
  Pose2 start;
  start.x_m = map->optional_double("x_m", 0.0, kCoordinate);
  start.y_m = map->optional_double("y_m", 0.0, kCoordinate);
  start.heading_rad =
      map->optional_double("heading_deg", 0.0, Bounds::closed(-360, 360)) * kDegToRad;
  map->finish();
  return start;
}

}  // namespace

Road read_road_yaml(YamlMap& doc) {
  const std::string name = doc.required_string("name");
  doc.optional_string("description", "");
  const Pose2 start = read_start(doc);
  const Defaults defaults = read_defaults(doc);

  std::vector<Segment> segments;
  std::vector<CubicRecord> bank;
  std::vector<CubicRecord> elevation;
  std::vector<CubicRecord> width;
  std::vector<StepRecord> mu_x;
  std::vector<StepRecord> mu_y;
  std::vector<StepRecord> speed_limit;
  Pose2 pose = start;
  double s = 0.0;
  double z = 0.0;
  double end_curvature = 0.0;

  auto items = doc.required_map_list("segments");
  if (items.empty()) doc.fail_at("segments", "a road needs at least one segment");
  if (items.size() > kL.max_segments) {
    doc.fail_at("segments", "a road has at most " + std::to_string(kL.max_segments) +
                                " segments, found " + std::to_string(items.size()));
  }
  for (auto& item : items) {
    const std::string type = item.required_choice("type", {"line", "arc", "clothoid"});
    double length = 0.0;
    Geometry geometry = LineGeometry{};
    bool used_radius = false;
    if (type == "line") {
      length = item.required_double("length_m", kLength);
      end_curvature = 0.0;
    } else if (type == "arc") {
      const double curvature =
          *read_curvature(item, "curvature_1pm", "radius_m", true, used_radius);
      if (curvature == 0.0) item.fail_at("curvature_1pm", "an arc needs a non-zero curvature");
      check_exclusive(item, "length_m", "angle_deg", true);
      length = item.has("length_m")
                   ? item.required_double("length_m", kLength)
                   : item.required_double("angle_deg", {0.0, 3600.0, false, true}) * kDegToRad /
                         std::abs(curvature);
      item.optional_double(item.has("length_m") ? "angle_deg" : "length_m", 0.0);
      geometry = ArcGeometry{curvature};
      end_curvature = curvature;
    } else {
      length = item.required_double("length_m", kLength);
      // The start defaults to the previous segment's end: curvature stays continuous.
      const double k0 =
          read_curvature(item, "curvature_start_1pm", "radius_start_m", false, used_radius)
              .value_or(end_curvature);
      const double k1 =
          *read_curvature(item, "curvature_end_1pm", "radius_end_m", true, used_radius);
      geometry = SpiralGeometry{k0, k1};
      end_curvature = k1;
    }
    if (!used_radius && item.has("direction")) {
      item.fail_at("direction", "goes with a radius_* key (curvature_* keys are signed: > 0 left)");
    }

    // Bank: constant, or a linear ramp (a clothoid's bank then follows its curvature).
    double bank0 = 0.0;
    double bank1 = 0.0;
    if (item.has("bank_deg")) {
      if (item.has("bank_start_deg") || item.has("bank_end_deg"))
        item.fail_at("bank_deg", "give either bank_deg or bank_start_deg/bank_end_deg");
      bank0 = bank1 = item.required_double("bank_deg", kBank) * kDegToRad;
    } else if (item.has("bank_start_deg") || item.has("bank_end_deg")) {
      bank0 = item.required_double("bank_start_deg", kBank) * kDegToRad;
      bank1 = item.required_double("bank_end_deg", kBank) * kDegToRad;
    }
    item.optional_double("bank_deg", 0.0);
    item.optional_double("bank_start_deg", 0.0);
    item.optional_double("bank_end_deg", 0.0);
    const double grade = item.optional_double("grade_deg", 0.0, kGrade) * kDegToRad;

    bank.push_back({s, bank0, (bank1 - bank0) / length, 0.0, 0.0});
    elevation.push_back({s, z, std::tan(grade), 0.0, 0.0});
    width.push_back({s, item.optional_double("width_m", defaults.width_m, kWidth), 0, 0, 0});
    mu_x.push_back({s, item.optional_double("mu_x", defaults.mu_x, kMu)});
    mu_y.push_back({s, item.optional_double("mu_y", defaults.mu_y, kMu)});
    speed_limit.push_back({s, read_speed_limit(item).value_or(defaults.speed_limit_mps)});
    item.finish();

    try {
      segments.emplace_back(pose, length, geometry);
    } catch (const std::invalid_argument& e) {
      item.fail(e.what());
    }
    pose = segments.back().end_pose();
    s += length;
    // Road's constructor bounds the sum of the lengths too, but the profiles are built first,
    // and past the bound their s stops increasing in doubles (an arc's angle over a huge
    // radius): the same bound, here, located at the segment.
    if (s > kL.max_road_length_m) {
      std::ostringstream out;
      out << "the road reaches " << s << " m here, longer than the " << kL.max_road_length_m
          << " m a road may be";
      item.fail(out.str());
    }
    z += std::tan(grade) * length;
  }

  RoadProfiles profiles;
  profiles.bank_rad = CubicProfile(bank);
  profiles.elevation_m = CubicProfile(elevation);
  profiles.width_m = CubicProfile(width);
  profiles.lane_offset_m = CubicProfile(defaults.lane_offset_m);
  profiles.mu_x = StepProfile(mu_x);
  profiles.mu_y = StepProfile(mu_y);
  profiles.speed_limit_mps = StepProfile(speed_limit);

  // Patches override the segments' adhesion over any s range (a wet patch mid-bend).
  for (auto& patch : doc.optional_map_list("adhesion_patches")) {
    const double s0 = patch.required_double("s_start_m", Bounds::non_negative());
    const double s1 = patch.required_double("s_end_m", kLength);
    if (!(s1 > s0)) patch.fail_at("s_end_m", "must be greater than s_start_m");
    if (s1 > s + 1e-9)
      patch.fail_at("s_end_m", "beyond the road's end at s = " + std::to_string(s) + " m");
    if (!patch.has("mu_x") && !patch.has("mu_y")) patch.fail("give mu_x, mu_y or both");
    if (patch.has("mu_x")) profiles.mu_x.set_range(s0, s1, patch.required_double("mu_x", kMu));
    if (patch.has("mu_y")) profiles.mu_y.set_range(s0, s1, patch.required_double("mu_y", kMu));
    patch.optional_double("mu_x", 0.0);
    patch.optional_double("mu_y", 0.0);
    patch.finish();
  }
  doc.finish();
  std::vector<double> starts;
  for (double at = 0.0; const auto& segment : segments) {
    starts.push_back(at);
    at += segment.length_m();
  }
  try {
    return Road(name, std::move(segments), std::move(profiles));
  } catch (const InvalidRoad& e) {
    // Point at the segment where the road first goes wrong.
    const auto it = std::upper_bound(starts.begin(), starts.end(), e.s_m());
    const auto index = it == starts.begin() ? 0 : static_cast<std::size_t>(it - starts.begin()) - 1;
    items[index].fail(e.what());
  } catch (const std::invalid_argument& e) {
    doc.fail_at("segments", e.what());
  }
}

Road parse_road_yaml(const std::string& text, const std::string& file_name) {
  YamlMap doc = YamlMap::load_string(text, file_name);
  return read_road_yaml(doc);
}

Road load_road_yaml(const std::string& path) {
  YamlMap doc = YamlMap::load_file(path);
  return read_road_yaml(doc);
}

}  // namespace leanguard::road
