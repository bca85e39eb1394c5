#pragma once
// Vehicle parameter files (config/vehicles/*.yaml). Every key is required (products of inertia
// excepted), unknown keys are rejected and every value is checked against the rules of
// find_parameter_problems. Failures are config::ConfigError "file:line:col: key: reason".

#include <string>

#include "components/vehicle/vehicle_parameters.hpp"

namespace leanguard::model {

VehicleParameters load_vehicle_parameters(const std::string& path);

// Parses text as if it were the named file.
VehicleParameters parse_vehicle_parameters(const std::string& text, const std::string& file_name);

}  // namespace leanguard::model
