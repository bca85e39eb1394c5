#include "components/arbiter/arbiter_config.hpp"

#include <filesystem>
#include <stdexcept>
#include <string>

namespace leanguard::arbiter {
namespace {

LevelThresholds read_level(config::YamlMap& map) {
  LevelThresholds l;
  // Utilization 10 is the risk library's cap (a wheel without load): a threshold above it
  // could never be reached.
  l.utilization = map.required_double("utilization", {0.0, 10.0, false, true});
  l.exceedance_time_s = map.required_double("exceedance_time_s", config::Bounds::non_negative());
  l.reaction_time_s = map.required_double("reaction_time_s", config::Bounds::closed(0.0, 10.0));
  // 30 m/s^2 is the risk model's bound on any acceleration (about 3 g).
  l.deceleration_mps2 = map.required_double("deceleration_mps2", {0.0, 30.0, false, true});
  l.hazard_utilization = map.required_double("hazard_utilization", {0.0, 10.0, false, true});
  map.finish();
  return l;
}

std::string number(double value) {
  std::string s = std::to_string(value);
  while (s.size() > 1 && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

enum class Order { kRise, kFall, kNotFall, kNotRise };

// Located at `stronger`'s key: the value that breaks the order is the one to fix.
void check_order(const config::YamlMap& stronger, const char* key, double weaker_value,
                 double stronger_value, Order order, const char* weaker_name) {
  bool ok = false;
  const char* what = "";
  switch (order) {
    case Order::kRise:
      ok = stronger_value > weaker_value;
      what = "above";
      break;
    case Order::kFall:
      ok = stronger_value < weaker_value;
      what = "below";
      break;
    case Order::kNotFall:
      ok = stronger_value >= weaker_value;
      what = "at least";
      break;
    case Order::kNotRise:
      ok = stronger_value <= weaker_value;
      what = "at most";
      break;
  }
  if (!ok) {
    stronger.fail_at(key, std::string("must be ") + what + " " + weaker_name + "." + key + " (" +
                              number(weaker_value) + "): the zones are concentric");
  }
}

}  // namespace

Thresholds read_thresholds(config::YamlMap& map) {
  Thresholds t;
  config::YamlMap low = map.required_map("low");
  config::YamlMap medium = map.required_map("medium");
  config::YamlMap strong = map.required_map("strong");
  t.low = read_level(low);
  t.medium = read_level(medium);
  t.strong = read_level(strong);
  const std::pair<const config::YamlMap*, const LevelThresholds*> pairs[] = {{&medium, &t.medium},
                                                                             {&strong, &t.strong}};
  const LevelThresholds* weaker = &t.low;
  const char* weaker_name = "low";
  for (const auto& [m, l] : pairs) {
    check_order(*m, "utilization", weaker->utilization, l->utilization, Order::kRise, weaker_name);
    check_order(*m, "exceedance_time_s", weaker->exceedance_time_s, l->exceedance_time_s,
                Order::kFall, weaker_name);
    check_order(*m, "reaction_time_s", weaker->reaction_time_s, l->reaction_time_s, Order::kNotRise,
                weaker_name);
    check_order(*m, "deceleration_mps2", weaker->deceleration_mps2, l->deceleration_mps2,
                Order::kNotFall, weaker_name);
    check_order(*m, "hazard_utilization", weaker->hazard_utilization, l->hazard_utilization,
                Order::kNotFall, weaker_name);
    weaker = l;
    weaker_name = "medium";
  }
  t.min_on_time_s =
      map.optional_double("min_on_time_s", t.min_on_time_s, config::Bounds::closed(0.0, 60.0));
  t.hold_s = map.optional_double("hold_s", t.hold_s, config::Bounds::closed(0.0, 60.0));
  t.longitudinal_lean_max_rad = map.optional_double(
      "longitudinal_lean_max_rad", t.longitudinal_lean_max_rad, config::Bounds::closed(0.0, 1.0));
  t.ellipse_share = map.optional_double("ellipse_share", t.ellipse_share, {0.0, 1.0, false, true});
  return t;
}

Thresholds load_thresholds_file(const std::string& path) {
  auto map = config::YamlMap::load_file(path);
  Thresholds t = read_thresholds(map);
  map.finish();
  return t;
}

std::string resolve_thresholds_file(config::YamlMap& map, const char* key) {
  return map.required_file(key);
}

ArbiterNodeConfig read_arbiter_node_config(config::YamlMap& map) {
  ArbiterNodeConfig config;
  if (map.has("risk_thresholds_file")) {
    config.thresholds_file = resolve_thresholds_file(map, "risk_thresholds_file");
    config.arbiter.thresholds = load_thresholds_file(config.thresholds_file);
  }
  // Open at the QoS deadline: a heartbeat exactly at it would miss it on any jitter.
  config.heartbeat_period_s = map.optional_double("heartbeat_period_s", config.heartbeat_period_s,
                                                  {0.001, kWarningDeadline_s, true, false});
  Supervision& s = config.arbiter.supervision;
  s.risk_deadline_s =
      map.optional_double("risk_deadline_s", s.risk_deadline_s, {0.0, 60.0, false, true});
  s.state_deadline_s =
      map.optional_double("state_deadline_s", s.state_deadline_s, {0.0, 60.0, false, true});
  try {
    validate(config.arbiter);
  } catch (const std::invalid_argument& e) {
    map.fail(e.what());  // every value was range-checked above; kept as a last guard
  }
  return config;
}

}  // namespace leanguard::arbiter
