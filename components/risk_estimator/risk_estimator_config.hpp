#pragma once
// The risk_estimator node's own keys of its --config file, and the vehicles they name. Read
// before any DDS entity exists, so that a bad file or vehicle ends the process with exit code 2
// and a located message ("file:line:col: key: what is wrong") before anything has started.
//
//   vehicle_file: ../vehicles/sport_tourer.yaml  # relative to this file's folder, or absolute;
//                                                # absent: the shipped sport_tourer
//   vehicle_overrides:                           # optional: other vehicles by vehicle_id
//     - vehicle_id: 7
//       vehicle_file: ../vehicles/scooter.yaml
//   preview_length_m: 150.0         # section 8 window ahead of the vehicle, (0, 1000]
//   utilization_target: 1.0         # safe speed: largest speed with utilization <= this, (0, 10]
//   longitudinal_split: paper       # or brake_distribution (docs/model.md section 7 step 3)
//   front_brake_share: 0.7          # brake_distribution only, [0, 1]
//   join_buffer_size: 8             # unmatched states / positions kept per vehicle, [1, 1024]
//   max_vehicles, vehicle_idle_expiry_s  # the vehicle table (tracking::VehicleTableConfig)
//   risk_thresholds_file: ../risk.yaml  # the warning levels (the arbiter's file): their braking
//                                       # envelopes; absent: the built-in defaults

#include <string>

#include "components/arbiter/arbiter.hpp"
#include "components/common/config/yaml_reader.hpp"
#include "components/risk_estimator/risk_estimator_core.hpp"

namespace leanguard::risk_estimator {

struct RiskEstimatorNodeConfig {
  std::string vehicle_file;     // resolved path of the default vehicle
  std::string thresholds_file;  // resolved path of the warning levels; empty: defaults
  std::map<std::uint32_t, std::string> override_files;
  CoreConfig core;  // vehicles loaded, options set
};

// Reads the node keys from `map` (the common keys are read by the caller) and loads every
// vehicle file. `default_vehicle_file` applies when vehicle_file is absent. Throws
// config::ConfigError located at the offending key (or inside the vehicle file).
// `vehicle_override` (the --vehicle flag, relative to the working directory), when not empty,
// replaces vehicle_file, as road_map's --road replaces its road_file.
RiskEstimatorNodeConfig read_risk_estimator_config(config::YamlMap& map,
                                                   const std::string& default_vehicle_file,
                                                   const std::string& vehicle_override = "");

// The envelopes of the warning levels a thresholds file defines.
risk::AdviceOptions advice_options(const arbiter::Thresholds& thresholds);

// No config file at all: defaults with the given vehicle. Throws config::ConfigError for a bad
// vehicle file.
RiskEstimatorNodeConfig default_risk_estimator_config(const std::string& default_vehicle_file);

}  // namespace leanguard::risk_estimator
