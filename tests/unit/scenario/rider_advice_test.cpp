// The rider profiles against synthetic advice on too_fast_bend (90 km/h into R 60 on mu 0.8,
// the bend from s = 100 m to 288.5 m; 1.06 g asked, a slide without a reaction). The advice is
// what a hazard-anchored warning would say: the bend's safe speed at 70 % of its grip,
// v = sqrt(0.7 mu g R), until the bend's end. Given where the braking envelope puts it for the
// profile (docs/model.md section 8's envelope, written here: d = u t_r + (u^2 - v^2) / (2 a_c),
// plus the capture's tail, about v / capture_gain), each profile reaches v by the bend and
// rides it without a loss of control; given at half that distance the late rider is still above
// v at the bend.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>

#include "sim/scenario/scenario.hpp"
#include "sim/scenario/scenario_stepper.hpp"

namespace ls = leanguard::scenario;
namespace lr = leanguard::rider;

namespace {

std::string src(const std::string& p) { return std::string(LEANGUARD_TEST_SOURCE_DIR) + "/" + p; }

constexpr double kBendStart_m = 100.0;
constexpr double kBendEnd_m = 100.0 + 3.14159265358979323846 * 60.0;

struct Outcome {
  bool event = false;
  double speed_at_bend_mps = 0.0;
  double lowest_mps = 1e9;
};

Outcome ride(const std::string& profile, double warn_at_s_m, double safe_mps) {
  ls::Scenario sc = ls::load_scenario(src("config/scenarios/too_fast_bend.yaml"));
  sc.rider = lr::load_rider_parameters(src("config/riders/" + profile + ".yaml"));
  ls::ScenarioStepper stepper(sc);
  Outcome out;
  bool warned = false;
  while (true) {
    const leanguard::wire::TraceRow row = stepper.row();
    if (row.s_m >= kBendStart_m && out.speed_at_bend_mps == 0.0) out.speed_at_bend_mps = row.speed_mps;
    if (row.s_m > kBendStart_m && row.s_m < kBendEnd_m) out.lowest_mps = std::min(out.lowest_mps, row.speed_mps);
    if (!warned && row.s_m >= warn_at_s_m) {
      stepper.set_warning({lr::WarningLevel::kMedium, true, safe_mps, kBendEnd_m - row.s_m});
      warned = true;
    }
    if (stepper.done()) break;
    stepper.advance();
  }
  out.event = stepper.first_event().has_value();
  return out;
}

TEST(RiderAdvice, EachProfileWarnedAtItsEnvelopeRidesTheBend) {
  const double u = 25.0, v = std::sqrt(0.7 * 0.8 * 9.80665 * 60.0);
  for (const char* profile : {"attentive", "average", "late"}) {
    const lr::RiderParameters p = lr::load_rider_parameters(src(std::string("config/riders/") + profile + ".yaml"));
    const double tr = p.warning.reaction_time_s, a = p.warning.deceleration_mps2;
    const double envelope_m = u * tr + (u * u - v * v) / (2.0 * a) + v / p.warning.capture_gain_1ps;
    const Outcome in_time = ride(profile, kBendStart_m - envelope_m, v);
    EXPECT_FALSE(in_time.event) << profile;
    EXPECT_LT(in_time.speed_at_bend_mps, v + 0.5) << profile;
    // Held through the bend: never accelerating back above the advice before its end.
    EXPECT_LT(in_time.lowest_mps, v + 0.5) << profile;
    const Outcome late = ride(profile, kBendStart_m - 0.5 * envelope_m, v);
    std::cout << "[ " << profile << ": envelope " << envelope_m << " m before the bend -> "
              << in_time.speed_at_bend_mps << " m/s at the bend (advice " << v << "), "
              << (in_time.event ? "loss of control" : "no event") << "; at half that distance -> "
              << late.speed_at_bend_mps << " m/s, " << (late.event ? "loss of control" : "no event")
              << " ]\n";
    if (std::string(profile) == "late") {
      EXPECT_GT(late.speed_at_bend_mps, v + 1.0);
    }
  }
}

}  // namespace
