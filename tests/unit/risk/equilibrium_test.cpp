// phi_equ is the physically connected root: the root of F(phi) = a_y(phi) - kappa u^2 of
// smallest |phi| on the side F(0) demands (a_y falls with the roll), found by the test's own
// scan of the balance (evaluate_roll at the reported roll rate) on a 0.05 deg grid with
// bisection in the first cell that changes sign; the library's Newton/bracketing is not used.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <random>

#include "components/risk/risk.hpp"
#include "sim/model/dip_model.hpp"
#include "tests/unit/risk/plant_balance.hpp"
#include "tests/unit/risk/risk_test_support.hpp"

namespace lr = leanguard::risk;
using risk_test::kDeg;

namespace {

struct ScanRoot {
  bool found = false;
  double phi = 0.0;
};

double demand_residual(const lr::RiskVehicle& v, const lr::OperatingPoint& p, double phi,
                       double rate, const lr::AssessmentOptions& o) {
  return lr::evaluate_roll(v, p, phi, rate, o).lateral_acceleration_mps2 -
         p.curvature_1pm * p.speed_mps * p.speed_mps;
}

// First sign change of F from phi = 0 outward on the demanded side, |phi| <= 80 deg.
ScanRoot scan_first_root(const lr::RiskVehicle& v, const lr::OperatingPoint& p, double rate,
                         const lr::AssessmentOptions& o) {
  const double f0 = demand_residual(v, p, 0.0, rate, o);
  if (f0 == 0.0) return {true, 0.0};
  const double direction = f0 > 0.0 ? 1.0 : -1.0;
  const double step = 0.05 * kDeg;
  double inside = 0.0;
  for (int i = 1; i <= 1600; ++i) {
    const double x = direction * i * step;
    if (demand_residual(v, p, x, rate, o) * f0 <= 0.0) {
      double a = inside, b = x;  // F has the sign of f0 at a
      for (int j = 0; j < 200 && std::abs(b - a) > 1e-14; ++j) {
        const double m = 0.5 * (a + b);
        if (demand_residual(v, p, m, rate, o) * f0 > 0.0) {
          a = m;
        } else {
          b = m;
        }
      }
      return {true, 0.5 * (a + b)};
    }
    inside = x;
  }
  return {};
}

// a_y at roll phi from the plant's own rows (lateral, yaw, roll of sim/model, solved for a_y,
// Fyf, Fyr; plant_balance.hpp): independent of the library's balance.
double plant_ay(const leanguard::model::DipModel& plant, const lr::OperatingPoint& p, double rate,
                double phi) {
  return risk_test::plant_balance(plant, p, rate, phi).ay_mps2;
}

lr::OperatingPoint fig9_bank3() {
  // docs/paper_studies.md, known glitch: fig9_bank3 at t = 6.64 s (paper vehicle, mu 0.4). The
  // old Newton (started at the point-mass roll) reported -0.33189 rad between neighbours at
  // about -7.4 deg.
  lr::OperatingPoint p;
  p.speed_mps = 9.7265116735843353;
  p.longitudinal_acceleration_mps2 = -0.0046250693842635315;
  p.curvature_1pm = 0.010234740403636811;
  p.dcurvature_ds_1pm2 = 4.1666666666666664e-4;
  p.chest_lean_rad = -1.2128962303777169e-06;
  p.chest_lean_rate_radps = -6.2106477116311127e-06;
  p.bank_rad = 0.032153385263464049;
  p.mu_x_max = 0.4;
  p.mu_y_max = 0.4;
  p.measured_roll_rad = -0.129;
  return p;
}

TEST(RiskEquilibrium, Fig9Bank3GlitchIsTheConnectedRoot) {
  const lr::RiskVehicle v(risk_test::vehicle("paper"));
  ASSERT_TRUE(v.valid());
  const lr::OperatingPoint p = fig9_bank3();
  const lr::AssessmentOptions o;
  const lr::RollAssessment a = lr::assess_roll(v, p, o);
  ASSERT_EQ(a.status, lr::RiskStatus::kOk);
  EXPECT_TRUE(a.equilibrium_found);
  // Neighbours at -7.41 and -7.48 deg.
  EXPECT_NEAR(a.phi_equ_rad / kDeg, -7.44, 0.1);
  const ScanRoot s = scan_first_root(v, p, a.roll_rate_radps, o);
  ASSERT_TRUE(s.found);
  EXPECT_NEAR(a.phi_equ_rad, s.phi, 1e-8);
  EXPECT_LT(std::abs(demand_residual(v, p, a.phi_equ_rad, a.roll_rate_radps, o)), 1e-7);
  // The plant's rows, scanned on a 0.05 deg grid from 0 toward the demanded side: the first
  // sign change of a_y - kappa u^2 is in the cell of phi_equ, and none is on the way.
  const leanguard::model::DipModel plant(risk_test::vehicle("paper"));
  const double target = p.curvature_1pm * p.speed_mps * p.speed_mps;
  const double f0 = plant_ay(plant, p, a.roll_rate_radps, 0.0) - target;
  const double direction = f0 > 0.0 ? 1.0 : -1.0;
  double first = 0.0;
  for (int i = 1; i <= 1600 && first == 0.0; ++i) {
    const double x = direction * i * 0.05 * kDeg;
    if ((plant_ay(plant, p, a.roll_rate_radps, x) - target) * f0 <= 0.0) first = x;
  }
  ASSERT_NE(first, 0.0);
  EXPECT_LE(std::abs(a.phi_equ_rad - first), 0.05 * kDeg);
  EXPECT_LT(std::abs(plant_ay(plant, p, a.roll_rate_radps, a.phi_equ_rad) - target), 1e-6);
  std::printf("fig9_bank3: phi_equ %.6f deg (scan %.6f deg), rate %.3e rad/s\n",
              a.phi_equ_rad / kDeg, s.phi / kDeg, a.roll_rate_radps);
}

TEST(RiskEquilibrium, RandomPointsGiveTheSmallestRootOnTheDemandedSide) {
  std::mt19937_64 rng(20261212);
  auto uniform = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  const char* names[] = {"sport_tourer", "paper", "scooter"};
  int ok = 0, not_found = 0, total = 0;
  double worst_residual = 0.0, worst_root = 0.0;
  for (const char* name : names) {
    const lr::RiskVehicle v(risk_test::vehicle(name));
    ASSERT_TRUE(v.valid());
    for (int i = 0; i < 400; ++i) {
      lr::OperatingPoint p;
      // The stress ranges of docs/risk.md section 6 (kappa to 0.05, u to 45, ax -6..4,
      // dkappa/ds to 8e-4), a tenth with tight curves and fast clothoids beyond them.
      const bool wide = i % 10 == 0;
      p.speed_mps = uniform(0.0, 45.0);
      p.longitudinal_acceleration_mps2 = uniform(-6.0, 4.0);
      p.curvature_1pm = uniform(-1.0, 1.0) * (wide ? 0.2 : 0.05);
      p.dcurvature_ds_1pm2 = uniform(-1.0, 1.0) * (wide ? 1e-2 : 8e-4);
      p.chest_lean_rad = uniform(-0.2, 0.2);
      p.chest_lean_rate_radps = i % 3 == 0 ? 0.0 : uniform(-0.5, 0.5);
      p.bank_rad = uniform(-0.1, 0.1);
      p.mu_x_max = uniform(0.2, 1.2);
      p.mu_y_max = uniform(0.2, 1.2);
      p.measured_roll_rad = uniform(-0.8, 0.8);
      lr::AssessmentOptions o;
      if (i % 2 == 1) o.split = lr::LongitudinalSplit::kBrakeDistribution;
      o.wheel_spin = i % 4 < 2 ? leanguard::model::WheelSpinCoupling::kAngularMomentumOnly
                               : leanguard::model::WheelSpinCoupling::kLiteralLagrangian;
      const lr::RollAssessment a = lr::assess_roll(v, p, o);
      ASSERT_NE(a.status, lr::RiskStatus::kInvalidInput) << name << " " << i;
      ++total;
      const ScanRoot s = scan_first_root(v, p, a.roll_rate_radps, o);
      if (!a.equilibrium_found) {
        ++not_found;
        EXPECT_NE(a.status, lr::RiskStatus::kOk) << name << " " << i;
        // Nothing in the domain balances (at the reported rate): the test's scan agrees.
        EXPECT_FALSE(s.found) << name << " " << i << " scan root " << s.phi;
        continue;
      }
      const double residual = std::abs(demand_residual(v, p, a.phi_equ_rad, a.roll_rate_radps, o));
      worst_residual = std::max(worst_residual, residual);
      // The rate is accepted when it moves by <= 1e-7 (1 + |p|) rad/s and dF/dp is below 1 m/s^2
      // per rad/s: that, not the root's 1e-10 rad, bounds the residual at the reported rate.
      EXPECT_LT(residual, 1e-7 * (1.0 + std::abs(a.roll_rate_radps)))
          << name << " " << i << " target " << p.curvature_1pm * p.speed_mps * p.speed_mps
          << " rate " << a.roll_rate_radps << " phi " << a.phi_equ_rad;
      ASSERT_TRUE(s.found) << name << " " << i << " phi_equ " << a.phi_equ_rad;
      worst_root = std::max(worst_root, std::abs(a.phi_equ_rad - s.phi));
      EXPECT_NEAR(a.phi_equ_rad, s.phi, 1e-8) << name << " " << i;
      if (a.status == lr::RiskStatus::kOk) ++ok;
    }
  }
  std::printf(
      "%d points: %d ok, %d without a balancing roll; worst residual %.3e m/s^2, worst "
      "distance to the scan's root %.3e rad\n",
      total, ok, not_found, worst_residual, worst_root);
}

}  // namespace
