#pragma once
// The vehicle-table keys every vehicle-serving node's config carries (road_map, risk_estimator,
// warning_arbiter), with their bounds in one place.
//   max_vehicles: 1024          # [1, 1024]: tracks kept; 1024 is the QoS profiles' max_instances
//   vehicle_idle_expiry_s: 5.0  # (0, 3600]: a vehicle silent this long is forgotten

#include <cstddef>

#include "components/common/config/yaml_reader.hpp"

namespace leanguard::tracking {

// The QoS profiles' max_instances (config/dds/leanguard_profiles.xml): a DDS reader or writer
// holds no more vehicles than this, so no table may either.
inline constexpr std::size_t kMaxInstances = 1024;

struct VehicleTableConfig {
  std::size_t max_vehicles = kMaxInstances;
  double idle_expiry_s = 5.0;
};

// Throws std::invalid_argument naming the value outside its bounds.
void validate(const VehicleTableConfig& config);

// Reads the keys above from `map`; throws config::ConfigError located at an offending key.
VehicleTableConfig read_vehicle_table_keys(config::YamlMap& map);

}  // namespace leanguard::tracking
