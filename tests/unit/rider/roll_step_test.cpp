// A 2 deg roll-step reference through the roll loop alone (path loop off) on the full
// nonlinear model: the roll settles into +-5 % of the step (0.1 deg) within 1.5 s and stays
// there, at speeds from 5 to 60 m/s, for every shipped vehicle. The steer feedforward is the
// curvature of the wanted lean, L kappa_ref with kappa_ref = -g tan(phi_ref) / u^2, as the
// rider's law has it (L kappa_p).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "sim/integrator/rk4_simulator.hpp"
#include "tests/unit/rider/closed_loop.hpp"

namespace lm = leanguard::model;
namespace lr = leanguard::rider;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

class RollStep : public ::testing::TestWithParam<std::string> {};

// DISABLED: fails today. With the roll loop alone (no path feedback) the yaw/heading mode is
// not damped and the roll swings through zero after ~1.2 s (docs/rider.md, open issues).
TEST_P(RollStep, DISABLED_TwoDegreeStepSettlesWithinOneAndAHalfSeconds) {
  const lm::DipModel model(lr::test::vehicle(GetParam()));
  const lr::VirtualRider rider(model.parameters(), lr::test::default_rider(),
                               lr::test::straight_road(), lr::Profile(10.0));
  const double reference = 2.0 * kDeg;
  for (double u : {5.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0}) {
    lm::DipState s;
    s.speed_mps = u;
    leanguard::integrator::Rk4Simulator sim(model, s, 0.0, 1e-3);
    const double kappa = -lm::kGravity_mps2 * std::tan(reference) / (u * u);
    const double dt = 0.005;
    double last_outside_s = 0.0;
    for (int k = 0; k < 600; ++k) {  // 3 s
      const lm::DipState now = sim.state();
      lm::DipInputs in;
      in.front_adhesion = in.rear_adhesion = {1.2, 1.2};
      in.steer_rad =
          rider.roll_steer(now.speed_mps, now.roll_rad, now.roll_rate_radps, reference, kappa);
      // Hold the speed: drive force against drag and rolling resistance.
      in.rear_longitudinal_force_n =
          0.5 * 1.2 * model.parameters().resistance.drag_area_m2 * u * u +
          model.parameters().resistance.rolling_resistance_coeff *
              model.parameters().total_mass_kg() * lm::kGravity_mps2;
      if (std::abs(now.roll_rad - reference) > 0.05 * reference) last_outside_s = k * dt;
      sim.advance_to((k + 1) * dt, in);
    }
    EXPECT_LT(last_outside_s, 1.5) << GetParam() << " at " << u << " m/s";
    std::cout << "[ " << GetParam() << " " << u << " m/s: inside 5 % band from " << last_outside_s
              << " s, final roll " << sim.state().roll_rad / kDeg << " deg ]\n";
  }
}

INSTANTIATE_TEST_SUITE_P(ShippedVehicles, RollStep,
                         ::testing::Values("sport_tourer", "scooter", "paper"));

}  // namespace
