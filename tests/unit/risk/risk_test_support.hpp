#pragma once
// Shared helpers of the risk tests: vehicles from config/vehicles and the point-mass variant
// of docs/model.md section 7's oracles.

#include <string>

#include "components/vehicle/vehicle_parameters.hpp"
#include "components/vehicle/vehicle_parameters_yaml.hpp"

namespace risk_test {

constexpr double kG = 9.80665;
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

inline leanguard::model::VehicleParameters vehicle(const std::string& name) {
  return leanguard::model::load_vehicle_parameters(std::string(LEANGUARD_TEST_SOURCE_DIR) +
                                                   "/config/vehicles/" + name + ".yaml");
}

// docs/model.md section 7's oracle vehicle: the paper variant (t = 0, i_w = 0) and, because the
// plant's yaw equation carries the aligning moments -tp Fy (docs/model.md section 3), tp = 0 too:
// with a trail the resultant lateral force acts behind the contacts and the front/rear split
// no longer follows the loads. On a straight (r = 0, no roll rate) inertias do not enter, so
// these are the point masses of the oracle.
inline leanguard::model::VehicleParameters point_mass_vehicle() {
  leanguard::model::VehicleParameters p = vehicle("paper");
  p.front_tyre.pneumatic_trail_m = 0.0;
  p.rear_tyre.pneumatic_trail_m = 0.0;
  return p;
}

}  // namespace risk_test
