#pragma once
// A batch scenario (config/scenarios/*.yaml, docs/scenarios.md): which vehicle, road and rider,
// the rider's speed and chest-lean profiles, the start, the duration, the output rate and the
// integrator tolerances. Files named in a scenario are resolved relative to the scenario file.

#include <memory>
#include <string>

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

// Throws config::ConfigError ("file:line:col: key: reason") for any problem, in the scenario
// file or in the vehicle, road or rider file it names.
Scenario load_scenario(const std::string& path);

integrator::CvodeSettings cvode_settings(const Scenario& scenario);

}  // namespace leanguard::scenario
