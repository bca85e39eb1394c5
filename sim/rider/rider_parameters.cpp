#include "sim/rider/rider_parameters.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace leanguard::rider {
namespace {

using config::Bounds;
using config::YamlMap;

constexpr double kDeg = std::numbers::pi / 180.0;

// The ranges below are the ones YAML loading and programmatic construction share.
const Bounds kFrequency = {0.05, 50.0, true, true};
const Bounds kDamping = {0.05, 5.0, true, true};
const Bounds kUnit = Bounds::closed(0.0, 1.0);
const Bounds kLeanExponent = Bounds::closed(0.0, 4.0);

void check(const char* key, double value, const Bounds& bounds) {
  if (!std::isfinite(value) || !bounds.contains(value)) {
    throw std::invalid_argument(std::string(key) + ": " + std::to_string(value) + " not in " +
                                bounds.describe());
  }
}

WarningLevel level_from(const std::string& name) {
  if (name == "low") return WarningLevel::kLow;
  if (name == "medium") return WarningLevel::kMedium;
  return WarningLevel::kStrong;
}

}  // namespace

std::string level_name(WarningLevel level) {
  switch (level) {
    case WarningLevel::kNone:
      return "none";
    case WarningLevel::kLow:
      return "low";
    case WarningLevel::kMedium:
      return "medium";
    case WarningLevel::kStrong:
      return "strong";
  }
  return "none";
}

void require_valid(const RiderParameters& p) {
  check("roll_control.natural_frequency_radps", p.roll.natural_frequency_radps, kFrequency);
  check("roll_control.damping_ratio", p.roll.damping_ratio, kDamping);
  check("roll_control.min_schedule_speed_mps", p.roll.min_schedule_speed_mps, {0.5, 20.0});
  check("roll_control.max_steer_rad", p.roll.max_steer_rad, {1 * kDeg, 60 * kDeg});
  check("path_control.preview_time_s", p.path.preview_time_s, {0.0, 3.0});
  check("path_control.min_preview_distance_m", p.path.min_preview_distance_m, {0.0, 50.0});
  check("path_control.preview_window_s", p.path.preview_window_s, {0.0, 3.0});
  check("path_control.natural_frequency_radps", p.path.natural_frequency_radps, kFrequency);
  check("path_control.damping_ratio", p.path.damping_ratio, kDamping);
  // Routh: the third-order offset loop is stable for integral_rate < 2 zeta omega.
  check("path_control.integral_rate_1ps", p.path.integral_rate_1ps,
        {0.0, 2.0 * p.path.damping_ratio * p.path.natural_frequency_radps, true, false});
  check("path_control.max_integral_offset_m", p.path.max_integral_offset_m, {0.0, 10.0});
  check("path_control.max_roll_rad", p.path.max_roll_rad, {5 * kDeg, 70 * kDeg});
  check("speed_control.proportional_gain_1ps", p.speed.proportional_gain_1ps, {0.0, 20.0});
  check("speed_control.integral_gain_1ps2", p.speed.integral_gain_1ps2, {0.0, 20.0});
  check("speed_control.max_acceleration_mps2", p.speed.max_acceleration_mps2, {0.1, 15.0});
  check("speed_control.max_deceleration_mps2", p.speed.max_deceleration_mps2, {0.1, 15.0});
  check("speed_control.front_brake_share", p.speed.front_brake_share, kUnit);
  check("speed_control.drive_grip_share", p.speed.drive_grip_share, kUnit);
  check("chest_control.stiffness_nmprad", p.chest.stiffness_nmprad, {0.0, 1e5});
  check("chest_control.damping_nmsprad", p.chest.damping_nmsprad, {0.0, 1e4});
  check("chest_control.max_torque_nm", p.chest.max_torque_nm, {0.0, 5000.0});
  check("warning_reaction.reaction_time_s", p.warning.reaction_time_s, {0.0, 10.0});
  check("warning_reaction.deceleration_mps2", p.warning.deceleration_mps2, {0.1, 15.0});
  check("warning_reaction.lateral_limit_mps2", p.warning.lateral_limit_mps2, {1.0, 15.0});
  check("warning_reaction.closed_throttle_mps2", p.warning.closed_throttle_mps2, {0.0, 5.0});
  check("warning_reaction.capture_gain_1ps", p.warning.capture_gain_1ps, {0.1, 20.0});
  check("warning_reaction.min_speed_mps", p.warning.min_speed_mps, {0.0, 30.0});
  const std::size_t n = p.roll.schedule_speeds_mps.size();
  if (p.roll.roll_gain_scale.size() != n || p.roll.roll_rate_gain_scale.size() != n) {
    throw std::invalid_argument(
        "roll_control.schedule: speeds_mps, roll_gain_scale and roll_rate_gain_scale need the "
        "same length");
  }
  for (std::size_t i = 0; i < n; ++i) {
    check("roll_control.schedule.speeds_mps", p.roll.schedule_speeds_mps[i], {0.0, 100.0});
    if (i > 0 && !(p.roll.schedule_speeds_mps[i] > p.roll.schedule_speeds_mps[i - 1])) {
      throw std::invalid_argument("roll_control.schedule.speeds_mps: must increase strictly");
    }
    check("roll_control.schedule.roll_gain_scale", p.roll.roll_gain_scale[i], {0.01, 100.0});
    check("roll_control.schedule.roll_rate_gain_scale", p.roll.roll_rate_gain_scale[i],
          {0.01, 100.0});
  }
  check("roll_control.lean_schedule.roll_gain_exponent", p.roll.lean_roll_gain_exponent,
        kLeanExponent);
  check("roll_control.lean_schedule.roll_rate_gain_exponent", p.roll.lean_roll_rate_gain_exponent,
        kLeanExponent);
  if (p.warning.min_level == WarningLevel::kNone) {
    throw std::invalid_argument("warning_reaction.min_level: must be low, medium or strong");
  }
}

RiderParameters read_rider_parameters(YamlMap& doc) {
  RiderParameters p;
  p.name = doc.required_string("name");
  {
    YamlMap m = doc.required_map("roll_control");
    p.roll.natural_frequency_radps = m.required_double("natural_frequency_radps", kFrequency);
    p.roll.damping_ratio = m.required_double("damping_ratio", kDamping);
    p.roll.min_schedule_speed_mps =
        m.optional_double("min_schedule_speed_mps", p.roll.min_schedule_speed_mps, {0.5, 20.0});
    p.roll.max_steer_rad = m.required_double("max_steer_deg", {1.0, 60.0}) * kDeg;
    if (auto schedule = m.optional_map("schedule")) {
      p.roll.schedule_speeds_mps = schedule->required_double_list("speeds_mps", {0.0, 100.0});
      p.roll.roll_gain_scale = schedule->required_double_list("roll_gain_scale", {0.01, 100.0});
      p.roll.roll_rate_gain_scale =
          schedule->required_double_list("roll_rate_gain_scale", {0.01, 100.0});
      const std::size_t n = p.roll.schedule_speeds_mps.size();
      if (p.roll.roll_gain_scale.size() != n) {
        schedule->fail_at("roll_gain_scale", "needs as many values as speeds_mps");
      }
      if (p.roll.roll_rate_gain_scale.size() != n) {
        schedule->fail_at("roll_rate_gain_scale", "needs as many values as speeds_mps");
      }
      for (std::size_t i = 1; i < n; ++i) {
        if (!(p.roll.schedule_speeds_mps[i] > p.roll.schedule_speeds_mps[i - 1])) {
          schedule->fail_at("speeds_mps", "must increase strictly");
        }
      }
      schedule->finish();
    }
    if (auto lean = m.optional_map("lean_schedule")) {
      p.roll.lean_roll_gain_exponent = lean->required_double("roll_gain_exponent", kLeanExponent);
      p.roll.lean_roll_rate_gain_exponent =
          lean->required_double("roll_rate_gain_exponent", kLeanExponent);
      lean->finish();
    }
    m.finish();
  }
  {
    YamlMap m = doc.required_map("path_control");
    p.path.preview_time_s = m.required_double("preview_time_s", {0.0, 3.0});
    p.path.min_preview_distance_m =
        m.optional_double("min_preview_distance_m", p.path.min_preview_distance_m, {0.0, 50.0});
    p.path.preview_window_s =
        m.optional_double("preview_window_s", p.path.preview_window_s, {0.0, 3.0});
    p.path.natural_frequency_radps = m.required_double("natural_frequency_radps", kFrequency);
    p.path.damping_ratio = m.required_double("damping_ratio", kDamping);
    p.path.integral_rate_1ps = m.optional_double(
        "integral_rate_1ps", p.path.integral_rate_1ps,
        {0.0, 2.0 * p.path.damping_ratio * p.path.natural_frequency_radps, true, false});
    p.path.max_integral_offset_m =
        m.optional_double("max_integral_offset_m", p.path.max_integral_offset_m, {0.0, 10.0});
    p.path.max_roll_rad = m.required_double("max_roll_deg", {5.0, 70.0}) * kDeg;
    p.path.tyre_width_correction =
        m.optional_bool("tyre_width_correction", p.path.tyre_width_correction);
    p.path.chest_lean_correction =
        m.optional_bool("chest_lean_correction", p.path.chest_lean_correction);
    m.finish();
  }
  {
    YamlMap m = doc.required_map("speed_control");
    p.speed.proportional_gain_1ps = m.required_double("proportional_gain_1ps", {0.0, 20.0});
    p.speed.integral_gain_1ps2 = m.required_double("integral_gain_1ps2", {0.0, 20.0});
    p.speed.max_acceleration_mps2 = m.required_double("max_acceleration_mps2", {0.1, 15.0});
    p.speed.drive_grip_share =
        m.optional_double("drive_grip_share", p.speed.drive_grip_share, {0.0, 1.0});
    p.speed.max_deceleration_mps2 = m.required_double("max_deceleration_mps2", {0.1, 15.0});
    p.speed.front_brake_share = m.required_double("front_brake_share", kUnit);
    m.finish();
  }
  {
    YamlMap m = doc.required_map("chest_control");
    p.chest.stiffness_nmprad = m.required_double("stiffness_nmprad", {0.0, 1e5});
    p.chest.damping_nmsprad = m.required_double("damping_nmsprad", {0.0, 1e4});
    p.chest.max_torque_nm = m.required_double("max_torque_nm", {0.0, 5000.0});
    m.finish();
  }
  if (auto m = doc.optional_map("warning_reaction")) {
    p.warning.enabled = m->optional_bool("enabled", p.warning.enabled);
    p.warning.min_level =
        level_from(m->optional_choice("min_level", "low", {"low", "medium", "strong"}));
    p.warning.reaction_time_s =
        m->optional_double("reaction_time_s", p.warning.reaction_time_s, {0.0, 10.0});
    p.warning.deceleration_mps2 =
        m->optional_double("deceleration_mps2", p.warning.deceleration_mps2, {0.1, 15.0});
    p.warning.lateral_limit_mps2 =
        m->optional_double("lateral_limit_mps2", p.warning.lateral_limit_mps2, {1.0, 15.0});
    p.warning.closed_throttle_mps2 =
        m->optional_double("closed_throttle_mps2", p.warning.closed_throttle_mps2, {0.0, 5.0});
    p.warning.capture_gain_1ps =
        m->optional_double("capture_gain_1ps", p.warning.capture_gain_1ps, {0.1, 20.0});
    p.warning.min_speed_mps =
        m->optional_double("min_speed_mps", p.warning.min_speed_mps, {0.0, 30.0});
    m->finish();
  }
  doc.finish();
  try {
    require_valid(p);
  } catch (const std::invalid_argument& e) {
    doc.fail(e.what());
  }
  return p;
}

RiderParameters load_rider_parameters(const std::string& path) {
  YamlMap doc = YamlMap::load_file(path);
  return read_rider_parameters(doc);
}

}  // namespace leanguard::rider
