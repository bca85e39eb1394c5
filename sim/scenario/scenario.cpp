#include "sim/scenario/scenario.hpp"

#include <filesystem>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <utility>
#include <vector>

#include "components/common/config/config_file.hpp"
#include "components/common/config/yaml_reader.hpp"
#include "components/road/road_file.hpp"
#include "components/road/route.hpp"
#include "components/vehicle/vehicle_parameters_yaml.hpp"

namespace leanguard::scenario {
namespace {

using config::Bounds;
using config::YamlMap;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kKph = 1.0 / 3.6;

// A speed given as speed_kph or speed_mps (exactly one).
double read_speed(YamlMap& map) {
  const bool kph = map.has("speed_kph"), mps = map.has("speed_mps");
  if (kph == mps) map.fail("needs exactly one of speed_kph, speed_mps");
  if (kph) return map.required_double("speed_kph", Bounds::closed(0.0, 300.0)) * kKph;
  return map.required_double("speed_mps", Bounds::closed(0.0, 85.0));
}

enum class ProfileKind { kSpeed, kChestLean };

rider::Profile read_profile(YamlMap& map, ProfileKind kind) {
  const std::string along = map.required_choice("along", {"distance", "time"});
  const rider::ProfileAxis axis =
      along == "distance" ? rider::ProfileAxis::kDistance : rider::ProfileAxis::kTime;
  const char* abscissa = axis == rider::ProfileAxis::kDistance ? "s_m" : "t_s";
  std::vector<rider::ProfilePoint> points;
  std::vector<YamlMap> items = map.required_map_list("points");
  if (items.empty()) map.fail_at("points", "needs at least one point");
  for (YamlMap& item : items) {
    rider::ProfilePoint point;
    point.at = item.required_double(abscissa, Bounds::non_negative());
    if (kind == ProfileKind::kSpeed) {
      point.value = read_speed(item);
    } else {
      point.value = item.required_double("lean_deg", Bounds::closed(-45.0, 45.0)) * kDeg;
    }
    if (!points.empty() && !(point.at > points.back().at)) {
      item.fail_at(abscissa, "must be larger than the previous point's");
    }
    points.push_back(point);
    item.finish();
  }
  map.finish();
  return rider::Profile(axis, std::move(points));
}

const Bounds kMu = {0.0, 2.0, false, true};

// true_adhesion: {scale, patches: [{s_start_m, s_end_m, mu_x, mu_y}]}, patches in increasing s
// without overlap (each is the truth on its stretch; none may hide another).
rider::TrueAdhesion read_true_adhesion(YamlMap& map) {
  rider::TrueAdhesion truth;
  truth.scale = map.optional_double("scale", 1.0, {0.0, 2.0, false, true});
  if (map.has("patches")) {
    for (YamlMap& item : map.required_map_list("patches")) {
      rider::AdhesionPatch patch;
      patch.s_start_m = item.required_double("s_start_m", Bounds::non_negative());
      patch.s_end_m = item.required_double("s_end_m", Bounds::positive());
      if (!(patch.s_end_m > patch.s_start_m)) item.fail_at("s_end_m", "must be greater than s_start_m");
      patch.mu_x = item.required_double("mu_x", kMu);
      patch.mu_y = item.required_double("mu_y", kMu);
      if (!truth.patches.empty() && patch.s_start_m < truth.patches.back().s_end_m) {
        item.fail_at("s_start_m", "overlaps the previous patch (patches go in increasing s)");
      }
      truth.patches.push_back(patch);
      item.finish();
    }
  }
  map.finish();
  return truth;
}

// The scenario keys of `doc` into `s`. kWhole: a scenario file, every required key. kChanges: a
// fleet entry, each key optional; a road given without a route drops the scenario's route
// (it belonged to the other road).
enum class Reading { kWhole, kChanges };

void read_keys(YamlMap& doc, Scenario& s, Reading reading) {
  const bool whole = reading == Reading::kWhole;
  const auto given = [&](const char* key) { return whole || doc.has(key); };
  if (given("vehicle")) s.vehicle_file = doc.required_file("vehicle");
  if (given("road")) {
    s.road_file = doc.required_file("road");
    s.route_file.clear();
  }
  if (doc.has("route")) s.route_file = doc.required_file("route");
  if (!s.route_file.empty() && std::filesystem::path(s.road_file).extension() != ".xodr") {
    doc.fail_at(doc.has("route") ? "route" : "road",
                "a route applies to OpenDRIVE (.xodr) roads only, not " + s.road_file);
  }
  if (given("rider")) s.rider_file = doc.required_file("rider");
  if (given("initial")) {
    YamlMap initial = doc.required_map("initial");
    s.initial_s_m = initial.required_double("s_m", Bounds::non_negative());
    s.initial_lateral_offset_m =
        initial.optional_double("lateral_offset_m", 0.0, Bounds::closed(-5.0, 5.0));
    s.initial_speed_mps = read_speed(initial);
    if (s.initial_speed_mps < 1.0) initial.fail("speed must be at least 1 m/s (riding model)");
    initial.finish();
  }
  if (given("speed_profile")) {
    YamlMap profile = doc.required_map("speed_profile");
    s.speed_profile_mps = read_profile(profile, ProfileKind::kSpeed);
  }
  if (auto profile = doc.optional_map("chest_lean_profile")) {
    s.chest_lean_profile_rad = read_profile(*profile, ProfileKind::kChestLean);
  }
  if (auto truth = doc.optional_map("true_adhesion")) s.true_adhesion = read_true_adhesion(*truth);
  if (given("duration_s")) {
    s.duration_s = doc.required_double("duration_s", {0.0, 3600.0, false, true});
  }
  s.stop_at_first_event = doc.optional_bool("stop_at_first_event", s.stop_at_first_event);
}

// The vehicle, road and rider the file names, each reporting its own located errors.
void load_files(Scenario& s, ScenarioFiles& files) {
  s.vehicle = files.vehicle(s.vehicle_file);
  s.road = files.road(s.road_file, s.route_file);
  s.rider = files.rider(s.rider_file);
}

std::string beyond_road_end(const Scenario& s) {
  return "beyond the road's end (" + std::to_string(s.road->length_m()) + " m)";
}

}  // namespace

const model::VehicleParameters& ScenarioFiles::vehicle(const std::string& path) {
  auto it = vehicles_.find(path);
  if (it == vehicles_.end())
    it = vehicles_.emplace(path, model::load_vehicle_parameters(path)).first;
  return it->second;
}

std::shared_ptr<const road::Road> ScenarioFiles::road(const std::string& road_file,
                                                      const std::string& route_file) {
  const auto key = std::make_pair(road_file, route_file);
  auto it = roads_.find(key);
  if (it == roads_.end()) {
    road::OpenDriveSelection selection;
    if (!route_file.empty()) selection.route = road::load_route_file(route_file);
    it =
        roads_
            .emplace(key,
                     std::make_shared<const road::Road>(road::load_road_file(road_file, selection)))
            .first;
  }
  return it->second;
}

const rider::RiderParameters& ScenarioFiles::rider(const std::string& path) {
  auto it = riders_.find(path);
  if (it == riders_.end()) it = riders_.emplace(path, rider::load_rider_parameters(path)).first;
  return it->second;
}

Scenario load_scenario(const std::string& path, ScenarioFiles& files) {
  YamlMap doc = YamlMap::load_file(path);
  Scenario s;
  s.file = path;
  s.name = doc.required_string("name");
  doc.optional_string("description", "");
  read_keys(doc, s, Reading::kWhole);
  s.output_rate_hz = doc.required_double("output_rate_hz", Bounds::closed(1.0, 10000.0));
  if (auto tol = doc.optional_map("tolerances")) {
    s.relative_tolerance =
        tol->optional_double("relative", s.relative_tolerance, Bounds::closed(1e-12, 1e-2));
    s.absolute_tolerance_scale =
        tol->optional_double("absolute_scale", 1.0, Bounds::closed(1e-6, 1e6));
    tol->finish();
  }
  doc.finish();
  load_files(s, files);
  if (s.initial_s_m > s.road->length_m()) {
    YamlMap again = YamlMap::load_file(path);
    again.required_map("initial").fail_at("s_m", beyond_road_end(s));
  }
  return s;
}

Scenario load_scenario(const std::string& path) {
  ScenarioFiles files;
  return load_scenario(path, files);
}

void apply_scenario_changes(YamlMap& entry, Scenario& s, ScenarioFiles& files) {
  read_keys(entry, s, Reading::kChanges);
  load_files(s, files);
  if (s.initial_s_m > s.road->length_m()) {
    if (entry.has("initial")) entry.required_map("initial").fail_at("s_m", beyond_road_end(s));
    entry.fail_at(
        entry.has("road") ? "road" : "initial",
        "the start (s = " + std::to_string(s.initial_s_m) + " m) is " + beyond_road_end(s));
  }
}

integrator::CvodeSettings cvode_settings(const Scenario& scenario) {
  integrator::CvodeSettings settings;
  settings.relative_tolerance = scenario.relative_tolerance;
  settings.absolute_tolerances =
      integrator::default_absolute_tolerances() * scenario.absolute_tolerance_scale;
  return settings;
}

}  // namespace leanguard::scenario
