#pragma once
// A route through an OpenDRIVE road network: where it starts and how it chooses where the
// network branches. The loader (opendrive.hpp) turns it into one continuous driving line with
// its own s: roads driven with or against their s, lanes followed through their links across
// lane sections, roads and junctions.
//
// In a route file or a `route:` section (docs/road.md, "Routes"):
//   start: {road: "1", lane: -1, direction: by_traffic}   # direction: by_traffic | with_s |
//   against_s # or start: {x_m: 12.0, y_m: -3.5, heading_deg: 90}   # the lane that pose is on
//   through: ["5"]             # roads to take where the route branches, in order
//   at_junctions: end          # past the listed roads: end | straightest
//   to_road: "3"               # instead of through: the shortest path to this road, ending with it
//   max_length_m: 5000         # the route ends once it is this long

#include <optional>
#include <string>
#include <vector>

#include "components/common/config/yaml_reader.hpp"
#include "components/road/pose.hpp"

namespace leanguard::road {

// How the start lane is driven. by_traffic: the lanes on the traffic side (right lanes under the
// road's rule="RHT", the default; left lanes under "LHT") with s, the others against it.
enum class RouteDirection { kByTraffic, kWithS, kAgainstS };

// Where the network branches and `through` names no road: end the route there, take the
// connection that turns least, or follow the shortest path to `to_road`.
enum class JunctionChoice { kEnd, kStraightest, kShortestPath };

struct Route {
  std::string start_road;  // empty: no route (unless start_pose)
  int start_lane = -1;
  // Instead of start_road and start_lane: the road and lane this pose lies on, driven the way
  // it heads (the lane nearest the pose among those within 60 deg of its heading).
  std::optional<Pose2> start_pose;
  RouteDirection direction = RouteDirection::kByTraffic;
  std::vector<std::string> through;
  JunctionChoice at_junctions = JunctionChoice::kEnd;
  std::string to_road;        // kShortestPath only
  double max_length_m = 0.0;  // 0: the road length bound (road_limits.hpp)
  // A chain of roads (road_ids): every road is listed, each must be the next one, and the
  // route ends with the last.
  bool every_road_listed = false;
  // Where a route file gave the start, through and to_road (read_route): a route the map
  // cannot drive is reported there. Empty for a route built in code: then at the map.
  std::optional<config::ConfigError> start_at, through_at, to_road_at;
};

// The route in an open mapping; throws config::ConfigError at the key.
Route read_route(config::YamlMap& map);
// A route file (its top level is the mapping above).
Route load_route_file(const std::string& path);

}  // namespace leanguard::road
