#include "harness/score/suite.hpp"

#include <filesystem>
#include <map>
#include <set>

namespace leanguard::score {
namespace {

using config::Bounds;
using config::YamlMap;

const std::map<std::string, FamilyType>& family_types() {
  static const std::map<std::string, FamilyType> types = {
      {"constant_bend", FamilyType::kConstantBend},
      {"clothoid_entry", FamilyType::kClothoidEntry},
      {"decreasing_radius", FamilyType::kDecreasingRadius},
      {"s_bend", FamilyType::kSBend},
      {"hairpin", FamilyType::kHairpin},
      {"banked_bend", FamilyType::kBankedBend},
      {"adverse_banked_bend", FamilyType::kAdverseBankedBend},
      {"mapped_wet_patch", FamilyType::kMappedWetPatch},
      {"unmapped_wet_patch", FamilyType::kUnmappedWetPatch},
      {"crest", FamilyType::kCrest},
      {"grade", FamilyType::kGrade},
  };
  return types;
}

std::string resolve(const YamlMap& map, const std::string& relative) {
  std::filesystem::path p(relative);
  if (p.is_relative()) p = std::filesystem::path(map.file()).parent_path() / p;
  return std::filesystem::absolute(p).lexically_normal().string();
}

// A range is [min, max], or [value] for a fixed value.
Range read_range(YamlMap& map, const char* key, Range fallback, Bounds bounds) {
  if (!map.has(key)) return fallback;
  const std::vector<double> values = map.required_double_list(key, bounds);
  if (values.size() == 1) return {values[0], values[0]};
  if (values.size() != 2) map.fail_at(key, "give [min, max] or [value]");
  if (values[1] < values[0]) map.fail_at(key, "max is below min");
  return {values[0], values[1]};
}

std::vector<NamedFile> read_files(YamlMap& doc, const char* key, bool riders) {
  std::vector<NamedFile> out;
  std::set<std::string> names;
  auto items = doc.required_map_list(key);
  if (items.empty()) doc.fail_at(key, "needs at least one entry");
  for (YamlMap& item : items) {
    NamedFile f;
    f.name = item.required_string("name");
    if (!names.insert(f.name).second) item.fail_at("name", "duplicate name " + f.name);
    f.file = resolve(item, item.required_string("file"));
    if (riders && item.has("fallback_file")) {
      f.fallback_file = resolve(item, item.required_string("fallback_file"));
      if (!std::filesystem::exists(f.fallback_file))
        item.fail_at("fallback_file", "file not found: " + f.fallback_file);
    }
    if (!std::filesystem::exists(f.file) && f.fallback_file.empty())
      item.fail_at("file", "file not found: " + f.file);
    item.finish();
    out.push_back(f);
  }
  return out;
}

Family read_family(YamlMap& item) {
  Family f;
  std::vector<std::string> names;
  for (const auto& [name, type] : family_types()) names.push_back(name);
  const std::string type = item.required_choice("type", names);
  f.type = family_types().at(type);
  f.name = item.optional_string("name", type);
  f.roads = static_cast<int>(item.optional_int("roads", 1, 1, 1000));
  f.radius_m = read_range(item, "radius_m", f.radius_m, Bounds::closed(5.0, 2000.0));
  f.angle_deg = read_range(item, "angle_deg", f.angle_deg, Bounds::closed(5.0, 180.0));
  f.clothoid_length_m =
      read_range(item, "clothoid_length_m", f.clothoid_length_m, Bounds::closed(5.0, 300.0));
  f.entry_radius_ratio =
      read_range(item, "entry_radius_ratio", f.entry_radius_ratio, Bounds::closed(1.1, 10.0));
  f.bank_deg = read_range(item, "bank_deg", f.bank_deg, Bounds::closed(0.0, 20.0));
  f.mu = read_range(item, "mu", f.mu, Bounds::closed(0.1, 1.5));
  f.patch_mu = read_range(item, "patch_mu", f.patch_mu, Bounds::closed(0.05, 1.5));
  f.patch_length_m =
      read_range(item, "patch_length_m", f.patch_length_m, Bounds::closed(2.0, 300.0));
  f.max_arc_length_m =
      item.optional_double("max_arc_length_m", f.max_arc_length_m, Bounds::closed(10.0, 2000.0));
  if (f.type == FamilyType::kCrest) {
    f.skip_reason =
        "the road YAML has no vertical curvature (only a grade per segment, and the plant takes "
        "no elevation), so a crest cannot be expressed";
  } else if (f.type == FamilyType::kGrade) {
    f.skip_reason =
        "the road YAML takes grade_deg, but neither the plant nor the risk model uses the grade: "
        "the rides would repeat the flat bends";
  }
  item.finish();
  return f;
}

std::vector<Floor> read_floors(YamlMap& doc) {
  std::vector<Floor> floors;
  for (YamlMap& item : doc.optional_map_list("floors")) {
    Floor f;
    f.metric = item.required_string("metric");
    if (item.has("min")) f.min = item.required_double("min");
    if (item.has("max")) f.max = item.required_double("max");
    if (!f.min && !f.max) item.fail("give min, max or both");
    item.optional_string("why", "");
    f.where = item.file() + ":" + std::to_string(item.line()) + ":" + std::to_string(item.column());
    item.finish();
    floors.push_back(f);
  }
  return floors;
}

}  // namespace

const char* to_string(FamilyType type) {
  for (const auto& [name, t] : family_types()) {
    if (t == type) return name.c_str();
  }
  return "?";
}

Suite read_suite(YamlMap& doc) {
  Suite s;
  s.file = doc.file();
  s.name = doc.required_string("name");
  doc.optional_string("description", "");
  s.seed = static_cast<std::uint64_t>(doc.optional_int("seed", 1, 0, 1LL << 62));
  s.vehicles = read_files(doc, "vehicles", false);
  s.riders = read_files(doc, "riders", true);
  s.speed_ratios = doc.required_double_list("speed_ratios", Bounds::closed(0.1, 3.0));
  if (s.speed_ratios.empty()) doc.fail_at("speed_ratios", "needs at least one ratio");
  if (auto ride = doc.optional_map("ride")) {
    RideTiming& t = s.timing;
    t.approach_time_s =
        ride->optional_double("approach_time_s", t.approach_time_s, Bounds::closed(1.0, 60.0));
    t.min_approach_m =
        ride->optional_double("min_approach_m", t.min_approach_m, Bounds::closed(10.0, 2000.0));
    t.exit_time_s = ride->optional_double("exit_time_s", t.exit_time_s, Bounds::closed(0.0, 60.0));
    t.max_duration_s =
        ride->optional_double("max_duration_s", t.max_duration_s, Bounds::closed(2.0, 600.0));
    t.output_rate_hz =
        ride->optional_double("output_rate_hz", t.output_rate_hz, Bounds::closed(10.0, 1000.0));
    t.max_speed_kph =
        ride->optional_double("max_speed_kph", t.max_speed_kph, Bounds::closed(10.0, 300.0));
    t.min_speed_kph =
        ride->optional_double("min_speed_kph", t.min_speed_kph, Bounds::closed(4.0, 300.0));
    if (t.min_speed_kph >= t.max_speed_kph)
      ride->fail_at("min_speed_kph", "must be below max_speed_kph");
    ride->finish();
  }
  if (auto sav = doc.optional_map("savability")) {
    SavabilityLimits& l = s.savability;
    l.min_loss_time_s =
        sav->optional_double("min_loss_time_s", l.min_loss_time_s, Bounds::closed(0.0, 60.0));
    l.reaction_time_s =
        sav->optional_double("reaction_time_s", l.reaction_time_s, Bounds::closed(0.0, 10.0));
    l.deceleration_mps2 =
        sav->optional_double("deceleration_mps2", l.deceleration_mps2, Bounds::closed(0.5, 15.0));
    sav->finish();
  }
  auto families = doc.required_map_list("families");
  if (families.empty()) doc.fail_at("families", "needs at least one family");
  std::set<std::string> names;
  for (YamlMap& item : families) {
    Family f = read_family(item);
    if (!names.insert(f.name).second) item.fail_at("name", "duplicate family name " + f.name);
    s.families.push_back(f);
  }
  s.floors = read_floors(doc);
  doc.finish();
  return s;
}

Suite load_suite(const std::string& path) {
  YamlMap doc = YamlMap::load_file(path);
  return read_suite(doc);
}

std::vector<Floor> load_floors(const std::string& path) {
  YamlMap doc = YamlMap::load_file(path);
  doc.optional_string("description", "");
  std::vector<Floor> floors = read_floors(doc);
  if (floors.empty()) doc.fail_at("floors", "needs at least one floor");
  doc.finish();
  return floors;
}

}  // namespace leanguard::score
