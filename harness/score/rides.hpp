#pragma once
// Ride generation: each road variant of each family, crossed with the suite's vehicles, speed
// ratios and rider profiles, becomes one RideSpec carrying its own road and scenario YAML text
// (docs/score.md). A ride's speed is its ratio times the bend's limiting speed for that vehicle:
// the largest steady speed at which the tightest point's utilization reaches 1 on the map's
// adhesion (risk::safe_speed_mps with target 1, over every 0.5 m of the feature).

#include <cstdint>
#include <string>
#include <vector>

#include "harness/score/suite.hpp"

namespace leanguard::score {

// An adhesion patch on the road's s axis (the map's adhesion_patches, or the plant's truth).
struct AdhesionPatch {
  double s_start_m = 0.0;
  double s_end_m = 0.0;
  double mu_x = 0.0;
  double mu_y = 0.0;
};

// Where the steady safe speed (target 1) falls below the ride's speed: the first and last such
// point, and the lowest safe speed there. found false: no hazard at the ride's speed.
struct Hazard {
  bool found = false;
  double start_s_m = 0.0;
  double end_s_m = 0.0;
  double min_safe_speed_mps = 0.0;
  // The braking envelope at the start (SavabilityLimits): largest start speed from which a rider
  // reacting after t_r and braking at a_c reaches every safe speed of the stretch in time.
  double envelope_at_start_mps = 0.0;
};

struct RideSpec {
  std::size_t index = 0;
  std::string id;  // unique, usable as a folder name
  std::string family;
  FamilyType family_type = FamilyType::kConstantBend;
  int road_variant = 0;
  std::string vehicle;
  std::string vehicle_file;
  std::string rider;
  std::string rider_file;
  double speed_ratio = 1.0;
  double limit_speed_mps = 0.0;  // the limiting speed on the map's adhesion
  double speed_mps = 0.0;        // initial speed and the scenario's (constant) speed profile
  double speed_limit_mps = 0.0;  // the road's posted limit (the whole road)
  double feature_start_s_m = 0.0;
  double feature_end_s_m = 0.0;
  double duration_s = 0.0;
  Hazard map_hazard;                        // on the map's adhesion
  Hazard true_hazard;                       // on the plant's (differs with an unmapped patch)
  // The slowest speed a warning built on the map asks for over the true hazard's stretch
  // (SavabilityLimits::advice_utilization; the ride's speed where the map shows no hazard).
  double map_advice_speed_mps = 0.0;
  std::vector<AdhesionPatch> true_patches;  // scenario true_adhesion patches (unmapped wet)
  std::string road_yaml;
  std::string scenario_yaml;  // names road.yaml in its own folder
  // Rides whose open-loop runs are the same run (same road, vehicle, speed and rider file: the
  // open loop never reaches the reaction) share this key.
  std::string open_loop_key;
};

struct Generation {
  std::vector<RideSpec> rides;
  // Per family: what was generated or why not.
  struct FamilyNote {
    std::string family;
    std::string type;
    int rides = 0;
    int dropped_speed = 0;  // outside [min_speed_kph, max_speed_kph]
    std::string skipped;    // non-empty: not generated, and why
  };
  std::vector<FamilyNote> families;
  std::vector<std::string> notes;  // e.g. a rider file replaced by its fallback
};

// Throws config::ConfigError for a bad vehicle file; std::runtime_error if a generated road does
// not load (a generator bug, never the user's input).
Generation generate_rides(const Suite& suite);

// A deterministic 64-bit generator (splitmix64) whose draws do not depend on the standard
// library's distributions, so a suite gives the same rides with any toolchain.
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next();
  double uniform();  // [0, 1)
  double in(const Range& range);
  double log_in(const Range& range);  // log-uniform (radii span decades)

 private:
  std::uint64_t state_;
};

}  // namespace leanguard::score
