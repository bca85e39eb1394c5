// scenario_info SCENARIO [--field NAME]...: what a launch script needs to know about a scenario,
// read with the loader the plant and the batch runner use (sim/scenario), so that a script never
// parses YAML itself and a bad scenario fails here with the loader's message, before any
// process starts. Prints one `key=value` line per field, in the order asked for (all fields
// when none is named): paths absolute, numbers in their shortest exact decimal form.
// Exit codes: 0 done, 2 bad flag, unknown field, or bad scenario, vehicle, road or rider file
// (file:line:col: key: reason on stderr), 1 any other failure.
#include <CLI/CLI.hpp>

#include <charconv>
#include <exception>
#include <filesystem>
#include <functional>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "components/common/config/config_error.hpp"
#include "sim/scenario/scenario.hpp"

namespace {

using leanguard::scenario::Scenario;

std::string absolute_path(const std::string& path) {
  return std::filesystem::absolute(path).lexically_normal().string();
}

std::string number(double value) {
  char text[64];
  const auto result = std::to_chars(text, text + sizeof text, value);
  return std::string(text, result.ptr);
}

using Field = std::pair<const char*, std::function<std::string(const Scenario&)>>;

const std::vector<Field>& fields() {
  static const std::vector<Field> table = {
      {"name", [](const Scenario& s) { return s.name; }},
      {"file", [](const Scenario& s) { return absolute_path(s.file); }},
      {"vehicle_file", [](const Scenario& s) { return absolute_path(s.vehicle_file); }},
      {"vehicle_name", [](const Scenario& s) { return s.vehicle.name; }},
      {"road_file", [](const Scenario& s) { return absolute_path(s.road_file); }},
      {"route_file",
       [](const Scenario& s) { return s.route_file.empty() ? "" : absolute_path(s.route_file); }},
      {"rider_file", [](const Scenario& s) { return absolute_path(s.rider_file); }},
      {"duration_s", [](const Scenario& s) { return number(s.duration_s); }},
      {"output_rate_hz", [](const Scenario& s) { return number(s.output_rate_hz); }},
      {"initial_s_m", [](const Scenario& s) { return number(s.initial_s_m); }},
      {"initial_speed_mps", [](const Scenario& s) { return number(s.initial_speed_mps); }},
      {"road_length_m", [](const Scenario& s) { return number(s.road->length_m()); }},
      {"stop_at_first_event",
       [](const Scenario& s) { return std::string(s.stop_at_first_event ? "true" : "false"); }},
  };
  return table;
}

const Field* find_field(const std::string& name) {
  for (const Field& field : fields()) {
    if (name == field.first) return &field;
  }
  return nullptr;
}

}  // namespace

int main(int argc, char** argv) {
  std::string known;
  for (const Field& field : fields())
    known += (known.empty() ? "" : ", ") + std::string(field.first);
  CLI::App app{"LeanGuard scenario_info: a scenario's resolved files and settings, key=value"};
  std::string scenario_path;
  std::vector<std::string> names;
  app.add_option("scenario", scenario_path, "scenario YAML (config/scenarios/*.yaml)")->required();
  app.add_option("--field", names, "print only this field (repeatable): " + known);
  CLI11_PARSE(app, argc, argv);

  std::vector<const Field*> selected;
  for (const std::string& name : names) {
    const Field* field = find_field(name);
    if (field == nullptr) {
      std::cerr << "scenario_info: --field: unknown field '" << name << "' (known: " << known
                << ")\n";
      return 2;
    }
    selected.push_back(field);
  }
  if (selected.empty()) {
    for (const Field& field : fields()) selected.push_back(&field);
  }
  try {
    const Scenario scenario = leanguard::scenario::load_scenario(scenario_path);
    std::string out;
    for (const Field* field : selected)
      out += std::string(field->first) + "=" + field->second(scenario) + "\n";
    std::cout << out;
    return 0;
  } catch (const leanguard::config::ConfigError& e) {
    std::cerr << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "scenario_info: " << e.what() << '\n';
    return 1;
  }
}
