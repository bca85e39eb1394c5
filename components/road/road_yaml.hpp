#pragma once
// LeanGuard's own road format (config/roads/*.yaml, described in docs/road.md): a start pose
// and a list of line / arc / clothoid segments, each with optional bank, grade, width,
// adhesion and speed limit, plus adhesion patches over s ranges. Every problem is a located
// config::ConfigError ("file:line:col: key: what is wrong"); unknown keys are rejected.

#include <string>

#include "components/common/config/yaml_reader.hpp"
#include "components/road/road.hpp"

namespace leanguard::road {

Road load_road_yaml(const std::string& path);
Road parse_road_yaml(const std::string& text, const std::string& file_name);
// The road described by an already-open mapping (a road embedded in another file).
Road read_road_yaml(config::YamlMap& doc);

}  // namespace leanguard::road
