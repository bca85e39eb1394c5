// Two implementations of one physics: the plant's full equations (sim/model mass matrix and
// right-hand side), put in the quasi-static state the risk model assumes (v = 0, r = kappa u,
// roll phi, chest lean phi_r, the risk model's roll rate and the given chest rate) with the
// tyre forces the risk model computed for that phi, the rider torque that holds the chest and
// the drive force that gives u_dot = ax, must produce zero roll and chest accelerations and the
// lateral and yaw accelerations the risk model assumed.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "components/risk/risk.hpp"
#include "sim/model/dip_model.hpp"
#include "tests/unit/risk/risk_test_support.hpp"

namespace lr = leanguard::risk;
namespace lm = leanguard::model;
using risk_test::kDeg;

namespace {

struct Worst {
  double roll_acc = 0.0, chest_acc = 0.0, lateral = 0.0, yaw = 0.0, longitudinal = 0.0, load = 0.0;
  int checked = 0;
};

// The plant at the risk model's state for roll phi; returns the largest deviations.
void check_roll(const lm::DipModel& plant, const lr::RiskVehicle& v, const lr::OperatingPoint& p,
                double phi, double rate, const lr::AssessmentOptions& o, Worst& worst) {
  const lr::RollEvaluation e = lr::evaluate_roll(v, p, phi, rate, o);
  lm::DipState s;
  s.speed_mps = p.speed_mps;
  s.yaw_rate_radps = p.curvature_1pm * p.speed_mps;
  s.roll_rad = phi;
  s.chest_lean_rad = p.chest_lean_rad;
  s.roll_rate_radps = rate;
  s.chest_lean_rate_radps = p.chest_lean_rate_radps;
  s.front_lateral_force_n = e.front_lateral_force_n;
  s.rear_lateral_force_n = e.rear_lateral_force_n;
  lm::DipInputs in;
  in.bank_rad = p.bank_rad;
  in.front_adhesion = {p.mu_x_max, p.mu_y_max};
  in.rear_adhesion = in.front_adhesion;
  // The accelerations the risk model assumed.
  const double ax = p.longitudinal_acceleration_mps2;
  lm::Vector5 a;
  a << ax, e.lateral_acceleration_mps2 - p.speed_mps * s.yaw_rate_radps, e.yaw_acceleration_radps2,
      0.0, 0.0;
  // The x and chest rows of M a - f are met by the total longitudinal force (steer 0, so it
  // enters Qx alone) and by the rider torque; the other three rows are the risk model's claim.
  const lm::Vector5 residual = plant.mass_matrix(s) * a - plant.right_hand_side(s, in, ax);
  in.front_longitudinal_force_n = e.front_longitudinal_force_n;
  in.rear_longitudinal_force_n = residual[lm::kRowX] - e.front_longitudinal_force_n;
  in.rider_torque_nm = residual[lm::kRowChest];
  const lm::DipEvaluation ev = plant.evaluate(s, in);
  const lm::Vector5& acc = ev.accelerations;
  worst.roll_acc = std::max(worst.roll_acc, std::abs(acc[lm::kRowRoll]));
  worst.chest_acc = std::max(worst.chest_acc, std::abs(acc[lm::kRowChest]));
  worst.lateral =
      std::max(worst.lateral, std::abs(ev.lateral_acceleration_mps2 - e.lateral_acceleration_mps2));
  worst.yaw = std::max(worst.yaw, std::abs(acc[lm::kRowYaw] - e.yaw_acceleration_radps2));
  worst.longitudinal = std::max(worst.longitudinal, std::abs(acc[lm::kRowX] - ax));
  worst.load = std::max(worst.load, std::abs(ev.front.normal_load_n - e.front_normal_load_n) +
                                        std::abs(ev.rear.normal_load_n - e.rear_normal_load_n));
  ++worst.checked;
}

void run(const char* name, lm::WheelSpinCoupling coupling, bool zero_rates, int points,
         unsigned seed) {
  const lm::VehicleParameters par = risk_test::vehicle(name);
  lm::ModelOptions mo;
  mo.wheel_spin = coupling;
  const lm::DipModel plant(par, mo);
  const lr::RiskVehicle v(par);
  lr::AssessmentOptions o;
  o.wheel_spin = coupling;
  std::mt19937_64 rng(seed);
  auto uni = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  Worst worst;
  int assessed = 0;
  for (int i = 0; i < points; ++i) {
    lr::OperatingPoint p;
    p.speed_mps = uni(3.0, 45.0);
    p.curvature_1pm = uni(-1.0, 1.0) * std::min(0.05, 7.0 / (p.speed_mps * p.speed_mps));
    p.longitudinal_acceleration_mps2 = zero_rates ? 0.0 : uni(-6.0, 3.0);
    // Road clothoids: the lean rate they demand, about u^3 dkappa/ds / g, stays below 1 rad/s.
    p.dcurvature_ds_1pm2 =
        zero_rates ? 0.0 : uni(-1.0, 1.0) * std::min(0.003, 9.81 / std::pow(p.speed_mps, 3));
    p.chest_lean_rad = uni(-0.3, 0.3);
    p.chest_lean_rate_radps = zero_rates ? 0.0 : uni(-0.5, 0.5);
    p.bank_rad = uni(-0.12, 0.12);
    p.mu_x_max = uni(0.4, 1.1);
    p.mu_y_max = uni(0.4, 1.1);
    o.split = i % 2 ? lr::LongitudinalSplit::kPaper : lr::LongitudinalSplit::kBrakeDistribution;
    const lr::RollAssessment a = lr::assess_roll(v, p, o);
    ASSERT_NE(a.status, lr::RiskStatus::kInvalidInput);
    if (zero_rates && par.front_tyre.spin_inertia_kgm2 == 0.0) {
      EXPECT_NEAR(a.roll_rate_radps, 0.0, 1e-12);  // nothing drives the lean along the path
    }
    check_roll(plant, v, p, a.phi_equ_rad, a.roll_rate_radps, o, worst);
    if (a.status == lr::RiskStatus::kOk) {
      ++assessed;
      check_roll(plant, v, p, a.phi_min_rad, a.roll_rate_radps, o, worst);
      check_roll(plant, v, p, a.phi_max_rad, a.roll_rate_radps, o, worst);
      check_roll(plant, v, p, uni(a.phi_min_rad, a.phi_max_rad), a.roll_rate_radps, o, worst);
    }
    // The equilibrium's lateral acceleration is the path's.
    EXPECT_NEAR(
        lr::evaluate_roll(v, p, a.phi_equ_rad, a.roll_rate_radps, o).lateral_acceleration_mps2,
        a.lateral_acceleration_mps2, 1e-7);
  }
  EXPECT_GT(assessed, points / 2);
  EXPECT_LT(worst.roll_acc, 1e-6) << name;
  EXPECT_LT(worst.chest_acc, 1e-6) << name;
  EXPECT_LT(worst.lateral, 1e-8) << name;
  EXPECT_LT(worst.yaw, 1e-8) << name;
  EXPECT_LT(worst.longitudinal, 1e-8) << name;
  EXPECT_LT(worst.load, 1e-8) << name;
  std::printf(
      "%s %s%s: %d rolls at %d points, worst |phi_ddot| %.2e |phi_r_ddot| %.2e rad/s^2, "
      "|d a_y| %.2e m/s^2, |d r_dot| %.2e rad/s^2, |d u_dot| %.2e, |d Fz| %.2e N\n",
      name, coupling == lm::WheelSpinCoupling::kLiteralLagrangian ? "literal" : "default",
      zero_rates ? " zero rates" : "", worst.checked, points, worst.roll_acc, worst.chest_acc,
      worst.lateral, worst.yaw, worst.longitudinal, worst.load);
}

}  // namespace

TEST(RiskPlantConsistency, GeneralQuasiStaticStates) {
  run("sport_tourer", lm::WheelSpinCoupling::kAngularMomentumOnly, false, 250, 1);
  run("paper", lm::WheelSpinCoupling::kAngularMomentumOnly, false, 250, 2);
  run("scooter", lm::WheelSpinCoupling::kAngularMomentumOnly, false, 250, 3);
}

TEST(RiskPlantConsistency, ZeroRollRates) {
  run("sport_tourer", lm::WheelSpinCoupling::kAngularMomentumOnly, true, 200, 4);
  run("paper", lm::WheelSpinCoupling::kAngularMomentumOnly, true, 200, 5);
}

TEST(RiskPlantConsistency, LiteralWheelSpinCoupling) {
  run("sport_tourer", lm::WheelSpinCoupling::kLiteralLagrangian, false, 200, 6);
}

// With a product of inertia (none of the shipped vehicles has one) the extra yaw-roll coupling
// terms must agree too.
TEST(RiskPlantConsistency, ProductOfInertia) {
  lm::VehicleParameters par = risk_test::vehicle("sport_tourer");
  par.main_body.inertia.xz_kgm2 = 3.0;
  par.chest.inertia.xz_kgm2 = 0.2;
  const lm::DipModel plant(par);
  const lr::RiskVehicle v(par);
  ASSERT_TRUE(v.valid()) << v.problem();
  std::mt19937_64 rng(9);
  auto uni = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  Worst worst;
  for (int i = 0; i < 200; ++i) {
    lr::OperatingPoint p;
    p.speed_mps = uni(5.0, 40.0);
    p.curvature_1pm = uni(-1.0, 1.0) * std::min(0.05, 6.0 / (p.speed_mps * p.speed_mps));
    p.longitudinal_acceleration_mps2 = uni(-5.0, 2.0);
    p.dcurvature_ds_1pm2 = uni(-1.0, 1.0) * std::min(0.003, 9.81 / std::pow(p.speed_mps, 3));
    p.chest_lean_rad = uni(-0.2, 0.2);
    p.chest_lean_rate_radps = uni(-0.5, 0.5);
    p.bank_rad = uni(-0.1, 0.1);
    p.mu_x_max = p.mu_y_max = uni(0.5, 1.0);
    const lr::RollAssessment a = lr::assess_roll(v, p);
    check_roll(plant, v, p, a.phi_equ_rad, a.roll_rate_radps, {}, worst);
    check_roll(plant, v, p, a.phi_equ_rad + uni(-10.0, 10.0) * kDeg, a.roll_rate_radps, {}, worst);
  }
  EXPECT_LT(worst.roll_acc, 1e-6);
  EXPECT_LT(worst.chest_acc, 1e-6);
  EXPECT_LT(worst.lateral, 1e-8);
  EXPECT_LT(worst.yaw, 1e-8);
}
