#include "components/common/config/node_config.hpp"

namespace leanguard::config {

CommonNodeConfig read_common_node_keys(YamlMap& map) {
  CommonNodeConfig common;
  common.health_period_s =
      map.optional_double("health_period_s", common.health_period_s, Bounds::closed(0.05, 60.0));
  common.naming = map.optional_choice("naming", common.naming, {"leanguard", "ros2"});
  if (map.has("serve_vehicles")) {
    std::string error;
    const auto slice = VehicleSlice::parse(map.required_string("serve_vehicles"), error);
    if (!slice) map.fail_at("serve_vehicles", error);
    common.serve_vehicles = *slice;
  }
  return common;
}

}  // namespace leanguard::config
