#pragma once
// A batch scenario (config/scenarios/*.yaml, docs/scenarios.md): which vehicle, road and rider,
// the rider's speed and chest-lean profiles, the start, the duration, the output rate and the
// integrator tolerances. Files named in a scenario are resolved relative to the scenario file.

#include <map>
#include <memory>
#include <string>
#include <utility>

#include "components/common/config/yaml_reader.hpp"
#include "components/road/road.hpp"
#include "components/vehicle/vehicle_parameters.hpp"
#include "sim/integrator/cvode_simulator.hpp"
#include "sim/rider/lane_tracking.hpp"
#include "sim/rider/profile.hpp"
#include "sim/rider/rider_parameters.hpp"

namespace leanguard::scenario {

struct Scenario {
  std::string name;
  std::string file;  // the scenario file itself (empty when built in code)
  std::string vehicle_file;
  std::string road_file;
  std::string route_file;  // OpenDRIVE route (components/road/route.hpp); empty for none
  std::string rider_file;
  model::VehicleParameters vehicle;
  std::shared_ptr<const road::Road> road;
  rider::RiderParameters rider;
  rider::Profile speed_profile_mps{20.0};
  rider::Profile chest_lean_profile_rad{0.0};
  // The plant's adhesion where it differs from the road file's map (`true_adhesion`).
  rider::TrueAdhesion true_adhesion;
  double initial_s_m = 0.0;
  double initial_lateral_offset_m = 0.0;
  double initial_speed_mps = 20.0;
  double duration_s = 10.0;
  double output_rate_hz = 200.0;
  double relative_tolerance = 1e-6;
  double absolute_tolerance_scale = 1.0;  // multiplies integrator::default_absolute_tolerances
  bool stop_at_first_event = true;        // end the run on the sample after the first event
};

// The vehicle, road (with its route) and rider files, each loaded once however many scenarios
// name it: the scenarios of a fleet share them.
class ScenarioFiles {
 public:
  const model::VehicleParameters& vehicle(const std::string& path);
  std::shared_ptr<const road::Road> road(const std::string& road_file,
                                         const std::string& route_file);
  const rider::RiderParameters& rider(const std::string& path);

 private:
  std::map<std::string, model::VehicleParameters> vehicles_;
  std::map<std::pair<std::string, std::string>, std::shared_ptr<const road::Road>> roads_;
  std::map<std::string, rider::RiderParameters> riders_;
};

// Throws config::ConfigError ("file:line:col: key: reason") for any problem, in the scenario
// file or in the vehicle, road or rider file it names.
Scenario load_scenario(const std::string& path);
Scenario load_scenario(const std::string& path, ScenarioFiles& files);

// A fleet entry's changes to a scenario (docs/scenarios.md, "Fleets"): any of the scenario
// file's keys vehicle, road, route, rider, initial, speed_profile, chest_lean_profile,
// true_adhesion, duration_s and stop_at_first_event, with the same meaning, files resolved
// against the entry's file. A road without a route drops the scenario's route. The entry's
// other keys are the caller's (it calls entry.finish()). ConfigError located in the entry.
void apply_scenario_changes(config::YamlMap& entry, Scenario& scenario, ScenarioFiles& files);

integrator::CvodeSettings cvode_settings(const Scenario& scenario);

}  // namespace leanguard::scenario
