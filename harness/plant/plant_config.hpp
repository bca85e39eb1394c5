#pragma once
// The plant node's own keys of its --config file (config/nodes/plant.yaml) and its flags, and
// the scenario they name. Read before any DDS entity exists: a bad file or scenario ends the
// process with exit code 2 and a located message before anything has started.
//
//   scenario_file: ../scenarios/default.yaml  # relative to this file's folder, or absolute
//   vehicle_id: 1                             # the simulated vehicle (--vehicle-id, repeatable)
//   fleet_file: ../fleets/mixed_traffic.yaml  # instead of the two above: many vehicles, each
//                                             # riding its own scenario (sim/scenario/fleet.hpp)
//   lockstep_timeout_s: 5.0                   # lockstep: longest wait for the warning of a state
//   start_timeout_s: 20.0                     # longest wait for readers / the warning writer
//   state_readers: 1                          # VehicleState readers to wait for before step 0
//   rt_priority: 0                            # realtime: SCHED_FIFO priority, 0 = none
//   lock_memory: false                        # realtime: mlockall(MCL_CURRENT | MCL_FUTURE)

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "components/common/config/yaml_reader.hpp"
#include "sim/scenario/fleet.hpp"

namespace leanguard::plant {

struct PlantNodeConfig {
  std::string scenario_file;  // resolved path; empty when fleet_file is set
  std::string fleet_file;     // resolved path; empty when scenario_file is set
  std::vector<std::uint32_t> vehicle_ids{1};
  double lockstep_timeout_s = 5.0;
  double start_timeout_s = 20.0;
  int state_readers = 1;
  int rt_priority = 0;
  bool lock_memory = false;
};

// The flags, which override the config's keys when given.
class PlantFlags {
 public:
  void add_to(CLI::App& app);
  // Flags over `config` (the config file's values or the defaults). Throws config::ConfigError
  // naming the flag for duplicate vehicle ids, and for --fleet with --scenario or --vehicle-id.
  void apply(PlantNodeConfig& config) const;

  std::string scenario_file;  // relative to the working directory
  std::string fleet_file;     // relative to the working directory

 private:
  std::vector<std::uint32_t> vehicle_ids_;
  double lockstep_timeout_s_ = 0.0;
  double start_timeout_s_ = 0.0;
  int state_readers_ = 0;
  int rt_priority_ = 0;
  bool lock_memory_ = false;
  CLI::Option* vehicle_option_ = nullptr;
  CLI::Option* lockstep_timeout_option_ = nullptr;
  CLI::Option* start_timeout_option_ = nullptr;
  CLI::Option* state_readers_option_ = nullptr;
  CLI::Option* rt_priority_option_ = nullptr;
};

// Reads the node keys from `map` (the common keys are read by the caller), then the flags over
// them. Throws config::ConfigError located at the offending key.
PlantNodeConfig read_plant_config(config::YamlMap& map, const PlantFlags& flags);
// No config file at all: defaults (config/scenarios/default.yaml from `config_dir`) and flags.
PlantNodeConfig default_plant_config(const PlantFlags& flags, const std::string& config_dir);

// Loads (and validates) the configured fleet, or the configured scenario ridden by every
// vehicle id; config::ConfigError for a bad file.
scenario::Fleet load_configured_fleet(const PlantNodeConfig& config);

}  // namespace leanguard::plant
