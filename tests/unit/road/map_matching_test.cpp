// Map matching round trips: points placed at a known (s, offset) on every segment type, near
// joints and on a 15 m bend, come back within 1 mm; a hairpin drive never jumps legs.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "components/road/map_matcher.hpp"
#include "components/road/opendrive.hpp"
#include "components/road/road_yaml.hpp"
#include "test_support.hpp"

namespace leanguard::road {
namespace {

using testing::source_path;

constexpr double kPi = std::numbers::pi;

// World pose at reference-line offset t from s, heading along the lane plus an error.
Pose2 place(const Road& road, double s, double t, double heading_error) {
  const CurvePoint p = road.reference(s);
  return {p.x_m - t * std::sin(p.heading_rad), p.y_m + t * std::cos(p.heading_rad),
          road.lane(s).heading_rad + heading_error};
}

// Test positions: each segment's middle and points within 5 m either side of every joint.
std::vector<double> test_stations(const Road& road) {
  std::vector<double> s;
  for (std::size_t k = 0; k < road.segments().size(); ++k) {
    const double start = road.segment_start_s(k);
    const double length = road.segments()[k].length_m();
    s.push_back(start + 0.5 * length);
    for (const double d : {0.0, 0.3, 2.0, 4.9}) {
      if (k > 0 && d > 0.0) s.push_back(start - d);
      if (d < length) s.push_back(start + d);
    }
  }
  std::sort(s.begin(), s.end());
  return s;
}

void expect_round_trip(const std::shared_ptr<const Road>& road,
                       const std::vector<double>& offsets) {
  const auto stations = test_stations(*road);
  for (const double t : offsets) {
    MapMatcher tracker(road);
    for (const double s : stations) {
      const Pose2 pose = place(*road, s, t, 0.05);
      // Fresh matcher: a global search; tracker: the same point after its predecessor.
      for (MapMatcher* m : {&tracker}) {
        const MatchResult r = m->update(pose);
        ASSERT_EQ(r.status, MatchStatus::kOnMap) << road->name() << " s=" << s << " t=" << t;
        EXPECT_NEAR(r.s_m, s, 1e-3) << road->name() << " s=" << s << " t=" << t;
        EXPECT_NEAR(r.reference_offset_m, t, 1e-3) << road->name() << " s=" << s;
        EXPECT_NEAR(r.lateral_offset_m, t - road->surface(s).lane_offset_m, 1e-3);
        EXPECT_NEAR(r.heading_error_rad, 0.05, 1e-6);
      }
      MapMatcher fresh(road);
      const MatchResult g = fresh.update(pose);
      EXPECT_TRUE(g.reacquired);
      EXPECT_NEAR(g.s_m, s, 1e-3) << road->name() << " global s=" << s << " t=" << t;
      EXPECT_NEAR(g.reference_offset_m, t, 1e-3);
    }
  }
}

std::shared_ptr<const Road> xodr(const std::string& name, int lane = -1) {
  return std::make_shared<const Road>(
      load_opendrive(source_path("tests/data/opendrive/" + name), {{}, lane}));
}

TEST(MapMatching, RoundTripOnLinesArcsAndSpirals) {
  expect_round_trip(xodr("leanguard_spirals.xodr"), {-3.0, -1.75, 0.0, 0.8, 2.5});
}

TEST(MapMatching, RoundTripOnPoly3AndParamPoly3) {
  expect_round_trip(xodr("leanguard_poly3.xodr"), {-2.0, 0.0, 1.5});
  expect_round_trip(xodr("leanguard_parampoly3.xodr"), {-2.0, 0.0, 1.5});
  expect_round_trip(xodr("jolengatan.xodr"), {-1.0, 0.5});
}

TEST(MapMatching, RoundTripOnA15mRadiusBend) {
  // Inside and outside of the tight bend, up to 5 m from the reference line.
  expect_round_trip(xodr("leanguard_tight_arc.xodr"), {-5.0, -1.75, 0.0, 3.0, 5.0});
}

TEST(MapMatching, RoundTripOnYamlRoadsWithLaneOffset) {
  auto road = std::make_shared<const Road>(
      parse_road_yaml("name: lane\ndefaults: {lane_offset_m: -1.75}\nsegments:\n"
                      "  - {type: line, length_m: 30}\n"
                      "  - {type: clothoid, length_m: 20, radius_end_m: 15, direction: right}\n"
                      "  - {type: arc, radius_m: 15, direction: right, angle_deg: 60}\n"
                      "  - {type: clothoid, length_m: 20, curvature_end_1pm: 0}\n"
                      "  - {type: line, length_m: 30}\n",
                      "lane.yaml"));
  expect_round_trip(road, {-4.0, -1.75, 0.0, 2.0});
}

Road hairpin() {
  // Two 150 m legs joined by a 5 m radius half circle: the legs run 10 m apart.
  return parse_road_yaml(
      "name: hairpin\nsegments:\n"
      "  - {type: line, length_m: 150}\n"
      "  - {type: arc, radius_m: 5, direction: left, angle_deg: 180}\n"
      "  - {type: line, length_m: 150}\n",
      "hairpin.yaml");
}

TEST(MapMatching, HairpinDriveNeverJumpsLegs) {
  const auto road = std::make_shared<const Road>(hairpin());
  // With and without the heading gate: continuity alone must hold the track.
  MatchConfig no_gate;
  no_gate.max_heading_error_rad = 4.0;
  for (const MatchConfig& config : {MatchConfig{}, no_gate}) {
    for (const double swing : {0.0, 2.0, 4.0}) {
      MapMatcher matcher(road, config);
      double previous = -1.0;
      // 10 m/s at 100 Hz, weaving toward the other leg by up to `swing` metres.
      for (double s = 0.0; s <= road->length_m(); s += 0.1) {
        const double t = swing * std::sin(s / 12.0) * std::sin(s / 12.0);
        const MatchResult r = matcher.update(place(*road, s, t, 0.1 * std::sin(s / 5.0)));
        ASSERT_EQ(r.status, MatchStatus::kOnMap) << "s=" << s;
        ASSERT_NEAR(r.s_m, s, 1e-3) << "s=" << s << " swing=" << swing;
        ASSERT_NEAR(r.lateral_offset_m, t, 1e-3);
        ASSERT_GT(r.s_m, previous);
        ASSERT_TRUE(r.s_m < 1.0 || !r.reacquired);
        previous = r.s_m;
      }
    }
  }
}

TEST(MapMatching, OffMapStatesAreExplicit) {
  const auto road = std::make_shared<const Road>(hairpin());
  MapMatcher matcher(road);
  EXPECT_EQ(matcher.update(place(*road, 20.0, 0.0, 0.0)).status, MatchStatus::kOnMap);
  // Far to the side.
  const MatchResult far = matcher.update(place(*road, 22.0, -30.0, 0.0));
  EXPECT_EQ(far.status, MatchStatus::kOffMap);
  EXPECT_EQ(far.reason, OffMapReason::kTooFarLateral);
  EXPECT_TRUE(std::isfinite(far.s_m) && std::isfinite(far.lateral_offset_m));
  // Non-finite input is refused without disturbing the track.
  const MatchResult nan = matcher.update({std::nan(""), 0.0, 0.0});
  EXPECT_EQ(nan.reason, OffMapReason::kInvalidInput);
  EXPECT_TRUE(std::isfinite(nan.s_m));
  // Behind the start.
  MapMatcher fresh(road);
  const MatchResult before = fresh.update({-10.0, 0.0, 0.0});
  EXPECT_EQ(before.status, MatchStatus::kOffMap);
  EXPECT_EQ(before.reason, OffMapReason::kBeforeStart);
  EXPECT_NEAR(before.s_m, 0.0, 1e-12);
  // Past the end (the second leg runs back along -x at y = 10).
  const MatchResult beyond = fresh.update({-10.0, 10.0, kPi});
  EXPECT_EQ(beyond.reason, OffMapReason::kBeyondEnd);
  EXPECT_NEAR(beyond.s_m, road->length_m(), 1e-12);
  // Heading the wrong way on a plain straight: no candidate.
  MapMatcher wrong_way(std::make_shared<const Road>(
      parse_road_yaml("name: s\nsegments:\n  - {type: line, length_m: 100}\n", "s.yaml")));
  EXPECT_EQ(wrong_way.update({50.0, 0.5, kPi}).reason, OffMapReason::kNoCandidate);
  EXPECT_THROW(MapMatcher(nullptr), std::invalid_argument);
}

TEST(MapMatching, ReacquiresAfterLosingTheTrack) {
  const auto road = std::make_shared<const Road>(hairpin());
  MapMatcher matcher(road);
  matcher.update(place(*road, 10.0, 0.0, 0.0));
  // A jump of 120 m (a gap in the input) is beyond the search window: global search.
  const MatchResult r = matcher.update(place(*road, 130.0, 1.0, 0.0));
  EXPECT_EQ(r.status, MatchStatus::kOnMap);
  EXPECT_TRUE(r.reacquired);
  EXPECT_NEAR(r.s_m, 130.0, 1e-6);
}

}  // namespace
}  // namespace leanguard::road
