#pragma once
// The arbiter's YAML: the warning thresholds file (config/risk.yaml) and the warning_arbiter
// node's own keys of its --config file (config/nodes/warning_arbiter.yaml). Both are read
// before any DDS entity exists, so a bad file ends the process with exit code 2 and a located
// message ("file:line:col: key: what is wrong") before anything has started.
//
// Thresholds file (every level key required; a missing one is an error, not a default). The
// risk_estimator reads the same file for the envelopes (reaction_time_s, deceleration_mps2,
// hazard_utilization, ellipse_share), so that one file defines each level:
//   low:    {utilization: 0.60, exceedance_time_s: 5.0,
//            reaction_time_s: 3.5, deceleration_mps2: 2.5, hazard_utilization: 0.65}
//   medium: {utilization: 0.75, exceedance_time_s: 3.0,
//            reaction_time_s: 2.5, deceleration_mps2: 3.5, hazard_utilization: 0.85}
//   strong: {utilization: 0.90, exceedance_time_s: 1.5,
//            reaction_time_s: 2.5, deceleration_mps2: 5.0, hazard_utilization: 0.95}
// (the shipped config/risk.yaml; the library's built-in defaults, Thresholds{}, are docs/model.md
// section 9's suggestions: reaction times 2.5 / 1.5 / 1.0 s, STRONG's hazard utilization 1.0)
//   ellipse_share: 0.7               # optional, (0, 1]
//   min_on_time_s: 1.5               # optional, >= 0
//   hold_s: 1.0                      # optional, >= 0
//   longitudinal_lean_max_rad: 0.1   # optional, >= 0
// From low to strong: utilization rises and exceedance time falls; reaction time does not
// rise, deceleration and hazard utilization do not fall (concentric envelopes).
//
// Node config:
//   risk_thresholds_file: ../risk.yaml  # relative to this file's folder, or absolute
//   heartbeat_period_s: 0.1             # < 0.5 s, the "warning.realtime" QoS deadline
//   risk_deadline_s: 0.1                # supervision: assessment age -> UNAVAILABLE
//   state_deadline_s: 0.2               # supervision: source_seq not advancing -> UNAVAILABLE

#include <string>

#include "components/arbiter/arbiter.hpp"
#include "components/common/config/yaml_reader.hpp"

namespace leanguard::arbiter {

// The "warning.realtime" QoS profile's deadline (config/dds/leanguard_profiles.xml): heartbeats must
// come faster, or a healthy arbiter would miss its own deadline.
inline constexpr double kWarningDeadline_s = 0.5;

// Reads a thresholds mapping; throws config::ConfigError located at the offending key. The
// caller calls map.finish().
Thresholds read_thresholds(config::YamlMap& map);
// Loads, reads and finishes a thresholds file.
Thresholds load_thresholds_file(const std::string& path);

// The thresholds file named at `key` of `map`, relative to the file's folder (or absolute).
// Returns the resolved path; throws config::ConfigError at the key when there is no such file.
std::string resolve_thresholds_file(config::YamlMap& map, const char* key);

struct ArbiterNodeConfig {
  std::string thresholds_file;  // resolved path; empty: built-in defaults (docs/model.md)
  ArbiterConfig arbiter;
  double heartbeat_period_s = 0.1;
};

// Reads the node keys from `map` (the common keys are read by the caller) and loads the
// thresholds file it names.
ArbiterNodeConfig read_arbiter_node_config(config::YamlMap& map);

}  // namespace leanguard::arbiter
