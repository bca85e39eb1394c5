// Routes through OpenDRIVE networks: the shipped routes (config/routes over config/maps) checked
// against the files' own records (each geometry's x, y, hdg and curvature where the route
// places it, the driven way round), joints continuous, bank and grade following the driving
// direction, the lane centre against its positions, map matching round trips across junctions
// and on roads driven against s, and the choices at junctions.
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>
#include <sstream>

#include "components/road/horizon.hpp"
#include "components/road/map_matcher.hpp"
#include "components/road/opendrive.hpp"
#include "components/road/route.hpp"
#include "lane_check.hpp"
#include "test_support.hpp"

namespace leanguard::road {
namespace {

using testing::check_lane_against_positions;
using testing::config_error_of;
using testing::source_path;
using tinyxml2::XMLElement;

constexpr double kPi = std::numbers::pi;

struct ShippedRoute {
  std::string route;
  std::string map;
};

// Every shipped route, with the map it runs on. Together they drive every multi-road sample
// map, each through a junction where the map has one.
const std::vector<ShippedRoute>& shipped_routes() {
  static const std::vector<ShippedRoute> routes = {
      {"fabriksgatan_turn", "fabriksgatan"},
      {"connected_junctions_ramp", "connected_junctions_simple"},
      {"multi_intersections_straightest", "multi_intersections"},
      {"consecutive_roads", "consecutive_roads"},
      {"opposite_lane_road", "oppositeLaneRoad"},
      {"straight_opposite", "straight_2x100m_opposite"},
  };
  return routes;
}

std::string map_path(const std::string& map) {
  return source_path("config/maps/" + map + ".xodr");
}

Road load_route(const std::string& map, const Route& route) {
  OpenDriveSelection selection;
  selection.route = route;
  return load_opendrive(map, selection);
}

Road load_shipped(const ShippedRoute& r) {
  return load_route(map_path(r.map),
                    load_route_file(source_path("config/routes/" + r.route + ".yaml")));
}

// A route's roads, from its name ("2+16+3(against s)") and the file's planView lengths.
struct Piece {
  const XMLElement* road = nullptr;
  bool against_s = false;
  double start_s = 0.0;
  double length_m = 0.0;
};

std::vector<const XMLElement*> geometries(const XMLElement* road) {
  std::vector<const XMLElement*> out;
  for (const XMLElement* g = road->FirstChildElement("planView")->FirstChildElement("geometry"); g;
       g = g->NextSiblingElement("geometry")) {
    if (g->DoubleAttribute("length") >= 1e-6) out.push_back(g);
  }
  return out;
}

std::vector<Piece> pieces_of(const Road& route, const tinyxml2::XMLDocument& doc) {
  std::vector<Piece> out;
  std::stringstream names(route.name());
  std::string name;
  double s = 0.0;
  while (std::getline(names, name, '+')) {
    Piece piece;
    const std::string suffix = "(against s)";
    piece.against_s = name.size() > suffix.size() &&
                      name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
    const std::string id = piece.against_s ? name.substr(0, name.size() - suffix.size()) : name;
    for (const XMLElement* r = doc.RootElement()->FirstChildElement("road"); r;
         r = r->NextSiblingElement("road")) {
      if (id == r->Attribute("id")) piece.road = r;
    }
    EXPECT_NE(piece.road, nullptr) << "no road " << id;
    if (!piece.road) return out;
    for (const XMLElement* g : geometries(piece.road))
      piece.length_m += g->DoubleAttribute("length");
    piece.start_s = s;
    s += piece.length_m;
    out.push_back(piece);
  }
  EXPECT_NEAR(s, route.length_m(), 1e-6) << route.name();
  return out;
}

// The route's s where the piece's file s (from the road's first geometry) lies.
double route_s(const Piece& piece, double file_s) {
  const double local = file_s - geometries(piece.road).front()->DoubleAttribute("s");
  return piece.start_s + (piece.against_s ? piece.length_m - local : local);
}

// A file cubic list (elevation, superelevation) evaluated as OpenDRIVE defines it.
struct FileCubic {
  double value = 0.0, slope = 0.0;
};
FileCubic file_cubic(const XMLElement* parent, const char* name, double s) {
  FileCubic out;
  for (const XMLElement* e = parent ? parent->FirstChildElement(name) : nullptr; e;
       e = e->NextSiblingElement(name)) {
    const double x = s - e->DoubleAttribute("s");
    if (x < 0.0 && e != parent->FirstChildElement(name)) break;
    const double a = e->DoubleAttribute("a"), b = e->DoubleAttribute("b"),
                 c = e->DoubleAttribute("c"), d = e->DoubleAttribute("d");
    out = {a + x * (b + x * (c + x * d)), b + x * (2.0 * c + 3.0 * d * x)};
  }
  return out;
}

// Positions, headings (turned by pi against s) and curvatures (sign flipped against s) of every
// geometry record where the route places it; bank and grade signs follow the driving direction.
int expect_route_follows_records(const Road& route, const std::string& file) {
  tinyxml2::XMLDocument doc;
  EXPECT_EQ(doc.LoadFile(file.c_str()), tinyxml2::XML_SUCCESS);
  int checked = 0;
  for (const Piece& piece : pieces_of(route, doc)) {
    const double sign = piece.against_s ? -1.0 : 1.0;
    for (const XMLElement* g : geometries(piece.road)) {
      const double s = g->DoubleAttribute("s");
      const double length = g->DoubleAttribute("length");
      const CurvePoint p = route.reference(route_s(piece, s));
      EXPECT_NEAR(p.x_m, g->DoubleAttribute("x"), 1e-3) << route.name() << " record at s=" << s;
      EXPECT_NEAR(p.y_m, g->DoubleAttribute("y"), 1e-3) << route.name() << " record at s=" << s;
      const double heading = g->DoubleAttribute("hdg") + (piece.against_s ? kPi : 0.0);
      EXPECT_NEAR(std::remainder(p.heading_rad - heading, 2.0 * kPi), 0.0, 1e-5)
          << route.name() << " record at s=" << s;
      const CurvePoint mid = route.reference(route_s(piece, s + 0.5 * length));
      if (const XMLElement* arc = g->FirstChildElement("arc")) {
        EXPECT_NEAR(mid.curvature_1pm, sign * arc->DoubleAttribute("curvature"), 1e-12);
      } else if (g->FirstChildElement("line")) {
        EXPECT_NEAR(mid.curvature_1pm, 0.0, 1e-12);
      } else if (const XMLElement* spiral = g->FirstChildElement("spiral")) {
        const double k =
            0.5 * (spiral->DoubleAttribute("curvStart") + spiral->DoubleAttribute("curvEnd"));
        EXPECT_NEAR(mid.curvature_1pm, sign * k, 1e-9);
      }
      const RoadSurface surface = route.surface(route_s(piece, s + 0.5 * length));
      const FileCubic bank = file_cubic(piece.road->FirstChildElement("lateralProfile"),
                                        "superelevation", s + 0.5 * length);
      const FileCubic z = file_cubic(piece.road->FirstChildElement("elevationProfile"), "elevation",
                                     s + 0.5 * length);
      EXPECT_NEAR(surface.bank_rad, sign * bank.value, 1e-12) << route.name();
      EXPECT_NEAR(surface.elevation_m, z.value, 1e-9) << route.name();
      EXPECT_NEAR(surface.grade_rad, std::atan(sign * z.slope), 1e-12) << route.name();
      ++checked;
    }
  }
  return checked;
}

// The driving line has no step at any joint of the route beyond what the loader accepts (5 cm,
// 0.01 rad; straight_2x100m_opposite's second road starts 9 mm off): the lane centre where one
// road ends is where the next begins, with the same heading.
double expect_joints_continuous(const Road& route) {
  double worst_m = 0.0;
  for (std::size_t k = 1; k < route.segments().size(); ++k) {
    const double s = route.segment_start_s(k);
    const CurvePoint before = route.lane(s - 1e-9);
    const CurvePoint after = route.lane(s);
    const double gap = std::hypot(after.x_m - before.x_m, after.y_m - before.y_m);
    EXPECT_LT(gap, 0.05) << route.name() << " joint at s=" << s;
    EXPECT_LT(std::abs(std::remainder(after.heading_rad - before.heading_rad, 2.0 * kPi)), 0.01)
        << route.name() << " joint at s=" << s;
    worst_m = std::max(worst_m, gap);
  }
  return worst_m;
}

TEST(Routes, EveryShippedRouteFollowsItsFileRecords) {
  int records = 0;
  for (const auto& shipped : shipped_routes()) {
    SCOPED_TRACE(shipped.route);
    const Road route = load_shipped(shipped);
    records += expect_route_follows_records(route, map_path(shipped.map));
    const double worst = expect_joints_continuous(route);
    if (shipped.map != "straight_2x100m_opposite") {
      EXPECT_LT(worst, 1e-3) << route.name();
    }
    EXPECT_GT(check_lane_against_positions(route, 0.9).points, 100);
  }
  EXPECT_GE(records, 50);
}

TEST(Routes, TheShippedRoutesCrossJunctionsAndDriveRoadsAgainstTheirS) {
  int junctions = 0, against = 0;
  for (const auto& shipped : shipped_routes()) {
    tinyxml2::XMLDocument doc;
    ASSERT_EQ(doc.LoadFile(map_path(shipped.map).c_str()), tinyxml2::XML_SUCCESS);
    const Road route = load_shipped(shipped);
    const bool map_has_junction = doc.RootElement()->FirstChildElement("junction") != nullptr;
    bool crossed = false;
    for (const Piece& piece : pieces_of(route, doc)) {
      crossed |= std::string(piece.road->Attribute("junction")) != "-1";
      against += piece.against_s;
    }
    EXPECT_EQ(crossed, map_has_junction) << shipped.route;
    junctions += crossed;
  }
  EXPECT_EQ(junctions, 3);
  EXPECT_GE(against, 8);
}

TEST(Routes, BankAndGradeFollowTheDrivingDirection) {
  // Road 2 of this map is a left bend filed with a favourable -0.1 rad and a 5 % climb; driven
  // against its s it is a right bend, banked into the turn, going down.
  const std::string file =
      source_path("tests/data/opendrive_routes/leanguard_banked_reversed.xodr");
  Route route;
  route.start_road = "1";
  const Road road = load_route(file, route);
  EXPECT_EQ(road.name(), "1+2(against s)");
  EXPECT_GT(expect_route_follows_records(road, file), 1);
  expect_joints_continuous(road);
  const double bend_length = 60.0 * kPi / 2.0;
  EXPECT_NEAR(road.length_m(), 100.0 + bend_length, 1e-9);
  for (double s = 101.0; s < road.length_m(); s += 7.0) {
    const RoadSurface surface = road.surface(s);
    const CurvePoint lane = road.lane(s);
    EXPECT_NEAR(lane.curvature_1pm, -1.0 / (60.0 - 1.75), 1e-12);  // lane 1: the inner lane
    EXPECT_NEAR(surface.bank_rad, 0.1, 1e-15);  // right side low, into the right bend
    EXPECT_NEAR(surface.grade_rad, -std::atan(0.05), 1e-15);
    EXPECT_NEAR(surface.elevation_m, 10.0 - 0.05 * (s - 100.0), 1e-9);
    // Still on the circle of radius 58.25 m around (100, -60).
    EXPECT_NEAR(std::hypot(lane.x_m - 100.0, lane.y_m + 60.0), 60.0 - 1.75, 1e-9);
  }
  EXPECT_GT(check_lane_against_positions(road, 0.7, true).points, 200);
  // What the risk estimator reads: the horizon from s = 50 m carries the bend's signs.
  HorizonConfig config;
  config.ds_m = 1.0;
  config.length_m = 140.0;
  const Horizon horizon = build_horizon(road, 50.0, config);
  int in_bend = 0;
  for (const HorizonSample& h : horizon.samples) {
    if (h.s_m <= 100.5) continue;
    EXPECT_NEAR(h.bank_rad, 0.1, 1e-15) << h.s_m;
    EXPECT_NEAR(h.grade_rad, -std::atan(0.05), 1e-15) << h.s_m;
    EXPECT_LT(h.curvature_1pm, 0.0) << h.s_m;
    ++in_bend;
  }
  EXPECT_GT(in_bend, 80);
}

TEST(Routes, EverySampleMapLoads) {
  // Each multi-road map through its shipped route; each single road as it is; tilted_crest is
  // refused: its elevation cubic climbs at 150 %, beyond the 30 % range (road_limits.hpp).
  int loaded = 0;
  for (const auto& entry : std::filesystem::directory_iterator(source_path("config/maps"))) {
    if (entry.path().extension() != ".xodr") continue;
    const std::string map = entry.path().stem().string();
    SCOPED_TRACE(map);
    tinyxml2::XMLDocument doc;
    ASSERT_EQ(doc.LoadFile(entry.path().c_str()), tinyxml2::XML_SUCCESS);
    int roads = 0;
    for (const XMLElement* r = doc.RootElement()->FirstChildElement("road"); r;
         r = r->NextSiblingElement("road")) {
      ++roads;
    }
    LoadWarnings warnings;
    if (map == "tilted_crest") {
      const auto e = config_error_of([&] { load_opendrive(entry.path().string(), {}, &warnings); });
      EXPECT_NE(e.reason().find("grade 150 %"), std::string::npos) << e.what();
      continue;
    }
    if (roads == 1) {
      EXPECT_GT(load_opendrive(entry.path().string(), {}, &warnings).length_m(), 0.0);
    } else {
      const auto it = std::find_if(shipped_routes().begin(), shipped_routes().end(),
                                   [&](const ShippedRoute& r) { return r.map == map; });
      ASSERT_NE(it, shipped_routes().end()) << "a network needs a route in config/routes";
      EXPECT_GT(load_shipped(*it).length_m(), 0.0);
    }
    ++loaded;
  }
  EXPECT_EQ(loaded, 12);
}

// A world pose at offset d from the lane centre (along the reference line's normal).
Pose2 place(const Road& road, double s, double d) {
  const CurvePoint p = road.reference(s);
  const double t = road.surface(s).lane_offset_m + d;
  return {p.x_m - t * std::sin(p.heading_rad), p.y_m + t * std::cos(p.heading_rad),
          road.lane(s).heading_rad + 0.05};
}

TEST(Routes, MapMatchingRoundTripsAcrossJunctionsAndAgainstS) {
  for (const auto& shipped : shipped_routes()) {
    SCOPED_TRACE(shipped.route);
    const auto road = std::make_shared<const Road>(load_shipped(shipped));
    std::vector<double> stations;
    for (std::size_t k = 0; k < road->segments().size(); ++k) {
      const double start = road->segment_start_s(k);
      const double length = road->segments()[k].length_m();
      stations.push_back(start + 0.5 * length);
      for (const double d : {0.0, 0.3, 2.0, 4.9}) {
        if (k > 0 && d > 0.0) stations.push_back(start - d);
        if (d < length) stations.push_back(start + d);
      }
    }
    std::sort(stations.begin(), stations.end());
    // A point placed exactly at a joint belongs to either side, which differ by the file's own
    // step there (9 mm in straight_2x100m_opposite, well under 1 mm elsewhere).
    const auto lateral_tolerance = [&](double s) {
      for (std::size_t k = 1; k < road->segments().size(); ++k) {
        const double joint = road->segment_start_s(k);
        if (std::abs(s - joint) > 1e-3) continue;
        const CurvePoint a = road->lane(joint - 1e-9), b = road->lane(joint);
        return 1e-3 + std::hypot(a.x_m - b.x_m, a.y_m - b.y_m);
      }
      return 1e-3;
    };
    for (const double d : {-1.0, 0.0, 1.0}) {
      MapMatcher tracker(road);
      for (const double s : stations) {
        const MatchResult r = tracker.update(place(*road, s, d));
        ASSERT_EQ(r.status, MatchStatus::kOnMap) << "s=" << s << " d=" << d;
        EXPECT_NEAR(r.s_m, s, 1e-3) << "s=" << s << " d=" << d;
        EXPECT_NEAR(r.lateral_offset_m, d, lateral_tolerance(s)) << "s=" << s << " d=" << d;
        // Against the lane where it matched: across a joint the file's own kink (at most
        // 1e-4 rad here) separates the two sides.
        const Pose2 pose = place(*road, s, d);
        EXPECT_NEAR(r.heading_error_rad,
                    std::remainder(pose.heading_rad - road->lane(r.s_m).heading_rad, 2.0 * kPi),
                    1e-9)
            << "s=" << s;
        EXPECT_NEAR(r.heading_error_rad, 0.05, 2e-4) << "s=" << s;
      }
    }
  }
}

TEST(Routes, StraightestTakesTheConnectionThatTurnsLeast) {
  // Junction 4 of fabriksgatan: from road 2's lane -1, connecting roads 14, 15 and 16.
  const auto turn = [](const Road& road, const std::string& connecting) {
    tinyxml2::XMLDocument doc;
    EXPECT_EQ(doc.LoadFile(map_path("fabriksgatan").c_str()), tinyxml2::XML_SUCCESS);
    for (const Piece& piece : pieces_of(road, doc)) {
      if (connecting != piece.road->Attribute("id")) continue;
      const double in = road.lane(piece.start_s).heading_rad;
      const double out = road.lane(piece.start_s + piece.length_m - 1e-9).heading_rad;
      return std::abs(std::remainder(out - in, 2.0 * kPi));
    }
    ADD_FAILURE() << "route " << road.name() << " does not pass road " << connecting;
    return 0.0;
  };
  Route route;
  route.start_road = "2";
  route.at_junctions = JunctionChoice::kStraightest;
  const Road straightest = load_route(map_path("fabriksgatan"), route);
  EXPECT_EQ(straightest.name().rfind("2+14+", 0), 0u) << straightest.name();
  const double least = turn(straightest, "14");
  for (const std::string connecting : {"15", "16"}) {
    Route through;
    through.start_road = "2";
    through.through = {connecting};
    const Road other = load_route(map_path("fabriksgatan"), through);
    EXPECT_GT(turn(other, connecting), least + 0.5) << connecting;
  }
}

TEST(Routes, ToRoadFollowsTheShortestPath) {
  Route route;
  route.start_road = "2";
  route.to_road = "1";
  route.at_junctions = JunctionChoice::kShortestPath;
  // The file's only connection from road 2 to road 1 is connecting road 15.
  EXPECT_EQ(load_route(map_path("fabriksgatan"), route).name(), "2+15+1");

  Route shortest;
  shortest.start_road = "196";
  shortest.to_road = "263";
  shortest.at_junctions = JunctionChoice::kShortestPath;
  Route straightest;
  straightest.start_road = "196";
  straightest.at_junctions = JunctionChoice::kStraightest;
  const Road a = load_route(map_path("multi_intersections"), shortest);
  const Road b = load_route(map_path("multi_intersections"), straightest);
  ASSERT_EQ(b.name().substr(b.name().size() - 4), "+263");  // the straightest ends on 263 too
  EXPECT_EQ(a.name().substr(a.name().size() - 4), "+263");
  EXPECT_LT(a.length_m(), b.length_m());
}

TEST(Routes, LanesDrivenByTheTrafficRule) {
  // e6mini-lht is e6mini for left-hand traffic: there lane 1 is driven with s.
  for (const auto& [map, lane, against] :
       {std::tuple{"e6mini", -1, false}, std::tuple{"e6mini", 1, true},
        std::tuple{"e6mini-lht", 1, false}, std::tuple{"e6mini-lht", -1, true}}) {
    Route route;
    route.start_road = "0";
    route.start_lane = lane;
    const Road road = load_route(map_path(map), route);
    EXPECT_EQ(road.name(), against ? "0(against s)" : "0") << map << " lane " << lane;
    // The driven lane is on the driver's side of the traffic rule.
    const bool lht = std::string(map) == "e6mini-lht";
    EXPECT_EQ(road.surface(100.0).lane_offset_m > 0.0, lht) << map << " lane " << lane;
  }
}

std::string two_sections(const std::string& extra_link) {
  // Section 1: lane -1 (3.5 m). Section 2 from s = 50: a new lane -1 opening from zero width
  // to 3 m over 50 m, and lane -2 (3.5 m), which continues section 1's lane -1.
  return R"(<OpenDRIVE><header revMajor="1" revMinor="6"/>
<road id="1" length="100"><planView>
<geometry s="0" x="0" y="0" hdg="0" length="100"><line/></geometry></planView>
<lanes>
<laneSection s="0"><right><lane id="-1"><link><successor id="-2"/></link>
<width sOffset="0" a="3.5" b="0" c="0" d="0"/></lane></right></laneSection>
<laneSection s="50"><right>
<lane id="-1"><width sOffset="0" a="0" b="0.06" c="0" d="0"/></lane>
<lane id="-2"><link><predecessor id="-1"/>)" +
         extra_link + R"(</link><width sOffset="0" a="3.5" b="0" c="0" d="0"/></lane>
</right></laneSection></lanes></road></OpenDRIVE>)";
}

TEST(Routes, LaneLinksCarryTheLaneAcrossLaneSections) {
  Route route;
  route.start_road = "1";
  route.start_lane = -1;
  OpenDriveSelection selection;
  selection.route = route;
  LoadWarnings warnings;  // the opening lane is at zero width at s = 50
  const Road road = parse_opendrive(two_sections(""), "sections.xodr", selection, &warnings);
  EXPECT_NEAR(road.surface(25.0).lane_offset_m, -1.75, 1e-12);
  // From s = 50 on, lane -2: outside the opening lane -1 of width 0.06 (s - 50).
  for (const double s : {50.0, 60.0, 99.0})
    EXPECT_NEAR(road.surface(s).lane_offset_m, -(0.06 * (s - 50.0) + 1.75), 1e-12) << s;
  // Against s from lane -2 of the last section: back onto lane -1 of the first.
  selection.route.start_lane = -2;
  selection.route.direction = RouteDirection::kAgainstS;
  const Road back = parse_opendrive(two_sections(""), "sections.xodr", selection, &warnings);
  EXPECT_NEAR(back.surface(1.0).lane_offset_m, 0.06 * 49.0 + 1.75, 1e-12);  // driver's right
  EXPECT_NEAR(back.surface(75.0).lane_offset_m, 1.75, 1e-12);
  // A link to a lane the next section does not have is refused at the link.
  selection.route.start_lane = -1;
  selection.route.direction = RouteDirection::kByTraffic;
  const std::string broken = R"(<OpenDRIVE><header revMajor="1" revMinor="6"/>
<road id="1" length="100"><planView>
<geometry s="0" x="0" y="0" hdg="0" length="100"><line/></geometry></planView>
<lanes>
<laneSection s="0"><right><lane id="-1"><link><successor id="-3"/></link>
<width sOffset="0" a="3.5" b="0" c="0" d="0"/></lane></right></laneSection>
<laneSection s="50"><right><lane id="-1"><width sOffset="0" a="3.5" b="0" c="0" d="0"/></lane>
</right></laneSection></lanes></road></OpenDRIVE>)";
  const auto e = config_error_of([&] { parse_opendrive(broken, "broken.xodr", selection); });
  EXPECT_EQ(e.line(), 5) << e.what();
  EXPECT_NE(e.reason().find("continues as lane -3"), std::string::npos) << e.what();
}

TEST(Routes, APoseStartsTheRouteOnTheLaneItLiesOn) {
  // Poses placed on known routes' lanes: the route from each begins on that road and lane.
  for (const auto& [map, road_id, lane] :
       {std::tuple{"fabriksgatan", "2", -1}, std::tuple{"fabriksgatan", "2", 1},
        std::tuple{"fabriksgatan", "3", -1}, std::tuple{"multi_intersections", "196", -1},
        std::tuple{"e6mini-lht", "0", 1}, std::tuple{"e6mini-lht", "0", -2}}) {
    SCOPED_TRACE(std::string(map) + " road " + road_id + " lane " + std::to_string(lane));
    Route known;
    known.start_road = road_id;
    known.start_lane = lane;
    const Road road = load_route(map_path(map), known);
    const std::string first = road.name().substr(0, road.name().find('+'));
    const double s = 0.3 * std::min(road.length_m(), 60.0);
    const CurvePoint p = road.lane(s);
    Route by_pose;
    by_pose.start_pose = Pose2{p.x_m + 0.2 * std::sin(p.heading_rad),
                               p.y_m - 0.2 * std::cos(p.heading_rad), p.heading_rad + 0.1};
    const Road found = load_route(map_path(map), by_pose);
    EXPECT_EQ(found.name(), road.name());
    EXPECT_NEAR(found.surface(s).lane_offset_m, road.surface(s).lane_offset_m, 1e-12);
  }
  Route nowhere;
  nowhere.start_pose = Pose2{5000.0, 5000.0, 0.0};
  const auto e = config_error_of([&] { load_route(map_path("fabriksgatan"), nowhere); });
  EXPECT_EQ(e.key(), "route.start") << e.what();
}

TEST(Routes, RoutesThatCannotBeDrivenAreLocated) {
  const std::string fabriksgatan = map_path("fabriksgatan");
  Route through;
  through.start_road = "2";
  through.through = {"8"};  // a connecting road from road 0, not from road 2
  auto e = config_error_of([&] { load_route(fabriksgatan, through); });
  EXPECT_EQ(e.key(), "route.through") << e.what();
  EXPECT_NE(e.reason().find("it leads to: 14, 15, 16"), std::string::npos) << e.what();

  Route unreachable;
  unreachable.start_road = "0";  // lane -1 runs out at road 0's end: no link there
  unreachable.to_road = "3";
  unreachable.at_junctions = JunctionChoice::kShortestPath;
  e = config_error_of([&] { load_route(fabriksgatan, unreachable); });
  EXPECT_EQ(e.key(), "route.to_road") << e.what();
  EXPECT_NE(e.reason().find("cannot be reached"), std::string::npos) << e.what();

  Route unknown;
  unknown.start_road = "99";
  e = config_error_of([&] { load_route(fabriksgatan, unknown); });
  EXPECT_EQ(e.key(), "route.start.road") << e.what();
  EXPECT_NE(e.reason().find("no road with id '99'"), std::string::npos) << e.what();

  Route no_lane;
  no_lane.start_road = "2";
  no_lane.start_lane = -5;
  e = config_error_of([&] { load_route(fabriksgatan, no_lane); });
  EXPECT_EQ(e.key(), "road[2]/lanes/laneSection") << e.what();
  EXPECT_NE(e.reason().find("no lane with id -5"), std::string::npos) << e.what();
}

TEST(Routes, RouteFilesAreCheckedWhereTheyAreWrong) {
  const struct {
    const char* text;
    int line;
    const char* key;
    const char* reason;
  } cases[] = {
      {"start: {road: \"1\", lane: 0}\n", 1, "start.lane", "centre lane"},
      {"start: {road: \"1\"}\nthrough: [\"5\"]\nto_road: \"3\"\n", 3, "to_road", "not both"},
      {"start: {road: \"1\"}\nat_junctions: left\n", 2, "at_junctions", "straightest"},
      {"start: {road: \"1\", direction: backwards}\n", 1, "start.direction", "against_s"},
      {"start: {road: \"1\"}\nmax_length_m: -5\n", 2, "max_length_m", ""},
      {"start: {road: \"1\"}\nvia: [\"5\"]\n", 2, "via", ""},
      {"through: [\"5\"]\n", 1, "start", "missing"},
      {"start: {road: \"1\", x_m: 3, y_m: 4, heading_deg: 0}\n", 1, "start.road", "not both"},
      {"start: {x_m: 3, y_m: 4}\n", 1, "start.heading_deg", "missing"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.text);
    const auto e = config_error_of([&] {
      config::YamlMap map = config::YamlMap::load_string(c.text, "route.yaml");
      read_route(map);
    });
    EXPECT_EQ(e.file(), "route.yaml");
    EXPECT_EQ(e.line(), c.line) << e.what();
    EXPECT_NE(e.key().find(c.key), std::string::npos) << e.what();
    EXPECT_NE(e.reason().find(c.reason), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace leanguard::road
