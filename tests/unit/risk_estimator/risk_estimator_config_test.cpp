// The node's config keys: vehicle files relative to the config file, per-vehicle overrides,
// the options, and every mistake located at its key (or inside the vehicle file).
#include <gtest/gtest.h>

#include <string>

#include "components/arbiter/arbiter_config.hpp"
#include "components/common/config/config_error.hpp"
#include "components/common/config/node_config.hpp"
#include "components/risk_estimator/risk_estimator_config.hpp"

namespace leanguard::risk_estimator {
namespace {

const std::string kSource = LEANGUARD_TEST_SOURCE_DIR;
// Parsed as if it lived in config/nodes/, so relative paths resolve like the shipped one.
const std::string kConfigName = kSource + "/config/nodes/test_risk_estimator.yaml";
const std::string kDefaultVehicle = kSource + "/config/vehicles/sport_tourer.yaml";

RiskEstimatorNodeConfig read(const std::string& text) {
  auto map = config::YamlMap::load_string(text, kConfigName);
  auto out = read_risk_estimator_config(map, kDefaultVehicle);
  map.finish();
  return out;
}

config::ConfigError error_of(const std::string& text) {
  try {
    read(text);
  } catch (const config::ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return config::ConfigError("", 0, 0, "", "");
}

TEST(RiskEstimatorConfig, ShippedConfigLoadsItsVehicle) {
  auto map = config::YamlMap::load_file(kSource + "/config/nodes/risk_estimator.yaml");
  (void)config::read_common_node_keys(map);  // the common keys, read by run_node
  const auto config = read_risk_estimator_config(map, kDefaultVehicle);
  map.finish();
  EXPECT_EQ(config.vehicle_file, kDefaultVehicle);
  ASSERT_TRUE(config.core.vehicle);
  EXPECT_TRUE(config.core.vehicle->valid());
  EXPECT_EQ(config.core.vehicle->parameters().name, "sport_tourer");
  EXPECT_EQ(config.core.preview_length_m, 150.0);
  EXPECT_EQ(config.core.options.utilization_target, 1.0);
  EXPECT_EQ(config.core.options.split, risk::LongitudinalSplit::kPaper);
  EXPECT_EQ(config.core.join_buffer_size, 8u);
  // The envelopes come from the arbiter's file, the one home of the warning levels.
  EXPECT_EQ(config.thresholds_file, kSource + "/config/risk.yaml");
  const arbiter::Thresholds levels = arbiter::load_thresholds_file(kSource + "/config/risk.yaml");
  EXPECT_EQ(config.core.advice.low.reaction_time_s, levels.low.reaction_time_s);
  EXPECT_EQ(config.core.advice.medium.deceleration_mps2, levels.medium.deceleration_mps2);
  EXPECT_EQ(config.core.advice.strong.hazard_utilization, levels.strong.hazard_utilization);
  EXPECT_EQ(config.core.advice.ellipse_share, levels.ellipse_share);
  EXPECT_NO_THROW(RiskEstimatorCore{config.core});
}

TEST(RiskEstimatorConfig, DefaultsWithoutAnyKey) {
  const auto config = read("{}");
  EXPECT_EQ(config.vehicle_file, kDefaultVehicle);
  EXPECT_TRUE(config.core.vehicle_overrides.empty());
  const auto none = default_risk_estimator_config(kDefaultVehicle);
  EXPECT_EQ(none.vehicle_file, kDefaultVehicle);
}

TEST(RiskEstimatorConfig, OverridesAndOptions) {
  const auto config = read(
      "vehicle_file: ../vehicles/paper.yaml\n"
      "vehicle_overrides:\n"
      "  - vehicle_id: 7\n"
      "    vehicle_file: ../vehicles/scooter.yaml\n"
      "  - vehicle_id: 8\n"
      "    vehicle_file: " +
      kSource +
      "/config/vehicles/scooter.yaml\n"
      "preview_length_m: 80\n"
      "utilization_target: 0.8\n"
      "longitudinal_split: brake_distribution\n"
      "front_brake_share: 0.6\n"
      "join_buffer_size: 3\n");
  EXPECT_EQ(config.vehicle_file, kSource + "/config/vehicles/paper.yaml");
  ASSERT_EQ(config.core.vehicle_overrides.size(), 2u);
  EXPECT_EQ(config.core.vehicle_overrides.at(7)->parameters().name, "scooter");
  // One file, one vehicle object.
  EXPECT_EQ(config.core.vehicle_overrides.at(7), config.core.vehicle_overrides.at(8));
  EXPECT_EQ(config.core.preview_length_m, 80.0);
  EXPECT_EQ(config.core.options.utilization_target, 0.8);
  EXPECT_EQ(config.core.options.split, risk::LongitudinalSplit::kBrakeDistribution);
  EXPECT_EQ(config.core.options.front_brake_share, 0.6);
  EXPECT_EQ(config.core.join_buffer_size, 3u);
  const RiskEstimatorCore core(config.core);
  EXPECT_EQ(core.vehicle_for(7).parameters().name, "scooter");
  EXPECT_EQ(core.vehicle_for(1).parameters().name, config.core.vehicle->parameters().name);
}

TEST(RiskEstimatorConfig, MistakesAreLocatedAtTheirKey) {
  struct Case {
    std::string text;
    int line;
    std::string key;
    std::string reason_part;
  };
  const Case cases[] = {
      {"preview_length_m: 150\npreveiw_length_m: 100\n", 2, "preveiw_length_m", "unknown key"},
      {"preview_length_m: 0\n", 1, "preview_length_m", ""},
      {"preview_length_m: .nan\n", 1, "preview_length_m", ""},
      {"utilization_target: 11\n", 1, "utilization_target", ""},
      {"longitudinal_split: front\n", 1, "longitudinal_split", ""},
      {"front_brake_share: 0.5\n", 1, "front_brake_share", "brake_distribution only"},
      {"longitudinal_split: brake_distribution\nfront_brake_share: 1.5\n", 2, "front_brake_share",
       ""},
      {"join_buffer_size: 0\n", 1, "join_buffer_size", ""},
      {"vehicle_file: no_such.yaml\n", 1, "vehicle_file", "no such file"},
      {"risk_thresholds_file: no_such.yaml\n", 1, "risk_thresholds_file", "no such file"},
      {"vehicle_overrides:\n  - vehicle_id: 3\n", 2, "vehicle_overrides[0].vehicle_file",
       "missing"},
      {"vehicle_overrides:\n  - vehicle_id: -1\n    vehicle_file: ../vehicles/paper.yaml\n", 2,
       "vehicle_overrides[0].vehicle_id", ""},
      {"vehicle_overrides:\n  - vehicle_id: 3\n    vehicle_file: ../vehicles/paper.yaml\n"
       "    colour: red\n",
       4, "vehicle_overrides[0].colour", "unknown key"},
      {"vehicle_overrides:\n  - vehicle_id: 3\n    vehicle_file: ../vehicles/paper.yaml\n"
       "  - vehicle_id: 3\n    vehicle_file: ../vehicles/paper.yaml\n",
       4, "vehicle_overrides[1].vehicle_id", "twice"},
  };
  for (const Case& c : cases) {
    const config::ConfigError e = error_of(c.text);
    EXPECT_EQ(e.file(), kConfigName) << c.text;
    EXPECT_EQ(e.line(), c.line) << c.text << e.what();
    EXPECT_EQ(e.key(), c.key) << c.text << e.what();
    EXPECT_NE(std::string(e.reason()).find(c.reason_part), std::string::npos) << c.text << e.what();
  }
}

TEST(RiskEstimatorConfig, VehicleFileErrorsNameTheVehicleFile) {
  // A broken vehicle file is reported inside that file, at its own line and key.
  const std::string bad_vehicle = "/tmp/risk_estimator_config_test_vehicle.yaml";
  {
    std::FILE* f = std::fopen(bad_vehicle.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs("name: broken\nmain_body:\n  mass_kg: -3\n", f);
    std::fclose(f);
  }
  const config::ConfigError e = error_of("vehicle_file: " + bad_vehicle + "\n");
  EXPECT_EQ(e.file(), bad_vehicle) << e.what();
  EXPECT_GT(e.line(), 0) << e.what();
  EXPECT_FALSE(e.key().empty()) << e.what();
  std::remove(bad_vehicle.c_str());
}

}  // namespace
}  // namespace leanguard::risk_estimator
