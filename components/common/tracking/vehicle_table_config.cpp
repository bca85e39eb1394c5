#include "components/common/tracking/vehicle_table_config.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace leanguard::tracking {

namespace {
constexpr double kMaxIdleExpiry_s = 3600.0;
}  // namespace

void validate(const VehicleTableConfig& config) {
  if (config.max_vehicles < 1 || config.max_vehicles > kMaxInstances) {
    throw std::invalid_argument("max_vehicles must be in [1, " + std::to_string(kMaxInstances) +
                                "], not " + std::to_string(config.max_vehicles));
  }
  if (!(config.idle_expiry_s > 0.0 && config.idle_expiry_s <= kMaxIdleExpiry_s)) {
    throw std::invalid_argument("vehicle_idle_expiry_s must be in (0, 3600], not " +
                                std::to_string(config.idle_expiry_s));
  }
}

VehicleTableConfig read_vehicle_table_keys(config::YamlMap& map) {
  VehicleTableConfig c;
  c.max_vehicles = static_cast<std::size_t>(
      map.optional_int("max_vehicles", static_cast<long long>(c.max_vehicles), 1,
                       static_cast<long long>(kMaxInstances)));
  c.idle_expiry_s = map.optional_double("vehicle_idle_expiry_s", c.idle_expiry_s,
                                        {0.0, kMaxIdleExpiry_s, false, true});
  return c;
}

}  // namespace leanguard::tracking
