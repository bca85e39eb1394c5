#include "components/road_map/road_map_config.hpp"

#include <filesystem>
#include <stdexcept>

#include "components/road/road_file.hpp"
#include "components/road/route.hpp"

namespace leanguard::road_map {
namespace {

bool is_opendrive(const std::string& path) {
  return std::filesystem::path(path).extension() == ".xodr";
}

}  // namespace

RoadMapNodeConfig default_road_map_config(const std::string& road_override, std::size_t max_samples,
                                          const std::string& route_override) {
  RoadMapNodeConfig config;
  config.road_file = road_override;
  config.route_file = route_override;
  config.horizon.max_samples = max_samples;
  return config;
}

RoadMapNodeConfig read_road_map_config(config::YamlMap& map, const std::string& road_override,
                                       std::size_t max_samples, const std::string& route_override) {
  RoadMapNodeConfig config = default_road_map_config(road_override, max_samples, route_override);

  const std::string road_file = map.optional_string("road_file", "");
  if (road_override.empty()) {
    if (road_file.empty()) map.fail_at("road_file", "required key is missing (or give --road)");
    config.road_file = map.resolve_file("road_file", road_file);
  }
  // A route inline (a mapping) or in a file of its own; --route replaces either.
  bool inline_route = false;
  std::string route_file;
  if (map.is_mapping("route")) {
    config::YamlMap route = map.required_map("route");
    const road::Route read = road::read_route(route);
    if (route_override.empty()) {
      config.selection.route = read;
      inline_route = true;
    }
  } else {
    route_file = map.optional_string("route", "");
  }
  if (route_override.empty() && !route_file.empty())
    config.route_file = map.resolve_file("route", route_file);

  config.selection.road_ids = map.optional_string_list("road_ids");
  const bool lane_given = map.has("lane_id");
  config.selection.lane_id = static_cast<int>(map.optional_int("lane_id", -1, -100, 100));
  if (config.selection.lane_id == 0)
    map.fail_at("lane_id", "lane 0 is the centre lane, which is never driven");
  if (!is_opendrive(config.road_file)) {
    // A selection that cannot apply is a mistake in the file, not something to ignore.
    if (!config.selection.road_ids.empty())
      map.fail_at("road_ids", "applies to OpenDRIVE (.xodr) roads only, not " + config.road_file);
    if (lane_given)
      map.fail_at("lane_id", "applies to OpenDRIVE (.xodr) roads only, not " + config.road_file);
    if (!config.route_file.empty() || inline_route)
      map.fail_at("route", "applies to OpenDRIVE (.xodr) roads only, not " + config.road_file);
  }
  if (!config.route_file.empty() || inline_route) {
    // A route names its own start road and lane.
    if (!config.selection.road_ids.empty())
      map.fail_at("road_ids", "give either a route or road_ids, not both");
    if (lane_given)
      map.fail_at("lane_id", "give either a route or lane_id (the route's start lane)");
  }

  config.horizon.ds_m =
      map.optional_double("horizon_ds_m", config.horizon.ds_m, config::Bounds::closed(0.01, 100.0));
  config.horizon.length_m =
      map.optional_double("horizon_length_m", config.horizon.length_m, config::Bounds::positive());
  config.horizon.reach_reaction_time_s =
      map.optional_double("horizon_reach_reaction_time_s", config.horizon.reach_reaction_time_s,
                          config::Bounds::closed(0.0, 30.0));
  config.horizon.reach_deceleration_mps2 =
      map.optional_double("horizon_reach_deceleration_mps2", config.horizon.reach_deceleration_mps2,
                          config::Bounds::closed(0.0, 15.0));
  try {
    road::validate(config.horizon);
  } catch (const std::invalid_argument& e) {
    map.fail_at("horizon_length_m", e.what());
  }
  config.vehicles = tracking::read_vehicle_table_keys(map);
  return config;
}

std::shared_ptr<const road::Road> load_configured_road(const RoadMapNodeConfig& config) {
  if (config.road_file.empty()) {
    throw config::ConfigError("", 0, 0, "road_file",
                              "no road: give --road FILE or road_file in --config");
  }
  road::OpenDriveSelection selection = config.selection;
  if (!config.route_file.empty()) {
    if (std::filesystem::path(config.road_file).extension() != ".xodr") {
      throw config::ConfigError(
          config.route_file, 0, 0, "route",
          "a route applies to OpenDRIVE (.xodr) roads only, not " + config.road_file);
    }
    selection.route = road::load_route_file(config.route_file);
  }
  return std::make_shared<const road::Road>(road::load_road_file(config.road_file, selection));
}

}  // namespace leanguard::road_map
