// OpenDRIVE import. Each file is its own oracle: the test reads the file's records with
// tinyxml2 itself and checks that the library's reference line reaches record k+1's stated
// x, y, hdg at the end of record k, and that superelevation, elevation and friction land in
// the horizon exactly where the file's own polynomials and records put them.
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "components/road/horizon.hpp"
#include "components/road/opendrive.hpp"
#include "test_support.hpp"

namespace leanguard::road {
namespace {

using testing::config_error_of;
using testing::source_path;
using tinyxml2::XMLElement;

std::string data(const std::string& name) {
  return source_path("tests/data/opendrive/" + name);
}

int lane_for(const std::string& file) {
  return file.find("lanes") != std::string::npos ? -2 : -1;
}

struct Record {
  double s, a, b, c, d;
};

// The file's cubic records of one kind (elevation, superelevation), straight from the XML.
std::vector<Record> cubic_records(const XMLElement* parent, const char* name) {
  std::vector<Record> out;
  for (const XMLElement* e = parent ? parent->FirstChildElement(name) : nullptr; e;
       e = e->NextSiblingElement(name)) {
    out.push_back({e->DoubleAttribute("s"), e->DoubleAttribute("a"), e->DoubleAttribute("b"),
                   e->DoubleAttribute("c"), e->DoubleAttribute("d")});
  }
  return out;
}

const Record* active(const std::vector<Record>& records, double s) {
  const Record* r = nullptr;
  for (const auto& candidate : records) {
    if (candidate.s <= s) r = &candidate;
  }
  return r ? r : (records.empty() ? nullptr : &records.front());
}

double cubic_value(const Record& r, double s) {
  const double x = s - r.s;
  return r.a + r.b * x + r.c * x * x + r.d * x * x * x;
}
double cubic_slope(const Record& r, double s) {
  const double x = s - r.s;
  return r.b + 2.0 * r.c * x + 3.0 * r.d * x * x;
}

std::vector<std::string> xodr_files() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(data(""))) {
    if (entry.path().extension() == ".xodr") files.push_back(entry.path().filename().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

Horizon whole_road(const Road& road) {
  HorizonConfig config;
  config.ds_m = 1.0;
  config.length_m = std::ceil(road.length_m());
  config.max_samples = static_cast<std::size_t>(config.length_m) + 1;
  return build_horizon(road, 0.0, config);
}

TEST(OpenDrive, EveryFileIsItsOwnGeometryOracle) {
  const auto files = xodr_files();
  ASSERT_GE(files.size(), 14u);
  int checked_joints = 0;
  for (const auto& file : files) {
    SCOPED_TRACE(file);
    tinyxml2::XMLDocument doc;
    ASSERT_EQ(doc.LoadFile(data(file).c_str()), tinyxml2::XML_SUCCESS);
    for (const XMLElement* r = doc.RootElement()->FirstChildElement("road"); r;
         r = r->NextSiblingElement("road")) {
      const std::string id = r->Attribute("id");
      const Road road = load_opendrive(data(file), {{id}, lane_for(file)});
      std::vector<const XMLElement*> records;
      for (const XMLElement* g = r->FirstChildElement("planView")->FirstChildElement("geometry"); g;
           g = g->NextSiblingElement("geometry")) {
        records.push_back(g);
      }
      ASSERT_EQ(road.segments().size(), records.size());
      const double s0 = records.front()->DoubleAttribute("s");
      for (std::size_t k = 1; k < records.size(); ++k) {
        const XMLElement* next = records[k];
        // The road's s at record k's start, and the end pose of record k-1 reached there.
        EXPECT_NEAR(road.segment_start_s(k), next->DoubleAttribute("s") - s0, 1e-6);
        const Segment& prev = road.segments()[k - 1];
        const CurvePoint end = prev.evaluate(prev.length_m());
        EXPECT_NEAR(end.x_m, next->DoubleAttribute("x"), 1e-3) << "record " << k;
        EXPECT_NEAR(end.y_m, next->DoubleAttribute("y"), 1e-3) << "record " << k;
        EXPECT_NEAR(
            std::remainder(end.heading_rad - next->DoubleAttribute("hdg"), 2.0 * std::numbers::pi),
            0.0, 1e-5)
            << "record " << k;
        ++checked_joints;
      }
    }
  }
  EXPECT_GT(checked_joints, 40);
}

TEST(OpenDrive, SuperelevationAndGradeLandInTheHorizonWhereTheFilePutsThem) {
  for (const std::string file :
       {"straight_500_superelevation_elevation_curve.xodr", "leanguard_superelevation.xodr",
        "leanguard_elevation_speed.xodr"}) {
    SCOPED_TRACE(file);
    tinyxml2::XMLDocument doc;
    ASSERT_EQ(doc.LoadFile(data(file).c_str()), tinyxml2::XML_SUCCESS);
    const XMLElement* r = doc.RootElement()->FirstChildElement("road");
    const auto bank = cubic_records(r->FirstChildElement("lateralProfile"), "superelevation");
    const auto z = cubic_records(r->FirstChildElement("elevationProfile"), "elevation");
    const Road road = load_opendrive(data(file), {});
    const Horizon horizon = whole_road(road);
    ASSERT_GT(horizon.samples.size(), 200u);
    for (const auto& sample : horizon.samples) {
      const Record* b = active(bank, sample.s_m);
      EXPECT_NEAR(sample.bank_rad, b ? cubic_value(*b, sample.s_m) : 0.0, 1e-12)
          << "s=" << sample.s_m;
      const Record* e = active(z, sample.s_m);
      EXPECT_NEAR(sample.grade_rad, e ? std::atan(cubic_slope(*e, sample.s_m)) : 0.0, 1e-12)
          << "s=" << sample.s_m;
    }
  }
  // Design values of leanguard_superelevation.xodr: flat, ramp, -0.1 rad through the arc.
  const Road road = load_opendrive(data("leanguard_superelevation.xodr"), {});
  EXPECT_EQ(road.surface(50.0).bank_rad, 0.0);
  EXPECT_NEAR(road.surface(180.0).bank_rad, -0.1, 1e-15);
  EXPECT_NEAR(road.surface(105.0).bank_rad, -0.05, 1e-12);  // mid-ramp of a symmetric cubic
}

TEST(OpenDrive, FrictionLandsInTheHorizonWhereTheFilePutsIt) {
  for (const std::string file : {"straight_road.xodr", "leanguard_friction.xodr"}) {
    SCOPED_TRACE(file);
    tinyxml2::XMLDocument doc;
    ASSERT_EQ(doc.LoadFile(data(file).c_str()), tinyxml2::XML_SUCCESS);
    // (s, friction) of lane -1 across all lane sections, read here from the file.
    std::vector<std::pair<double, double>> materials;
    const XMLElement* lanes =
        doc.RootElement()->FirstChildElement("road")->FirstChildElement("lanes");
    for (const XMLElement* sec = lanes->FirstChildElement("laneSection"); sec;
         sec = sec->NextSiblingElement("laneSection")) {
      for (const XMLElement* lane = sec->FirstChildElement("right")->FirstChildElement("lane");
           lane; lane = lane->NextSiblingElement("lane")) {
        if (lane->IntAttribute("id") != -1) continue;
        for (const XMLElement* m = lane->FirstChildElement("material"); m;
             m = m->NextSiblingElement("material")) {
          materials.emplace_back(sec->DoubleAttribute("s") + m->DoubleAttribute("sOffset"),
                                 m->DoubleAttribute("friction"));
        }
      }
    }
    ASSERT_FALSE(materials.empty());
    const Horizon horizon = whole_road(load_opendrive(data(file), {}));
    for (const auto& sample : horizon.samples) {
      double expected = materials.front().second;
      for (const auto& [s, mu] : materials) {
        if (s <= sample.s_m) expected = mu;
      }
      EXPECT_EQ(sample.mu_x, expected) << "s=" << sample.s_m;
      EXPECT_EQ(sample.mu_y, expected) << "s=" << sample.s_m;
    }
  }
  // Design values: dry, the wet patch from 80 m to 120 m, then the second section's 0.6.
  const Road road = load_opendrive(data("leanguard_friction.xodr"), {});
  EXPECT_EQ(road.surface(79.9).mu_y, 0.9);
  EXPECT_EQ(road.surface(80.0).mu_y, 0.35);
  EXPECT_EQ(road.surface(119.9).mu_y, 0.35);
  EXPECT_EQ(road.surface(120.0).mu_y, 0.9);
  EXPECT_EQ(road.surface(250.0).mu_y, 0.6);
}

TEST(OpenDrive, LaneOffsetAndWidthFollowLaneOffsetPlusInnerLanes) {
  const Road road = load_opendrive(data("leanguard_lanes.xodr"), {{"1"}, -2});
  // Hand-evaluated from the file: centre of lane -2 = laneOffset - (w(-1) + w(-2) / 2).
  EXPECT_NEAR(road.surface(30.0).lane_offset_m, 0.5 - (3.0 + 0.005 * 30.0 + 3.25 / 2.0), 1e-12);
  const double w2_at_80 = 3.25 + 0.0003 * 400.0 - 2e-6 * 8000.0;
  EXPECT_NEAR(road.surface(80.0).lane_offset_m,
              0.5 - 0.0004 * 900.0 - (3.0 + 0.005 * 80.0 + w2_at_80 / 2.0), 1e-12);
  EXPECT_NEAR(road.surface(80.0).width_m, w2_at_80, 1e-12);
  EXPECT_NEAR(road.surface(120.0).lane_offset_m, 0.5 - 0.0004 * 4900.0 - (3.5 + 3.75 / 2.0), 1e-12);
  EXPECT_NEAR(road.surface(120.0).width_m, 3.75, 1e-12);
  // The lane centre lies at that offset along the reference line's normal.
  const CurvePoint ref = road.reference(120.0);
  const CurvePoint lane = road.lane(120.0);
  const double t = road.surface(120.0).lane_offset_m;
  EXPECT_NEAR(lane.x_m, ref.x_m - t * std::sin(ref.heading_rad), 1e-12);
  EXPECT_NEAR(lane.y_m, ref.y_m + t * std::cos(ref.heading_rad), 1e-12);
}

TEST(OpenDrive, GradeAndSpeedLimitsFromTheFile) {
  const Road road = load_opendrive(data("leanguard_elevation_speed.xodr"), {});
  EXPECT_NEAR(road.surface(50.0).grade_rad, std::atan(0.04), 1e-15);
  EXPECT_NEAR(road.surface(150.0).grade_rad, 0.0, 1e-15);
  EXPECT_NEAR(road.surface(220.0).grade_rad, std::atan(-0.04), 1e-15);
  EXPECT_NEAR(road.surface(220.0).elevation_m, 104.0 - 0.04 * 20.0, 1e-12);
  EXPECT_NEAR(road.surface(50.0).speed_limit_mps, 80.0 / 3.6, 1e-12);
  EXPECT_NEAR(road.surface(150.0).speed_limit_mps, 13.5, 1e-12);
  // jolengatan has a "town" type without speed: the default applies.
  EXPECT_NEAR(load_opendrive(data("jolengatan.xodr"), {}).surface(10.0).speed_limit_mps,
              100.0 / 3.6, 1e-12);
}

TEST(OpenDrive, LinkedRoadsChainEndToEnd) {
  const Road chain = load_opendrive(data("leanguard_chain.xodr"), {{"10", "11", "12"}, -1});
  EXPECT_NEAR(chain.length_m(), 100.0 + 120.0 + 70.0, 1e-9);
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.LoadFile(data("leanguard_chain.xodr").c_str()), tinyxml2::XML_SUCCESS);
  const XMLElement* road11 =
      doc.RootElement()->FirstChildElement("road")->NextSiblingElement("road");
  const XMLElement* first11 = road11->FirstChildElement("planView")->FirstChildElement("geometry");
  // s continues across the joint: s = 100 m is road 11's start as the file places it.
  const CurvePoint joint = chain.segments()[1].evaluate(chain.segments()[1].length_m());
  EXPECT_NEAR(joint.x_m, first11->DoubleAttribute("x"), 1e-3);
  EXPECT_NEAR(joint.y_m, first11->DoubleAttribute("y"), 1e-3);
  EXPECT_NEAR(chain.reference(100.0).x_m, first11->DoubleAttribute("x"), 1e-12);
  EXPECT_NEAR(chain.reference(150.0).curvature_1pm, 1.0 / 50.0, 1e-15);
  EXPECT_NEAR(chain.surface(250.0).lane_offset_m, -1.75, 1e-12);
  // Not in driving order: rejected, naming the road whose link is missing.
  const auto e = config_error_of([] {
    load_opendrive(data("leanguard_chain.xodr"), {{"10", "12"}, -1});
  });
  EXPECT_NE(e.key().find("road[10]/link"), std::string::npos) << e.what();
}

TEST(OpenDrive, LanePositionIsOnTheChosenSide) {
  const Road right = load_opendrive(data("curve_r100.xodr"), {{"0"}, -1});
  EXPECT_NEAR(right.surface(10.0).lane_offset_m, -3.07 / 2.0, 1e-12);
  // In the left arc of radius 100 m the right lane is the outer one.
  EXPECT_NEAR(right.lane(550.0).curvature_1pm, 1.0 / (100.0 + 3.07 / 2.0), 1e-12);
  // Lane 1 under right-hand traffic is driven against s: still the driver's right of the
  // (reversed) reference line, and the inner lane of what is now a right-hand bend.
  const Road left = load_opendrive(data("curve_r100.xodr"), {{"0"}, 1});
  const double length = left.length_m();
  EXPECT_NEAR(left.surface(10.0).lane_offset_m, -3.07 / 2.0, 1e-12);
  EXPECT_NEAR(left.lane(length - 550.0).curvature_1pm, -1.0 / (100.0 - 3.07 / 2.0), 1e-12);
  // Driven with s on request, it is left of the reference line, as the file places it.
  OpenDriveSelection with_s;
  with_s.route.start_road = "0";
  with_s.route.start_lane = 1;
  with_s.route.direction = RouteDirection::kWithS;
  const Road forward = load_opendrive(data("curve_r100.xodr"), with_s);
  EXPECT_NEAR(forward.surface(10.0).lane_offset_m, 3.07 / 2.0, 1e-12);
  EXPECT_NEAR(forward.lane(550.0).curvature_1pm, 1.0 / (100.0 - 3.07 / 2.0), 1e-12);
}

}  // namespace
}  // namespace leanguard::road
