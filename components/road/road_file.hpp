#pragma once
// One entry point for "the road file the user gave": LeanGuard YAML (.yaml, .yml) or ASAM
// OpenDRIVE (.xodr), chosen by extension. The selection applies to OpenDRIVE only.

#include <string>

#include "components/road/opendrive.hpp"
#include "components/road/road.hpp"

namespace leanguard::road {

// Throws config::ConfigError for an unknown extension or any problem in the file.
// OpenDRIVE warnings as in load_opendrive.
Road load_road_file(const std::string& path, const OpenDriveSelection& selection = {},
                    LoadWarnings* warnings = nullptr);

}  // namespace leanguard::road
