// Second derivation: phi_equ, phi_min and phi_max from a brute-force scan of E_f and E_r on a
// fine roll grid, where E at each grid roll comes from the plant's own equations (sim/model
// mass matrix and right-hand side: the lateral, yaw and roll rows solved numerically for a_y,
// Fyf, Fyr), not from the risk library's closed-form balance, and the roots come from the scan,
// not from the library's Newton/bracketing code. Only the roll rate is taken from the library
// (it is an input of the quasi-static state).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>
#include <vector>

#include "components/risk/risk.hpp"
#include "sim/model/dip_model.hpp"
#include "tests/unit/risk/plant_balance.hpp"
#include "tests/unit/risk/risk_test_support.hpp"

namespace lr = leanguard::risk;
namespace lm = leanguard::model;
using risk_test::kDeg;
using risk_test::kG;

namespace {

struct Case {
  lr::OperatingPoint p;
  bool brake_distribution = false;
  double front_share = 0.0;
  double rate = 0.0;
};

struct PlantRoll {
  double ay = 0.0, ef = 0.0, er = 0.0;
};

// a_y, E_f, E_r at roll phi from the plant's own rows (plant_balance.hpp).
PlantRoll plant_roll(const lm::DipModel& plant, const Case& c, double phi) {
  const lr::OperatingPoint& p = c.p;
  const risk_test::PlantBalance balance = risk_test::plant_balance(plant, p, c.rate, phi);
  const lm::DipState& s = balance.state;
  const double ax = balance.ax_mps2;
  const Eigen::Vector2d fz = plant.normal_loads(s, p.bank_rad, ax);
  const double mass = plant.parameters().total_mass_kg();
  auto ellipse = [&](double fy, double fzi, double fx) {
    const double lat = fy / (fzi * p.mu_y_max);
    const double lon = c.brake_distribution ? fx / (fzi * p.mu_x_max) : ax / (kG * p.mu_x_max);
    return lat * lat + lon * lon;
  };
  double fxf = fz[0] * ax / kG, fxr = fz[1] * ax / kG;
  if (c.brake_distribution) {
    const double share = ax < 0.0 ? c.front_share : 0.0;
    fxf = share * mass * ax;
    fxr = (1.0 - share) * mass * ax;
  }
  return {balance.ay_mps2, ellipse(balance.front_lateral_force_n, fz[0], fxf),
          ellipse(balance.rear_lateral_force_n, fz[1], fxr)};
}

// Linear interpolation of the zero of y between two grid rolls.
double cross(double x0, double y0, double x1, double y1) {
  return x0 + (x1 - x0) * y0 / (y0 - y1);
}

struct Scan {
  bool found = false;
  double phi_equ = 0.0, phi_min = 0.0, phi_max = 0.0;
};

// Coarse grid (0.25 deg) over +-79 deg, then a fine grid (0.0025 deg) inside each bracketing
// cell, then linear interpolation (error ~ curvature * cell^2, far below 0.001 deg).
Scan scan(const lm::DipModel& plant, const Case& c) {
  const double coarse = 0.25 * kDeg, fine = 0.0025 * kDeg, limit = 79.0 * kDeg;
  const int n = static_cast<int>(2.0 * limit / coarse) + 1;
  std::vector<double> phi(n), ay(n), g(n);
  for (int i = 0; i < n; ++i) {
    phi[i] = -limit + i * coarse;
    const PlantRoll r = plant_roll(plant, c, phi[i]);
    ay[i] = r.ay - c.p.curvature_1pm * c.p.speed_mps * c.p.speed_mps;
    g[i] = std::max(r.ef, r.er) - 1.0;
  }
  auto refine = [&](int i, bool equ) {  // zero inside [phi[i], phi[i+1]]
    double x0 = phi[i];
    auto value = [&](double x) {
      const PlantRoll r = plant_roll(plant, c, x);
      return equ ? r.ay - c.p.curvature_1pm * c.p.speed_mps * c.p.speed_mps
                 : std::max(r.ef, r.er) - 1.0;
    };
    double y0 = value(x0);
    for (double x1 = x0 + fine; x1 <= phi[i + 1] + 0.5 * fine; x1 += fine) {
      const double y1 = value(x1);
      if ((y0 > 0.0) != (y1 > 0.0)) return cross(x0, y0, x1, y1);
      x0 = x1;
      y0 = y1;
    }
    return phi[i + 1];
  };
  Scan out;
  int equ = -1;
  for (int i = 0; i + 1 < n; ++i) {
    if (ay[i] > 0.0 && ay[i + 1] <= 0.0) {
      equ = i;
      break;
    }
  }
  int best = 0;
  for (int i = 1; i < n; ++i) {
    if (g[i] < g[best]) best = i;
  }
  if (equ < 0 || g[best] > 0.0) return out;
  int hi = best, lo = best;
  while (hi + 1 < n && g[hi + 1] <= 0.0) ++hi;
  while (lo > 0 && g[lo - 1] <= 0.0) --lo;
  if (hi + 1 >= n || lo == 0) return out;  // grip beyond the scanned range
  out.found = true;
  out.phi_equ = refine(equ, true);
  out.phi_max = refine(hi, false);
  out.phi_min = refine(lo - 1, false);
  return out;
}

}  // namespace

TEST(RiskBruteForce, ScanOfThePlantEquationsAgreesWithTheSolver) {
  std::mt19937_64 rng(11);
  auto uni = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  int compared = 0;
  double worst_equ = 0.0, worst_max = 0.0, worst_min = 0.0;
  for (const char* name : {"sport_tourer", "paper", "scooter"}) {
    const lm::VehicleParameters par = risk_test::vehicle(name);
    const lm::DipModel plant(par);
    const lr::RiskVehicle v(par);
    for (int i = 0; i < 190; ++i) {
      Case c;
      lr::OperatingPoint& p = c.p;
      p.speed_mps = uni(3.0, 40.0);
      p.curvature_1pm = uni(-1.0, 1.0) * std::min(0.05, 6.0 / (p.speed_mps * p.speed_mps));
      p.longitudinal_acceleration_mps2 = uni(-5.0, 2.5);
      p.dcurvature_ds_1pm2 = uni(-1.0, 1.0) * std::min(0.003, 9.81 / std::pow(p.speed_mps, 3));
      p.chest_lean_rad = uni(-0.25, 0.25);
      p.chest_lean_rate_radps = uni(-0.4, 0.4);
      p.bank_rad = uni(-0.1, 0.1);
      p.mu_x_max = uni(0.5, 1.1);
      p.mu_y_max = uni(0.3, 1.1);
      c.brake_distribution = i % 3 == 0;
      c.front_share = uni(0.5, 0.9);
      lr::AssessmentOptions o;
      o.split = c.brake_distribution ? lr::LongitudinalSplit::kBrakeDistribution
                                     : lr::LongitudinalSplit::kPaper;
      o.front_brake_share = c.front_share;
      const lr::RollAssessment a = lr::assess_roll(v, p, o);
      c.rate = a.roll_rate_radps;
      const Scan s = scan(plant, c);
      ASSERT_EQ(s.found, a.status == lr::RiskStatus::kOk) << name << " case " << i;
      if (!s.found) continue;
      ++compared;
      EXPECT_NEAR(a.phi_equ_rad / kDeg, s.phi_equ / kDeg, 0.01) << name << " case " << i;
      EXPECT_NEAR(a.phi_max_rad / kDeg, s.phi_max / kDeg, 0.01) << name << " case " << i;
      EXPECT_NEAR(a.phi_min_rad / kDeg, s.phi_min / kDeg, 0.01) << name << " case " << i;
      worst_equ = std::max(worst_equ, std::abs(a.phi_equ_rad - s.phi_equ) / kDeg);
      worst_max = std::max(worst_max, std::abs(a.phi_max_rad - s.phi_max) / kDeg);
      worst_min = std::max(worst_min, std::abs(a.phi_min_rad - s.phi_min) / kDeg);
    }
  }
  EXPECT_GE(compared, 500);
  std::printf(
      "compared %d operating points: worst |d phi_equ| %.2e deg, |d phi_max| %.2e deg, "
      "|d phi_min| %.2e deg\n",
      compared, worst_equ, worst_max, worst_min);
}
