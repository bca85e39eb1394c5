// A 2 deg roll-step reference through the roll loop (MODEL.md section 6: "roll step settling
// < 1.5 s") on the full nonlinear model, sampled at 200 Hz with the inputs held, as the batch
// runner rides it. The roll loop is the inner loop; the step is in its reference phi_des, with
// the path loop open (phi_des is the path loop's output, not free inside it) and the rider's
// other loops active: chest PD (the chest alone is an unstable inverted pendulum on the body,
// about +5.6 1/s) and a drive force holding the speed. The steer feedforward is the curvature
// of the wanted lean, L kappa_ref with kappa_ref = -g tan(phi_ref) / u^2, as the rider's law
// has it (L kappa_p).
// Settling: the roll stays within 5 % of the step (0.1 deg) of the reference from the settling
// time to the end of a 4 s run (so a steady offset counts as not settled).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "sim/integrator/rk4_simulator.hpp"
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
  const double kappa = -lm::kGravity_mps2 * std::tan(reference) / (u * u);
  const double dt = 0.005;
  const auto& p = model.parameters();
  double last_outside_s = 0.0;
  for (int k = 0; k < 800; ++k) {
    const lm::DipState now = sim.state();
    lm::DipInputs in;
    in.front_adhesion = in.rear_adhesion = {1.2, 1.2};
    in.steer_rad =
        rider.roll_steer(now.speed_mps, now.roll_rad, now.roll_rate_radps, reference, kappa);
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
  for (double u : {10.0, 20.0, 30.0, 40.0}) {
    const double t = settling_time_s(model, rider, u);
    EXPECT_LT(t, 1.5) << GetParam() << " at " << u << " m/s";
    std::cout << "[ " << GetParam() << " " << u << " m/s: settled (0.1 deg band) at " << t
              << " s ]\n";
  }
  // Outside the tested range, for the record (docs/rider.md): 5 and 60 m/s.
  for (double u : {5.0, 60.0}) {
    std::cout << "[ " << GetParam() << " " << u << " m/s (not asserted): settled at "
              << settling_time_s(model, rider, u) << " s ]\n";
  }
}

INSTANTIATE_TEST_SUITE_P(ShippedVehicles, RollStep,
                         ::testing::Values("sport_tourer", "scooter", "paper"));

}  // namespace
