#include "components/vehicle/vehicle_parameters_yaml.hpp"

#include <deque>
#include <map>
#include <utility>

#include "components/common/config/yaml_reader.hpp"

namespace leanguard::model {
namespace {

using config::YamlMap;

// Reads the document and remembers where every key lives, so that a rule broken by a value
// (or by a combination of values) is reported at the right line.
class VehicleReader {
 public:
  explicit VehicleReader(YamlMap root) { maps_.push_back(std::move(root)); }

  VehicleParameters read() {
    YamlMap& root = maps_.front();
    VehicleParameters p;
    p.name = root.required_string("name");

    YamlMap& main = sub(root, "main_body");
    p.main_body.mass_kg = number(main, "mass_kg");
    p.main_body.cog_height_m = number(main, "cog_height_m");
    p.main_body.inertia = inertia(main);
    main.finish();

    YamlMap& chest = sub(root, "chest");
    p.chest.mass_kg = number(chest, "mass_kg");
    p.chest.joint_height_m = number(chest, "joint_height_m");
    p.chest.cog_above_joint_m = number(chest, "cog_above_joint_m");
    p.chest.inertia = inertia(chest);
    chest.finish();

    YamlMap& geometry = sub(root, "geometry");
    p.front_contact_ahead_m = number(geometry, "front_contact_ahead_m");
    p.rear_contact_behind_m = number(geometry, "rear_contact_behind_m");
    geometry.finish();

    YamlMap& tyres = sub(root, "tyres");
    p.front_tyre = tyre(sub(tyres, "front"));
    p.rear_tyre = tyre(sub(tyres, "rear"));
    tyres.finish();

    YamlMap& resistance = sub(root, "resistance");
    p.resistance.drag_area_m2 = number(resistance, "drag_area_m2");
    p.resistance.air_density_kgpm3 = number(resistance, "air_density_kgpm3");
    p.resistance.rolling_resistance_coeff = number(resistance, "rolling_resistance_coeff");
    resistance.finish();
    root.finish();

    const auto problems = find_parameter_problems(p);
    if (!problems.empty()) locate(problems.front());
    return p;
  }

 private:
  YamlMap& sub(YamlMap& parent, const char* key) {
    maps_.push_back(parent.required_map(key));
    places_[maps_.back().key_path()] = {&parent, key};
    return maps_.back();
  }

  double number(YamlMap& map, const char* key) {
    places_[map.key_path() + "." + key] = {&map, key};
    return map.required_double(key);
  }

  InertiaTensor inertia(YamlMap& body) {
    YamlMap& map = sub(body, "inertia");
    InertiaTensor tensor;
    tensor.xx_kgm2 = number(map, "xx_kgm2");
    tensor.yy_kgm2 = number(map, "yy_kgm2");
    tensor.zz_kgm2 = number(map, "zz_kgm2");
    places_[map.key_path() + ".xz_kgm2"] = {&map, "xz_kgm2"};
    tensor.xz_kgm2 = map.optional_double("xz_kgm2", 0.0);
    map.finish();
    return tensor;
  }

  TyreParameters tyre(YamlMap& map) {
    TyreParameters t;
    t.cornering_stiffness_per_rad = number(map, "cornering_stiffness_per_rad");
    t.camber_stiffness_per_rad = number(map, "camber_stiffness_per_rad");
    t.relaxation_length_m = number(map, "relaxation_length_m");
    t.crown_radius_m = number(map, "crown_radius_m");
    t.pneumatic_trail_m = number(map, "pneumatic_trail_m");
    t.spin_inertia_kgm2 = number(map, "spin_inertia_kgm2");
    t.rolling_radius_m = number(map, "rolling_radius_m");
    map.finish();
    return t;
  }

  [[noreturn]] void locate(const ParameterProblem& problem) {
    const auto place = places_.find(problem.key);
    if (place == places_.end()) maps_.front().fail(problem.key + ": " + problem.reason);
    // An optional key that is absent is reported at its mapping (fail_at does that).
    place->second.first->fail_at(place->second.second, problem.reason);
  }

  std::deque<YamlMap> maps_;  // deque: references handed out stay valid
  std::map<std::string, std::pair<YamlMap*, std::string>> places_;
};

}  // namespace

VehicleParameters load_vehicle_parameters(const std::string& path) {
  return VehicleReader(YamlMap::load_file(path)).read();
}

VehicleParameters parse_vehicle_parameters(const std::string& text, const std::string& file_name) {
  return VehicleReader(YamlMap::load_string(text, file_name)).read();
}

}  // namespace leanguard::model
