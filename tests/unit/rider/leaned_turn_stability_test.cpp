// Closed-loop stability of the virtual rider in leaned steady turns (docs/rider.md "Gain
// schedule", criterion 5): the rider-vehicle loop linearized about its own steady turn on a
// circle (tests/unit/rider/leaned_turn.hpp: the turn is a fixed point in the frame turning with
// it) at 15-40 m/s, lateral demand 0.3-0.85 of the road's grip on mu 1.0 and 0.8, flat and on an
// 8 deg adverse bank, for every shipped vehicle. Every eigenvalue but the one of sliding along
// the circle is in the open left half-plane, the oscillatory steer-roll modes (above 5 rad/s)
// decay with real part below -0.5 up to 0.8 of the grip (the upright criterion's floor) and
// below -0.3 at 0.85, where the tyres' slope near their cap is lowest, and the roll-path modes
// (0.5-5 rad/s: the lean following the path loop) with real part below -0.3, so that a leaned
// turn settles within seconds. The truth the
// linearization point is checked against is the plant's own steady turn (Newton on the model
// alone, tests/unit/model/steady_turn_equilibrium.hpp); where that turn already puts a tyre
// above 0.95 of its cap (the drive force against drag above 35 m/s), it is left out. The upright
// eigenvalues are in stability_test.cpp, the time-domain bend in steady_bend_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>

#include "tests/unit/rider/leaned_turn.hpp"

namespace lm = leanguard::model;
namespace lr = leanguard::rider;

namespace {

constexpr double kG = 9.80665;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

class LeanedTurnStability : public ::testing::TestWithParam<std::string> {};

TEST_P(LeanedTurnStability, EveryEigenvalueInTheOpenLeftHalfPlaneAndTheWeaveDamped) {
  const std::string name = GetParam();
  const lm::DipModel model(lr::test::vehicle(name));
  double worst = -1e9, worst_weave = -1e9, worst_weave_at_cap = -1e9, least_damping = 1e9;
  double worst_roll_path = -1e9;
  int turns = 0, beyond_grip = 0;
  for (double u = 15.0; u <= 40.0 + 1e-9; u += 2.5) {
    for (double mu : {1.0, 0.8}) {
      for (double bank_deg : {0.0, 8.0}) {
        for (double share : {0.3, 0.5, 0.7, 0.8, 0.85}) {
          // The tyres' demand (a_y + g sin(bank)) / (g cos(bank)) is `share` of mu.
          const double bank = bank_deg * kDeg;
          const double ay = share * mu * kG * std::cos(bank) - kG * std::sin(bank);
          const auto road = lr::test::circle_road(u * u / ay, mu, bank);
          const lr::VirtualRider rider(model.parameters(), lr::test::default_rider(), road,
                                       lr::Profile(u));
          const lr::test::LeanedTurn turn = lr::test::leaned_turn(model, rider, u, mu);
          const std::string where = name + " " + std::to_string(u) + " m/s, mu " +
                                    std::to_string(mu) + ", bank " + std::to_string(bank_deg) +
                                    " deg, " + std::to_string(share) + " of the grip";
          // The drive force against drag takes part of the rear tyre's ellipse: at 37.5-40 m/s
          // (scooter, mu 0.8) 0.85 of the lateral grip puts a tyre of the plant's own steady
          // turn above 0.95 of its cap, or leaves no steady turn at all. Those turns are beyond
          // the grid; nowhere below 35 m/s.
          if (turn.plant_utilization > 0.95) {
            EXPECT_GE(u, 35.0) << where << ": plant utilization " << turn.plant_utilization;
            ++beyond_grip;
            continue;
          }
          ASSERT_TRUE(turn.converged) << where << ": residual " << turn.residual;
          ASSERT_LT(turn.sliding_eigenvalue, 1e-6) << where;
          ++turns;
          for (int i = 0; i < turn.eigenvalues.size(); ++i) {
            const std::complex<double> l = turn.eigenvalues[i];
            EXPECT_LT(l.real(), 0.0) << where << ": " << l;
            worst = std::max(worst, l.real());
            if (std::abs(l.imag()) <= 0.5) continue;
            if (std::abs(l.imag()) <= 5.0) {
              EXPECT_LT(l.real(), -0.3) << where << ": " << l;
              worst_roll_path = std::max(worst_roll_path, l.real());
              continue;
            }
            least_damping = std::min(least_damping, -l.real() / std::abs(l));
            if (share <= 0.8 + 1e-9) {
              EXPECT_LT(l.real(), -0.5) << where << ": " << l;
              worst_weave = std::max(worst_weave, l.real());
            } else {
              EXPECT_LT(l.real(), -0.3) << where << ": " << l;
              worst_weave_at_cap = std::max(worst_weave_at_cap, l.real());
            }
          }
        }
      }
    }
  }
  EXPECT_EQ(turns + beyond_grip, 11 * 2 * 2 * 5);
  std::cout << "[ " << name << ", " << turns << " leaned turns at 15-40 m/s (" << beyond_grip
            << " beyond the grip with the drive force): largest real part " << worst
            << "; steer-roll modes above 5 rad/s: largest real part " << worst_weave
            << " (<= 0.8 of the grip), " << worst_weave_at_cap << " (0.85), least damping ratio "
            << least_damping << "; roll-path modes (0.5-5 rad/s): largest real part "
            << worst_roll_path << " ]\n";
}

// The linearization point is the plant's own steady turn: the closed loop settles where the
// model alone, solved by Newton for the same circle, speed and grip, is in equilibrium.
TEST_P(LeanedTurnStability, TheLinearizationPointIsThePlantsSteadyTurn) {
  const std::string name = GetParam();
  const lm::DipModel model(lr::test::vehicle(name));
  for (double share : {0.3, 0.8}) {
    const double u = 30.0, mu = 0.8;
    const auto road = lr::test::circle_road(u * u / (share * mu * kG), mu);
    const lr::VirtualRider rider(model.parameters(), lr::test::default_rider(), road,
                                 lr::Profile(u));
    const lr::test::LeanedTurn turn = lr::test::leaned_turn(model, rider, u, mu);
    ASSERT_TRUE(turn.converged);
    const lm::DipState s = lm::DipState::from_vector(turn.z.head<lm::kStateSize>());
    const auto lane = lr::locate_on_lane(*road, s.x_m, s.y_m, s.yaw_rad, turn.s_m);
    // On the lane (the offset integrator removes the offset), at the profile's speed.
    EXPECT_LT(std::abs(lane.lateral_offset_m), 1e-6) << name << " " << share;
    EXPECT_NEAR(s.speed_mps, u, 1e-9) << name << " " << share;
    const double radius_m = 1.0 / lane.lane.curvature_1pm;
    const auto plant =
        lm::test::steady_turn_equilibrium(model, u, radius_m, false, s.chest_lean_rad, mu);
    ASSERT_LT(plant.residual, 1e-9);
    EXPECT_NEAR(s.roll_rad, plant.state.roll_rad, 1e-6) << name << " " << share;
    EXPECT_NEAR(s.yaw_rate_radps, plant.state.yaw_rate_radps, 1e-9) << name << " " << share;
    EXPECT_NEAR(s.front_lateral_force_n, plant.state.front_lateral_force_n, 1e-3) << name;
  }
}

// The lean schedule's k(phi) against the model's own inertia: a lateral force at O with the
// chest rigid (the (y, phi) block of the mass matrix, docs/model.md section 3) rolls the vehicle
// at [M^-1]_phi,y per N; k is the upright value over the leaned one.
TEST_P(LeanedTurnStability, LeanFactorIsTheModelsForceToRollResponseRelativeToUpright) {
  const lm::DipModel model(lr::test::vehicle(GetParam()));
  const lr::VirtualRider rider(model.parameters(), lr::test::default_rider(),
                               lr::test::straight_road(), lr::Profile(20.0));
  const auto roll_per_newton = [&](double roll_rad) {
    lm::DipState s;
    s.roll_rad = roll_rad;
    const lm::Matrix5 m = model.mass_matrix(s);
    Eigen::Matrix2d block;
    block << m(lm::kRowY, lm::kRowY), m(lm::kRowY, lm::kRowRoll), m(lm::kRowRoll, lm::kRowY),
        m(lm::kRowRoll, lm::kRowRoll);
    return std::abs(block.inverse()(1, 0));
  };
  EXPECT_NEAR(rider.lean_factor(0.0), 1.0, 1e-12);
  for (double roll_deg : {10.0, 20.0, 37.0, 50.0}) {
    const double roll = -roll_deg * kDeg;
    const double truth = roll_per_newton(0.0) / roll_per_newton(roll);
    EXPECT_NEAR(rider.lean_factor(roll), truth, 1e-9 * truth) << GetParam() << " " << roll_deg;
    EXPECT_NEAR(rider.lean_factor(-roll), truth, 1e-9 * truth) << GetParam() << " " << roll_deg;
    std::cout << "[ " << GetParam() << " k(" << roll_deg << " deg) = " << truth << " ]\n";
  }
}

INSTANTIATE_TEST_SUITE_P(ShippedVehicles, LeanedTurnStability,
                         ::testing::Values("sport_tourer", "scooter", "paper"));

}  // namespace
