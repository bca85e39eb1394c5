#pragma once
// The road_map node's own keys of its --config file, and the map they name. Read before any
// DDS entity exists, so a bad file or road ends the process with exit code 2 and a located
// message ("file:line:col: key: what is wrong") before anything has started.
//
//   road_file: ../roads/mountain_pass.yaml  # LeanGuard YAML or OpenDRIVE (.xodr); relative to
//                                           # this file's folder, or absolute
//   road_ids: ["1", "2"]                    # OpenDRIVE only: road id(s) in driving order
//   lane_id: -1                             # OpenDRIVE only: driving lane (!= 0)
//   route: ../routes/x.yaml                 # OpenDRIVE only, instead of road_ids and lane_id:
//                                           # a route file (components/road/route.hpp), or the
//                                           # route inline: route: {start: {road: "2"}, ...}
//   horizon_ds_m: 1.0                       # horizon grid spacing
//   horizon_length_m: 300.0                 # horizon length; floor(length / ds) + 1 samples
//                                           # must fit the IDL bound HORIZON_MAX_SAMPLES
//   max_vehicles, vehicle_idle_expiry_s     # the vehicle table (tracking::VehicleTableConfig)

#include <cstddef>
#include <memory>
#include <string>

#include "components/common/config/yaml_reader.hpp"
#include "components/common/tracking/vehicle_table_config.hpp"
#include "components/road/horizon.hpp"
#include "components/road/opendrive.hpp"
#include "components/road/road.hpp"

namespace leanguard::road_map {

struct RoadMapNodeConfig {
  std::string road_file;  // resolved path, empty when neither config nor flag names one
  std::string route_file;  // resolved path, empty for none
  road::OpenDriveSelection selection;
  road::HorizonConfig horizon;
  tracking::VehicleTableConfig vehicles;
};

// Reads the node keys from `map` (the common keys are read by the caller). `road_override`
// (the --road flag, relative to the working directory) replaces road_file, `route_override`
// (--route) the route. `max_samples` is the wire bound. Throws config::ConfigError located at
// the offending key, or in the route file.
RoadMapNodeConfig read_road_map_config(config::YamlMap& map, const std::string& road_override,
                                       std::size_t max_samples,
                                       const std::string& route_override = "");

// Defaults (no config file): only the flags' road and route, default horizon.
RoadMapNodeConfig default_road_map_config(const std::string& road_override, std::size_t max_samples,
                                          const std::string& route_override = "");

// Loads the configured road. Throws config::ConfigError (file, line, element) for a bad or
// missing road, or when no road was configured.
std::shared_ptr<const road::Road> load_configured_road(const RoadMapNodeConfig& config);

}  // namespace leanguard::road_map
