#include "harness/plant/plant_config.hpp"

#include <filesystem>
#include <set>

#include "components/common/config/config_error.hpp"

namespace leanguard::plant {

void PlantFlags::add_to(CLI::App& app) {
  app.add_option("--scenario", scenario_file,
                 "scenario YAML (config/scenarios/*.yaml); overrides the config's scenario_file")
      ->check(CLI::ExistingFile);
  app.add_option("--fleet", fleet_file,
                 "fleet YAML (config/fleets/*.yaml): many vehicles, each riding its own scenario; "
                 "instead of --scenario and --vehicle-id, overrides the config's")
      ->check(CLI::ExistingFile);
  vehicle_option_ = app.add_option("--vehicle-id", vehicle_ids_,
                                   "simulated vehicle id; repeat for several vehicles riding the "
                                   "same scenario (default 1)");
  lockstep_timeout_option_ =
      app.add_option("--lockstep-timeout", lockstep_timeout_s_,
                     "lockstep: seconds to wait for the warning of each state (default 5)")
          ->check(CLI::Range(0.01, 3600.0));
  start_timeout_option_ =
      app.add_option("--start-timeout", start_timeout_s_,
                     "seconds to wait for readers / the warning writer before step 0 (default 20)")
          ->check(CLI::Range(0.01, 3600.0));
  state_readers_option_ =
      app.add_option("--state-readers", state_readers_,
                     "VehicleState readers to wait for before step 0 (default 1)")
          ->check(CLI::Range(0, 64));
  rt_priority_option_ =
      app.add_option("--rt-priority", rt_priority_,
                     "realtime: SCHED_FIFO priority 1-99 for the loop (0: normal scheduling); "
                     "reported, not fatal, when not permitted")
          ->check(CLI::Range(0, 99));
  app.add_flag("--mlockall", lock_memory_,
               "realtime: lock the process's memory (reported, not fatal, when not permitted)");
}

void PlantFlags::apply(PlantNodeConfig& config) const {
  const bool ids_given = vehicle_option_ && vehicle_option_->count() > 0;
  if (!fleet_file.empty()) {
    if (!scenario_file.empty() || ids_given) {
      throw config::ConfigError("", 0, 0, "--fleet",
                                "a fleet names its vehicles and their scenarios: give it without "
                                "--scenario and --vehicle-id");
    }
    config.fleet_file = std::filesystem::path(fleet_file).lexically_normal().string();
    config.scenario_file.clear();
  }
  if (!scenario_file.empty()) {
    config.scenario_file = std::filesystem::path(scenario_file).lexically_normal().string();
    config.fleet_file.clear();
  }
  if (ids_given) {
    std::set<std::uint32_t> seen;
    for (std::uint32_t id : vehicle_ids_) {
      if (!seen.insert(id).second) {
        throw config::ConfigError("", 0, 0, "--vehicle-id",
                                  "vehicle " + std::to_string(id) + " given twice");
      }
    }
    config.vehicle_ids = vehicle_ids_;
  }
  if (lockstep_timeout_option_ && lockstep_timeout_option_->count() > 0)
    config.lockstep_timeout_s = lockstep_timeout_s_;
  if (start_timeout_option_ && start_timeout_option_->count() > 0)
    config.start_timeout_s = start_timeout_s_;
  if (state_readers_option_ && state_readers_option_->count() > 0)
    config.state_readers = state_readers_;
  if (rt_priority_option_ && rt_priority_option_->count() > 0) config.rt_priority = rt_priority_;
  if (lock_memory_) config.lock_memory = true;
}

PlantNodeConfig read_plant_config(config::YamlMap& map, const PlantFlags& flags) {
  using config::Bounds;
  PlantNodeConfig c;
  const std::string scenario = map.optional_string("scenario_file", "");
  const std::string fleet = map.optional_string("fleet_file", "");
  if (!scenario.empty() && !fleet.empty()) {
    map.fail_at("fleet_file", "give scenario_file or fleet_file, not both");
  }
  if (flags.scenario_file.empty() && flags.fleet_file.empty()) {
    if (scenario.empty() && fleet.empty())
      map.fail_at("scenario_file", "required key is missing (or give --scenario or --fleet)");
    if (!scenario.empty()) c.scenario_file = map.resolve_file("scenario_file", scenario);
    if (!fleet.empty()) c.fleet_file = map.resolve_file("fleet_file", fleet);
  }
  if (!c.fleet_file.empty() && map.has("vehicle_id")) {
    map.fail_at("vehicle_id", "a fleet_file names its own vehicles");
  }
  c.vehicle_ids = {static_cast<std::uint32_t>(map.optional_int("vehicle_id", 1, 0, 4294967295LL))};
  c.lockstep_timeout_s =
      map.optional_double("lockstep_timeout_s", c.lockstep_timeout_s, Bounds::closed(0.01, 3600.0));
  c.start_timeout_s =
      map.optional_double("start_timeout_s", c.start_timeout_s, Bounds::closed(0.01, 3600.0));
  c.state_readers = static_cast<int>(map.optional_int("state_readers", c.state_readers, 0, 64));
  c.rt_priority = static_cast<int>(map.optional_int("rt_priority", c.rt_priority, 0, 99));
  c.lock_memory = map.optional_bool("lock_memory", c.lock_memory);
  flags.apply(c);
  return c;
}

PlantNodeConfig default_plant_config(const PlantFlags& flags, const std::string& config_dir) {
  PlantNodeConfig c;
  c.scenario_file = (std::filesystem::path(config_dir) / "scenarios" / "default.yaml").string();
  flags.apply(c);
  return c;
}

scenario::Fleet load_configured_fleet(const PlantNodeConfig& config) {
  if (!config.fleet_file.empty()) return scenario::load_fleet(config.fleet_file);
  return scenario::uniform_fleet(scenario::load_scenario(config.scenario_file), config.vehicle_ids);
}

}  // namespace leanguard::plant
