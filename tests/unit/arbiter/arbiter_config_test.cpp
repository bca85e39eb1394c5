// The thresholds file and the node config: the shipped files load with docs/model.md's defaults,
// and every mistake (unknown key, non-monotonic zones, negative times, heartbeat at or above
// the QoS deadline, missing file) is rejected located at its key.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>

#include "components/arbiter/arbiter_config.hpp"
#include "components/common/config/config_error.hpp"
#include "components/common/config/node_config.hpp"

namespace leanguard::arbiter {
namespace {

const std::string kSource = LEANGUARD_TEST_SOURCE_DIR;
const std::string kName = "thresholds.yaml";

const std::string kGood =
    "low:\n"
    "  utilization: 0.6\n"
    "  exceedance_time_s: 5.0\n"
    "  reaction_time_s: 2.5\n"
    "  deceleration_mps2: 2.5\n"
    "  hazard_utilization: 0.7\n"
    "medium:\n"
    "  utilization: 0.75\n"
    "  exceedance_time_s: 3.0\n"
    "  reaction_time_s: 1.5\n"
    "  deceleration_mps2: 3.5\n"
    "  hazard_utilization: 0.85\n"
    "strong:\n"
    "  utilization: 0.9\n"
    "  exceedance_time_s: 1.5\n"
    "  reaction_time_s: 1.0\n"
    "  deceleration_mps2: 5.0\n"
    "  hazard_utilization: 1.0\n";

Thresholds read(const std::string& text) {
  auto map = config::YamlMap::load_string(text, kName);
  Thresholds t = read_thresholds(map);
  map.finish();
  return t;
}

config::ConfigError error_of(const std::string& text) {
  try {
    read(text);
  } catch (const config::ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return config::ConfigError("", 0, 0, "", "");
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// A rider profile's reaction time, read from its file (config/riders, docs/rider.md).
double rider_reaction_time_s(const std::string& name) {
  auto rider = config::YamlMap::load_file(kSource + "/config/riders/" + name + ".yaml");
  auto reaction = rider.required_map("warning_reaction");
  return reaction.required_double("reaction_time_s");
}

TEST(ArbiterConfig, ShippedThresholds) {
  const Thresholds t = load_thresholds_file(kSource + "/config/risk.yaml");
  // The present-state zones of docs/model.md section 9.
  EXPECT_EQ(t.low.utilization, 0.60);
  EXPECT_EQ(t.medium.utilization, 0.75);
  EXPECT_EQ(t.strong.utilization, 0.90);
  EXPECT_EQ(t.low.exceedance_time_s, 5.0);
  EXPECT_EQ(t.medium.exceedance_time_s, 3.0);
  EXPECT_EQ(t.strong.exceedance_time_s, 1.5);
  // Every level still leaves the slowest shipped rider profile its reaction time, and STRONG's
  // hazard lies inside the grip: a bend ridden at its limit is a hazard for it.
  double slowest = 0.0;
  for (const char* rider : {"attentive", "average", "late", "default"})
    slowest = std::max(slowest, rider_reaction_time_s(rider));
  EXPECT_GT(t.strong.reaction_time_s, slowest);
  EXPECT_LT(t.strong.hazard_utilization, 1.0);
  EXPECT_GE(t.medium.reaction_time_s, t.strong.reaction_time_s);
  EXPECT_GE(t.low.reaction_time_s, t.medium.reaction_time_s);
  // LOW comes at least the slowest rider's reaction time before MEDIUM's envelope is crossed
  // (the gap is t_low - t_medium + (u^2 - v^2) (1 / (2 a_low) - 1 / (2 a_medium)) / u, and the
  // second term is >= 0 with LOW's gentler deceleration): a rider acting on LOW is braking
  // before MEDIUM would be shown.
  EXPECT_GE(t.low.reaction_time_s - t.medium.reaction_time_s, slowest);
  EXPECT_LE(t.low.deceleration_mps2, t.medium.deceleration_mps2);
  // A rider who rides the advice overshoots it on a bend's entry (the lean lags the curvature,
  // then passes it: about a tenth more utilization for a while); that must not reach MEDIUM's
  // now trigger, or the warning would rise on a rider doing what he was told.
  EXPECT_LE(t.low.hazard_utilization * 1.1, t.medium.utilization);
  // The same overshoot on a bend ridden at STRONG's aim must stay inside the grip, or STRONG
  // would come after the point where the tyres let go.
  EXPECT_LE(t.strong.hazard_utilization * 1.1, 1.0);
  // The library's built-in defaults agree where the file keeps the contract's suggestions.
  const Thresholds d;
  EXPECT_EQ(d.low.utilization, t.low.utilization);
  EXPECT_EQ(d.medium.deceleration_mps2, t.medium.deceleration_mps2);
  EXPECT_EQ(d.low.hazard_utilization, t.low.hazard_utilization);
  EXPECT_EQ(d.medium.hazard_utilization, t.medium.hazard_utilization);
  EXPECT_EQ(d.ellipse_share, t.ellipse_share);
  EXPECT_EQ(d.strong.exceedance_time_s, t.strong.exceedance_time_s);
}

// A warning can only name a hazard inside the road horizon: the road_map's reach at speed must
// hold the LOW envelope's stopping distance (a longer reaction, a gentler deceleration).
TEST(ArbiterConfig, ShippedHorizonReachHoldsTheLowEnvelope) {
  const Thresholds t = load_thresholds_file(kSource + "/config/risk.yaml");
  auto road_map = config::YamlMap::load_file(kSource + "/config/nodes/road_map.yaml");
  const double reaction_s = road_map.required_double("horizon_reach_reaction_time_s");
  const double deceleration = road_map.required_double("horizon_reach_deceleration_mps2");
  EXPECT_GE(reaction_s, t.low.reaction_time_s);
  EXPECT_LE(deceleration, t.low.deceleration_mps2);
  EXPECT_GT(deceleration, 0.0);
}

TEST(ArbiterConfig, ShippedNodeConfigLoadsTheThresholds) {
  auto map = config::YamlMap::load_file(kSource + "/config/nodes/warning_arbiter.yaml");
  (void)config::read_common_node_keys(map);  // the common keys, read by run_node
  const ArbiterNodeConfig c = read_arbiter_node_config(map);
  (void)map.optional_string_list("supervised_components");  // the node's own (warning_arbiter)
  map.finish();
  EXPECT_EQ(c.thresholds_file, kSource + "/config/risk.yaml");
  EXPECT_EQ(c.heartbeat_period_s, 0.1);
  EXPECT_LT(c.heartbeat_period_s, kWarningDeadline_s);
  EXPECT_EQ(c.arbiter.supervision.risk_deadline_s, 0.1);
  EXPECT_EQ(c.arbiter.supervision.state_deadline_s, 0.2);
  EXPECT_EQ(c.arbiter.thresholds.medium.utilization, 0.75);
}

TEST(ArbiterConfig, ReadsEveryKey) {
  const Thresholds t = read(kGood +
                            "min_on_time_s: 0.25\nhold_s: 0.5\nlongitudinal_lean_max_rad: 0.2\n"
                            "ellipse_share: 0.5\n");
  EXPECT_EQ(t.medium.deceleration_mps2, 3.5);
  EXPECT_EQ(t.medium.reaction_time_s, 1.5);
  EXPECT_EQ(t.medium.hazard_utilization, 0.85);
  EXPECT_EQ(t.ellipse_share, 0.5);
  EXPECT_EQ(t.min_on_time_s, 0.25);
  EXPECT_EQ(t.hold_s, 0.5);
  EXPECT_EQ(t.longitudinal_lean_max_rad, 0.2);
}

TEST(ArbiterConfig, UnknownKeyIsLocated) {
  auto e = error_of(kGood + "hold_time_s: 1.0\n");
  EXPECT_EQ(e.line(), 19);
  EXPECT_EQ(e.key(), "hold_time_s");
  EXPECT_NE(e.reason().find("unknown key"), std::string::npos) << e.what();
  e = error_of(
      replace(kGood, "  deceleration_mps2: 3.5\n", "  deceleration_mps2: 3.5\n  colour: red\n"));
  EXPECT_EQ(e.line(), 12);
  EXPECT_EQ(e.key(), "medium.colour");
}

TEST(ArbiterConfig, NonMonotonicThresholdsAreLocated) {
  auto e = error_of(replace(kGood, "utilization: 0.75", "utilization: 0.55"));
  EXPECT_EQ(e.file(), kName);
  EXPECT_EQ(e.line(), 8);
  EXPECT_EQ(e.key(), "medium.utilization");
  EXPECT_NE(e.reason().find("above low.utilization (0.6)"), std::string::npos) << e.what();
  e = error_of(replace(kGood, "exceedance_time_s: 1.5", "exceedance_time_s: 3.0"));
  EXPECT_EQ(e.line(), 15);
  EXPECT_EQ(e.key(), "strong.exceedance_time_s");
  EXPECT_NE(e.reason().find("below medium.exceedance_time_s (3)"), std::string::npos) << e.what();
  e = error_of(replace(kGood, "deceleration_mps2: 5.0", "deceleration_mps2: 3.0"));
  EXPECT_EQ(e.line(), 17);
  EXPECT_EQ(e.key(), "strong.deceleration_mps2");
  EXPECT_NE(e.reason().find("at least medium.deceleration_mps2 (3.5)"), std::string::npos)
      << e.what();
  e = error_of(replace(kGood, "reaction_time_s: 1.0", "reaction_time_s: 2.0"));
  EXPECT_EQ(e.line(), 16);
  EXPECT_EQ(e.key(), "strong.reaction_time_s");
  e = error_of(replace(kGood, "hazard_utilization: 0.85", "hazard_utilization: 0.6"));
  EXPECT_EQ(e.line(), 12);
  EXPECT_EQ(e.key(), "medium.hazard_utilization");
  // Equal envelopes are allowed (concentric, not strictly).
  EXPECT_NO_THROW(read(replace(kGood, "reaction_time_s: 1.0", "reaction_time_s: 1.5")));
}

TEST(ArbiterConfig, NegativeTimesAreLocated) {
  auto e = error_of(kGood + "hold_s: -0.5\n");
  EXPECT_EQ(e.line(), 19);
  EXPECT_EQ(e.key(), "hold_s");
  e = error_of(kGood + "min_on_time_s: -1\n");
  EXPECT_EQ(e.key(), "min_on_time_s");
  e = error_of(replace(kGood, "exceedance_time_s: 5.0", "exceedance_time_s: -5.0"));
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.key(), "low.exceedance_time_s");
}

TEST(ArbiterConfig, MissingAndMistypedValuesAreLocated) {
  auto e = error_of(replace(kGood, "  utilization: 0.9\n", ""));
  EXPECT_EQ(e.key(), "strong.utilization");
  EXPECT_NE(e.reason().find("missing"), std::string::npos) << e.what();
  e = error_of(replace(kGood, "utilization: 0.6", "utilization: high"));
  EXPECT_EQ(e.line(), 2);
  e = error_of(replace(kGood, "utilization: 0.9", "utilization: 12"));
  EXPECT_EQ(e.key(), "strong.utilization");
  e = error_of("low: 1\n");
  EXPECT_EQ(e.key(), "low");
}

ArbiterNodeConfig read_node(const std::string& text) {
  // Parsed as if it lived in config/nodes/, so the relative thresholds path resolves like the
  // shipped one.
  auto map = config::YamlMap::load_string(text, kSource + "/config/nodes/test_arbiter.yaml");
  ArbiterNodeConfig c = read_arbiter_node_config(map);
  map.finish();
  return c;
}

config::ConfigError node_error_of(const std::string& text) {
  try {
    read_node(text);
  } catch (const config::ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return config::ConfigError("", 0, 0, "", "");
}

TEST(ArbiterNodeConfig, KeysAndBounds) {
  const ArbiterNodeConfig c = read_node(
      "risk_thresholds_file: ../risk.yaml\nheartbeat_period_s: 0.2\nrisk_deadline_s: 0.3\n"
      "state_deadline_s: 0.4\n");
  EXPECT_EQ(c.thresholds_file, kSource + "/config/risk.yaml");
  EXPECT_EQ(c.heartbeat_period_s, 0.2);
  EXPECT_EQ(c.arbiter.supervision.risk_deadline_s, 0.3);
  EXPECT_EQ(c.arbiter.supervision.state_deadline_s, 0.4);
  // Without a thresholds file: docs/model.md's defaults.
  EXPECT_EQ(read_node("heartbeat_period_s: 0.05\n").arbiter.thresholds.low.utilization, 0.6);

  auto e = node_error_of("heartbeat_period_s: 0.5\n");  // at the QoS deadline
  EXPECT_EQ(e.line(), 1);
  EXPECT_EQ(e.key(), "heartbeat_period_s");
  e = node_error_of("risk_deadline_s: 0\n");
  EXPECT_EQ(e.key(), "risk_deadline_s");
  e = node_error_of("state_deadline_s: -1\n");
  EXPECT_EQ(e.key(), "state_deadline_s");
  e = node_error_of("risk_thresholds_file: no_such.yaml\n");
  EXPECT_EQ(e.key(), "risk_thresholds_file");
  EXPECT_NE(e.reason().find("no such file"), std::string::npos) << e.what();
}

TEST(ArbiterNodeConfig, BadThresholdsFileIsLocatedInThatFile) {
  const std::string bad =
      (std::filesystem::path(testing::TempDir()) / "arbiter_bad_thresholds.yaml")
          .lexically_normal()
          .string();
  {
    FILE* f = std::fopen(bad.c_str(), "w");
    ASSERT_NE(f, nullptr);
    const std::string text = replace(kGood, "utilization: 0.9", "utilization: 0.7");
    std::fputs(text.c_str(), f);
    std::fclose(f);
  }
  const auto e = node_error_of("risk_thresholds_file: " + bad + "\n");
  EXPECT_EQ(e.file(), bad);
  EXPECT_EQ(e.line(), 14);
  EXPECT_EQ(e.key(), "strong.utilization");
}

}  // namespace
}  // namespace leanguard::arbiter
