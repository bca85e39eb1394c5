// The rider's reaction to a warning's advice (docs/rider.md "Reaction to warnings"), against
// synthetic warnings on the full model (RK4, 200 Hz zero-order hold, as the batch runs it):
// nothing before the reaction time, then braking at the chosen deceleration upright and at the
// rider's ellipse value when leaned, the cap held (no re-acceleration whatever the level does)
// until the odometer passes the hazard's end, a tighter advice taking over at once, and the
// profile resumed within the acceleration limit afterwards.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>

#include "sim/integrator/rk4_simulator.hpp"
#include "tests/unit/rider/closed_loop.hpp"

namespace lm = leanguard::model;
namespace lr = leanguard::rider;
namespace lrt = leanguard::rider::test;

namespace {

constexpr double kDt = 0.005;
constexpr double kG = 9.80665;

struct Sample {
  double t_s = 0.0;
  lm::DipState state;
  lr::RiderCommand command;
  double ax_mps2 = 0.0;  // the model's longitudinal acceleration at the sample
  double odometer_m = 0.0;
};

// Rides `duration_s`; before each advance, `warn(t, rider)` may feed a warning at t.
std::vector<Sample> ride(lr::VirtualRider& rider, const lm::DipState& start, double duration_s,
                         const std::function<void(double, lr::VirtualRider&)>& warn) {
  const lm::DipModel model(rider.vehicle());
  leanguard::integrator::Rk4Simulator sim(model, start, 0.0, 0.001);
  rider.reset({}, start.x_m);
  std::vector<Sample> out;
  const long n = std::lround(duration_s / kDt);
  for (long k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) * kDt;
    const lm::DipState s = sim.state();
    const lm::DipInputs in = rider.step(t, s);
    out.push_back({t, s, rider.last_command(), model.evaluate(s, in).longitudinal_acceleration_mps2,
                   rider.odometer_m()});
    warn(t, rider);
    sim.advance_to(t + kDt, in);
    rider.advance(kDt);
  }
  return out;
}

lm::DipState straight_at(double speed_mps) {
  lm::DipState s;
  s.x_m = 10.0;
  s.speed_mps = speed_mps;
  return s;
}

lr::WarningAdvice advice(lr::WarningLevel level, double speed_mps, double end_distance_m) {
  return {level, true, speed_mps, end_distance_m};
}

std::size_t index_at(double t_s) { return static_cast<std::size_t>(std::lround(t_s / kDt)); }

TEST(WarningReaction, CapsBrakesHoldsAndResumesOnAStraight) {
  lr::RiderParameters p = lrt::default_rider();
  p.warning.reaction_time_s = 1.0;
  p.warning.deceleration_mps2 = 4.0;
  lr::VirtualRider rider(lrt::vehicle("sport_tourer"), p, lrt::straight_road(), lr::Profile(25.0));
  const double warn_at = 1.0, cap = 15.0, end_distance = 400.0;
  double odometer_at_warning = 0.0, odometer_at_update = 0.0;
  const auto samples = ride(rider, straight_at(25.0), 30.0, [&](double t, lr::VirtualRider& r) {
    if (std::abs(t - warn_at) < 1e-9) {
      odometer_at_warning = r.odometer_m();
      r.set_warning(advice(lr::WarningLevel::kLow, cap, end_distance), t);
    }
    // The level steps up, then clears, while the rider brakes and holds: no effect on the cap.
    if (std::abs(t - 2.5) < 1e-9) {
      odometer_at_update = r.odometer_m();
      r.set_warning(advice(lr::WarningLevel::kStrong, cap, 390.0), t);
    }
    if (t > 4.0 && t < 6.0) r.set_warning({lr::WarningLevel::kNone, false, 0.0, 0.0}, t);
  });
  const std::size_t react = index_at(warn_at + p.warning.reaction_time_s);
  // Nothing during the reaction time: the profile's 25 m/s, no braking.
  for (std::size_t k = 0; k < react; ++k) {
    ASSERT_FALSE(samples[k].command.braking_for_warning) << samples[k].t_s;
    ASSERT_NEAR(samples[k].state.speed_mps, 25.0, 1e-9) << samples[k].t_s;
  }
  // From the reaction on: the chosen deceleration upright, measured on the model, until the
  // capture band (a / capture gain = 2 m/s above the cap).
  ASSERT_TRUE(samples[react].command.braking_for_warning);
  for (std::size_t k = react + 1; samples[k].state.speed_mps > cap + 2.5; ++k) {
    ASSERT_NEAR(samples[k].ax_mps2, -4.0, 0.02) << samples[k].t_s;
  }
  // The hold: from the cap's arrival until the odometer passes the hazard's end, the speed stays
  // at the cap (never above it by more than the capture's tail, never accelerating back).
  // The update's end (390 m from 37 m further on) lies beyond the first one's: it extends.
  const double hold_end = std::max(odometer_at_warning + end_distance, odometer_at_update + 390.0);
  EXPECT_GT(hold_end, odometer_at_warning + end_distance);
  EXPECT_NEAR(rider.hold_end_odometer_m(), hold_end, 1e-9);
  std::size_t arrive = react;
  while (samples[arrive].state.speed_mps > cap + 0.05) ++arrive;
  // Braking 25 -> 15 m/s at 4 m/s^2 takes 2.5 s plus the capture's exponential tail.
  EXPECT_LT(samples[arrive].t_s - samples[react].t_s, 2.5 + 2.0);
  std::size_t release = arrive;
  for (; samples[release].odometer_m < hold_end; ++release) {
    ASSERT_LT(samples[release].state.speed_mps, cap + 0.05) << samples[release].t_s;
    ASSERT_GT(samples[release].state.speed_mps, cap - 0.1) << samples[release].t_s;
    ASSERT_LE(samples[release].command.target_speed_mps, cap) << samples[release].t_s;
  }
  ASSERT_LT(release + 10, samples.size());
  // Released one sample after the odometer passes the end: the profile again, accelerating at
  // most at the limit.
  EXPECT_FALSE(rider.speed_cap().active);
  EXPECT_EQ(samples[release + 1].command.target_speed_mps, 25.0);
  double peak_ax = 0.0;
  for (std::size_t k = release + 1; k < samples.size(); ++k) {
    peak_ax = std::max(peak_ax, samples[k].ax_mps2);
    ASSERT_LE(samples[k].ax_mps2, p.speed.max_acceleration_mps2 + 0.02) << samples[k].t_s;
  }
  // The P term saturates on a 10 m/s error: the drive limit binds (docs/rider.md "Drive": the
  // rear's grip as the rider judges it, less the resistance, over the effective mass).
  const double bound = rider.drive_limit_mps2(samples[release + 1].state, 0.0);
  EXPECT_GT(peak_ax, 0.8 * bound);
  EXPECT_LT(peak_ax, bound + 0.02);
  std::cout << "[ cap 15 m/s from 25: braking from " << samples[react].t_s << " s, at the cap "
            << samples[arrive].t_s << " s, released at " << samples[release].t_s << " s ("
            << samples[release].odometer_m - odometer_at_warning << " m after the warning) ]\n";
}

TEST(WarningReaction, ATighterAdviceTightensTheCapAtOnceAndExtendsTheHold) {
  lr::RiderParameters p = lrt::default_rider();
  lr::VirtualRider rider(lrt::vehicle("sport_tourer"), p, lrt::straight_road(), lr::Profile(25.0));
  double tighten_odometer = 0.0;
  const auto samples = ride(rider, straight_at(25.0), 12.0, [&](double t, lr::VirtualRider& r) {
    if (std::abs(t - 0.5) < 1e-9) r.set_warning(advice(lr::WarningLevel::kMedium, 20.0, 100.0), t);
    // Looser advice while capped changes nothing; a tighter one takes over with a later end.
    if (std::abs(t - 2.0) < 1e-9) r.set_warning(advice(lr::WarningLevel::kMedium, 22.0, 500.0), t);
    if (std::abs(t - 3.0) < 1e-9) {
      tighten_odometer = r.odometer_m();
      r.set_warning(advice(lr::WarningLevel::kStrong, 12.0, 150.0), t);
    }
  });
  EXPECT_EQ(samples[index_at(2.5)].command.target_speed_mps, 20.0);
  // Acts from the next sample, without a second reaction time: the rider is already attending.
  EXPECT_EQ(samples[index_at(3.0) + 1].command.target_speed_mps, 12.0);
  EXPECT_TRUE(samples[index_at(3.0) + 1].command.braking_for_warning);
  // The 500 m end of the looser advice is the farthest, so it sets the hold.
  EXPECT_TRUE(rider.speed_cap().active);
  EXPECT_GT(rider.hold_end_odometer_m(), tighten_odometer + 150.0);
}

TEST(WarningReaction, NoAdviceNoLevelNoReaction) {
  lr::RiderParameters p = lrt::default_rider();
  p.warning.min_level = lr::WarningLevel::kMedium;
  lr::VirtualRider rider(lrt::vehicle("sport_tourer"), p, lrt::straight_road(), lr::Profile(25.0));
  const auto samples = ride(rider, straight_at(25.0), 4.0, [&](double t, lr::VirtualRider& r) {
    // A STRONG warning without advice (no recommendation: its speed field is no advice), and
    // advice below the rider's min level.
    r.set_warning({lr::WarningLevel::kStrong, false, 5.0, 100.0}, t);
    r.set_warning(advice(lr::WarningLevel::kLow, 5.0, 100.0), t);
  });
  for (const Sample& s : samples) {
    ASSERT_FALSE(s.command.braking_for_warning);
    ASSERT_NEAR(s.state.speed_mps, 25.0, 1e-9);
  }
}

// Leaned: the rider's ellipse, a = a_c sqrt(1 - (a_y / a_y,limit)^2), with a_y the lateral
// acceleration of the measured roll. The rider's corrections are switched off so that the
// roll's lateral acceleration is g tan(-phi) exactly (an independent closed form).
TEST(WarningReaction, BrakesLessWhileLeanedOnTheRidersEllipse) {
  lr::RiderParameters p = lrt::default_rider();
  p.path.tyre_width_correction = false;
  p.path.chest_lean_correction = false;
  p.warning.deceleration_mps2 = 5.0;
  p.warning.lateral_limit_mps2 = 8.0;
  p.warning.closed_throttle_mps2 = 1.0;
  const lr::VirtualRider rider(lrt::vehicle("sport_tourer"), p, lrt::straight_road(),
                               lr::Profile(20.0));
  for (double roll_deg : {0.0, -10.0, 20.0, -30.0, 38.0, -45.0}) {
    lm::DipState s;
    s.roll_rad = roll_deg * 3.14159265358979323846 / 180.0;
    const double ay = kG * std::tan(std::abs(s.roll_rad));
    const double want = std::max(5.0 * std::sqrt(std::max(0.0, 1.0 - (ay / 8.0) * (ay / 8.0))), 1.0);
    EXPECT_NEAR(rider.warned_deceleration(s), want, 1e-9) << roll_deg << " deg";
  }
}

// Closed loop in a steady bend: warned while leaned at 0.5 g, the rider brakes at its ellipse
// value (measured on the model) and the tyres stay inside their grip.
TEST(WarningReaction, InABendTheModelDeceleratesAtTheEllipseValue) {
  lr::RiderParameters p = lrt::default_rider();
  p.warning.deceleration_mps2 = 5.0;
  const std::string text =
      "name: bend\nstart: {x_m: 0.0, y_m: 0.0, heading_deg: 0.0}\n"
      "defaults: {width_m: 3.5, mu_x: 1.0, mu_y: 1.0, speed_limit_kph: 250}\nsegments:\n"
      "  - {type: line, length_m: 50.0}\n"
      "  - {type: clothoid, length_m: 60.0, radius_end_m: 60.0, direction: left}\n"
      "  - {type: arc, radius_m: 60.0, direction: left, angle_deg: 300.0}\n";
  const auto road = std::make_shared<const leanguard::road::Road>(
      leanguard::road::parse_road_yaml(text, "bend.yaml"));
  const double speed = std::sqrt(0.5 * kG * 60.0);  // 0.5 g on R 60
  lr::VirtualRider rider(lrt::vehicle("sport_tourer"), p, road, lr::Profile(speed));
  const double warn_at = 10.0;
  const auto samples = ride(rider, straight_at(speed), 16.0, [&](double t, lr::VirtualRider& r) {
    if (std::abs(t - warn_at) < 1e-9) r.set_warning(advice(lr::WarningLevel::kStrong, 8.0, 300.0), t);
  });
  const std::size_t react = index_at(warn_at + p.warning.reaction_time_s);
  double peak_util = 0.0;
  const lm::DipModel model(rider.vehicle());
  double sum_ax = 0.0, sum_cmd = 0.0;
  std::size_t n = 0, k = react;
  for (; samples[k].state.speed_mps > 8.0 + 3.0; ++k) {
    // The law: the commanded acceleration is the ellipse value at the measured roll.
    ASSERT_NEAR(samples[k].command.acceleration_command_mps2,
                -rider.warned_deceleration(samples[k].state), 1e-12)
        << samples[k].t_s;
    sum_ax += samples[k].ax_mps2;
    sum_cmd += samples[k].command.acceleration_command_mps2;
    ++n;
    const lm::DipInputs in = rider.plant_inputs(samples[k].command, rider.locate(samples[k].state));
    const lm::DipEvaluation e = model.evaluate(samples[k].state, in);
    peak_util = std::max({peak_util, e.front.utilization, e.rear.utilization});
  }
  const double first = -samples[react + 20].command.acceleration_command_mps2;
  // At 0.5 g of lean on a 0.8 g ellipse: 5 sqrt(1 - 0.625^2) = 3.9 m/s^2, less than upright;
  // it grows toward 5 as the rider stands the vehicle up with the speed.
  EXPECT_LT(first, 4.2);
  EXPECT_GT(first, 3.5);
  EXPECT_GT(-samples[k - 1].command.acceleration_command_mps2, 4.7);
  // The model's deceleration: the commanded one plus what the roll and yaw couplings add while
  // the vehicle stands up (mass-matrix terms of the leaned bodies), on average within 0.3 m/s^2.
  EXPECT_NEAR(sum_ax / static_cast<double>(n), sum_cmd / static_cast<double>(n), 0.3);
  EXPECT_LT(peak_util, 0.95);
  std::cout << "[ leaned braking: commanded " << first << " m/s^2 at 0.5 g, mean model ax "
            << sum_ax / static_cast<double>(n) << " for commanded " << sum_cmd / static_cast<double>(n)
            << ", peak utilization " << peak_util << " ]\n";
}

}  // namespace

namespace {

// Drive (docs/rider.md "Drive"): accelerating on a dry straight from 15 m/s toward 50 m/s, the
// rider never asks the rear tyre for more than drive_grip_share of the grip he judges it to have
// (lateral_limit_mps2 times the rear's static load, computed here from the vehicle file), the
// plant's rear tyre on mu 0.8 stays below the slide band with that margin, the acceleration
// falls as the drag grows, and the ride still gets fast.
TEST(Drive, WithinTheRearTyresGripAsTheRiderJudgesIt) {
  const lr::RiderParameters p = lrt::default_rider();
  ASSERT_GT(p.speed.drive_grip_share, 0.0);
  const lm::VehicleParameters v = lrt::vehicle("sport_tourer");
  lr::VirtualRider rider(v, p, lrt::straight_road(0.8), lr::Profile(50.0));
  const std::vector<Sample> samples = ride(rider, straight_at(15.0), 30.0, [](double, auto&) {});
  const double rear_load_n =
      v.total_mass_kg() * kG * v.front_contact_ahead_m / v.wheelbase_m();
  const double bound_n =
      p.speed.drive_grip_share * rear_load_n * p.warning.lateral_limit_mps2 / kG;
  const lm::DipModel model(v);
  double peak_rear = 0.0, ax_at_20 = 0.0, ax_at_35 = 0.0;
  for (const Sample& s : samples) {
    EXPECT_LE(s.command.rear_longitudinal_force_n, bound_n + 1e-6) << "t " << s.t_s;
    const auto e = model.evaluate(s.state, rider.plant_inputs(s.command, rider.locate(s.state)));
    peak_rear = std::max(peak_rear, e.rear.utilization);
    if (ax_at_20 == 0.0 && s.state.speed_mps >= 20.0) ax_at_20 = s.ax_mps2;
    if (ax_at_35 == 0.0 && s.state.speed_mps >= 35.0) ax_at_35 = s.ax_mps2;
  }
  std::cout << "[ drive: bound " << bound_n << " N, peak rear utilization " << peak_rear
            << ", ax at 20 / 35 m/s " << ax_at_20 << " / " << ax_at_35 << " m/s^2, final speed "
            << samples.back().state.speed_mps << " m/s ]\n";
  EXPECT_LT(peak_rear, p.speed.drive_grip_share * p.warning.lateral_limit_mps2 / (0.8 * kG) + 0.05);
  EXPECT_GT(ax_at_20, ax_at_35);
  EXPECT_GT(samples.back().state.speed_mps, 35.0);
}

}  // namespace
