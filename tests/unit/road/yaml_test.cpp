// The LeanGuard road files: each loads, is tangent-continuous, and carries the geometry and
// profiles its comments state. Expected values come from the road's design (radius, angle,
// bank), computed here in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "components/road/road_yaml.hpp"
#include "test_support.hpp"

namespace leanguard::road {
namespace {

using testing::config_error_of;
using testing::source_path;

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

Road load(const std::string& name) {
  return load_road_yaml(source_path("config/roads/" + name));
}

TEST(RoadYaml, EveryShippedRoadLoadsAndIsTangentContinuous) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(source_path("config/roads"))) {
    if (entry.path().extension() != ".yaml") continue;
    ++count;
    SCOPED_TRACE(entry.path().string());
    const Road road = load_road_yaml(entry.path().string());
    for (std::size_t k = 1; k < road.segments().size(); ++k) {
      const Segment& prev = road.segments()[k - 1];
      const CurvePoint a = prev.evaluate(prev.length_m());
      const CurvePoint b = road.segments()[k].evaluate(0.0);
      EXPECT_LT(std::hypot(a.x_m - b.x_m, a.y_m - b.y_m), 1e-9);
      EXPECT_LT(std::abs(std::remainder(a.heading_rad - b.heading_rad, 2 * kPi)), 1e-9);
    }
  }
  EXPECT_GE(count, 7);
}

TEST(RoadYaml, StraightCircleHasItsDesignedShape) {
  const Road road = load("straight_circle_r60.yaml");
  EXPECT_NEAR(road.length_m(), 200.0 + kPi * 60.0, 1e-9);
  // Half circle to the left: exit straight runs back parallel, 2 R to the left.
  const CurvePoint end = road.reference(road.length_m());
  EXPECT_NEAR(end.x_m, 0.0, 1e-9);
  EXPECT_NEAR(end.y_m, 120.0, 1e-9);
  EXPECT_NEAR(std::abs(end.heading_rad), kPi, 1e-12);
  EXPECT_NEAR(road.reference(150.0).curvature_1pm, 1.0 / 60.0, 1e-15);
  const RoadSurface surface = road.surface(150.0);
  EXPECT_NEAR(surface.speed_limit_mps, 80.0 / 3.6, 1e-12);
  EXPECT_DOUBLE_EQ(surface.mu_x, 0.8);
  EXPECT_DOUBLE_EQ(surface.width_m, 3.5);
  EXPECT_EQ(surface.bank_rad, 0.0);
}

TEST(RoadYaml, ClothoidEntryRampsCurvatureLinearly) {
  const Road road = load("clothoid_entry_r60.yaml");
  const CurvePoint mid = road.reference(120.0);
  EXPECT_NEAR(mid.curvature_1pm, 0.5 / 60.0, 1e-15);
  EXPECT_NEAR(mid.dcurvature_ds_1pm2, 1.0 / 60.0 / 40.0, 1e-15);
  // Total turn 180 deg: exit straight heads back along -x.
  EXPECT_NEAR(std::abs(road.reference(road.length_m()).heading_rad), kPi, 1e-6);
  const CurvePoint exit = road.reference(road.length_m() - 120.0);
  EXPECT_NEAR(exit.dcurvature_ds_1pm2, -1.0 / 60.0 / 40.0, 1e-15);
}

TEST(RoadYaml, BankedVariantsUseTheModelSignRule) {
  const Road road = load("straight_circle_r60_bank5.yaml");
  EXPECT_NEAR(road.surface(150.0).bank_rad, -5.0 * kDeg, 1e-15);  // left side low in a left bend
  EXPECT_NEAR(road.surface(90.0).bank_rad, -2.5 * kDeg, 1e-15);   // half way up the ramp
  EXPECT_EQ(road.surface(50.0).bank_rad, 0.0);
  EXPECT_NEAR(load("straight_circle_r60_bank10.yaml").surface(150.0).bank_rad, -10.0 * kDeg, 1e-15);
  EXPECT_NEAR(load("straight_circle_r60_adverse_bank3.yaml").surface(150.0).bank_rad, 3.0 * kDeg,
              1e-15);
}

TEST(RoadYaml, WetPatchCoversItsRangeOnly) {
  const Road road = load("straight_circle_r60_wet_patch.yaml");
  EXPECT_DOUBLE_EQ(road.surface(149.99).mu_y, 0.8);
  EXPECT_DOUBLE_EQ(road.surface(150.0).mu_y, 0.3);
  EXPECT_DOUBLE_EQ(road.surface(179.99).mu_x, 0.3);
  EXPECT_DOUBLE_EQ(road.surface(180.0).mu_x, 0.8);
}

TEST(RoadYaml, MountainPassNeverPassesNearItself) {
  const Road road = load("mountain_pass.yaml");
  EXPECT_GT(road.length_m(), 2000.0);
  double min_gap = 1e9;
  for (double a = 0.0; a < road.length_m(); a += 2.0) {
    const CurvePoint p = road.reference(a);
    for (double b = a + 150.0; b < road.length_m(); b += 2.0) {
      const CurvePoint q = road.reference(b);
      min_gap = std::min(min_gap, std::hypot(p.x_m - q.x_m, p.y_m - q.y_m));
    }
  }
  EXPECT_GT(min_gap, 50.0);
  // First straight climbs at 3 deg, hairpin radius 20 m with 30 km/h.
  EXPECT_NEAR(road.surface(75.0).grade_rad, 3.0 * kDeg, 1e-15);
  EXPECT_NEAR(road.surface(150.0).elevation_m, 150.0 * std::tan(3.0 * kDeg), 1e-9);
  double tightest = 0.0;
  for (double s = 0.0; s < road.length_m(); s += 0.5) {
    tightest = std::max(tightest, std::abs(road.reference(s).curvature_1pm));
  }
  EXPECT_NEAR(tightest, 1.0 / 20.0, 1e-12);
}

TEST(RoadYaml, ArcByAngleAndByLengthAgree) {
  const Road by_angle = parse_road_yaml(
      "name: a\nsegments:\n  - {type: arc, radius_m: 50, direction: right, angle_deg: 90}\n",
      "a.yaml");
  const Road by_length = parse_road_yaml(
      "name: b\nsegments:\n  - {type: arc, curvature_1pm: -0.02, length_m: 78.53981633974483}\n",
      "b.yaml");
  EXPECT_NEAR(by_angle.length_m(), by_length.length_m(), 1e-12);
  const CurvePoint end = by_angle.reference(by_angle.length_m());
  EXPECT_NEAR(end.x_m, 50.0, 1e-9);
  EXPECT_NEAR(end.y_m, -50.0, 1e-9);
  EXPECT_NEAR(end.heading_rad, -kPi / 2, 1e-12);
}

TEST(RoadYaml, LaneOffsetAndStartPoseApply) {
  const Road road = parse_road_yaml(
      "name: lane\nstart: {x_m: 10, y_m: 5, heading_deg: 90}\ndefaults: {lane_offset_m: -1.75}\n"
      "segments:\n  - {type: line, length_m: 20}\n",
      "lane.yaml");
  const CurvePoint p = road.lane(10.0);
  EXPECT_NEAR(p.x_m, 11.75, 1e-12);  // heading +y, right is +x
  EXPECT_NEAR(p.y_m, 15.0, 1e-12);
}

}  // namespace
}  // namespace leanguard::road
