// The arbiter's state machine on synthetic rides toward one hazard (docs/arbiter.md): the
// assessments a risk estimator would publish (hazard stretch, constant-arc braking envelopes
// from their closed form, steady utilization inside the hazard) for a vehicle moved by simple
// kinematics and a rider who reacts to the warning (or does not). Judged against the envelope
// arithmetic and the ride's own events, not against numbers the arbiter printed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "components/arbiter/arbiter.hpp"

namespace leanguard::arbiter {
namespace {

constexpr double kDt = 0.01;

// The envelope of a constant arc starting d ahead (its first sample binds):
// u t + (u^2 - v^2) / (2 a) = d, never below v.
double envelope(double v, double d, double t, double a) {
  const double u = -a * t + std::sqrt(a * a * t * t + v * v + 2.0 * a * std::max(d, 0.0));
  return std::max(u, v);
}

struct Arc {
  double start_s_m, end_s_m;
};

struct World {
  double start_s_m = 200.0, end_s_m = 260.0;
  // A second arc at the same v_safe (the other bend of an S), if second.start_s_m >= 0.
  Arc second{-1.0, -1.0};
  // v_safe of the arcs at each level's hazard utilization (LOW's is the advice).
  double v_low = 20.0, v_medium = 22.0, v_strong = 24.0;
  double window_m = 150.0;  // the preview length
  Thresholds levels;

  std::vector<Arc> arcs() const {
    std::vector<Arc> out{{start_s_m, end_s_m}};
    if (second.start_s_m >= 0.0) out.push_back(second);
    return out;
  }

  Assessment assess(std::uint64_t seq, double s, double u, double ax) const {
    Assessment a;
    a.vehicle_id = 1;
    a.seq = seq;
    a.source_stamp.sim_time_s = kDt * static_cast<double>(seq);
    a.s_m = s;
    a.speed_mps = u;
    a.ax_mps2 = ax;
    a.phi_equ_rad = 0.3;
    // Steady point mass: utilization grows with u^2 and is the advice's at v_low.
    const double arc_util = levels.low.hazard_utilization * (u / v_low) * (u / v_low);
    bool inside = false;
    for (const Arc& arc : arcs()) inside = inside || (s >= arc.start_s_m && s <= arc.end_s_m);
    const double util = inside ? arc_util : 0.1;
    a.util_equ_front = a.util_equ_rear = a.util_now_front = a.util_now_rear = util;
    for (const Arc& arc : arcs()) {
      const bool visible = arc.start_s_m - s <= window_m && s <= arc.end_s_m;
      if (!visible) continue;
      // The preview's peak (ax ~ 0 here): the nearest arc in the window.
      if (a.peak_util < arc_util) {
        a.peak_util = arc_util;
        a.peak_distance_m = std::max(0.0, arc.start_s_m - s);
      }
      if (u <= v_low || a.hazard_ahead) continue;
      a.hazard_ahead = true;
      a.hazard_start_s_m = std::max(arc.start_s_m, std::ceil(s));
      a.hazard_binding_s_m = a.hazard_start_s_m;
      a.hazard_end_s_m = std::min(arc.end_s_m, std::floor(s + window_m));  // the preview's end
      a.hazard_safe_speed_mps = v_low;
      const double d = a.hazard_start_s_m - s;
      const auto level = [&](const LevelThresholds& l, double v) {
        return u > v ? std::min(u, envelope(v, d, l.reaction_time_s, l.deceleration_mps2)) : u;
      };
      a.envelope_low_mps = level(levels.low, v_low);
      a.envelope_medium_mps = level(levels.medium, v_medium);
      a.envelope_strong_mps = level(levels.strong, v_strong);
    }
    return a;
  }
};

// A rider as docs/model.md section 6 describes: after reaction_s from the first warning with a
// recommendation, takes the recommended speed as a cap, brakes toward it at decel_mps2, holds
// it until the hazard's end is behind, then resumes cruise_mps at 2 m/s^2.
struct Rider {
  bool reacts = true;
  double reaction_s = 1.0;
  double decel_mps2 = 4.0;
  double cruise_mps = 30.0;
  // A rider who brakes on his own from brake_at_s_m at decel_mps2 (no reaction to warnings).
  double brake_at_s_m = -1.0;
};

struct RideLog {
  std::vector<Level> levels;  // per sample
  std::vector<double> s, u;
  std::vector<Warning> warnings;
  int level_changes = 0;
  int braking_phases = 0;
  Level max_level = Level::kNone;
  double first_strong_s_m = -1.0;
  bool above_medium_envelope = false;  // the speed exceeded MEDIUM's envelope at some sample
};

RideLog ride(const World& world, const Rider& rider, double seconds = 20.0) {
  ArbiterConfig config;
  config.thresholds = world.levels;
  Arbiter arbiter(config);
  RideLog log;
  double s = 0.0, u = rider.cruise_mps, ax = 0.0;
  double warned_at = -1.0, cap = 0.0, hold_until_s = -1.0;
  bool braking = false;
  Level previous = Level::kNone;
  const auto steps = static_cast<std::uint64_t>(seconds / kDt);
  for (std::uint64_t k = 1; k <= steps; ++k) {
    const Assessment a = world.assess(k, s, u, ax);
    if (a.hazard_ahead && u > a.envelope_medium_mps) log.above_medium_envelope = true;
    const Warning w = arbiter.decide(a, a.source_stamp.sim_time_s);
    log.warnings.push_back(w);
    log.levels.push_back(w.level);
    log.s.push_back(s);
    log.u.push_back(u);
    if (w.level != previous) ++log.level_changes;
    previous = w.level;
    log.max_level = std::max(log.max_level, w.level);
    if (w.level == Level::kStrong && log.first_strong_s_m < 0.0) log.first_strong_s_m = s;

    const double t = a.source_stamp.sim_time_s;
    if (rider.reacts && w.has_recommendation && warned_at < 0.0) warned_at = t;
    if (rider.reacts && warned_at >= 0.0 && t - warned_at >= rider.reaction_s &&
        w.has_recommendation) {
      cap = w.recommended_speed_mps;
      hold_until_s = s + w.hazard_end_distance_m;
    }
    const bool capped = rider.reacts && cap > 0.0 && s <= hold_until_s;
    if (capped) {
      ax = u > cap ? -rider.decel_mps2 : 0.0;
    } else if (rider.brake_at_s_m >= 0.0 && s >= rider.brake_at_s_m && s <= world.end_s_m) {
      ax = u > world.v_low ? -rider.decel_mps2 : 0.0;
    } else {
      ax = u < rider.cruise_mps ? 2.0 : 0.0;
    }
    if (ax < 0.0 && !braking) ++log.braking_phases;
    braking = ax < 0.0;
    const double u_next = std::max(0.0, u + ax * kDt);
    s += 0.5 * (u + u_next) * kDt;
    u = ax > 0.0 ? std::min(u_next, rider.cruise_mps) : std::max(u_next, capped ? cap : 0.0);
  }
  return log;
}

TEST(ArbiterRide, AReactingRiderGetsOneWarningHeldUntilTheHazardIsBehind) {
  const World world;
  const RideLog log = ride(world, Rider{});
  // NONE -> LOW once, LOW -> NONE once after the hazard: two changes, no escalation.
  EXPECT_EQ(log.max_level, Level::kLow);
  EXPECT_LE(log.level_changes, 2);
  EXPECT_EQ(log.braking_phases, 1);  // no brake-release-accelerate cycle
  // From the first warning until the vehicle is past the hazard's end the advice stands,
  // naming the hazard and its safe speed.
  std::size_t first = 0;
  while (first < log.levels.size() && log.levels[first] == Level::kNone) ++first;
  ASSERT_LT(first, log.levels.size());
  for (std::size_t i = first; i < log.levels.size() && log.s[i] <= world.end_s_m; ++i) {
    ASSERT_TRUE(log.warnings[i].has_recommendation) << "s " << log.s[i];
    EXPECT_EQ(log.warnings[i].recommended_speed_mps, world.v_low);
    // The end grows with the preview while the speed is above v_safe; the arc is seen whole
    // before the vehicle enters it. Inside the arc, at the advised speed, the end is kept at
    // least one hold time's distance (at most one sample's travel old) ahead of the vehicle.
    if (log.s[i] < world.start_s_m) {
      EXPECT_LE(log.warnings[i].hazard_end_s_m, world.end_s_m);
    } else {
      EXPECT_GE(log.warnings[i].hazard_end_s_m, world.end_s_m);
      EXPECT_LE(log.warnings[i].hazard_end_s_m,
                std::max(world.end_s_m, log.s[i] + log.u[i] * world.levels.hold_s) + 1e-9);
    }
    EXPECT_NE(log.levels[i], Level::kNone) << "s " << log.s[i];
  }
  // Once past the end (and the hold time's distance the end was kept ahead inside the arc):
  // no advice, and NONE after the hold (1 s) and minimum on-time (1.5 s).
  bool cleared = false;
  for (std::size_t i = 0; i < log.levels.size(); ++i) {
    if (log.s[i] <= world.end_s_m + log.u[i] * world.levels.hold_s + 0.3) continue;
    EXPECT_FALSE(log.warnings[i].has_recommendation) << "s " << log.s[i];
    if (log.levels[i] == Level::kNone) cleared = true;
  }
  EXPECT_TRUE(cleared);
}

TEST(ArbiterRide, ABendLongerThanThePreviewHoldsTheAdviceToItsEnd) {
  World world;
  world.end_s_m = 600.0;  // a 400 m arc: at the advised speed its far part is never a hazard
  const RideLog log = ride(world, Rider{}, 30.0);
  EXPECT_EQ(log.max_level, Level::kLow);
  EXPECT_EQ(log.braking_phases, 1);
  std::size_t first = 0;
  while (first < log.levels.size() && log.levels[first] == Level::kNone) ++first;
  ASSERT_LT(first, log.levels.size());
  // Held to the arc's end, then (the extension runs one hold time, 1 s at 20 m/s, ahead of the
  // vehicle) released within 20 m plus a sample after it.
  bool past = false;
  for (std::size_t i = first; i < log.levels.size(); ++i) {
    if (log.s[i] <= world.end_s_m) {
      ASSERT_TRUE(log.warnings[i].has_recommendation) << "s " << log.s[i];
      // Inside the bend the end the rider is told stays a hold time's distance ahead (less one
      // sample's travel): a rider holding the advice to its end is never released in the bend.
      if (log.s[i] >= world.start_s_m) {
        EXPECT_GE(log.warnings[i].hazard_end_distance_m,
                  log.u[i] * (world.levels.hold_s - kDt) - 1e-9)
            << "s " << log.s[i];
      }
    } else if (log.s[i] > world.end_s_m + 20.0 + 0.3) {
      past = true;
      EXPECT_FALSE(log.warnings[i].has_recommendation) << "s " << log.s[i];
    }
  }
  EXPECT_TRUE(past);
}

TEST(ArbiterRide, ARiderWhoDoesNotReactIsEscalatedToStrongInTime) {
  const World world;
  Rider rider;
  rider.reacts = false;
  const RideLog log = ride(world, rider);
  EXPECT_EQ(log.max_level, Level::kStrong);
  // The levels rise in order, never falling before STRONG.
  Level highest = Level::kNone;
  for (Level l : log.levels) {
    if (highest == Level::kStrong) break;
    EXPECT_GE(l, highest);
    highest = std::max(highest, l);
  }
  // STRONG where 30 m/s first exceeds STRONG's envelope to v 24 m/s: d = u t + (u^2 - v^2) / (2 a)
  // = 30 + 324 / 10 = 62.4 m before the arc, i.e. 2.08 s before it at 30 m/s.
  const double d = 30.0 * 1.0 + (30.0 * 30.0 - 24.0 * 24.0) / (2.0 * 5.0);
  // The first sample past that point (samples are 30 kDt = 0.3 m apart).
  EXPECT_GT(log.first_strong_s_m, world.start_s_m - d);
  EXPECT_LE(log.first_strong_s_m, world.start_s_m - d + 30.0 * kDt + 1e-9);
}

TEST(ArbiterRide, BrakingThatSufficesIsNotEscalatedAndBrakingThatDoesNotIs) {
  // LOW and MEDIUM aim at the same v_safe here, so that MEDIUM's envelope is crossed by a
  // rider who brakes enough but later than MEDIUM's rider would.
  World world;
  world.v_medium = world.v_low;
  // Braking on his own at 2 m/s^2 from s = 60 m reaches 20 m/s 15 m before the arc: enough.
  Rider adequate;
  adequate.reacts = false;
  adequate.brake_at_s_m = 60.0;
  adequate.decel_mps2 = 2.0;
  const RideLog ok = ride(world, adequate);
  ASSERT_TRUE(ok.above_medium_envelope);  // MEDIUM's envelope alone would have escalated
  EXPECT_EQ(ok.max_level, Level::kLow);
  // At 1 m/s^2 from the same place the speed is still sqrt(620) = 24.9 m/s at the arc.
  Rider soft = adequate;
  soft.decel_mps2 = 1.0;
  const RideLog late = ride(world, soft);
  EXPECT_GE(late.max_level, Level::kMedium);
}

TEST(ArbiterRide, NoHazardNoRecommendation) {
  World world;
  world.v_low = world.v_medium = world.v_strong = 35.0;  // the arc is fine at 30 m/s
  const RideLog log = ride(world, Rider{});
  for (const Warning& w : log.warnings) {
    EXPECT_FALSE(w.has_recommendation);
    EXPECT_EQ(w.recommended_speed_mps, 0.0);
    EXPECT_EQ(w.hazard_end_distance_m, 0.0);
  }
  EXPECT_EQ(log.max_level, Level::kNone);
}

TEST(ArbiterRide, TheAdviceCoversAShrinkingStretchAndAFurtherHazard) {
  ArbiterConfig config;
  Arbiter arbiter(config);
  Assessment a;
  a.vehicle_id = 1;
  a.speed_mps = 30.0;
  a.hazard_ahead = true;
  a.hazard_start_s_m = 100.0;
  a.hazard_binding_s_m = 120.0;
  a.hazard_end_s_m = 160.0;
  a.hazard_safe_speed_mps = 20.0;
  a.envelope_low_mps = 25.0;
  a.envelope_medium_mps = a.envelope_strong_mps = 30.0;
  a.seq = 1;
  Warning w = arbiter.decide(a, 0.01);
  ASSERT_TRUE(w.has_recommendation);
  // Slower, the stretch where v_safe is below the speed shrinks: the end is kept.
  a.seq = 2;
  a.s_m = 10.0;
  a.speed_mps = 22.0;
  a.hazard_start_s_m = 110.0;
  a.hazard_end_s_m = 130.0;
  a.envelope_low_mps = a.envelope_medium_mps = a.envelope_strong_mps = 22.0;
  w = arbiter.decide(a, 0.02);
  EXPECT_EQ(w.hazard_start_s_m, 100.0);
  EXPECT_EQ(w.hazard_end_s_m, 160.0);
  EXPECT_EQ(w.hazard_end_distance_m, 150.0);
  // At the safe speed the assessment shows no hazard any more: the advice stays.
  a.seq = 3;
  a.speed_mps = 20.0;
  a.hazard_ahead = false;
  w = arbiter.decide(a, 0.03);
  EXPECT_TRUE(w.has_recommendation);
  EXPECT_EQ(w.recommended_speed_mps, 20.0);
  EXPECT_EQ(w.level, Level::kLow);
  // A further, slower hazard that asks for action before the first is behind: both covered.
  a.seq = 4;
  a.s_m = 150.0;
  a.hazard_ahead = true;
  a.hazard_start_s_m = 200.0;
  a.hazard_binding_s_m = 210.0;
  a.hazard_end_s_m = 230.0;
  a.hazard_safe_speed_mps = 15.0;
  a.envelope_low_mps = 19.0;
  w = arbiter.decide(a, 0.04);
  EXPECT_EQ(w.recommended_speed_mps, 15.0);
  EXPECT_EQ(w.hazard_start_s_m, 100.0);
  EXPECT_EQ(w.hazard_end_s_m, 230.0);
  // Past the end: cleared.
  a.seq = 5;
  a.s_m = 231.0;
  a.hazard_ahead = false;
  w = arbiter.decide(a, 0.05);
  EXPECT_FALSE(w.has_recommendation);
}

// An S: a second bend at the same safe speed 40 m after the first. At the advised speed neither
// is a hazard any more when the rider reaches the gap, but the preview's peak (the second bend)
// asks the advice's utilization: the advice is held through both, so the rider brakes once and
// never speeds up between them. With the second bend beyond the preview from the first's end,
// the rider is released between the two.
TEST(ArbiterRide, TheAdviceIsHeldThroughBothBendsOfAnS) {
  World world;
  world.second = {300.0, 360.0};
  Rider rider;
  const RideLog log = ride(world, rider, 25.0);
  EXPECT_EQ(log.braking_phases, 1);
  EXPECT_EQ(log.level_changes, 2);  // NONE -> LOW, then LOW -> NONE past the second bend
  const auto first = static_cast<std::size_t>(
      std::find(log.levels.begin(), log.levels.end(), Level::kLow) - log.levels.begin());
  ASSERT_LT(first, log.levels.size());
  for (std::size_t i = first; i < log.s.size() && log.s[i] <= world.second.end_s_m; ++i) {
    ASSERT_TRUE(log.warnings[i].has_recommendation) << "s " << log.s[i];
    if (log.s[i] >= world.start_s_m) {
      EXPECT_LE(log.u[i], world.v_low + 1e-9) << "s " << log.s[i];
    }
  }

  World far = world;
  far.second = {world.end_s_m + far.window_m + 200.0, world.end_s_m + far.window_m + 260.0};
  const RideLog apart = ride(far, rider, 40.0);
  bool released_between = false;
  for (std::size_t i = 0; i < apart.s.size(); ++i) {
    if (apart.s[i] > world.end_s_m + 30.0 && apart.s[i] < far.second.start_s_m - far.window_m) {
      released_between = released_between || !apart.warnings[i].has_recommendation;
    }
  }
  EXPECT_TRUE(released_between);
  EXPECT_EQ(apart.braking_phases, 2);
}

}  // namespace
}  // namespace leanguard::arbiter
