// The node's config keys: paths relative to the config file, the --road override, OpenDRIVE
// selection, the horizon bound, and every mistake located at its key.
#include <gtest/gtest.h>

#include <string>

#include "components/common/config/config_error.hpp"
#include "components/common/config/node_config.hpp"
#include "components/road_map/road_map_config.hpp"

namespace leanguard::road_map {
namespace {

const std::string kSource = LEANGUARD_TEST_SOURCE_DIR;
// Parsed as if it lived in config/nodes/, so relative road paths resolve like the shipped one.
const std::string kConfigName = kSource + "/config/nodes/test_road_map.yaml";

RoadMapNodeConfig read(const std::string& text, const std::string& road_override = "") {
  auto map = config::YamlMap::load_string(text, kConfigName);
  auto out = read_road_map_config(map, road_override, 1024);
  map.finish();
  return out;
}

config::ConfigError error_of(const std::string& text, const std::string& road_override = "") {
  try {
    read(text, road_override);
  } catch (const config::ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return config::ConfigError("", 0, 0, "", "");
}

TEST(RoadMapConfig, ShippedConfigLoadsItsRoad) {
  auto map = config::YamlMap::load_file(kSource + "/config/nodes/road_map.yaml");
  (void)config::read_common_node_keys(map);  // the common keys, read by run_node
  const auto config = read_road_map_config(map, "", 1024);
  map.finish();
  EXPECT_EQ(config.road_file, kSource + "/config/roads/mountain_pass.yaml");
  EXPECT_EQ(config.horizon.ds_m, 1.0);
  EXPECT_EQ(config.horizon.length_m, 300.0);
  EXPECT_EQ(config.horizon.max_samples, 1024u);
  EXPECT_EQ(config.vehicles.max_vehicles, 1024u);
  EXPECT_EQ(config.vehicles.idle_expiry_s, 5.0);
  EXPECT_EQ(
      read("road_file: ../roads/tight_circle_r40.yaml\nmax_vehicles: 3\n").vehicles.max_vehicles,
      3u);
  const auto road = load_configured_road(config);
  EXPECT_EQ(road->name(), "mountain_pass");
}

TEST(RoadMapConfig, RelativeAbsoluteAndOverride) {
  EXPECT_EQ(read("road_file: ../roads/tight_circle_r40.yaml\n").road_file,
            kSource + "/config/roads/tight_circle_r40.yaml");
  const std::string absolute = kSource + "/config/roads/clothoid_entry_r60.yaml";
  EXPECT_EQ(read("road_file: " + absolute + "\n").road_file, absolute);
  // --road wins, and then road_file may even be absent.
  EXPECT_EQ(read("road_file: ../roads/tight_circle_r40.yaml\n", "x.xodr").road_file, "x.xodr");
  EXPECT_EQ(read("horizon_ds_m: 0.5\n", "x.yaml").horizon.ds_m, 0.5);
}

TEST(RoadMapConfig, OpenDriveSelection) {
  const auto config = read(
      "road_file: ../../tests/data/opendrive/leanguard_chain.xodr\nroad_ids: [\"1\", 2]\n"
      "lane_id: 1\n");
  ASSERT_EQ(config.selection.road_ids.size(), 2u);
  EXPECT_EQ(config.selection.road_ids[0], "1");
  EXPECT_EQ(config.selection.road_ids[1], "2");
  EXPECT_EQ(config.selection.lane_id, 1);
}

TEST(RoadMapConfig, RouteFileRelativeToTheConfig) {
  const auto config =
      read("road_file: ../maps/fabriksgatan.xodr\nroute: ../routes/fabriksgatan_turn.yaml\n");
  EXPECT_EQ(config.route_file, kSource + "/config/routes/fabriksgatan_turn.yaml");
  const auto road = load_configured_road(config);
  EXPECT_EQ(road->name(), "2+16+3(against s)");
  // --route replaces it (relative to the working directory, as --road).
  config::YamlMap map =
      config::YamlMap::load_string("road_file: ../maps/fabriksgatan.xodr\n", kConfigName);
  const auto flagged = read_road_map_config(map, "", 1024, "elsewhere.yaml");
  EXPECT_EQ(flagged.route_file, "elsewhere.yaml");
  // Inline, the same route.
  const auto inline_config = read(
      "road_file: ../maps/fabriksgatan.xodr\nroute:\n  start: {road: \"2\", lane: -1}\n"
      "  through: [\"16\"]\n");
  EXPECT_TRUE(inline_config.route_file.empty());
  EXPECT_EQ(load_configured_road(inline_config)->name(), "2+16+3(against s)");
}

TEST(RoadMapConfig, MistakesAreLocatedAtTheirKey) {
  struct Case {
    std::string text;
    int line;
    std::string key;
  };
  const Case cases[] = {
      {"road_file: ../roads/tight_circle_r40.yaml\nhorizon_lenght_m: 100\n", 2, "horizon_lenght_m"},
      {"horizon_ds_m: 1.0\n", 0, "road_file"},
      {"road_file: ../roads/no_such_road.yaml\n", 1, "road_file"},
      {"road_file: ../roads/tight_circle_r40.yaml\nhorizon_length_m: 1024\n", 2,
       "horizon_length_m"},
      {"road_file: ../roads/tight_circle_r40.yaml\nhorizon_ds_m: 0.1\nhorizon_length_m: 200\n", 3,
       "horizon_length_m"},
      {"road_file: ../roads/tight_circle_r40.yaml\nhorizon_ds_m: 0\n", 2, "horizon_ds_m"},
      {"road_file: ../roads/tight_circle_r40.yaml\nhorizon_length_m: -5\n", 2, "horizon_length_m"},
      {"road_file: ../roads/tight_circle_r40.yaml\nroad_ids: [\"1\"]\n", 2, "road_ids"},
      {"road_file: ../roads/tight_circle_r40.yaml\nlane_id: -1\n", 2, "lane_id"},
      {"road_file: ../../tests/data/opendrive/curves.xodr\nlane_id: 0\n", 2, "lane_id"},
      {"road_file: ../../tests/data/opendrive/curves.xodr\nroad_ids: 1\n", 2, "road_ids"},
      {"road_file: [a, b]\n", 1, "road_file"},
      {"road_file: ../roads/tight_circle_r40.yaml\nmax_vehicles: 0\n", 2, "max_vehicles"},
      {"road_file: ../roads/tight_circle_r40.yaml\nmax_vehicles: 1025\n", 2, "max_vehicles"},
      {"road_file: ../roads/tight_circle_r40.yaml\nvehicle_idle_expiry_s: 0\n", 2,
       "vehicle_idle_expiry_s"},
      {"road_file: ../roads/tight_circle_r40.yaml\nroute: ../routes/fabriksgatan_turn.yaml\n", 2,
       "route"},
      {"road_file: ../maps/fabriksgatan.xodr\nroute: ../routes/none.yaml\n", 2, "route"},
      {"road_file: ../maps/fabriksgatan.xodr\nroute:\n  start: {road: \"2\", lane: 0}\n", 3,
       "route.start.lane"},
      {"road_file: ../roads/tight_circle_r40.yaml\nroute: {start: {road: \"2\"}}\n", 2, "route"},
      {"road_file: ../maps/fabriksgatan.xodr\nroute: ../routes/fabriksgatan_turn.yaml\n"
       "road_ids: [\"2\"]\n",
       3, "road_ids"},
      {"road_file: ../maps/fabriksgatan.xodr\nroute: ../routes/fabriksgatan_turn.yaml\n"
       "lane_id: -1\n",
       3, "lane_id"},
  };
  for (const Case& c : cases) {
    const config::ConfigError e = error_of(c.text);
    EXPECT_EQ(e.file(), kConfigName) << c.text;
    if (c.line) {
      EXPECT_EQ(e.line(), c.line) << c.text << e.what();
    }
    EXPECT_EQ(e.key(), c.key) << c.text << e.what();
  }
}

TEST(RoadMapConfig, RoadErrorsNameTheRoadFile) {
  for (const std::string& file : {kSource + "/tests/data/bad_roads/yaml/negative_length.yaml",
                                  kSource + "/tests/data/bad_roads/opendrive/broken_xml.xodr",
                                  kSource + "/config/roads/nope.yaml"}) {
    try {
      load_configured_road(default_road_map_config(file, 1024));
      ADD_FAILURE() << "no error for " << file;
    } catch (const config::ConfigError& e) {
      EXPECT_EQ(e.file(), file) << e.what();
    }
  }
  EXPECT_THROW(load_configured_road(default_road_map_config("", 1024)), config::ConfigError);
}

}  // namespace
}  // namespace leanguard::road_map
