#include "components/risk_estimator/risk_estimator_config.hpp"

#include <filesystem>
#include <limits>
#include <map>
#include <memory>

#include "components/arbiter/arbiter_config.hpp"
#include "components/common/config/config_file.hpp"
#include "components/vehicle/vehicle_parameters_yaml.hpp"

namespace leanguard::risk_estimator {
namespace {

using VehicleCache = std::map<std::string, std::shared_ptr<const risk::RiskVehicle>>;

// A vehicle file named at `key` of `map`: relative to the config file's folder, so that a
// deployment's folder can move as a whole. Problems inside the file are reported by the
// vehicle reader at their own line; a missing file at the key that names it.
std::shared_ptr<const risk::RiskVehicle> load_vehicle_at(config::YamlMap& map,
                                                         const std::string& key,
                                                         const std::string& fallback,
                                                         std::string& resolved,
                                                         VehicleCache& cache) {
  const std::string named = map.optional_string(key, "");
  if (named.empty() && fallback.empty()) map.fail_at(key, "required key is missing");
  if (!named.empty()) {
    resolved = map.resolve_file(key, named);
  } else {
    resolved = std::filesystem::path(fallback).lexically_normal().string();
    if (auto problem = config::config_file_problem(resolved)) {
      throw config::ConfigError(map.file(), map.line(), map.column(), key,
                                "default vehicle file: " + *problem + ": " + resolved);
    }
  }
  if (auto it = cache.find(resolved); it != cache.end()) return it->second;
  auto vehicle =
      std::make_shared<const risk::RiskVehicle>(model::load_vehicle_parameters(resolved));
  if (!vehicle->valid()) map.fail_at(key, resolved + ": " + vehicle->problem());
  cache.emplace(resolved, vehicle);
  return vehicle;
}

risk::EnvelopeLevel envelope_level(const arbiter::LevelThresholds& l) {
  return {l.reaction_time_s, l.deceleration_mps2, l.hazard_utilization};
}

}  // namespace

risk::AdviceOptions advice_options(const arbiter::Thresholds& t) {
  risk::AdviceOptions a;
  a.low = envelope_level(t.low);
  a.medium = envelope_level(t.medium);
  a.strong = envelope_level(t.strong);
  a.ellipse_share = t.ellipse_share;
  return a;
}

RiskEstimatorNodeConfig default_risk_estimator_config(const std::string& default_vehicle_file) {
  config::YamlMap empty = config::YamlMap::load_string("{}", "(defaults)");
  return read_risk_estimator_config(empty, default_vehicle_file);
}

RiskEstimatorNodeConfig read_risk_estimator_config(config::YamlMap& map,
                                                   const std::string& default_vehicle_file,
                                                   const std::string& vehicle_override) {
  RiskEstimatorNodeConfig config;
  CoreConfig& core = config.core;
  VehicleCache cache;
  if (vehicle_override.empty()) {
    core.vehicle =
        load_vehicle_at(map, "vehicle_file", default_vehicle_file, config.vehicle_file, cache);
  } else {
    // The key is still read (and so not an unknown key), but the flag's file applies; a
    // problem inside that file is reported by the vehicle reader at its own line.
    (void)map.optional_string("vehicle_file", "");
    config.vehicle_file = std::filesystem::path(vehicle_override).lexically_normal().string();
    if (!std::filesystem::is_regular_file(config.vehicle_file)) {
      throw config::ConfigError(config.vehicle_file, 0, 0, "--vehicle",
                                "no such file: " + config.vehicle_file);
    }
    auto vehicle = std::make_shared<const risk::RiskVehicle>(
        model::load_vehicle_parameters(config.vehicle_file));
    if (!vehicle->valid()) {
      throw config::ConfigError(config.vehicle_file, 0, 0, "--vehicle", vehicle->problem());
    }
    cache.emplace(config.vehicle_file, vehicle);
    core.vehicle = std::move(vehicle);
  }
  for (config::YamlMap& item : map.optional_map_list("vehicle_overrides")) {
    const auto id = static_cast<std::uint32_t>(
        item.required_int("vehicle_id", 0, std::numeric_limits<std::uint32_t>::max()));
    if (config.override_files.count(id))
      item.fail_at("vehicle_id", "vehicle " + std::to_string(id) + " is overridden twice");
    std::string resolved;
    core.vehicle_overrides[id] = load_vehicle_at(item, "vehicle_file", "", resolved, cache);
    config.override_files[id] = resolved;
    item.finish();
  }

  core.preview_length_m = map.optional_double("preview_length_m", core.preview_length_m,
                                              config::Bounds{0.0, 1000.0, false, true});
  core.options.utilization_target =
      map.optional_double("utilization_target", core.options.utilization_target,
                          config::Bounds{0.0, 10.0, false, true});
  const std::string split =
      map.optional_choice("longitudinal_split", "paper", {"paper", "brake_distribution"});
  core.options.split = split == "paper" ? risk::LongitudinalSplit::kPaper
                                        : risk::LongitudinalSplit::kBrakeDistribution;
  const bool share_given = map.has("front_brake_share");
  core.options.front_brake_share = map.optional_double(
      "front_brake_share", core.options.front_brake_share, config::Bounds::closed(0.0, 1.0));
  // A setting that cannot apply is a mistake in the file, not something to ignore.
  if (share_given && core.options.split == risk::LongitudinalSplit::kPaper)
    map.fail_at("front_brake_share", "applies to longitudinal_split: brake_distribution only");
  core.join_buffer_size = static_cast<std::size_t>(
      map.optional_int("join_buffer_size", static_cast<long long>(core.join_buffer_size), 1, 1024));
  core.vehicles = tracking::read_vehicle_table_keys(map);
  // The warning levels' envelopes come from the arbiter's thresholds file, read by the same
  // loader, so that a level's reaction time and deceleration have one home.
  if (map.has("risk_thresholds_file")) {
    config.thresholds_file = arbiter::resolve_thresholds_file(map, "risk_thresholds_file");
    core.advice = advice_options(arbiter::load_thresholds_file(config.thresholds_file));
  } else {
    core.advice = advice_options(arbiter::Thresholds{});
  }
  return config;
}

}  // namespace leanguard::risk_estimator
