// fleet_info FLEET: what a launch script needs to know about a fleet (sim/scenario/fleet.hpp),
// read with the loader the plant and the batch runner use, so that a script never parses YAML
// and a bad fleet fails here with the loader's message, before any process starts. Prints
// `key=value` lines, paths absolute, tab-separated within a value:
//   name=, file=, output_rate_hz=, duration_s= (the longest ride), count=, vehicles= (a slice:
//   "1-4,101-104")
//   road_group=SLICE<TAB>ROAD_FILE<TAB>ROUTE_FILE     one per road (with its route): the
//                                                     vehicles a road_map shard serves
//   vehicle_group=SLICE<TAB>VEHICLE_FILE              one per vehicle file: the vehicles a
//                                                     risk_estimator shard serves
//   vehicle=ID<TAB>SCENARIO<TAB>VEHICLE<TAB>RIDER     one per vehicle, in the fleet's order
// Exit codes: 0 done, 2 bad flag or bad fleet, scenario, vehicle, road or rider file
// (file:line:col: key: reason on stderr), 1 any other failure.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "components/common/config/config_error.hpp"
#include "components/common/config/vehicle_slice.hpp"
#include "sim/scenario/fleet.hpp"

namespace {

std::string absolute_path(const std::string& path) {
  return path.empty() ? "" : std::filesystem::absolute(path).lexically_normal().string();
}

using leanguard::config::VehicleSlice;

std::string number(double value) {
  char text[64];
  const auto result = std::to_chars(text, text + sizeof text, value);
  return std::string(text, result.ptr);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"LeanGuard fleet_info: a fleet's vehicles and the shards that serve them"};
  std::string fleet_path;
  app.add_option("fleet", fleet_path, "fleet YAML (config/fleets/*.yaml)")->required();
  CLI11_PARSE(app, argc, argv);
  try {
    const leanguard::scenario::Fleet fleet = leanguard::scenario::load_fleet(fleet_path);
    // Groups in order of first appearance, so that the output follows the file.
    std::vector<std::pair<std::string, std::vector<std::uint32_t>>> roads, vehicles;
    const auto add = [](auto& groups, const std::string& key, std::uint32_t id) {
      auto it =
          std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.first == key; });
      if (it == groups.end()) it = groups.insert(groups.end(), {key, {}});
      it->second.push_back(id);
    };
    std::string out = "name=" + fleet.name + "\nfile=" + absolute_path(fleet.file) +
                      "\noutput_rate_hz=" + number(fleet.output_rate_hz) +
                      "\nduration_s=" + number(fleet.longest_duration_s()) +
                      "\ncount=" + std::to_string(fleet.vehicles.size()) +
                      "\nvehicles=" + VehicleSlice::of(fleet.vehicle_ids()).text() + "\n";
    for (const auto& v : fleet.vehicles) {
      const auto& s = v.scenario;
      add(roads, absolute_path(s.road_file) + "\t" + absolute_path(s.route_file), v.id);
      add(vehicles, absolute_path(s.vehicle_file), v.id);
    }
    for (const auto& [key, ids] : roads)
      out += "road_group=" + VehicleSlice::of(ids).text() + "\t" + key + "\n";
    for (const auto& [key, ids] : vehicles)
      out += "vehicle_group=" + VehicleSlice::of(ids).text() + "\t" + key + "\n";
    for (const auto& v : fleet.vehicles) {
      out += "vehicle=" + std::to_string(v.id) + "\t" + v.scenario.name + "\t" +
             v.scenario.vehicle.name + "\t" + v.scenario.rider.name + "\n";
    }
    std::cout << out;
    return 0;
  } catch (const leanguard::config::ConfigError& e) {
    std::cerr << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "fleet_info: " << e.what() << '\n';
    return 1;
  }
}
