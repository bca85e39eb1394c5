// Irregularities other OpenDRIVE tools accept load with a warning naming file, line and element
// (tests/data/opendrive_irregular, hand-written): each file states its irregularity, and the
// loaded road is checked against what the file means once the irregularity is resolved the
// documented way (the last record at an s wins, zero-length geometries drop out, s continues
// from the previous geometry's end).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "components/road/opendrive.hpp"
#include "test_support.hpp"

namespace leanguard::road {
namespace {

using testing::config_error_of;
using testing::source_path;

std::string data(const std::string& name) {
  return source_path("tests/data/opendrive_irregular/" + name);
}

struct Expected {
  int line;
  std::string key;     // substring of the warning's key
  std::string reason;  // substring of its reason
};

// Loads the file and checks it gave exactly the expected warnings, in file order.
Road load_expecting(const std::string& name, const std::vector<Expected>& expected) {
  LoadWarnings warnings;
  Road road = load_opendrive(data(name), {}, &warnings);
  EXPECT_EQ(warnings.size(), expected.size()) << name;
  for (std::size_t i = 0; i < std::min(warnings.size(), expected.size()); ++i) {
    SCOPED_TRACE(name + " warning " + std::to_string(i));
    EXPECT_EQ(warnings[i].file, data(name));
    EXPECT_EQ(warnings[i].line, expected[i].line) << warnings[i].what();
    EXPECT_NE(warnings[i].key.find(expected[i].key), std::string::npos) << warnings[i].what();
    EXPECT_NE(warnings[i].reason.find(expected[i].reason), std::string::npos) << warnings[i].what();
    EXPECT_EQ(
        warnings[i].what().rfind(data(name) + ":" + std::to_string(expected[i].line) + ": ", 0), 0u)
        << warnings[i].what();
    EXPECT_NE(warnings[i].what().find("warning: "), std::string::npos);
  }
  return road;
}

TEST(Irregular, RecordsAtTheSameSLetTheLastOneWin) {
  const Road road =
      load_expecting("duplicate_records.xodr",
                     {{13, "lateralProfile/superelevation", "replaces the one on line 12"},
                      {20, "lane[-1]/width", "replaces the one on line 19"},
                      {22, "lane[-1]/material", "replaces the one on line 21"}});
  for (double s : {0.0, 77.0, 200.0}) {
    EXPECT_EQ(road.surface(s).bank_rad, -0.1);
    EXPECT_EQ(road.surface(s).width_m, 3.5);
    EXPECT_EQ(road.surface(s).mu_x, 0.9);
    EXPECT_EQ(road.surface(s).lane_offset_m, -1.75);
  }
  // The lane of a left arc of radius 100 m, 1.75 m to its right: a circle of radius 101.75 m.
  EXPECT_NEAR(road.lane(100.0).curvature_1pm, 1.0 / 101.75, 1e-15);
}

TEST(Irregular, ZeroLengthGeometriesDropOut) {
  const Road road = load_expecting("zero_length_geometry.xodr",
                                   {{10, "planView/geometry@length", "zero-length geometry"}});
  ASSERT_EQ(road.segments().size(), 2u);
  EXPECT_EQ(road.length_m(), 100.0);
  for (double s : {0.0, 50.0, 100.0}) {
    EXPECT_NEAR(road.reference(s).x_m, s, 1e-12);
    EXPECT_EQ(road.reference(s).curvature_1pm, 0.0);  // the zero-length arc leaves no trace
  }
}

TEST(Irregular, JointsOffByLessThanTheToleranceAreWarnedAbout) {
  const Road road = load_expecting(
      "joint_off.xodr", {{10, "geometry@s", "0.003 m off"}, {10, "planView/geometry", "0.002 m"}});
  ASSERT_EQ(road.segments().size(), 2u);
  EXPECT_EQ(road.length_m(), 100.0);            // s continues from the first geometry's end
  EXPECT_EQ(road.reference(50.0).x_m, 50.002);  // the second one starts where the file puts it
  EXPECT_NEAR(road.reference(100.0).x_m, 100.002, 1e-12);
}

TEST(Irregular, ALaneMayOpenFromZeroWidth) {
  const Road road =
      load_expecting("lane_opens.xodr", {{15, "lane[-1]/width", "zero width at s=0 m"}});
  EXPECT_EQ(road.surface(0.0).width_m, 0.0);
  EXPECT_NEAR(road.surface(10.0).width_m, 1.0, 1e-15);
  EXPECT_NEAR(road.surface(10.0).lane_offset_m, -0.5, 1e-15);
  EXPECT_EQ(road.surface(60.0).width_m, 3.5);
  // The lane centre drifts right at half the opening rate: heading atan(-0.05).
  EXPECT_NEAR(road.lane(10.0).heading_rad, std::atan(-0.05), 1e-15);
}

std::string text_of(const std::string& name) {
  std::ifstream in(data(name));
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(Irregular, ARefusedFileShowsItsErrorAlone) {
  // The lane opens from zero width (a warning) and then narrows to below zero (an error).
  std::string text = text_of("lane_opens.xodr");
  const std::string wide = "sOffset=\"35\" a=\"3.5\" b=\"0\"";
  text.replace(text.find(wide), wide.size(), "sOffset=\"35\" a=\"3.5\" b=\"-1\"");
  LoadWarnings warnings;
  const auto e = config_error_of([&] { parse_opendrive(text, "narrows.xodr", {}, &warnings); });
  EXPECT_EQ(e.line(), 16) << e.what();
  EXPECT_NE(e.reason().find("lane width -61.5 m at s=100 m"), std::string::npos) << e.what();
  EXPECT_TRUE(warnings.empty());
}

TEST(Irregular, JointsBeyondTheToleranceAreStillRefused) {
  // The corpus's gap of 5 m is refused (tests/data/bad_roads); so is 6 cm, just beyond 5 cm.
  std::string text = text_of("joint_off.xodr");
  const std::string moved = "x=\"50.06\"";
  text.replace(text.find("x=\"50.002\""), std::string("x=\"50.002\"").size(), moved);
  const auto e = config_error_of([&] { parse_opendrive(text, "moved.xodr", {}); });
  EXPECT_EQ(e.line(), 10);
  EXPECT_NE(e.reason().find("away from where the previous geometry ends"), std::string::npos)
      << e.what();
}

}  // namespace
}  // namespace leanguard::road
