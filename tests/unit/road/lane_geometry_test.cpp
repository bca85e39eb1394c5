// The lane centre's heading and curvature against a second derivation: finite differences of
// the lane positions the road computes (lane_check.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "components/road/opendrive.hpp"
#include "components/road/road.hpp"
#include "lane_check.hpp"
#include "test_support.hpp"

namespace leanguard::road {
namespace {

using testing::check_lane_against_positions;
using testing::Checked;

std::string scientific(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2e", value);
  return text;
}

// A cubic lane offset in two pieces whose slope and curvature jump at s = 27.3 m.
RoadProfiles cubic_offset() {
  RoadProfiles p;
  p.lane_offset_m = CubicProfile(std::vector<CubicRecord>{{0.0, -1.8, 0.02, -0.001, 2e-5},
                                                          {27.3, -2.5, -0.03, 0.0015, -1e-5}});
  return p;
}

TEST(LaneGeometry, HeadingAndCurvatureMatchThePositionsOnEverySegmentType) {
  const Pose2 start{12.0, -7.0, 0.3};
  ParamPoly3Geometry normalized;  // |dr/ds| about 1.03: s is not the curve's arc length
  normalized.au = 0.0, normalized.bu = 62.0, normalized.cu = 3.0, normalized.du = -1.0;
  normalized.av = 0.0, normalized.bv = 2.0, normalized.cv = 8.0, normalized.dv = -3.0;
  normalized.normalized = true;
  ParamPoly3Geometry arc_length;  // |dr/ds| from about 0.95 to 0.91
  arc_length.au = 0.0, arc_length.bu = 0.95, arc_length.cu = -0.001, arc_length.du = 1e-6;
  arc_length.av = 0.0, arc_length.bv = 0.1, arc_length.cv = 0.002, arc_length.dv = -2e-5;
  arc_length.normalized = false;
  const std::vector<std::pair<std::string, Geometry>> kinds = {
      {"line", LineGeometry{}},
      {"arc", ArcGeometry{0.02}},
      {"spiral", SpiralGeometry{-0.01, 0.03}},
      {"poly3", Poly3Geometry{0.0, 0.1, 0.004, -4e-5}},
      {"paramPoly3 normalized", normalized},
      {"paramPoly3 arcLength", arc_length},
  };
  for (const auto& [name, geometry] : kinds) {
    SCOPED_TRACE(name);
    const Road road(name, {Segment(start, 60.0, geometry)}, cubic_offset());
    const bool exact_rate = name == "line" || name == "arc" || name == "spiral";
    const Checked c = check_lane_against_positions(road, 0.37, exact_rate);
    EXPECT_GT(c.points, 150);
    RecordProperty(name + "_worst_heading_rad", scientific(c.worst_heading_rad));
    RecordProperty(name + "_worst_curvature_1pm", scientific(c.worst_curvature_1pm));
  }
}

TEST(LaneGeometry, EveryOpenDriveSampleLaneMatchesItsPositions) {
  int roads = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(testing::source_path("tests/data/opendrive"))) {
    if (entry.path().extension() != ".xodr") continue;
    const std::string file = entry.path().filename().string();
    SCOPED_TRACE(file);
    const int lane = file.find("lanes") != std::string::npos ? -2 : -1;
    const std::vector<std::string> ids = file == "leanguard_chain.xodr"
                                             ? std::vector<std::string>{"10", "11", "12"}
                                             : std::vector<std::string>{};
    const Road road = load_opendrive(entry.path().string(), {ids, lane});
    EXPECT_GT(check_lane_against_positions(road, 1.3).points, 5);
    ++roads;
  }
  EXPECT_GE(roads, 14);
}

}  // namespace
}  // namespace leanguard::road
