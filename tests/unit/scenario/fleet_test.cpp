// Fleet files (sim/scenario/fleet.hpp): the shipped fleets load; a listed vehicle rides its
// scenario with the entry's changes and a generated one its group's variations, each checked
// against the files loaded on their own; every file of tests/data/bad_fleets/ is rejected with
// a ConfigError naming that file, the hand-counted line ("# line N") and the key ("# key K").
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "components/common/config/config_error.hpp"
#include "components/vehicle/vehicle_parameters_yaml.hpp"
#include "sim/rider/rider_parameters.hpp"
#include "sim/scenario/fleet.hpp"
#include "tests/unit/scenario/located_error_files.hpp"

namespace ls = leanguard::scenario;

namespace {

std::string src(const std::string& p) {
  return std::string(LEANGUARD_TEST_SOURCE_DIR) + "/" + p;
}

const ls::FleetVehicle& vehicle(const ls::Fleet& fleet, std::uint32_t id) {
  for (const ls::FleetVehicle& v : fleet.vehicles) {
    if (v.id == id) return v;
  }
  throw std::runtime_error("no vehicle " + std::to_string(id));
}

TEST(Fleet, ShippedFleetsLoad) {
  leanguard::testing::expect_all_load(src("config/fleets"),
                                      [](const std::string& path) { ls::load_fleet(path); });
}

TEST(Fleet, ListedVehiclesRideTheirScenarioWithTheEntrysChanges) {
  const ls::Fleet fleet = ls::load_fleet(src("config/fleets/mixed_traffic.yaml"));
  EXPECT_EQ(fleet.name, "mixed_traffic");
  EXPECT_EQ(fleet.output_rate_hz, 50.0);
  EXPECT_EQ(fleet.vehicle_ids(), (std::vector<std::uint32_t>{1, 2, 3, 4, 101, 102, 103, 104}));
  for (const ls::FleetVehicle& v : fleet.vehicles) {
    EXPECT_EQ(v.scenario.output_rate_hz, 50.0) << v.id;  // the fleet's rate, whatever the file's
  }

  const ls::Scenario bend = ls::load_scenario(src("config/scenarios/too_fast_bend.yaml"));
  const ls::Scenario& one = vehicle(fleet, 1).scenario;
  EXPECT_EQ(one.road_file, bend.road_file);
  EXPECT_EQ(one.vehicle.name, bend.vehicle.name);
  EXPECT_EQ(one.initial_speed_mps, bend.initial_speed_mps);
  EXPECT_EQ(one.duration_s, bend.duration_s);
  EXPECT_EQ(one.rider.warning.reaction_time_s,
            leanguard::rider::load_rider_parameters(src("config/riders/average.yaml"))
                .warning.reaction_time_s);

  const ls::Scenario& two = vehicle(fleet, 2).scenario;
  EXPECT_EQ(two.vehicle.name,
            leanguard::model::load_vehicle_parameters(src("config/vehicles/scooter.yaml")).name);
  EXPECT_EQ(two.rider.warning.reaction_time_s,
            leanguard::rider::load_rider_parameters(src("config/riders/late.yaml"))
                .warning.reaction_time_s);
  EXPECT_EQ(two.initial_s_m, 20.0);
  EXPECT_DOUBLE_EQ(two.initial_speed_mps, 70.0 / 3.6);
  // One road object for the two vehicles on the same file: each file is loaded once.
  EXPECT_EQ(one.road.get(), two.road.get());

  const ls::Scenario network =
      ls::load_scenario(src("config/scenarios/networks/consecutive_roads.yaml"));
  const ls::Scenario& three = vehicle(fleet, 3).scenario;
  EXPECT_EQ(three.route_file, network.route_file);
  EXPECT_FALSE(three.route_file.empty());
  EXPECT_DOUBLE_EQ(three.road->length_m(), network.road->length_m());
}

TEST(Fleet, GeneratedVehiclesTakeTheirGroupsVariationsInTurn) {
  const ls::Fleet fleet = ls::load_fleet(src("config/fleets/mixed_traffic.yaml"));
  const ls::Scenario base = ls::load_scenario(src("config/scenarios/default.yaml"));
  const std::string scooter =
      leanguard::model::load_vehicle_parameters(src("config/vehicles/scooter.yaml")).name;
  const std::string tourer =
      leanguard::model::load_vehicle_parameters(src("config/vehicles/sport_tourer.yaml")).name;
  ASSERT_NE(scooter, tourer);
  const double reaction[3] = {
      leanguard::rider::load_rider_parameters(src("config/riders/attentive.yaml"))
          .warning.reaction_time_s,
      leanguard::rider::load_rider_parameters(src("config/riders/average.yaml"))
          .warning.reaction_time_s,
      leanguard::rider::load_rider_parameters(src("config/riders/late.yaml"))
          .warning.reaction_time_s};
  for (std::uint32_t i = 0; i < 4; ++i) {
    const ls::Scenario& s = vehicle(fleet, 101 + i).scenario;
    EXPECT_EQ(s.vehicle.name, i % 2 == 0 ? scooter : tourer) << i;
    EXPECT_EQ(s.rider.warning.reaction_time_s, reaction[i % 3]) << i;
    EXPECT_DOUBLE_EQ(s.initial_s_m, base.initial_s_m + 40.0 * i) << i;
    const double scale = 0.9 + 0.2 * i / 3.0;
    EXPECT_DOUBLE_EQ(s.initial_speed_mps, base.initial_speed_mps * scale) << i;
    ASSERT_EQ(s.speed_profile_mps.points().size(), base.speed_profile_mps.points().size());
    for (std::size_t k = 0; k < s.speed_profile_mps.points().size(); ++k) {
      EXPECT_EQ(s.speed_profile_mps.points()[k].at, base.speed_profile_mps.points()[k].at);
      EXPECT_DOUBLE_EQ(s.speed_profile_mps.points()[k].value,
                       base.speed_profile_mps.points()[k].value * scale);
    }
    EXPECT_EQ(s.duration_s, 20.0);
  }
  EXPECT_DOUBLE_EQ(fleet.longest_duration_s(), 20.0);
}

TEST(Fleet, UniformFleetIsOneScenarioPerId) {
  const ls::Scenario bend = ls::load_scenario(src("config/scenarios/too_fast_bend.yaml"));
  const ls::Fleet fleet = ls::uniform_fleet(bend, {7, 3});
  EXPECT_EQ(fleet.vehicle_ids(), (std::vector<std::uint32_t>{7, 3}));
  EXPECT_EQ(fleet.output_rate_hz, bend.output_rate_hz);
  EXPECT_EQ(fleet.vehicles[1].scenario.road.get(), bend.road.get());
}

TEST(Fleet, BadFilesNameFileLineAndKey) {
  const int count = leanguard::testing::expect_located_errors(
      src("tests/data/bad_fleets"), [](const std::string& path) { ls::load_fleet(path); });
  EXPECT_GE(count, 11);
}

}  // namespace
