#pragma once
// The keys every node's config file may carry beside its own (health_period_s, naming), with
// their bounds in one place: dds::run_node reads them before the node's own keys, and the
// in-process batch (harness/batch), which reads the very same files, reads them alike.

#include "components/common/config/vehicle_slice.hpp"
#include "components/common/config/yaml_reader.hpp"

namespace leanguard::config {

struct CommonNodeConfig {
  double health_period_s = 0.5;  // ComponentHealth period [s], in [0.05, 60]
  // Topic and type names on the wire: "leanguard" or "ros2" (dds::Naming); --naming overrides.
  std::string naming = "leanguard";
  // The vehicles this process serves, as a slice ("1-100,200"; every vehicle when absent):
  // its per-vehicle readers take only those (docs/system.md, "Sharding by vehicle").
  // --serve-vehicles overrides.
  VehicleSlice serve_vehicles;
};

// Reads the common keys of `map`; throws ConfigError located at an offending key.
CommonNodeConfig read_common_node_keys(YamlMap& map);

}  // namespace leanguard::config
