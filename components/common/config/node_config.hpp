#pragma once
// The keys every node's config file may carry beside its own (today: health_period_s), with
// their bounds in one place: dds::run_node reads them before the node's own keys, and the
// in-process batch (harness/batch), which reads the very same files, reads them alike.

#include "components/common/config/yaml_reader.hpp"

namespace leanguard::config {

struct CommonNodeConfig {
  double health_period_s = 0.5;  // ComponentHealth period [s], in [0.05, 60]
};

// Reads the common keys of `map`; throws ConfigError located at an offending key.
CommonNodeConfig read_common_node_keys(YamlMap& map);

}  // namespace leanguard::config
