#include "components/road/route.hpp"

#include <numbers>

#include "components/road/road_limits.hpp"

namespace leanguard::road {

Route read_route(config::YamlMap& map) {
  Route route;
  config::YamlMap start = map.required_map("start");
  route.start_at = start.has("road") ? start.error_at("road", "") : map.error_at("start", "");
  if (start.has("x_m") || start.has("y_m") || start.has("heading_deg")) {
    for (const char* key : {"road", "lane", "direction"}) {
      if (start.has(key))
        start.fail_at(key,
                      "a start is a road and lane, or a pose (x_m, y_m, heading_deg), not both");
    }
    const double xy = kRoadLimits.max_abs_coordinate_m;
    Pose2 pose;
    pose.x_m = start.required_double("x_m", config::Bounds::closed(-xy, xy));
    pose.y_m = start.required_double("y_m", config::Bounds::closed(-xy, xy));
    pose.heading_rad = start.required_double("heading_deg", config::Bounds::closed(-360.0, 360.0)) *
                       std::numbers::pi / 180.0;
    route.start_pose = pose;
  } else {
    route.start_road = start.required_string("road");
    route.start_lane = static_cast<int>(start.optional_int("lane", -1, -100, 100));
    if (route.start_lane == 0)
      start.fail_at("lane", "lane 0 is the centre lane, which is never driven");
    const std::string direction =
        start.optional_choice("direction", "by_traffic", {"by_traffic", "with_s", "against_s"});
    route.direction = direction == "with_s"      ? RouteDirection::kWithS
                      : direction == "against_s" ? RouteDirection::kAgainstS
                                                 : RouteDirection::kByTraffic;
  }
  start.finish();

  route.through = map.optional_string_list("through");
  route.to_road = map.optional_string("to_road", "");
  if (!route.through.empty()) route.through_at = map.error_at("through", "");
  if (!route.to_road.empty()) route.to_road_at = map.error_at("to_road", "");
  const std::string at = map.optional_choice("at_junctions", "end", {"end", "straightest"});
  route.at_junctions = at == "straightest" ? JunctionChoice::kStraightest : JunctionChoice::kEnd;
  if (!route.to_road.empty()) {
    if (!route.through.empty())
      map.fail_at("to_road", "give either to_road (the shortest path) or through, not both");
    if (map.has("at_junctions"))
      map.fail_at("at_junctions", "does not apply with to_road: the shortest path chooses");
    route.at_junctions = JunctionChoice::kShortestPath;
  }
  route.max_length_m =
      map.optional_double("max_length_m", kRoadLimits.max_road_length_m,
                          config::Bounds{1.0, kRoadLimits.max_road_length_m, true, true});
  map.finish();
  return route;
}

Route load_route_file(const std::string& path) {
  config::YamlMap map = config::YamlMap::load_file(path);
  return read_route(map);
}

}  // namespace leanguard::road
