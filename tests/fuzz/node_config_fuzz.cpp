// The nodes' --config files (config/nodes/*.yaml): each input is read by every node's reader
// as run_node() reads it (common keys, the node's keys, finish), plus what the node loads from
// it before starting (road_map's road, the plant's scenario). The file is named as if it lay in
// config/nodes/, so that the shipped relative names resolve.
#include "components/arbiter/arbiter_config.hpp"
#include "components/common/config/node_config.hpp"
#include "components/common/config/yaml_reader.hpp"
#include "components/fields/validation_limits.hpp"
#include "components/risk_estimator/risk_estimator_config.hpp"
#include "components/road_map/road_map_config.hpp"
#include "harness/plant/plant_config.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace {

const std::string kConfigDir = LEANGUARD_FUZZ_CONFIG_DIR;
const std::string kFile = kConfigDir + "/nodes/fuzz_node.yaml";

template <class ReadNodeKeys>
void read_as_node(const std::string& text, ReadNodeKeys&& read_node_keys) {
  leanguard::fuzz::expect_accepted_or_located(text, [&] {
    auto map = leanguard::config::YamlMap::load_string(text, kFile);
    leanguard::config::read_common_node_keys(map);
    read_node_keys(map);
    map.finish();
  });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace lg = leanguard;
  const std::string text = lg::fuzz::text_of(data, size);
  read_as_node(text, [](lg::config::YamlMap& map) {
    const auto config =
        lg::road_map::read_road_map_config(map, "", lg::fields::kLimits.max_horizon_samples);
    if (!config.road_file.empty()) lg::road_map::load_configured_road(config);
  });
  read_as_node(text, [](lg::config::YamlMap& map) {
    lg::risk_estimator::read_risk_estimator_config(map, kConfigDir + "/vehicles/sport_tourer.yaml");
  });
  read_as_node(text, [](lg::config::YamlMap& map) { lg::arbiter::read_arbiter_node_config(map); });
  read_as_node(text, [](lg::config::YamlMap& map) {
    const lg::plant::PlantFlags flags;
    const auto config = lg::plant::read_plant_config(map, flags);
    lg::plant::load_configured_fleet(config);
  });
  return 0;
}
