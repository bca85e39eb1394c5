#pragma once
// A fleet (config/fleets/*.yaml, docs/scenarios.md "Fleets"): many vehicles, each with its own
// id and scenario (vehicle, rider, road or route, start, speed profile), ridden together at one
// output rate. Vehicles are listed one by one, or generated in groups from a base scenario:
//
//   name: mixed_traffic
//   output_rate_hz: 50            # optional: the fleet's rate; else the scenarios' common one
//   vehicles:
//     - id: 1
//       scenario: ../scenarios/too_fast_bend.yaml
//       rider: ../riders/late.yaml          # any scenario key changes that vehicle's ride
//   generate:
//     - count: 100
//       first_id: 100                       # ids 100..199
//       scenario: ../scenarios/default.yaml
//       vehicle_files: [../vehicles/scooter.yaml, ../vehicles/sport_tourer.yaml]  # in turn
//       rider_files: [../riders/attentive.yaml, ../riders/average.yaml]           # in turn
//       spacing_m: 10                       # vehicle i starts spacing_m * i further along
//       speed_scale: {first: 0.8, last: 1.2}  # speeds scaled linearly from first to last
//
// Files are resolved against the fleet file's folder. Each vehicle, road and rider file is
// loaded once, however many vehicles name it.

#include <cstdint>
#include <string>
#include <vector>

#include "sim/scenario/scenario.hpp"

namespace leanguard::scenario {

struct FleetVehicle {
  std::uint32_t id = 0;
  Scenario scenario;  // its output_rate_hz is the fleet's
};

struct Fleet {
  std::string name;
  std::string file;  // empty for a fleet built in code
  double output_rate_hz = 200.0;
  std::vector<FleetVehicle> vehicles;  // in file order (listed, then generated), ids unique

  double longest_duration_s() const;
  std::vector<std::uint32_t> vehicle_ids() const;
};

// Throws config::ConfigError ("file:line:col: key: reason") for any problem, in the fleet file
// or in a file it names; ids given twice and rates that differ (without output_rate_hz) are
// errors located at the vehicle that brings them.
Fleet load_fleet(const std::string& path);

// Every id riding `scenario` from the same start (the plant's --scenario with --vehicle-id).
Fleet uniform_fleet(const Scenario& scenario, const std::vector<std::uint32_t>& vehicle_ids);

}  // namespace leanguard::scenario
