// The plant node's config keys and flags: defaults, relative paths, flag precedence, located
// errors (config::ConfigError with file, line and key).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "components/common/config/config_error.hpp"
#include "components/common/config/node_config.hpp"
#include "harness/plant/plant_config.hpp"

namespace leanguard::plant {
namespace {

const std::string kConfig = std::string(LEANGUARD_TEST_SOURCE_DIR) + "/config/";

PlantNodeConfig read(const std::string& text, const std::vector<std::string>& args = {}) {
  CLI::App app;
  PlantFlags flags;
  flags.add_to(app);
  std::vector<std::string> argv_storage = {"plant"};
  argv_storage.insert(argv_storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_storage) argv.push_back(a.data());
  app.parse(static_cast<int>(argv.size()), argv.data());
  auto map = config::YamlMap::load_string(text, kConfig + "nodes/test.yaml");
  PlantNodeConfig c = read_plant_config(map, flags);
  map.finish();
  return c;
}

TEST(PlantConfig, ShippedFileLoadsItsScenario) {
  CLI::App app;
  PlantFlags flags;
  flags.add_to(app);
  auto map = config::YamlMap::load_file(kConfig + "nodes/plant.yaml");
  (void)config::read_common_node_keys(map);
  const PlantNodeConfig c = read_plant_config(map, flags);
  map.finish();
  EXPECT_EQ(c.scenario_file,
            std::filesystem::path(kConfig + "scenarios/default.yaml").lexically_normal().string());
  EXPECT_EQ(c.vehicle_ids, std::vector<std::uint32_t>{1});
  EXPECT_EQ(c.lockstep_timeout_s, 5.0);
  EXPECT_EQ(load_configured_fleet(c).name, "default");
  EXPECT_EQ(load_configured_fleet(c).vehicle_ids(), std::vector<std::uint32_t>{1});
}

TEST(PlantConfig, FleetFromKeyOrFlag) {
  const PlantNodeConfig key = read("fleet_file: ../fleets/mixed_traffic.yaml\n");
  EXPECT_TRUE(key.scenario_file.empty());
  EXPECT_EQ(load_configured_fleet(key).vehicles.size(), 8u);
  const PlantNodeConfig flag = read("scenario_file: ../scenarios/default.yaml\n",
                                    {"--fleet", kConfig + "fleets/mixed_traffic.yaml"});
  EXPECT_TRUE(flag.scenario_file.empty());
  EXPECT_EQ(load_configured_fleet(flag).name, "mixed_traffic");
  // A scenario flag replaces the config's fleet.
  const PlantNodeConfig back = read("fleet_file: ../fleets/mixed_traffic.yaml\n",
                                    {"--scenario", kConfig + "scenarios/too_fast_bend.yaml"});
  EXPECT_TRUE(back.fleet_file.empty());
  EXPECT_EQ(load_configured_fleet(back).name, "too_fast_bend");
}

TEST(PlantConfig, FleetExcludesScenarioAndIds) {
  EXPECT_THROW(read("scenario_file: ../scenarios/default.yaml\nfleet_file: "
                    "../fleets/mixed_traffic.yaml\n"),
               config::ConfigError);
  EXPECT_THROW(read("fleet_file: ../fleets/mixed_traffic.yaml\nvehicle_id: 3\n"),
               config::ConfigError);
  EXPECT_THROW(read("scenario_file: ../scenarios/default.yaml\n",
                    {"--fleet", kConfig + "fleets/mixed_traffic.yaml", "--vehicle-id", "2"}),
               config::ConfigError);
  EXPECT_THROW(read("scenario_file: ../scenarios/default.yaml\n",
                    {"--fleet", kConfig + "fleets/mixed_traffic.yaml", "--scenario",
                     kConfig + "scenarios/default.yaml"}),
               config::ConfigError);
}

TEST(PlantConfig, FlagsOverrideKeys) {
  const PlantNodeConfig c =
      read("scenario_file: ../scenarios/default.yaml\nlockstep_timeout_s: 2\nvehicle_id: 4\n",
           {"--vehicle-id", "7", "--vehicle-id", "9", "--lockstep-timeout", "0.5", "--rt-priority",
            "20", "--mlockall", "--scenario", kConfig + "scenarios/too_fast_bend.yaml"});
  EXPECT_EQ(c.vehicle_ids, (std::vector<std::uint32_t>{7, 9}));
  EXPECT_EQ(c.lockstep_timeout_s, 0.5);
  EXPECT_EQ(c.rt_priority, 20);
  EXPECT_TRUE(c.lock_memory);
  EXPECT_NE(c.scenario_file.find("too_fast_bend"), std::string::npos);
  const PlantNodeConfig keys = read("scenario_file: ../scenarios/default.yaml\nvehicle_id: 4\n");
  EXPECT_EQ(keys.vehicle_ids, std::vector<std::uint32_t>{4});
}

TEST(PlantConfig, LocatedErrors) {
  try {
    read("scenario_file: ../scenarios/default.yaml\nrt_priority: 120\n");
    FAIL() << "no error";
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.key(), "rt_priority");
  }
  try {
    read("scenario_file: nowhere.yaml\n");
    FAIL() << "no error";
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.line(), 1);
    EXPECT_NE(std::string(e.what()).find("no such file"), std::string::npos);
  }
  EXPECT_THROW(read("lockstep_timeout_s: 1\n"), config::ConfigError);  // no scenario at all
  EXPECT_THROW(read("scenario_file: ../scenarios/default.yaml\nlockstep_timeout_s: 0\n"),
               config::ConfigError);
  EXPECT_THROW(read("scenario_file: ../scenarios/default.yaml\n",
                    {"--vehicle-id", "3", "--vehicle-id", "3"}),
               config::ConfigError);
}

TEST(PlantConfig, DefaultsWithoutConfigFile) {
  CLI::App app;
  PlantFlags flags;
  flags.add_to(app);
  const PlantNodeConfig c = default_plant_config(flags, kConfig);
  EXPECT_EQ(load_configured_fleet(c).name, "default");
}

}  // namespace
}  // namespace leanguard::plant
