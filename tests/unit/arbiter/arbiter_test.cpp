// Every transition of the arbiter's state machine (docs/arbiter.md): the zones, escalation at
// once, hold before de-escalation, minimum on-time, each cause, UNAVAILABLE for each missing or
// invalid input and recovery, and determinism (same inputs and times -> identical outputs).
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "components/arbiter/arbiter.hpp"
#include "tests/unit/arbiter/arbiter_test_support.hpp"

namespace leanguard::arbiter {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDt = 0.01;  // 100 Hz

using arbiter_test::calm;  // at simulation time seq * kDt
using arbiter_test::with_envelopes;

// calm() for vehicle 1, as a plain function of the seq.
Assessment quiet(std::uint64_t seq) {
  return calm(seq);
}

Assessment with_util(Assessment a, double util) {
  a.util_now_front = util;
  return a;
}

Assessment with_exceedance(Assessment a, double time_s) {
  a.exceedance_ahead = true;
  a.exceed_time_s = time_s;
  a.exceed_distance_m = 20.0 * time_s;
  return a;
}

Thresholds defaults() {
  return {};
}

ArbiterConfig config(double hold_s = 1.0, double min_on_s = 1.5) {
  ArbiterConfig c;
  c.thresholds.hold_s = hold_s;
  c.thresholds.min_on_time_s = min_on_s;
  return c;
}

// Feeds calm-based assessments from seq `from` to `to` (inclusive) with `make`, at their own
// simulation time; returns the last warning.
template <class Make>
Warning feed(Arbiter& arbiter, std::uint64_t from, std::uint64_t to, Make make) {
  Warning w;
  for (std::uint64_t k = from; k <= to; ++k) {
    const Assessment a = make(k);
    w = arbiter.decide(a, a.source_stamp.sim_time_s);
  }
  return w;
}

TEST(ArbiterClassify, ZonesOfUtilization) {
  const Thresholds t = defaults();
  EXPECT_EQ(classify(with_util(calm(1), 0.59), t).level, Level::kNone);
  EXPECT_EQ(classify(with_util(calm(1), 0.60), t).level, Level::kLow);
  EXPECT_EQ(classify(with_util(calm(1), 0.75), t).level, Level::kMedium);
  EXPECT_EQ(classify(with_util(calm(1), 0.90), t).level, Level::kStrong);
  // Every one of the four utilizations counts.
  Assessment a = calm(1);
  a.util_equ_rear = 0.8;
  EXPECT_EQ(classify(a, t).level, Level::kMedium);
  a = calm(1);
  a.util_now_rear = 0.95;
  EXPECT_EQ(classify(a, t).level, Level::kStrong);
  EXPECT_EQ(classify(calm(1), t).cause, Cause::kNone);
}

TEST(ArbiterClassify, ZonesOfExceedanceTime) {
  const Thresholds t = defaults();
  EXPECT_EQ(classify(with_exceedance(calm(1), 5.1), t).level, Level::kNone);
  EXPECT_EQ(classify(with_exceedance(calm(1), 5.0), t).level, Level::kLow);
  EXPECT_EQ(classify(with_exceedance(calm(1), 3.0), t).level, Level::kMedium);
  EXPECT_EQ(classify(with_exceedance(calm(1), 1.5), t).level, Level::kStrong);
  EXPECT_EQ(classify(with_exceedance(calm(1), 0.0), t).level, Level::kStrong);
  // A vehicle that does not move never reaches it.
  EXPECT_EQ(classify(with_exceedance(calm(1), kInf), t).level, Level::kNone);
  // The time counts only with an exceedance ahead.
  Assessment a = calm(1);
  a.exceed_time_s = 1.0;
  EXPECT_EQ(classify(a, t).level, Level::kNone);
}

TEST(ArbiterClassify, ZonesOfTheBrakingEnvelopes) {
  const Thresholds t = defaults();
  // Speed 20: above an envelope means that level's rider is no longer in time.
  EXPECT_EQ(classify(with_envelopes(calm(1), 20.0, 20.0, 20.0), t).level, Level::kNone);
  EXPECT_EQ(classify(with_envelopes(calm(1), 19.0, 20.0, 20.0), t).level, Level::kLow);
  EXPECT_EQ(classify(with_envelopes(calm(1), 18.0, 19.9, 20.0), t).level, Level::kMedium);
  EXPECT_EQ(classify(with_envelopes(calm(1), 17.0, 18.0, 19.0), t).level, Level::kStrong);
  EXPECT_EQ(classify(with_envelopes(calm(1), 17.0, 18.0, 19.0), t).cause, Cause::kCurveAhead);
  // The cap limits what the envelopes alone ask for; it is reported uncapped.
  const RawDecision capped = classify(with_envelopes(calm(1), 17.0, 18.0, 19.0), t, Level::kLow);
  EXPECT_EQ(capped.level, Level::kLow);
  EXPECT_EQ(capped.envelope_level, Level::kStrong);
  // Envelopes without a hazard are not read.
  Assessment a = with_envelopes(calm(1), 17.0, 18.0, 19.0);
  a.hazard_ahead = false;
  EXPECT_EQ(classify(a, t).level, Level::kNone);
}

TEST(ArbiterClassify, BrakingSufficesIsTheConstantDecelerationTest) {
  // 20 -> 15 m/s over 100 m needs (400 - 225) / 200 = 0.875 m/s^2.
  Assessment a = with_envelopes(calm(1), 17.0, 18.0, 19.0);
  a.ax_mps2 = -0.87;
  EXPECT_FALSE(braking_suffices(a));
  a.ax_mps2 = -0.875;
  EXPECT_TRUE(braking_suffices(a));
  a.ax_mps2 = 1.0;
  EXPECT_FALSE(braking_suffices(a));
  a.speed_mps = 15.0;  // at the safe speed already
  EXPECT_TRUE(braking_suffices(a));
  a.speed_mps = 20.0;
  a.s_m = 100.0;  // at the binding point and too fast: nothing suffices
  a.ax_mps2 = -9.0;
  EXPECT_FALSE(braking_suffices(a));
  EXPECT_TRUE(braking_suffices(calm(1)));  // no hazard
}

TEST(ArbiterClassify, EachCause) {
  const Thresholds t = defaults();
  EXPECT_EQ(classify(with_util(calm(1), 0.8), t).cause, Cause::kCurrentLean);
  EXPECT_EQ(classify(with_exceedance(calm(1), 2.0), t).cause, Cause::kCurveAhead);
  // Upright and near the ellipse: the braking/acceleration uses the grip.
  Assessment upright = with_util(calm(1), 0.8);
  upright.phi_equ_rad = 0.05;
  EXPECT_EQ(classify(upright, t).cause, Cause::kLongitudinalDemand);
  upright.phi_equ_rad = -0.05;
  EXPECT_EQ(classify(upright, t).cause, Cause::kLongitudinalDemand);
  // No admissible lean at all: STRONG, longitudinal.
  Assessment over = calm(1);
  over.status = RiskStatus::kNoAdmissibleLean;
  EXPECT_EQ(classify(over, t).level, Level::kStrong);
  EXPECT_EQ(classify(over, t).cause, Cause::kLongitudinalDemand);
  // The higher trigger names the cause; a tie goes to the present.
  EXPECT_EQ(classify(with_exceedance(with_util(calm(1), 0.65), 1.0), t).cause, Cause::kCurveAhead);
  EXPECT_EQ(classify(with_exceedance(with_util(calm(1), 0.95), 4.0), t).cause, Cause::kCurrentLean);
  EXPECT_EQ(classify(with_exceedance(with_util(calm(1), 0.8), 2.0), t).cause, Cause::kCurrentLean);
}

// An assessment whose friction ellipse holds the lateral share `lateral` at both tyres while the
// vehicle accelerates at ax on mu_x 0.8 (paper split: the longitudinal share ax / (g mu_x) at
// both): utilization sqrt(lateral^2 + (ax / (g mu_x))^2), the largest at the front.
Assessment on_ellipse(Assessment a, double lateral, double ax_mps2) {
  constexpr double kG = 9.80665;
  a.mu_x_map = a.mu_y_map = 0.8;
  a.ax_mps2 = ax_mps2;
  const double longitudinal = ax_mps2 / (kG * 0.8);
  const double util = std::hypot(lateral, longitudinal);
  a.util_now_front = util;
  a.util_now_rear = 0.9 * util;
  a.util_equ_front = a.util_equ_rear = 0.95 * util;
  return a;
}

TEST(ArbiterClassify, LateralUtilizationIsTheEllipseWithoutTheLongitudinalTerm) {
  EXPECT_NEAR(lateral_utilization(on_ellipse(calm(1), 0.5, -4.9)), 0.5, 1e-12);
  EXPECT_NEAR(lateral_utilization(on_ellipse(calm(1), 0.3, 2.0)), 0.3, 1e-12);
  EXPECT_NEAR(lateral_utilization(on_ellipse(calm(1), 0.7, 0.0)), 0.7, 1e-15);
  // Upright braking: nothing left for the lean.
  EXPECT_NEAR(lateral_utilization(on_ellipse(calm(1), 0.0, -6.0)), 0.0, 1e-7);
  // Without a mapped adhesion there is nothing to take off.
  Assessment unknown = on_ellipse(calm(1), 0.5, -4.9);
  unknown.mu_x_map = 0.0;
  EXPECT_EQ(lateral_utilization(unknown), unknown.util_now_front);
}

TEST(ArbiterClassify, BrakingForTheAdviceCountsOnlyTheLeansShareBelowStrong) {
  const Thresholds t = defaults();
  // Half the grip for the lean, braking to 0.8 in all: MEDIUM's utilization, but the lean's own
  // share is below LOW's.
  const Assessment braking = on_ellipse(calm(1), 0.5, -4.9);
  ASSERT_GT(braking.util_now_front, t.medium.utilization);
  ASSERT_LT(braking.util_now_front, t.strong.utilization);
  EXPECT_EQ(classify(braking, t).level, Level::kMedium);
  EXPECT_EQ(classify(braking, t, Level::kStrong, true).level, Level::kNone);
  // The lean alone at MEDIUM's utilization: MEDIUM, braking or not.
  const Assessment leaned = on_ellipse(calm(1), 0.78, -2.4);
  EXPECT_EQ(classify(leaned, t, Level::kStrong, true).level, Level::kMedium);
  EXPECT_EQ(classify(leaned, t, Level::kStrong, true).cause, Cause::kCurrentLean);
  // STRONG's utilization is shown whatever takes the grip.
  const Assessment hard = on_ellipse(calm(1), 0.5, -6.0);
  ASSERT_GE(hard.util_now_front, t.strong.utilization);
  EXPECT_EQ(classify(hard, t, Level::kStrong, true).level, Level::kStrong);
}

TEST(ArbiterClassify, InvalidInputAndMissingHorizon) {
  const Thresholds t = defaults();
  Assessment invalid = calm(1);
  invalid.status = RiskStatus::kInvalidInput;
  EXPECT_EQ(classify(invalid, t).level, Level::kUnavailable);
  EXPECT_EQ(classify(invalid, t).reason, UnavailableReason::kInvalidInput);
  for (HorizonStatus h : {HorizonStatus::kMissing, HorizonStatus::kStale}) {
    Assessment a = with_exceedance(calm(1), 1.0);  // a stale preview is not believed
    a.horizon_status = h;
    EXPECT_EQ(classify(a, t).level, Level::kUnavailable);
    EXPECT_EQ(classify(a, t).reason, UnavailableReason::kHorizonMissing);
    // A present danger is still shown, with the reason.
    a = with_util(a, 0.8);
    EXPECT_EQ(classify(a, t).level, Level::kMedium);
    EXPECT_EQ(classify(a, t).reason, UnavailableReason::kHorizonMissing);
  }
  Assessment short_horizon = with_exceedance(calm(1), 1.0);
  short_horizon.horizon_status = HorizonStatus::kShort;  // the road ends: still the map's truth
  EXPECT_EQ(classify(short_horizon, t).level, Level::kStrong);
}

TEST(Arbiter, EscalatesAtOnce) {
  Arbiter arbiter(config());
  EXPECT_EQ(feed(arbiter, 1, 50, quiet).level, Level::kNone);
  Warning w = arbiter.decide(with_util(calm(51), 0.65), calm(51).source_stamp.sim_time_s);
  EXPECT_EQ(w.level, Level::kLow);
  EXPECT_EQ(w.level_since_s, calm(51).source_stamp.sim_time_s);
  EXPECT_EQ(w.level_changes, 1u);
  // Straight past MEDIUM to STRONG within the LOW's minimum on-time.
  w = arbiter.decide(with_util(calm(52), 0.95), calm(52).source_stamp.sim_time_s);
  EXPECT_EQ(w.level, Level::kStrong);
  EXPECT_EQ(w.cause, Cause::kCurrentLean);
  EXPECT_EQ(w.level_changes, 2u);
  EXPECT_EQ(w.seq, 52u);
}

TEST(Arbiter, HoldsBeforeDeEscalating) {
  Arbiter arbiter(config(/*hold_s=*/1.0, /*min_on_s=*/0.0));
  feed(arbiter, 1, 100, [](std::uint64_t k) { return with_util(calm(k), 0.8); });  // MEDIUM
  // Calm from seq 101 (t = 1.01 s): MEDIUM stays for the hold ...
  Warning w = feed(arbiter, 101, 200, quiet);  // t = 2.00 s: 0.99 s of calm
  EXPECT_EQ(w.level, Level::kMedium);
  EXPECT_EQ(w.cause, Cause::kCurrentLean);
  // ... and drops once the hold has passed (the exact boundary sample is left out: 1.0 s
  // of 0.01 s steps is not exact in binary).
  w = feed(arbiter, 201, 202, quiet);
  EXPECT_EQ(w.level, Level::kNone);
  EXPECT_EQ(w.cause, Cause::kNone);
  EXPECT_GE(w.level_since_s, calm(201).source_stamp.sim_time_s);
  EXPECT_EQ(w.level_changes, 2u);
}

TEST(Arbiter, HoldRestartsWhenTheInputsReturn) {
  Arbiter arbiter(config(1.0, 0.0));
  feed(arbiter, 1, 10, [](std::uint64_t k) { return with_util(calm(k), 0.8); });
  feed(arbiter, 11, 90, quiet);                                                    // 0.8 s calm
  feed(arbiter, 91, 91, [](std::uint64_t k) { return with_util(calm(k), 0.8); });  // MEDIUM again
  Warning w = feed(arbiter, 92, 190, quiet);  // 0.98 s since the first calm after the blip
  EXPECT_EQ(w.level, Level::kMedium);
  w = feed(arbiter, 191, 193, quiet);
  EXPECT_EQ(w.level, Level::kNone);
}

TEST(Arbiter, DeEscalatesToTheHighestLevelAskedForDuringTheHold) {
  Arbiter arbiter(config(1.0, 0.0));
  feed(arbiter, 1, 10, [](std::uint64_t k) { return with_util(calm(k), 0.95); });  // STRONG
  // One LOW among the calm: STRONG goes to LOW first, then NONE after a hold of its own.
  feed(arbiter, 11, 20, quiet);
  feed(arbiter, 21, 21, [](std::uint64_t k) { return with_util(calm(k), 0.65); });
  Warning w = feed(arbiter, 22, 110, quiet);  // t = 1.10: 0.99 s since seq 11 (t = 0.11)
  EXPECT_EQ(w.level, Level::kStrong);
  w = feed(arbiter, 111, 112, quiet);
  EXPECT_EQ(w.level, Level::kLow);
  EXPECT_EQ(w.cause, Cause::kCurrentLean);
  w = feed(arbiter, 113, 210, quiet);  // < 1 s after the step to LOW
  EXPECT_EQ(w.level, Level::kLow);
  w = feed(arbiter, 211, 214, quiet);
  EXPECT_EQ(w.level, Level::kNone);
  EXPECT_EQ(w.level_changes, 3u);
}

TEST(Arbiter, MinimumOnTime) {
  // Hold 0.2 s, on-time 1.0 s: a short STRONG still shows for 1 s.
  Arbiter arbiter(config(0.2, 1.0));
  feed(arbiter, 1, 10, quiet);
  Warning w =
      arbiter.decide(with_util(calm(11), 0.95), calm(11).source_stamp.sim_time_s);  // t = 0.11
  EXPECT_EQ(w.level, Level::kStrong);
  w = feed(arbiter, 12, 110, quiet);  // t = 1.10: on for 0.99 s, hold long passed
  EXPECT_EQ(w.level, Level::kStrong);
  w = feed(arbiter, 111, 112, quiet);  // t = 1.12: on for 1.01 s
  EXPECT_EQ(w.level, Level::kNone);
}

// The hysteresis rules on the current-ax exceedance alone (no hazard at the steady safe speed,
// so no held advice): LOW from t = 0, the inputs ask for NONE from t = 1.0, LOW drops to NONE
// once the hold (1 s) and the minimum on-time (1.5 s) have passed, at t = 2.0; an exceedance
// 2.1 s ahead on the next sample gives MEDIUM at once (the rise needs no hold, and there is no
// minimum off-time). With a hazard the held advice keeps LOW instead (ArbiterRide).
TEST(Arbiter, DeEscalationAfterTheHoldThenImmediateEscalation) {
  constexpr double dt = 0.005;  // 200 Hz, the scenario's rate
  auto at = [&](std::uint64_t k, Assessment a) {
    a.seq = k;
    a.source_stamp.sim_time_s = dt * static_cast<double>(k);
    return a;
  };
  Arbiter arbiter(config(/*hold_s=*/1.0, /*min_on_s=*/1.5));
  Warning w;
  for (std::uint64_t k = 0; k < 200; ++k) {  // t < 1.0: exceedance 4 s ahead -> LOW
    const Assessment a = at(k, with_exceedance(calm(k), 4.0 - dt * static_cast<double>(k)));
    w = arbiter.decide(a, a.source_stamp.sim_time_s);
    ASSERT_EQ(w.level, Level::kLow) << k;
  }
  EXPECT_EQ(w.cause, Cause::kCurveAhead);
  for (std::uint64_t k = 200; k < 399; ++k) {  // braking: nothing ahead; held for 1 s
    const Assessment a = at(k, calm(k));
    w = arbiter.decide(a, a.source_stamp.sim_time_s);
    ASSERT_EQ(w.level, Level::kLow) << k;
  }
  // t = 2.0 (the hold's boundary, exact in the 0.005 s steps' rounding or not) or 2.005.
  std::uint64_t k = 399;
  for (; k < 402 && w.level == Level::kLow; ++k) {
    const Assessment a = at(k, calm(k));
    w = arbiter.decide(a, a.source_stamp.sim_time_s);
  }
  ASSERT_EQ(w.level, Level::kNone);
  EXPECT_EQ(w.level_changes, 2u);
  const double none_since = w.level_since_s;
  EXPECT_NEAR(none_since, 2.0, dt + 1e-12);
  // Next sample: exceedance 2.14 s ahead (MEDIUM's 3 s) -> MEDIUM at once.
  const Assessment a = at(k, with_exceedance(calm(k), 2.14));
  w = arbiter.decide(a, a.source_stamp.sim_time_s);
  EXPECT_EQ(w.level, Level::kMedium);
  EXPECT_EQ(w.cause, Cause::kCurveAhead);
  EXPECT_EQ(w.level_changes, 3u);
  EXPECT_DOUBLE_EQ(w.level_since_s, a.source_stamp.sim_time_s);
  EXPECT_NEAR(w.level_since_s - none_since, dt, 1e-12);
}

TEST(Arbiter, NoHysteresisMeansImmediateDrop) {
  Arbiter arbiter(config(0.0, 0.0));
  EXPECT_EQ(arbiter.decide(with_util(calm(1), 0.8), 0.01).level, Level::kMedium);
  EXPECT_EQ(arbiter.decide(calm(2), 0.02).level, Level::kNone);
}

TEST(Arbiter, CausesOnTheWarning) {
  Arbiter arbiter(config(0.0, 0.0));
  EXPECT_EQ(arbiter.decide(with_util(calm(1), 0.8), 0.01).cause, Cause::kCurrentLean);
  EXPECT_EQ(arbiter.decide(with_exceedance(calm(2), 2.0), 0.02).cause, Cause::kCurveAhead);
  Assessment braking = with_util(calm(3), 0.8);
  braking.phi_equ_rad = 0.0;
  EXPECT_EQ(arbiter.decide(braking, 0.03).cause, Cause::kLongitudinalDemand);
  Assessment over = calm(4);
  over.status = RiskStatus::kNoAdmissibleLean;
  const Warning w = arbiter.decide(over, 0.04);
  EXPECT_EQ(w.level, Level::kStrong);
  EXPECT_EQ(w.cause, Cause::kLongitudinalDemand);
}

TEST(Arbiter, AdviceOnlyWithAHazard) {
  Arbiter arbiter(config());
  // The present course runs out of grip, but no hazard at the steady safe speed: where and
  // when, without a recommended speed (the current-ax preview is no basis for advice).
  Warning w = arbiter.decide(with_exceedance(calm(1), 2.5), 0.01);
  EXPECT_EQ(w.level, Level::kMedium);
  EXPECT_FALSE(w.has_recommendation);
  EXPECT_EQ(w.recommended_speed_mps, 0.0);
  EXPECT_EQ(w.binding_distance_m, 50.0);
  EXPECT_EQ(w.time_to_binding_s, 2.5);
  // Nothing ahead: nothing to say, even with the old safe speed on the assessment.
  w = arbiter.decide(calm(2), 0.02);
  EXPECT_FALSE(w.has_recommendation);
  EXPECT_EQ(w.recommended_speed_mps, 0.0);
  EXPECT_EQ(w.binding_distance_m, 0.0);
  // The present lean near the limit, no hazard: a warning, no recommended speed.
  w = arbiter.decide(with_util(calm(3), 0.8), 0.03);
  EXPECT_EQ(w.level, Level::kMedium);
  EXPECT_FALSE(w.has_recommendation);
  EXPECT_EQ(w.recommended_speed_mps, 0.0);
  // A hazard whose LOW envelope the speed exceeds: named, with its distances.
  Assessment h = with_envelopes(calm(4), 19.0, 20.0, 20.0);
  h.s_m = 30.0;
  w = arbiter.decide(h, 0.04);
  EXPECT_TRUE(w.has_recommendation);
  EXPECT_EQ(w.recommended_speed_mps, 15.0);
  EXPECT_EQ(w.hazard_start_s_m, 100.0);
  EXPECT_EQ(w.hazard_end_s_m, 150.0);
  EXPECT_EQ(w.hazard_distance_m, 70.0);
  EXPECT_EQ(w.hazard_end_distance_m, 120.0);
  EXPECT_EQ(w.binding_distance_m, 70.0);
  EXPECT_EQ(w.time_to_binding_s, 3.5);
}

TEST(Arbiter, ARiderBrakingForTheAdviceIsNotWarnedForTheBraking) {
  // LOW for the hazard at s 100 m (recommended 15 m/s); the rider brakes at 4.9 m/s^2 leaned
  // (lateral share 0.5, utilization 0.8, MEDIUM's) on his way down from 20 m/s.
  const auto warned = [](std::uint64_t k) {
    return with_envelopes(calm(k), 19.0, 20.0, 20.0);
  };
  const auto braking = [&](std::uint64_t k, double speed_mps) {
    Assessment a = on_ellipse(warned(k), 0.5, -4.9);
    a.speed_mps = speed_mps;
    a.s_m = 0.2 * static_cast<double>(k);
    return a;
  };
  Arbiter arbiter(config());
  EXPECT_EQ(feed(arbiter, 1, 10, warned).level, Level::kLow);
  const Warning w = feed(arbiter, 11, 60, [&](std::uint64_t k) { return braking(k, 19.0); });
  EXPECT_EQ(w.level, Level::kLow);
  EXPECT_EQ(w.level_changes, 1u);
  EXPECT_TRUE(w.has_recommendation);

  // The same braking with no advice shown, or below the recommended speed, or the same
  // utilization while accelerating: MEDIUM.
  Arbiter unwarned(config());
  EXPECT_EQ(unwarned.decide(on_ellipse(calm(1), 0.5, -4.9), 0.01).level, Level::kMedium);
  Arbiter slow(config());
  feed(slow, 1, 10, warned);
  EXPECT_EQ(slow.decide(braking(11, 14.0), 0.11).level, Level::kMedium);
  Arbiter accelerating(config());
  feed(accelerating, 1, 10, warned);
  Assessment pushing = on_ellipse(warned(11), 0.5, 4.9);
  EXPECT_EQ(accelerating.decide(pushing, 0.11).level, Level::kMedium);
}

TEST(Arbiter, AHazardNoLevelAsksForIsNotAdvice) {
  Arbiter arbiter(config());
  // Speed above v_safe far ahead, but within every envelope: no warning, no advice.
  const Warning w = arbiter.decide(with_envelopes(calm(1), 20.0, 20.0, 20.0), 0.01);
  EXPECT_EQ(w.level, Level::kNone);
  EXPECT_FALSE(w.has_recommendation);
}

TEST(Arbiter, UnavailableWhenAssessmentsStopAndRecovery) {
  ArbiterConfig c = config();
  c.supervision.risk_deadline_s = 0.1;
  Arbiter arbiter(c);
  feed(arbiter, 1, 100, [](std::uint64_t k) { return with_util(calm(k), 0.8); });  // t = 1.00
  EXPECT_TRUE(arbiter.supervise(1.09).empty());  // within the deadline: still fine
  const std::vector<Warning> changed = arbiter.supervise(1.1001);
  ASSERT_EQ(changed.size(), 1u);
  EXPECT_EQ(changed[0].level, Level::kUnavailable);
  EXPECT_EQ(changed[0].reason, UnavailableReason::kRiskMissing);
  EXPECT_EQ(changed[0].seq, 100u);  // the last assessment decided on
  EXPECT_EQ(changed[0].recommended_speed_mps, 0.0);
  EXPECT_NEAR(changed[0].level_since_s, 1.1001, 1e-12);
  EXPECT_TRUE(arbiter.supervise(1.5).empty());  // reported once, not again
  EXPECT_EQ(arbiter.current(1)->level, Level::kUnavailable);
  // Inputs return: the level they ask for at once, no hold (UNAVAILABLE is not on the scale).
  Warning w = arbiter.decide(calm(151), 1.51);
  EXPECT_EQ(w.level, Level::kNone);
  EXPECT_EQ(w.reason, UnavailableReason::kNone);
  w = arbiter.decide(with_util(calm(152), 0.65), 1.52);
  EXPECT_EQ(w.level, Level::kLow);
}

TEST(Arbiter, OnlyTheSilentVehicleTurnsUnavailable) {
  Arbiter arbiter(config());
  for (std::uint64_t k = 1; k <= 50; ++k) {
    arbiter.decide(calm(k, 1), kDt * static_cast<double>(k));
    arbiter.decide(calm(k, 2), kDt * static_cast<double>(k));
  }
  for (std::uint64_t k = 51; k <= 80; ++k) arbiter.decide(calm(k, 1), kDt * static_cast<double>(k));
  const std::vector<Warning> changed = arbiter.supervise(0.80);
  ASSERT_EQ(changed.size(), 1u);
  EXPECT_EQ(changed[0].vehicle_id, 2u);
  EXPECT_EQ(arbiter.current(1)->level, Level::kNone);
}

TEST(Arbiter, UnavailableWhenTheStateBehindStopsAndRecovery) {
  ArbiterConfig c = config();
  c.supervision.state_deadline_s = 0.2;
  Arbiter arbiter(c);
  feed(arbiter, 1, 10, quiet);
  // The same state assessed again and again (seq 10): fine until the state deadline ...
  Warning w;
  for (int i = 1; i <= 19; ++i) w = arbiter.decide(calm(10), 0.10 + kDt * i);  // t = 0.29
  EXPECT_EQ(w.level, Level::kNone);
  w = arbiter.decide(calm(10), 0.31);
  EXPECT_EQ(w.level, Level::kUnavailable);
  EXPECT_EQ(w.reason, UnavailableReason::kStateMissing);
  // ... and supervise() sees it too, without another assessment.
  Arbiter other(c);
  feed(other, 1, 10, quiet);
  other.decide(calm(10), 0.25);
  const auto changed = other.supervise(0.31);
  ASSERT_EQ(changed.size(), 1u);
  EXPECT_EQ(changed[0].reason, UnavailableReason::kStateMissing);
  // The state advances again: recovered.
  w = arbiter.decide(calm(11), 0.32);
  EXPECT_EQ(w.level, Level::kNone);
  EXPECT_EQ(w.reason, UnavailableReason::kNone);
}

TEST(Arbiter, RiskMissingOutranksStateMissing) {
  ArbiterConfig c = config();
  c.supervision.risk_deadline_s = 0.1;
  c.supervision.state_deadline_s = 0.05;
  Arbiter arbiter(c);
  arbiter.decide(calm(1), 0.0);
  ASSERT_EQ(arbiter.supervise(0.06).at(0).reason, UnavailableReason::kStateMissing);
  ASSERT_EQ(arbiter.supervise(0.11).at(0).reason, UnavailableReason::kRiskMissing);
}

// next_supervision_s is the deadline supervise() acts past: nothing changes a moment before
// it, the warning changes a moment after; in turn the state deadline, then the risk deadline; once
// RISK_MISSING is told, nothing is due until an input comes.
TEST(Arbiter, NextSupervisionIsTheDeadlineSuperviseActsJustPast) {
  ArbiterConfig c = config();
  c.supervision.risk_deadline_s = 0.1;
  c.supervision.state_deadline_s = 0.2;
  Arbiter arbiter(c);
  EXPECT_EQ(arbiter.next_supervision_s(), std::numeric_limits<double>::infinity());
  arbiter.decide(calm(10), 1.0);
  arbiter.decide(calm(10), 1.15);  // the same state again: it stopped at 1.0
  double due_s = arbiter.next_supervision_s();
  EXPECT_DOUBLE_EQ(due_s, 1.2);  // the state's, before the risk's 1.25
  EXPECT_TRUE(arbiter.supervise(due_s - 1e-6).empty());
  auto changed = arbiter.supervise(due_s + 1e-6);
  ASSERT_EQ(changed.size(), 1u);
  EXPECT_EQ(changed[0].reason, UnavailableReason::kStateMissing);
  due_s = arbiter.next_supervision_s();
  EXPECT_DOUBLE_EQ(due_s, 1.25);
  EXPECT_TRUE(arbiter.supervise(due_s - 1e-6).empty());
  changed = arbiter.supervise(due_s + 1e-6);
  ASSERT_EQ(changed.size(), 1u);
  EXPECT_EQ(changed[0].reason, UnavailableReason::kRiskMissing);
  EXPECT_EQ(arbiter.next_supervision_s(), std::numeric_limits<double>::infinity());
  arbiter.decide(calm(11), 2.0);  // back: due again from this input
  EXPECT_DOUBLE_EQ(arbiter.next_supervision_s(), 2.1);
}

TEST(Arbiter, InvalidInputAndMissingHorizonAndRecovery) {
  Arbiter arbiter(config());
  feed(arbiter, 1, 10, [](std::uint64_t k) { return with_util(calm(k), 0.8); });
  Assessment invalid = calm(11);
  invalid.status = RiskStatus::kInvalidInput;
  Warning w = arbiter.decide(invalid, 0.11);
  EXPECT_EQ(w.level, Level::kUnavailable);  // at once, not held
  EXPECT_EQ(w.reason, UnavailableReason::kInvalidInput);
  Assessment no_horizon = calm(12);
  no_horizon.horizon_status = HorizonStatus::kMissing;
  w = arbiter.decide(no_horizon, 0.12);
  EXPECT_EQ(w.level, Level::kUnavailable);
  EXPECT_EQ(w.reason, UnavailableReason::kHorizonMissing);
  EXPECT_EQ(w.level_changes, 2u);  // NONE->MEDIUM, MEDIUM->UNAVAILABLE; the reason changed only
  EXPECT_EQ(arbiter.decide(calm(13), 0.13).level, Level::kNone);
}

TEST(Arbiter, SameMessageComparesWhatTheRiderSees) {
  Warning a, b;
  EXPECT_TRUE(same_message(a, b));
  b.binding_distance_m = 30.0;  // changes every sample; the rider acts on the rest
  EXPECT_TRUE(same_message(a, b));
  b.recommended_speed_mps = 3.0;  // a new speed to hold
  EXPECT_FALSE(same_message(a, b));
  b = a;
  b.has_recommendation = true;
  EXPECT_FALSE(same_message(a, b));
  b = a;
  b.cause = Cause::kCurveAhead;
  EXPECT_FALSE(same_message(a, b));
}

TEST(ArbiterValidation, RejectsCorruptSamples) {
  EXPECT_EQ(find_invalid_field(calm(1)), nullptr);
  Assessment a = calm(1);
  a.safe_speed_mps = kInf;
  a.required_decel_mps2 = kInf;
  a.exceed_time_s = kInf;
  EXPECT_EQ(find_invalid_field(a), nullptr);  // documented infinities

  DropReason reason = DropReason::kNone;
  a = calm(1);
  a.util_now_front = std::numeric_limits<double>::quiet_NaN();
  EXPECT_STREQ(find_invalid_field(a, &reason), "util_now_front");
  EXPECT_EQ(reason, DropReason::kNonFinite);
  a = calm(1);
  a.safe_speed_mps = std::numeric_limits<double>::quiet_NaN();
  EXPECT_STREQ(find_invalid_field(a, &reason), "safe_speed_mps");
  a = calm(1);
  a.source_stamp.sim_time_s = kInf;
  EXPECT_STREQ(find_invalid_field(a, &reason), "source_sim_time_s");
  a = calm(1);
  a.required_decel_mps2 = -kInf;
  EXPECT_STREQ(find_invalid_field(a, &reason), "required_decel_mps2");
  a = calm(1);
  a.exceed_distance_m = -1.0;
  EXPECT_STREQ(find_invalid_field(a, &reason), "exceed_distance_m");
  EXPECT_EQ(reason, DropReason::kOutOfRange);
  a = calm(1);
  a.peak_util = 1000.0;
  EXPECT_STREQ(find_invalid_field(a, &reason), "peak_util");
  a = with_envelopes(calm(1), 17.0, 18.0, 19.0);
  EXPECT_EQ(find_invalid_field(a), nullptr);
  a.envelope_medium_mps = std::numeric_limits<double>::quiet_NaN();
  EXPECT_STREQ(find_invalid_field(a, &reason), "envelope_medium_mps");
  EXPECT_EQ(reason, DropReason::kNonFinite);
  a = with_envelopes(calm(1), 17.0, 18.0, 19.0);
  a.hazard_safe_speed_mps = -1.0;
  EXPECT_STREQ(find_invalid_field(a, &reason), "hazard_safe_speed_mps");
  a = with_envelopes(calm(1), 17.0, 18.0, 19.0);
  a.ax_mps2 = kInf;
  EXPECT_STREQ(find_invalid_field(a, &reason), "ax_mps2");
  a = with_envelopes(calm(1), 17.0, 18.0, 19.0);
  a.hazard_binding_s_m = 200.0;  // beyond the stretch's end
  EXPECT_STREQ(find_invalid_field(a, &reason), "hazard_binding_s_m");
  EXPECT_EQ(reason, DropReason::kOutOfRange);
}

TEST(ArbiterValidation, RejectsInconsistentConfig) {
  EXPECT_NO_THROW(Arbiter{ArbiterConfig{}});
  ArbiterConfig c;
  c.thresholds.medium.utilization = 0.5;
  EXPECT_THROW(Arbiter{c}, std::invalid_argument);
  c = {};
  c.thresholds.strong.exceedance_time_s = 4.0;
  EXPECT_THROW(Arbiter{c}, std::invalid_argument);
  c = {};
  c.thresholds.hold_s = -1.0;
  EXPECT_THROW(Arbiter{c}, std::invalid_argument);
  c = {};
  c.thresholds.strong.reaction_time_s = 2.0;  // later than MEDIUM's
  EXPECT_THROW(Arbiter{c}, std::invalid_argument);
  c = {};
  c.thresholds.medium.deceleration_mps2 = 2.0;  // softer than LOW's
  EXPECT_THROW(Arbiter{c}, std::invalid_argument);
  c = {};
  c.thresholds.low.hazard_utilization = 0.9;  // above MEDIUM's
  EXPECT_THROW(Arbiter{c}, std::invalid_argument);
  c = {};
  c.thresholds.ellipse_share = 0.0;
  EXPECT_THROW(Arbiter{c}, std::invalid_argument);
  c = {};
  c.supervision.risk_deadline_s = 0.0;
  EXPECT_THROW(Arbiter{c}, std::invalid_argument);
}

bool same_bits(const Warning& a, const Warning& b) {
  return fields::first_difference(fields::kRiderWarningFields, a, b) == nullptr;
}

TEST(Arbiter, DeterministicForTheSameInputs) {
  // A random ride of 3 vehicles with gaps, stalls, invalid and horizon-less samples, run twice.
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> util(0.0, 1.1);
  std::uniform_real_distribution<double> ahead(0.0, 8.0);
  std::uniform_int_distribution<int> event(0, 49);
  std::vector<Assessment> inputs;
  for (std::uint64_t k = 1; k <= 3000; ++k) {
    for (std::uint32_t v = 1; v <= 3; ++v) {
      const int e = event(rng);
      if (e == 0 && v == 3) continue;  // a missing sample
      Assessment a = calm(k, v);
      a.util_now_front = util(rng);
      if (e < 20) a = with_exceedance(a, ahead(rng));
      if (e >= 10 && e < 30) {
        const double low = 20.0 - ahead(rng);
        a = with_envelopes(a, low, low + 0.5 * ahead(rng), low + ahead(rng));
        a.s_m = 10.0 * ahead(rng);
        a.ax_mps2 = -ahead(rng);
      }
      if (e == 1) a.status = RiskStatus::kInvalidInput;
      if (e == 2) a.horizon_status = HorizonStatus::kMissing;
      if (e == 3) a.seq = k > 1 ? k - 1 : k;
      inputs.push_back(a);
    }
  }
  const auto run = [&] {
    Arbiter arbiter(config(0.5, 0.8));
    std::vector<Warning> out;
    for (const Assessment& a : inputs) {
      out.push_back(arbiter.decide(a, a.source_stamp.sim_time_s));
      for (const Warning& w : arbiter.supervise(a.source_stamp.sim_time_s)) out.push_back(w);
    }
    return out;
  };
  const std::vector<Warning> first = run();
  const std::vector<Warning> second = run();
  ASSERT_EQ(first.size(), second.size());
  std::size_t levels_seen[5] = {};
  for (std::size_t i = 0; i < first.size(); ++i) {
    ASSERT_TRUE(same_bits(first[i], second[i])) << "output " << i;
    ++levels_seen[static_cast<int>(first[i].level)];
  }
  for (std::size_t n : levels_seen) EXPECT_GT(n, 0u);  // every level was exercised
}

}  // namespace
}  // namespace leanguard::arbiter
