// Steady turning (docs/model.md section 7 closed forms) as equilibria of the full model: on a
// circle of radius R at speed u (left turn), Newton's method (steady_turn_equilibrium.hpp) finds
// roll, steer, lateral speed, tyre forces, rear drive force and chest torque (or chest lean) at
// which every derivative of the model vanishes; the roll is compared with
//   paper.yaml (t = 0, i_w = 0):  |phi| = atan(u^2 / (g R))
//   sport_tourer:  theta = atan(a_y/g (1 + sum(i_w/R_w) / (M hG))), |phi| = theta +
//                  asin(t sin(theta) / (hG - t)), t the load-weighted crown radius.
// docs/model.md: the formulas neglect the r^2 S terms (the leaned masses run on a smaller radius),
// so in a turn they hold to about 0.02-0.2 deg, more with tyre width; tolerance 0.3 deg.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <iostream>
#include <string>

#include "components/vehicle/vehicle_parameters_yaml.hpp"
#include "sim/model/dip_model.hpp"
#include "tests/unit/model/steady_turn_equilibrium.hpp"

namespace lm = leanguard::model;

namespace {

constexpr double kG = 9.80665;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

lm::VehicleParameters vehicle(const std::string& name) {
  return lm::load_vehicle_parameters(std::string(LEANGUARD_TEST_SOURCE_DIR) + "/config/vehicles/" +
                                     name + ".yaml");
}

using Equilibrium = lm::test::SteadyTurnEquilibrium;

Equilibrium steady_turn(const lm::DipModel& model, double speed_mps, double radius_m,
                        bool chest_free, double chest_lean_rad = 0.0) {
  return lm::test::steady_turn_equilibrium(model, speed_mps, radius_m, chest_free, chest_lean_rad);
}

struct Turn {
  double radius_m;
  double speed_kmh;
};

// kappa u <= 0.33 rad/s: where docs/model.md's closed forms are meant to hold to ~0.3 deg.
const Turn kTurns[] = {{30, 30}, {60, 30}, {60, 50}, {60, 70}, {120, 50}, {120, 70}, {120, 90}};
// Includes R = 30 m at 50 km/h (kappa u = 0.46 rad/s), where the r^2 terms the closed forms
// neglect are worth 0.4 deg.
const Turn kAllTurns[] = {{30, 30}, {30, 50},  {60, 30},  {60, 50},
                          {60, 70}, {120, 50}, {120, 70}, {120, 90}};

TEST(SteadyTurn, PaperVehicleRollIsPointMassAtan) {
  const lm::DipModel model(vehicle("paper"));
  for (bool chest_free : {true, false}) {
    for (const Turn& turn : kTurns) {
      const double u = turn.speed_kmh / 3.6;
      const Equilibrium e = steady_turn(model, u, turn.radius_m, chest_free);
      ASSERT_LT(e.residual, 1e-9);
      const double formula = std::atan(u * u / (kG * turn.radius_m));
      const double roll = -e.state.roll_rad;  // left turn: negative roll
      EXPECT_NEAR(roll, formula, 0.3 * kDeg)
          << "R " << turn.radius_m << " u " << turn.speed_kmh << " chest free " << chest_free;
      if (chest_free) {
        // With Mrider = 0 the chest aligns with gravity plus centrifugal force as well.
        EXPECT_NEAR(-(e.state.roll_rad + e.state.chest_lean_rad), formula, 0.3 * kDeg);
      }
      std::cout << "[ paper R " << turn.radius_m << " m, " << turn.speed_kmh << " km/h, chest "
                << (chest_free ? "free" : "held") << ": roll " << roll / kDeg << " deg, formula "
                << formula / kDeg << " deg ]\n";
    }
  }
}

double tyre_width_and_spin_roll(const lm::VehicleParameters& p, double u, double radius_m) {
  const double m = p.total_mass_kg();
  const double hg = p.upright_cog_height_m();
  const double lf = p.front_contact_ahead_m, lr = p.rear_contact_behind_m;
  const double gyro = p.front_tyre.spin_inertia_kgm2 / p.front_tyre.rolling_radius_m +
                      p.rear_tyre.spin_inertia_kgm2 / p.rear_tyre.rolling_radius_m;
  // Static loads Lr/L front, Lf/L rear weight the two crown radii.
  const double t = (p.front_tyre.crown_radius_m * lr + p.rear_tyre.crown_radius_m * lf) / (lf + lr);
  const double ay = u * u / radius_m;
  const double theta = std::atan(ay / kG * (1.0 + gyro / (m * hg)));
  return theta + std::asin(t * std::sin(theta) / (hg - t));
}

TEST(SteadyTurn, SportTourerWithTyreWidthAndWheelSpin) {
  const lm::VehicleParameters p = vehicle("sport_tourer");
  const lm::DipModel model(p);
  // docs/model.md section 7's quoted example: R = 60 m at 60 km/h, about 29.0 against 25.3 deg.
  EXPECT_NEAR(tyre_width_and_spin_roll(p, 60.0 / 3.6, 60.0) / kDeg, 29.0, 0.05);
  EXPECT_NEAR(std::atan(std::pow(60.0 / 3.6, 2) / (kG * 60.0)) / kDeg, 25.3, 0.05);
  const Equilibrium example = steady_turn(model, 60.0 / 3.6, 60.0, false);
  EXPECT_NEAR(-example.state.roll_rad / kDeg, 29.0, 0.3);
  std::cout << "[ sport_tourer R 60 m, 60 km/h: roll " << -example.state.roll_rad / kDeg
            << " deg (docs/model.md: about 29.0) ]\n";
  for (const Turn& turn : kTurns) {
    const double u = turn.speed_kmh / 3.6;
    const Equilibrium e = steady_turn(model, u, turn.radius_m, false);  // rigid rider
    ASSERT_LT(e.residual, 1e-9);
    const double formula = tyre_width_and_spin_roll(p, u, turn.radius_m);
    EXPECT_NEAR(-e.state.roll_rad, formula, 0.3 * kDeg)
        << "R " << turn.radius_m << " u " << turn.speed_kmh;
    std::cout << "[ sport_tourer R " << turn.radius_m << " m, " << turn.speed_kmh << " km/h: roll "
              << -e.state.roll_rad / kDeg << " deg, formula " << formula / kDeg << " deg ]\n";
  }
}

// The exact steady roll balance of a rigid rider (phi_r = 0) without tyre width and wheel spin,
// derived by hand from T and V: -dT/dphi + dV/dphi = 0 with w = (u, v, r, 0, 0) gives
//   g A sin(phi) + u r A cos(phi) + r^2 (sum m_i h_i^2 + sum (Iy - Iz)) sin(phi) cos(phi) = 0,
// h_i the CoG heights (main body h, chest hc + lc). It holds at every turn rate, including the
// tight, fast one where the point-mass formula is 0.4 deg off.
TEST(SteadyTurn, PaperVehicleExactRollBalanceWithYawRateSquaredTerms) {
  const lm::VehicleParameters p = vehicle("paper");
  const lm::DipModel model(p);
  const double hc = p.chest.joint_height_m + p.chest.cog_above_joint_m;
  const double a = p.main_body.mass_kg * p.main_body.cog_height_m + p.chest.mass_kg * hc;
  const double k = p.main_body.mass_kg * p.main_body.cog_height_m * p.main_body.cog_height_m +
                   p.chest.mass_kg * hc * hc + p.main_body.inertia.yy_kgm2 -
                   p.main_body.inertia.zz_kgm2 + p.chest.inertia.yy_kgm2 - p.chest.inertia.zz_kgm2;
  for (const Turn& turn : kAllTurns) {
    const double u = turn.speed_kmh / 3.6;
    const Equilibrium e = steady_turn(model, u, turn.radius_m, false, 0.0);
    ASSERT_LT(e.residual, 1e-9);
    const double r = e.state.yaw_rate_radps;  // sqrt(u^2 + v^2) / R
    const double phi = e.state.roll_rad;
    const double balance = kG * a * std::sin(phi) + u * r * a * std::cos(phi) +
                           r * r * k * std::sin(phi) * std::cos(phi);
    EXPECT_LT(std::abs(balance), 1e-6 * kG * a) << "R " << turn.radius_m << " u " << turn.speed_kmh;
  }
  const Equilibrium tight = steady_turn(model, 50.0 / 3.6, 30.0, false, 0.0);
  const double point_mass = std::atan(std::pow(50.0 / 3.6, 2) / (kG * 30.0));
  EXPECT_GT(point_mass + tight.state.roll_rad, 0.3 * kDeg);  // the formula's error is real
}

// docs/model.md section 3: phi + phi_r Mc lc / A = -u r / g to first order, so a chest leaned into
// the turn lets the vehicle lean less (paper fig. 8).
TEST(SteadyTurn, ChestLeanIntoTheTurnReducesRoll) {
  const lm::VehicleParameters p = vehicle("paper");
  const lm::DipModel model(p);
  const double u = 30.0 / 3.6, radius = 120.0;
  const double a = p.main_body.mass_kg * p.main_body.cog_height_m +
                   p.chest.mass_kg * (p.chest.joint_height_m + p.chest.cog_above_joint_m);
  double previous_roll = 1.0;
  for (double chest_deg : {0.0, -2.0, -5.0, -10.0}) {  // negative: leaning left, into the turn
    const double chest = chest_deg * kDeg;
    const Equilibrium e = steady_turn(model, u, radius, false, chest);
    ASSERT_LT(e.residual, 1e-9);
    const double first_order =
        -u * (u / radius) / kG - chest * p.chest.mass_kg * p.chest.cog_above_joint_m / a;
    EXPECT_NEAR(e.state.roll_rad, first_order, 0.05 * kDeg) << "chest " << chest_deg;
    EXPECT_LT(std::abs(e.state.roll_rad), previous_roll);
    previous_roll = std::abs(e.state.roll_rad);
  }
}

// The formula's error is the r^2 terms: at constant speed it vanishes as kappa u -> 0.
TEST(SteadyTurn, FormulaErrorVanishesForGentleTurns) {
  const lm::DipModel model(vehicle("paper"));
  double previous = 1.0;
  for (double radius : {50.0, 200.0, 800.0, 3200.0}) {
    const double u = 20.0;
    const Equilibrium e = steady_turn(model, u, radius, true);
    const double error = std::abs(-e.state.roll_rad - std::atan(u * u / (kG * radius)));
    EXPECT_LT(error, previous);
    previous = error;
  }
  EXPECT_LT(previous, 1e-3 * kDeg);
}

// The closed forms over the closed-loop tests' whole grid (R 30 / 60 / 120 m, 30-90 km/h every
// 10 km/h with u^2 / R <= 0.6 mu g, mu 1.2): within 0.3 deg where kappa u <= 0.3 rad/s; beyond,
// the error (docs/model.md section 7.2) is the r^2 terms, which the exact balance test covers.
TEST(SteadyTurn, ClosedFormsOverTheSteadyTurnGrid) {
  const lm::VehicleParameters paper = vehicle("paper");
  const lm::VehicleParameters tourer = vehicle("sport_tourer");
  const lm::DipModel paper_model(paper), tourer_model(tourer);
  for (double radius : {30.0, 60.0, 120.0}) {
    for (double kmh = 30.0; kmh <= 90.0; kmh += 10.0) {
      const double u = kmh / 3.6;
      if (u * u / radius > 0.6 * 1.2 * kG) continue;
      const Equilibrium p = steady_turn(paper_model, u, radius, false);
      const Equilibrium t = steady_turn(tourer_model, u, radius, false);
      ASSERT_LT(std::max(p.residual, t.residual), 1e-9);
      const double paper_error = std::atan(u * u / (kG * radius)) + p.state.roll_rad;
      const double tourer_error = tyre_width_and_spin_roll(tourer, u, radius) + t.state.roll_rad;
      if (u / radius <= 0.3) {
        EXPECT_LT(std::abs(paper_error), 0.3 * kDeg) << "R " << radius << " " << kmh;
        EXPECT_LT(std::abs(tourer_error), 0.3 * kDeg) << "R " << radius << " " << kmh;
      }
      std::cout << "[ R " << radius << " m, " << kmh << " km/h (kappa u " << u / radius
                << "): closed form minus model, paper " << paper_error / kDeg
                << " deg, sport_tourer " << tourer_error / kDeg << " deg ]\n";
    }
  }
}

}  // namespace
