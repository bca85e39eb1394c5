// A 2 deg roll-step reference through the roll loop (docs/model.md section 6: "roll step settling
// < 1.5 s") on the full nonlinear model, sampled at 200 Hz with the inputs held, as the batch
// runner rides it. The roll loop is the inner loop; the step is in its reference phi_des, with
// the path loop open (phi_des is the path loop's output, not free inside it) and the rider's
// other loops active: chest PD (the chest alone is an unstable inverted pendulum on the body,
// about +5.6 1/s) and a drive force holding the speed. The steer feedforward is the rider's
// steady steer for the wanted roll (VirtualRider::steady_steer at the lateral acceleration that
// roll holds, with tyre width, wheel spin and the tyres' slip beside camber), as the rider's
// law has it for the preview turn; the truth is the plant's roll, so a wrong feedforward shows
// as a steady offset.
// Settling: the roll stays within 5 % of the step (0.1 deg) of the reference from the settling
// time to the end of a 4 s run (so a steady offset counts as not settled).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "sim/integrator/rk4_simulator.hpp"
#include "tests/unit/model/steady_turn_equilibrium.hpp"
#include "tests/unit/rider/closed_loop.hpp"

namespace lm = leanguard::model;
namespace lr = leanguard::rider;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// Last time the roll was outside the band, over a 4 s step response at speed u.
double settling_time_s(const lm::DipModel& model, const lr::VirtualRider& rider, double u) {
  const double reference = 2.0 * kDeg;
  lm::DipState s;
  s.speed_mps = u;
  leanguard::integrator::Rk4Simulator sim(model, s, 0.0, 1e-3);
  const double feedforward_rad =
      rider.steady_steer(u, rider.lateral_acceleration_for_roll(reference, 0.0), reference, 0.0);
  const double dt = 0.005;
  const auto& p = model.parameters();
  double last_outside_s = 0.0;
  for (int k = 0; k < 800; ++k) {
    const lm::DipState now = sim.state();
    lm::DipInputs in;
    in.front_adhesion = in.rear_adhesion = {1.2, 1.2};
    in.steer_rad = rider.roll_steer(now.speed_mps, now.roll_rad, now.roll_rate_radps, reference,
                                    feedforward_rad);
    in.rider_torque_nm = rider.chest_torque(now.chest_lean_rad, now.chest_lean_rate_radps, 0.0);
    // Hold the speed: drive force against drag and rolling resistance.
    in.rear_longitudinal_force_n =
        0.5 * p.resistance.air_density_kgpm3 * p.resistance.drag_area_m2 * u * u +
        p.resistance.rolling_resistance_coeff * p.total_mass_kg() * lm::kGravity_mps2;
    if (std::abs(now.roll_rad - reference) > 0.05 * reference) last_outside_s = k * dt;
    sim.advance_to((k + 1) * dt, in);
  }
  const double final_error = std::abs(sim.state().roll_rad - reference);
  if (final_error > 0.05 * reference) last_outside_s = 4.0;
  return last_outside_s;
}

class RollStep : public ::testing::TestWithParam<std::string> {};

TEST_P(RollStep, TwoDegreeStepSettlesWithinOneAndAHalfSeconds) {
  const lm::DipModel model(lr::test::vehicle(GetParam()));
  const lr::VirtualRider rider(model.parameters(), lr::test::default_rider(),
                               lr::test::straight_road(), lr::Profile(10.0));
  // 3-10 m/s every 1 m/s, then every 2.5 m/s to 60 m/s: the whole of docs/model.md's speed range.
  double worst_s = 0.0, worst_speed = 0.0;
  for (double u = 3.0; u <= 60.0 + 1e-9; u += (u < 10.0 - 1e-9 ? 1.0 : 2.5)) {
    const double t = settling_time_s(model, rider, u);
    EXPECT_LT(t, 1.5) << GetParam() << " at " << u << " m/s";
    if (t > worst_s) {
      worst_s = t;
      worst_speed = u;
    }
  }
  std::cout << "[ " << GetParam() << ": slowest settling (0.1 deg band) " << worst_s << " s at "
            << worst_speed << " m/s ]\n";
}

INSTANTIATE_TEST_SUITE_P(ShippedVehicles, RollStep,
                         ::testing::Values("sport_tourer", "scooter", "paper"));

// The feedforward against the full model's own steady turn (Newton on the state derivatives,
// tests/unit/model/steady_turn_equilibrium.hpp, nothing of the rider): on the circle the rider
// expects for a roll (radius u^2 / a_y), the model's equilibrium has that roll and needs that
// steer. Small and moderate rolls, where the closed forms' r^2 terms are small.
TEST(SteadySteer, MatchesTheModelsSteadyTurn) {
  for (const std::string name : {"sport_tourer", "scooter", "paper"}) {
    const lm::DipModel model(lr::test::vehicle(name));
    const lr::VirtualRider rider(model.parameters(), lr::test::default_rider(),
                                 lr::test::straight_road(), lr::Profile(10.0));
    for (double u : {5.0, 10.0, 20.0, 40.0}) {
      for (double roll_deg : {-2.0, -10.0}) {  // left turns
        const double roll = roll_deg * kDeg;
        const double ay = rider.lateral_acceleration_for_roll(roll, 0.0);
        EXPECT_NEAR(rider.steady_roll(ay, 0.0), roll, 1e-12);  // the two are inverses
        const auto e = lm::test::steady_turn_equilibrium(model, u, u * u / ay, false, 0.0);
        ASSERT_LT(e.residual, 1e-9);
        const double steer = rider.steady_steer(u, ay, roll, 0.0);
        std::cout << "[ " << name << " " << u << " m/s, roll " << roll_deg << ": model roll "
                  << e.state.roll_rad / kDeg << " deg, steer " << e.inputs.steer_rad
                  << " rad, feedforward " << steer << " rad, kinematic "
                  << model.parameters().wheelbase_m() * ay / (u * u) << " ]\n";
        // 0.1 deg: the roll step's band; the r^2 terms are worth 0.09 deg at 10 deg and 5 m/s.
        EXPECT_NEAR(e.state.roll_rad, roll, 0.1 * kDeg) << name << " " << u;
        // The kinematic L kappa alone is 2-60 % off.
        EXPECT_NEAR(steer, e.inputs.steer_rad, 0.005 * std::abs(e.inputs.steer_rad))
            << name << " " << u << " m/s, roll " << roll_deg;
      }
    }
  }
}

}  // namespace
