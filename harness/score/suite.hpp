#pragma once
// An effectiveness suite (config/score/*.yaml, docs/score.md): families of roads with parameter
// ranges, crossed with vehicles, speed ratios and rider profiles. generate_rides() turns a suite
// into ride specs, each with the road and scenario YAML text a batch run takes, deterministically
// (the same suite always gives the same rides).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "components/common/config/yaml_reader.hpp"

namespace leanguard::score {

// [min, max]; min == max is a fixed value.
struct Range {
  double min = 0.0;
  double max = 0.0;
};

struct NamedFile {
  std::string name;
  std::string file;           // resolved against the suite file's folder
  std::string fallback_file;  // riders only: taken while `file` does not exist yet (empty: none)
};

enum class FamilyType {
  kConstantBend,       // straight, arc (a step in curvature), straight
  kClothoidEntry,      // straight, clothoid, arc, clothoid, straight
  kDecreasingRadius,   // clothoid into a wide arc, clothoid tightening into the tight arc
  kSBend,              // left then right arc, one clothoid through zero curvature between
  kHairpin,            // a tight clothoid-arc-clothoid turn of 150-180 deg
  kBankedBend,         // clothoid entry, the bend banked into the turn (bank ramped with it)
  kAdverseBankedBend,  // the same, banked against the turn
  kMappedWetPatch,     // clothoid entry bend with a low-adhesion patch the map knows
  kUnmappedWetPatch,   // the same patch in the plant's truth only (scenario true_adhesion)
  kCrest,              // not generated: the road YAML has no vertical curvature
  kGrade,              // not generated: neither the plant nor the risk model uses the grade
};

const char* to_string(FamilyType type);

struct Family {
  FamilyType type = FamilyType::kConstantBend;
  std::string name;             // defaults to the type's name
  int roads = 1;                // road variants drawn from the ranges
  Range radius_m{60.0, 60.0};   // the tightest radius (drawn log-uniformly)
  Range angle_deg{90.0, 90.0};  // turn of the (tightest) arc
  Range clothoid_length_m{40.0, 40.0};
  Range entry_radius_ratio{2.0, 2.0};  // decreasing radius: entry radius / tight radius
  Range bank_deg{5.0, 5.0};            // banked families: magnitude
  Range mu{0.8, 0.8};                  // the map's (and by default the true) dry adhesion
  Range patch_mu{0.3, 0.3};            // wet patch adhesion
  Range patch_length_m{30.0, 30.0};
  double max_arc_length_m = 250.0;  // long arcs of large radius are cut to this
  std::string skip_reason;          // non-empty: the family is listed but not generated
};

struct RideTiming {
  double approach_time_s = 8.0;  // straight before the feature, at the ride's speed
  double min_approach_m = 60.0;
  double exit_time_s = 4.0;  // ride on after the feature
  double max_duration_s = 40.0;
  double output_rate_hz = 200.0;
  double max_speed_kph = 200.0;  // rides faster than this are not generated (counted)
  double min_speed_kph = 15.0;   // nor slower
};

struct Floor {
  std::string metric;
  std::optional<double> min;
  std::optional<double> max;
  std::string where;  // file:line:col of the entry, for the failure message
};

// What no rider could be asked to do: a hazard closer at the start than the braking envelope
// with these values is reported as not savable by any warning.
struct SavabilityLimits {
  double min_loss_time_s = 4.0;
  double reaction_time_s = 1.0;
  double deceleration_mps2 = 5.0;
  // The utilization the product's advice rides a hazard at (the LOW level's hazard_utilization
  // of the thresholds file the pipeline uses; the score sets it from that file, not the suite).
  // A ride whose true limiting speed lies below the slowest speed such advice asks for on the
  // map cannot be saved by any warning built on that map.
  double advice_utilization = 0.70;
};

struct Suite {
  std::string name;
  std::string file;
  std::uint64_t seed = 1;
  std::vector<NamedFile> vehicles;
  std::vector<NamedFile> riders;
  std::vector<double> speed_ratios;
  RideTiming timing;
  SavabilityLimits savability;
  std::vector<Family> families;
  std::vector<Floor> floors;
};

// Throws config::ConfigError ("file:line:col: key: reason").
Suite load_suite(const std::string& path);
Suite read_suite(config::YamlMap& doc);
// Floors alone (--assert-floors FILE): a file with a `floors:` list.
std::vector<Floor> load_floors(const std::string& path);

}  // namespace leanguard::score
