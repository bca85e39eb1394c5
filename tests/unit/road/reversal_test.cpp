// A road driven against its s (reversed_road) is the same driving line traced backwards: at
// s' = L - s the same lane position, the heading turned by pi, the curvature's sign flipped and
// its rate kept; bank and grade change sign, elevation, width, adhesion and speed limit do not.
// Checked on every geometry kind (the LeanGuard files of tests/data/opendrive, which are their
// own oracles) and against finite differences of the reversed lane's own positions.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "components/road/opendrive.hpp"
#include "components/road/road.hpp"
#include "lane_check.hpp"
#include "test_support.hpp"

namespace leanguard::road {
namespace {

using testing::check_lane_against_positions;
using testing::source_path;

constexpr double kPi = std::numbers::pi;

Road xodr(const std::string& name, int lane = -1) {
  OpenDriveSelection selection;
  selection.route.start_road = name == "leanguard_chain.xodr" ? "10" : "1";
  selection.route.start_lane = lane;
  selection.route.direction = RouteDirection::kWithS;
  if (name == "leanguard_chain.xodr") selection.route.at_junctions = JunctionChoice::kStraightest;
  return load_opendrive(source_path("tests/data/opendrive/" + name), selection);
}

TEST(Reversal, ReversedRoadIsTheSameLineTracedBackwards) {
  for (const auto& [file, lane] : {std::pair{"leanguard_spirals.xodr", -1},
                                   {"leanguard_poly3.xodr", -1},
                                   {"leanguard_parampoly3.xodr", -1},
                                   {"leanguard_superelevation.xodr", -1},
                                   {"leanguard_elevation_speed.xodr", -1},
                                   {"leanguard_lanes.xodr", -2},
                                   {"leanguard_friction.xodr", -1},
                                   {"leanguard_chain.xodr", -1}}) {
    SCOPED_TRACE(file);
    const Road road = xodr(file, lane);
    const Road back = reversed_road(road, road.name() + "(against s)");
    const double length = road.length_m();
    ASSERT_NEAR(back.length_m(), length, 1e-12);
    int points = 0;
    // Off every record's s: there a step profile's value belongs to one side.
    for (double s = 0.113; s < length; s += 0.731) {
      const CurvePoint a = road.lane(s);
      const CurvePoint b = back.lane(length - s);
      EXPECT_NEAR(b.x_m, a.x_m, 1e-9) << s;
      EXPECT_NEAR(b.y_m, a.y_m, 1e-9) << s;
      EXPECT_NEAR(std::remainder(b.heading_rad - a.heading_rad - kPi, 2.0 * kPi), 0.0, 1e-12);
      EXPECT_NEAR(b.curvature_1pm, -a.curvature_1pm, 1e-12) << s;
      EXPECT_NEAR(b.dcurvature_ds_1pm2, a.dcurvature_ds_1pm2, 1e-12) << s;
      const RoadSurface x = road.surface(s);
      const RoadSurface y = back.surface(length - s);
      EXPECT_NEAR(y.bank_rad, -x.bank_rad, 1e-12) << s;
      EXPECT_NEAR(y.grade_rad, -x.grade_rad, 1e-12) << s;
      EXPECT_NEAR(y.elevation_m, x.elevation_m, 1e-9) << s;
      EXPECT_NEAR(y.lane_offset_m, -x.lane_offset_m, 1e-9) << s;
      EXPECT_NEAR(y.width_m, x.width_m, 1e-9) << s;
      EXPECT_EQ(y.mu_x, x.mu_x) << s;
      EXPECT_EQ(y.mu_y, x.mu_y) << s;
      EXPECT_EQ(y.speed_limit_mps, x.speed_limit_mps) << s;
      ++points;
    }
    EXPECT_GT(points, 100);
    // Its heading and curvature are its own positions' (a derivation that knows no reversal).
    EXPECT_GT(check_lane_against_positions(back, 1.3).points, 50);
    // Reversed twice: the road as filed.
    const Road again = reversed_road(back, "again");
    for (double s = 0.0; s <= length; s += 3.7) {
      EXPECT_NEAR(again.lane(s).x_m, road.lane(s).x_m, 1e-9);
      EXPECT_NEAR(again.lane(s).y_m, road.lane(s).y_m, 1e-9);
      EXPECT_NEAR(again.surface(s).bank_rad, road.surface(s).bank_rad, 1e-12);
    }
  }
}

TEST(Reversal, StepsKeepTheirStretches) {
  // A wet patch at [40, 70) on a 100 m road lies at (30, 60] driven backwards.
  StepProfile mu(std::vector<StepRecord>{{0.0, 0.8}, {40.0, 0.3}, {70.0, 0.8}});
  const StepProfile back = mu.reflected(100.0);
  EXPECT_EQ(back.value(10.0), 0.8);
  EXPECT_EQ(back.value(30.5), 0.3);
  EXPECT_EQ(back.value(59.5), 0.3);
  EXPECT_EQ(back.value(60.5), 0.8);
  // A profile whose first record starts after 0 still covers the whole road backwards.
  const StepProfile late = StepProfile(std::vector<StepRecord>{{20.0, 1.1}}).reflected(50.0);
  EXPECT_EQ(late.value(0.0), 1.1);
  EXPECT_EQ(late.value(45.0), 1.1);
}

}  // namespace
}  // namespace leanguard::road
