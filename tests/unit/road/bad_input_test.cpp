// The bad-input corpus (tests/data/bad_roads): every malformed file gives a ConfigError that
// names the file, the line and the key or element at fault. Expected lines are counted by
// hand in the corpus files.
#include <gtest/gtest.h>

#include <filesystem>

#include "components/road/opendrive.hpp"
#include "components/road/road_yaml.hpp"
#include "test_support.hpp"

namespace leanguard::road {
namespace {

using testing::config_error_of;
using testing::source_path;

struct BadFile {
  std::string file;
  int line;
  std::string key;     // substring the error's key must contain
  std::string reason;  // substring of the reason
};

void expect_located(const config::ConfigError& e, const std::string& path, const BadFile& bad) {
  EXPECT_EQ(e.file(), path);
  EXPECT_EQ(e.line(), bad.line) << e.what();
  EXPECT_NE(e.key().find(bad.key), std::string::npos) << e.what();
  EXPECT_NE(e.reason().find(bad.reason), std::string::npos) << e.what();
  const std::string what = e.what();
  EXPECT_EQ(what.rfind(path + ":" + std::to_string(bad.line), 0), 0u) << what;
}

TEST(BadInput, MalformedYamlRoadsAreLocated) {
  const std::vector<BadFile> corpus = {
      {"syntax_error.yaml", 4, "", "YAML syntax error"},
      {"misspelt_required_key.yaml", 3, "segments[0].length_m", "required key is missing"},
      {"unknown_key.yaml", 5, "segments[0].bank_dg", "unknown key"},
      {"negative_length.yaml", 4, "segments[1].length_m", "outside"},
      {"unknown_geometry.yaml", 4, "segments[1].type", "'spiral' is not one of"},
      {"missing_length.yaml", 3, "segments[0].length_m", "required key is missing"},
      {"arc_without_direction.yaml", 4, "segments[1].direction", "required with radius_m"},
      {"radius_and_curvature.yaml", 4, "segments[0].radius_m", "not both"},
      {"mu_out_of_range.yaml", 4, "defaults.mu_y", "outside"},
      {"patch_beyond_end.yaml", 5, "adhesion_patches[0].s_end_m", "beyond the road's end"},
      {"bank_out_of_range.yaml", 5, "segments[1].bank_deg", "outside"},
      {"empty_segments.yaml", 2, "segments", "at least one segment"},
      {"missing_name.yaml", 1, "name", "required key is missing"},
      {"direction_with_curvature.yaml", 3, "segments[0].direction", "goes with a radius"},
      {"lane_offset_beyond_radius.yaml", 5, "segments[1]", "centre of curvature"},
      {"top_level_list.yaml", 1, "", "must be a mapping"},
      {"length_not_a_number.yaml", 3, "segments[0].length_m", "expected a number"},
      {"heading_in_radians.yaml", 2, "start.heading_rad", "unknown key"},
      {"grade_too_steep.yaml", 4, "segments[1].grade_deg", "outside [-16.6992, 16.6992]"},
      {"length_too_long.yaml", 3, "segments[0].length_m", "outside (0, 100000]"},
      {"road_too_long.yaml", 4, "segments[1]", "longer than the 100000 m a road may be"},
      // The arc's length is its angle over a radius no single bound refuses.
      {"arc_angle_too_long.yaml", 4, "segments[1]", "longer than the 100000 m a road may be"},
  };
  std::size_t files = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(source_path("tests/data/bad_roads/yaml"))) {
    files += entry.path().extension() == ".yaml";
  }
  EXPECT_EQ(files, corpus.size()) << "every corpus file has an expectation";
  EXPECT_GE(corpus.size(), 10u);
  for (const auto& bad : corpus) {
    SCOPED_TRACE(bad.file);
    const std::string path = source_path("tests/data/bad_roads/yaml/" + bad.file);
    expect_located(config_error_of([&] { load_road_yaml(path); }), path, bad);
  }
}

struct BadXodr {
  BadFile expect;
  std::vector<std::string> road_ids;
};

TEST(BadInput, MalformedOpenDriveIsLocated) {
  const std::vector<BadXodr> corpus = {
      // tinyxml2 reports a mismatched end tag (line 8) at the element it fails to close.
      {{"broken_xml.xodr", 6, "", "broken XML: an element is closed by the wrong end tag"}, {}},
      {{"unknown_geometry.xodr", 7, "geometry/clothoid", "unknown geometry <clothoid>"}, {}},
      {{"negative_length.xodr", 6, "geometry@length", "must be > 0"}, {}},
      {{"missing_hdg.xodr", 6, "geometry@hdg", "missing attribute 'hdg'"}, {}},
      {{"missing_arc_curvature.xodr", 7, "arc@curvature", "missing attribute"}, {}},
      {{"spiral_missing_curv_end.xodr", 7, "spiral@curvEnd", "missing attribute"}, {}},
      {{"bad_number.xodr", 6, "geometry@x", "expected a finite number, found 'abc'"}, {}},
      {{"wrong_root.xodr", 2, "OpenROAD", "root element must be <OpenDRIVE>"}, {}},
      {{"unsupported_version.xodr", 3, "header@revMinor", "1.3 is not supported"}, {}},
      // A revision beyond int's range (found by the opendrive fuzz target) is named as written.
      {{"huge_revision.xodr", 3, "header@revMinor", "is not supported (1.4 to 1.8)"}, {}},
      {{"missing_lane.xodr", 11, "laneSection", "no lane with id -1"}, {}},
      {{"missing_width.xodr", 13, "lane[-1]", "no <width>"}, {}},
      {{"bad_prange.xodr", 7, "paramPoly3@pRange", "'meters'"}, {}},
      {{"friction_out_of_range.xodr", 14, "material@friction", "(0, 2]"}, {}},
      {{"geometry_gap.xodr", 9, "planView/geometry", "away from where the previous"}, {}},
      {{"s_not_continuing.xodr", 9, "geometry@s", "does not continue"}, {}},
      {{"no_plan_view.xodr", 4, "road[1]", "missing element <planView>"}, {}},
      {{"unknown_road_id.xodr", 2, "road_id", "no road with id '7'"}, {"7"}},
      {{"unlinked_chain.xodr", 4, "road[1]/link", "not linked to road 2"}, {"1", "2"}},
      {{"duplicate_road_id.xodr", 18, "road@id", "duplicate road id '1'"}, {}},
      // Values out of their physical range (road_limits.hpp), each at its record.
      {{"bank_cubic_runaway.xodr", 11, "lateralProfile/superelevation", "outside [-60, 60] deg"},
       {}},
      {{"bank_too_steep.xodr", 12, "lateralProfile/superelevation", "bank 63.0"}, {}},
      {{"grade_too_steep.xodr", 11, "elevationProfile/elevation", "grade 35 %"}, {}},
      {{"road_length_nan.xodr", 4, "road[1]@length", "finite number, found 'nan'"}, {}},
      {{"width_nan.xodr", 14, "lane[-1]/width@a", "finite number, found 'nan'"}, {}},
      {{"width_subnormal.xodr", 14, "lane[-1]/width@a", "subnormal"}, {}},
      {{"width_soffset_huge_negative.xodr", 14, "width@sOffset", "must lie in [0, 100000]"}, {}},
      {{"width_coefficient_huge.xodr", 14, "lane[-1]/width", "lane width inf m"}, {}},
      {{"width_negative.xodr", 14, "lane[-1]/width", "lane width -6.5 m at s=100 m"}, {}},
      {{"lane_closed_throughout.xodr", 13, "lane[-1]/width", "zero width over its whole"}, {}},
      {{"road_1e8_m.xodr", 6, "geometry@length", "longer than the 100000 m"}, {}},
      {{"road_1e12_m.xodr", 6, "geometry@length", "longer than the 100000 m"}, {}},
      {{"speed_too_high.xodr", 11, "type/speed@max", "found 900 km/h"}, {}},
      {{"arc_too_tight.xodr", 7, "arc@curvature", "must lie in [-1, 1]"}, {}},
      {{"empty.xodr", 1, "OpenDRIVE", "the file is empty"}, {}},
      {{"blank.xodr", 1, "OpenDRIVE", "the file is empty"}, {}},
  };
  std::size_t files = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(source_path("tests/data/bad_roads/opendrive"))) {
    files += entry.path().extension() == ".xodr";
  }
  EXPECT_EQ(files, corpus.size()) << "every corpus file has an expectation";
  EXPECT_GE(corpus.size(), 10u);
  for (const auto& bad : corpus) {
    SCOPED_TRACE(bad.expect.file);
    const std::string path = source_path("tests/data/bad_roads/opendrive/" + bad.expect.file);
    expect_located(config_error_of([&] {
                     load_opendrive(path, {bad.road_ids, -1});
                   }),
                   path, bad.expect);
  }
}

TEST(BadInput, RoadsWithMoreGeometriesThanTheBoundAreRefused) {
  // 20001 geometries of 1 m: 20 km, inside the length bound, beyond the segment bound.
  std::string text =
      "<OpenDRIVE>\n<header revMajor=\"1\" revMinor=\"6\"/>\n<road id=\"1\">\n<planView>\n";
  constexpr int kGeometries = 20001;
  for (int k = 0; k < kGeometries; ++k) {
    text += "<geometry s=\"" + std::to_string(k) + "\" x=\"" + std::to_string(k) +
            "\" y=\"0\" hdg=\"0\" length=\"1\"><line/></geometry>\n";
  }
  text += "</planView>\n</road>\n</OpenDRIVE>\n";
  const auto e = config_error_of([&] { parse_opendrive(text, "many.xodr", {}); });
  EXPECT_EQ(e.line(), 4 + kGeometries) << e.what();  // the first geometry beyond the bound
  EXPECT_NE(e.reason().find("more than 20000 geometries"), std::string::npos) << e.what();
}

TEST(BadInput, NonRegularFilesAreRefusedUnread) {
  // A directory and a device that never ends: refused before a byte is parsed.
  for (const std::string& path :
       {source_path("tests/data/bad_roads/opendrive"), std::string("/dev/zero")}) {
    const auto e = config_error_of([&] { load_opendrive(path, {}); });
    EXPECT_EQ(e.file(), path);
    EXPECT_NE(e.reason().find("not a regular file"), std::string::npos) << e.what();
    const auto y = config_error_of([&] { load_road_yaml(path); });
    EXPECT_NE(y.reason().find("not a regular file"), std::string::npos) << y.what();
  }
}

TEST(BadInput, MissingFilesAreConfigErrors) {
  const auto e = config_error_of([] { load_road_yaml("/nonexistent/road.yaml"); });
  EXPECT_EQ(e.file(), "/nonexistent/road.yaml");
  const auto x = config_error_of([] { load_opendrive("/nonexistent/road.xodr", {}); });
  EXPECT_NE(std::string(x.what()).find("cannot open"), std::string::npos);
}

}  // namespace
}  // namespace leanguard::road
