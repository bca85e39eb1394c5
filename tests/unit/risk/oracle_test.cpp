// docs/model.md section 7 oracles on a straight: point masses give |phi_max| = atan(mu); with ax
// (paper's split) atan(mu_y sqrt(1 - (ax / (g mu_x))^2)) for each tyre separately; tyre width
// theta + asin(t sin(theta) / (hG - t)); a longitudinal demand beyond the ellipse has no
// admissible lean; another brake distribution separates the front and rear limits.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "components/risk/risk.hpp"
#include "tests/unit/risk/risk_test_support.hpp"

namespace lr = leanguard::risk;
using risk_test::kDeg;
using risk_test::kG;

namespace {

lr::OperatingPoint straight(double speed, double ax, double mu_x, double mu_y) {
  lr::OperatingPoint p;
  p.speed_mps = speed;
  p.longitudinal_acceleration_mps2 = ax;
  p.mu_x_max = mu_x;
  p.mu_y_max = mu_y;
  return p;
}

// The roll in (0, 80 deg) at which one tyre's E reaches 1, by plain bisection on that tyre
// alone (independent of the library's interval search).
double tyre_limit(const lr::RiskVehicle& v, const lr::OperatingPoint& p, bool front,
                  const lr::AssessmentOptions& o = {}) {
  auto e = [&](double phi) {
    const lr::RollEvaluation r = lr::evaluate_roll(v, p, phi, 0.0, o);
    return (front ? r.front_ellipse : r.rear_ellipse) - 1.0;
  };
  double lo = 0.0, hi = 80.0 * kDeg;
  EXPECT_LT(e(lo), 0.0);
  EXPECT_GT(e(hi), 0.0);
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (e(mid) > 0.0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

TEST(RiskOracle, AtanMuOnAStraight) {
  const lr::RiskVehicle v(risk_test::point_mass_vehicle());
  ASSERT_TRUE(v.valid()) << v.problem();
  const double mus[] = {0.8, 0.6, 0.4, 0.2};
  const double expected_deg[] = {38.66, 30.96, 21.80, 11.31};  // docs/model.md section 7
  for (int i = 0; i < 4; ++i) {
    for (double speed : {5.0, 15.0, 30.0}) {
      const lr::RollAssessment a = lr::assess_roll(v, straight(speed, 0.0, mus[i], mus[i]));
      ASSERT_EQ(a.status, lr::RiskStatus::kOk);
      EXPECT_NEAR(a.phi_max_rad / kDeg, std::atan(mus[i]) / kDeg, 0.01);
      EXPECT_NEAR(-a.phi_min_rad / kDeg, std::atan(mus[i]) / kDeg, 0.01);
      EXPECT_NEAR(a.phi_max_rad / kDeg, expected_deg[i], 0.01);  // the printed values
      EXPECT_NEAR(a.phi_equ_rad, 0.0, 1e-12);
      EXPECT_NEAR(a.roll_margin_rad, std::atan(mus[i]), 0.01 * kDeg);
    }
  }
}

TEST(RiskOracle, CombinedSlipOnAStraightEqualForBothTyres) {
  const lr::RiskVehicle v(risk_test::point_mass_vehicle());
  for (double mu_x : {0.5, 0.9}) {
    for (double mu_y : {0.4, 0.8}) {
      for (double ax : {-0.8 * kG * mu_x, -3.0, -1.0, 0.5, 2.0, 0.6 * kG * mu_x}) {
        const lr::OperatingPoint p = straight(20.0, ax, mu_x, mu_y);
        const double oracle = std::atan(mu_y * std::sqrt(1.0 - std::pow(ax / (kG * mu_x), 2)));
        const lr::RollAssessment a = lr::assess_roll(v, p);
        ASSERT_EQ(a.status, lr::RiskStatus::kOk) << ax;
        EXPECT_NEAR(a.phi_max_rad / kDeg, oracle / kDeg, 0.01) << "ax " << ax;
        EXPECT_NEAR(-a.phi_min_rad / kDeg, oracle / kDeg, 0.01) << "ax " << ax;
        // Each tyre on its own reaches its ellipse at the same roll (docs/model.md: the S ax term
        // of the yaw equation shifts lateral force in exactly the proportion of the loads).
        EXPECT_NEAR(tyre_limit(v, p, true) / kDeg, oracle / kDeg, 0.01) << "front, ax " << ax;
        EXPECT_NEAR(tyre_limit(v, p, false) / kDeg, oracle / kDeg, 0.01) << "rear, ax " << ax;
      }
    }
  }
}

TEST(RiskOracle, TyreWidthOnAStraight) {
  for (double t : {0.04, 0.07, 0.1}) {
    leanguard::model::VehicleParameters par = risk_test::point_mass_vehicle();
    par.front_tyre.crown_radius_m = t;
    par.rear_tyre.crown_radius_m = t;
    const lr::RiskVehicle v(par);
    ASSERT_TRUE(v.valid()) << v.problem();
    const double hg = par.upright_cog_height_m();
    for (double mu : {0.3, 0.6, 0.9}) {
      const double theta = std::atan(mu);
      const double oracle = theta + std::asin(t * std::sin(theta) / (hg - t));
      const lr::RollAssessment a = lr::assess_roll(v, straight(25.0, 0.0, mu, mu));
      ASSERT_EQ(a.status, lr::RiskStatus::kOk);
      EXPECT_NEAR(a.phi_max_rad / kDeg, oracle / kDeg, 0.01) << "t " << t << " mu " << mu;
      EXPECT_NEAR(-a.phi_min_rad / kDeg, oracle / kDeg, 0.01);
      EXPECT_GT(a.phi_max_rad, theta + 0.5 * kDeg);  // the width effect is really there
    }
  }
}

TEST(RiskOracle, LongitudinalDemandBeyondTheEllipseHasNoAdmissibleLean) {
  const lr::RiskVehicle v(risk_test::point_mass_vehicle());
  for (double ax : {-1.01 * 0.8 * kG, -1.5 * 0.8 * kG, 1.2 * 0.8 * kG}) {
    for (double kappa : {0.0, 0.02}) {
      lr::OperatingPoint p = straight(20.0, ax, 0.8, 0.9);
      p.curvature_1pm = kappa;
      const lr::RollAssessment a = lr::assess_roll(v, p);
      EXPECT_EQ(a.status, lr::RiskStatus::kNoAdmissibleLean) << ax;
      EXPECT_TRUE(a.longitudinal_demand_exceeds_ellipse);
      EXPECT_TRUE(std::isfinite(a.phi_equ_rad) && std::isfinite(a.phi_min_rad) &&
                  std::isfinite(a.phi_max_rad) && std::isfinite(a.roll_margin_rad) &&
                  std::isfinite(a.utilization_equ.max()));
      EXPECT_LE(a.roll_margin_rad, 0.0);
      EXPECT_GE(a.utilization_equ.max(), 1.0);
    }
  }
  // Just inside the ellipse there is a (narrow) interval.
  const lr::RollAssessment inside = lr::assess_roll(v, straight(20.0, -0.99 * 0.8 * kG, 0.8, 0.9));
  EXPECT_EQ(inside.status, lr::RiskStatus::kOk);
  EXPECT_GT(inside.phi_max_rad, 0.0);
  EXPECT_NEAR(inside.phi_max_rad, std::atan(0.9 * std::sqrt(1.0 - 0.99 * 0.99)), 0.01 * kDeg);
}

TEST(RiskOracle, BrakeDistributionSeparatesFrontAndRearLimits) {
  const lr::RiskVehicle v(risk_test::point_mass_vehicle());
  lr::AssessmentOptions o;
  o.split = lr::LongitudinalSplit::kBrakeDistribution;
  const double ax = -4.0;
  const lr::OperatingPoint p = straight(20.0, ax, 0.9, 0.9);
  for (double share : {0.3, 0.9}) {
    o.front_brake_share = share;
    const double front = tyre_limit(v, p, true, o);
    const double rear = tyre_limit(v, p, false, o);
    EXPECT_GT(std::abs(front - rear), 0.5 * kDeg) << share;
    // The tyre that brakes more than its load share reaches its ellipse first.
    const double load_share_front = lr::evaluate_roll(v, p, 0.0, 0.0, o).front_normal_load_n /
                                    (v.parameters().total_mass_kg() * kG);
    EXPECT_EQ(front<rear, share> load_share_front) << share;
    const lr::RollAssessment a = lr::assess_roll(v, p, o);
    ASSERT_EQ(a.status, lr::RiskStatus::kOk);
    EXPECT_NEAR(a.phi_max_rad, std::min(front, rear), 1e-6 * kDeg);
    // Independent closed form per tyre: Fy_i / Fz_i = a_y / g, so
    // tan(phi_i) = mu_y sqrt(1 - (Fx_i / (mu_x Fz_i))^2) with the transferred loads at phi_i.
  }
  // The paper's split gives both the same limit (previous test); the distribution moves them.
  o.split = lr::LongitudinalSplit::kPaper;
  EXPECT_NEAR(tyre_limit(v, p, true, o), tyre_limit(v, p, false, o), 1e-6);
}
