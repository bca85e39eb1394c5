#include "sim/scenario/fleet.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <utility>

#include "components/common/config/config_file.hpp"
#include "components/common/config/yaml_reader.hpp"

namespace leanguard::scenario {
namespace {

using config::Bounds;
using config::YamlMap;

// Bounded so that a fleet file cannot ask for unbounded memory; ten times the 1024 vehicles the
// shipped DDS profiles and node tables provide for.
constexpr long long kMaxVehicles = 10000;

class FleetReader {
 public:
  explicit FleetReader(Fleet& fleet) : fleet_(fleet) {}

  void set_rate(std::optional<double> rate_hz) { rate_hz_ = rate_hz; }

  // The base scenario an entry names (each file loaded once), then the entry's changes.
  Scenario ride(YamlMap& entry) {
    const std::string path = entry.required_file("scenario");
    auto it = bases_.find(path);
    if (it == bases_.end()) it = bases_.emplace(path, load_scenario(path, files_)).first;
    Scenario s = it->second;
    apply_scenario_changes(entry, s, files_);
    return s;
  }

  // Adds a vehicle; `entry` and `key` locate the errors its id or rate bring.
  void add(std::uint32_t id, Scenario s, const YamlMap& entry, std::string_view key) {
    if (fleet_.vehicles.size() >= static_cast<std::size_t>(kMaxVehicles)) {
      entry.fail_at(key,
                    "the fleet would have more than " + std::to_string(kMaxVehicles) + " vehicles");
    }
    if (!ids_.insert(id).second) {
      entry.fail_at(key, "vehicle " + std::to_string(id) + " is already in the fleet");
    }
    if (rate_hz_) {
      s.output_rate_hz = *rate_hz_;
    } else if (!fleet_.vehicles.empty() &&
               s.output_rate_hz != fleet_.vehicles.front().scenario.output_rate_hz) {
      std::ostringstream why;
      why << "its output_rate_hz (" << s.output_rate_hz << " Hz) differs from vehicle "
          << fleet_.vehicles.front().id << "'s (" << fleet_.vehicles.front().scenario.output_rate_hz
          << " Hz): give the fleet's output_rate_hz";
      entry.fail_at("scenario", why.str());
    }
    fleet_.vehicles.push_back({id, std::move(s)});
  }

  ScenarioFiles& files() { return files_; }

 private:
  Fleet& fleet_;
  std::optional<double> rate_hz_;
  ScenarioFiles files_;
  std::map<std::string, Scenario> bases_;
  std::set<std::uint32_t> ids_;
};

std::uint32_t read_id(YamlMap& map, const char* key) {
  return static_cast<std::uint32_t>(map.required_int(key, 0, 4294967295LL));
}

// Resolved paths of a list of files (empty when absent).
std::vector<std::string> read_files(YamlMap& group, const char* key) {
  std::vector<std::string> paths = group.optional_string_list(key);
  if (group.has(key) && paths.empty()) group.fail_at(key, "needs at least one file");
  for (std::string& p : paths) p = group.resolve_file(key, p);
  return paths;
}

void scale_speeds(Scenario& s, double scale) {
  s.initial_speed_mps *= scale;
  std::vector<rider::ProfilePoint> points = s.speed_profile_mps.points();
  if (points.empty()) {
    s.speed_profile_mps = rider::Profile(s.speed_profile_mps.value(0.0, 0.0) * scale);
    return;
  }
  for (rider::ProfilePoint& p : points) p.value *= scale;
  s.speed_profile_mps = rider::Profile(s.speed_profile_mps.axis(), std::move(points));
}

void generate(YamlMap& group, FleetReader& reader) {
  const auto count = static_cast<std::uint32_t>(group.required_int("count", 1, kMaxVehicles));
  const std::uint32_t first_id = read_id(group, "first_id");
  if (static_cast<std::uint64_t>(first_id) + count - 1 > 4294967295ULL) {
    group.fail_at("count", "ids beyond 4294967295");
  }
  const std::vector<std::string> vehicles = read_files(group, "vehicle_files");
  const std::vector<std::string> riders = read_files(group, "rider_files");
  const double spacing_m = group.optional_double("spacing_m", 0.0, Bounds::non_negative());
  double first_scale = 1.0, last_scale = 1.0;
  if (auto scale = group.optional_map("speed_scale")) {
    first_scale = scale->required_double("first", Bounds::closed(0.1, 3.0));
    last_scale = scale->required_double("last", Bounds::closed(0.1, 3.0));
    scale->finish();
  }
  const Scenario base = reader.ride(group);
  group.finish();

  for (std::uint32_t i = 0; i < count; ++i) {
    Scenario s = base;
    if (!vehicles.empty()) {
      s.vehicle_file = vehicles[i % vehicles.size()];
      s.vehicle = reader.files().vehicle(s.vehicle_file);
    }
    if (!riders.empty()) {
      s.rider_file = riders[i % riders.size()];
      s.rider = reader.files().rider(s.rider_file);
    }
    s.initial_s_m += spacing_m * i;
    if (s.initial_s_m > s.road->length_m()) {
      group.fail_at("spacing_m", "vehicle " + std::to_string(first_id + i) +
                                     " would start at s = " + std::to_string(s.initial_s_m) +
                                     " m, beyond the road's end (" +
                                     std::to_string(s.road->length_m()) + " m)");
    }
    const double scale =
        count > 1 ? first_scale + (last_scale - first_scale) * i / (count - 1.0) : first_scale;
    if (scale != 1.0) scale_speeds(s, scale);
    if (s.initial_speed_mps < 1.0) {
      group.fail_at("speed_scale", "vehicle " + std::to_string(first_id + i) +
                                       " would start below 1 m/s (riding model)");
    }
    reader.add(first_id + i, std::move(s), group, "first_id");
  }
}

}  // namespace

double Fleet::longest_duration_s() const {
  double longest = 0.0;
  for (const FleetVehicle& v : vehicles) longest = std::max(longest, v.scenario.duration_s);
  return longest;
}

std::vector<std::uint32_t> Fleet::vehicle_ids() const {
  std::vector<std::uint32_t> ids;
  ids.reserve(vehicles.size());
  for (const FleetVehicle& v : vehicles) ids.push_back(v.id);
  return ids;
}

Fleet load_fleet(const std::string& path) {
  YamlMap doc = YamlMap::load_file(path);
  Fleet fleet;
  fleet.file = path;
  fleet.name = doc.required_string("name");
  doc.optional_string("description", "");
  FleetReader reader(fleet);
  if (doc.has("output_rate_hz")) {
    reader.set_rate(doc.required_double("output_rate_hz", Bounds::closed(1.0, 10000.0)));
  }
  if (!doc.has("vehicles") && !doc.has("generate")) {
    doc.fail("needs vehicles, generate, or both");
  }
  for (YamlMap& entry : doc.optional_map_list("vehicles")) {
    const std::uint32_t id = read_id(entry, "id");
    Scenario s = reader.ride(entry);
    entry.finish();
    reader.add(id, std::move(s), entry, "id");
  }
  for (YamlMap& group : doc.optional_map_list("generate")) generate(group, reader);
  doc.finish();
  if (fleet.vehicles.empty()) doc.fail("has no vehicle");
  fleet.output_rate_hz = fleet.vehicles.front().scenario.output_rate_hz;
  return fleet;
}

Fleet uniform_fleet(const Scenario& scenario, const std::vector<std::uint32_t>& vehicle_ids) {
  Fleet fleet;
  fleet.name = scenario.name;
  fleet.output_rate_hz = scenario.output_rate_hz;
  for (std::uint32_t id : vehicle_ids) fleet.vehicles.push_back({id, scenario});
  return fleet;
}

}  // namespace leanguard::scenario
