// docs/model.md section 8 on a straight leading into a circle that needs more grip than the road
// has: the predicted exceedance distance shrinks by u dt per sample as the vehicle approaches,
// and the safe speed is the steady-state one for that circle.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "components/risk/risk.hpp"
#include "tests/unit/risk/risk_test_support.hpp"

namespace lr = leanguard::risk;
using risk_test::kG;

namespace {

constexpr double kKmh = 3.6;

std::vector<lr::HorizonPoint> straight_then_circle(double circle_start_m, double radius_m,
                                                   double mu, double length_m) {
  std::vector<lr::HorizonPoint> h;
  for (double s = 0.0; s <= length_m + 1e-9; s += 1.0) {
    lr::HorizonPoint p;
    p.s_m = s;
    p.curvature_1pm = s >= circle_start_m ? 1.0 / radius_m : 0.0;
    p.mu_x = p.mu_y = mu;
    h.push_back(p);
  }
  return h;
}

// The steady turn of a rigid rider (chest straight), zero-width tyres, no wheel spin, no trail,
// derived here from the Lagrangian of docs/model.md section 2 (docs/model.md section 7.2):
//   roll:    g A sin(phi) + a A cos(phi) + r^2 K sin(phi) cos(phi) = 0,  a = u^2 / R, r = u / R
//   lateral: Fyf + Fyr = M a + A sin(phi) r^2, split in proportion to the loads (no yaw demand)
// with A = Mr h + Mc (hc + lc), K = Mr h^2 + Mc (hc + lc)^2 + (Iry - Irz) + (Icy - Icz). The
// safe speed puts (Fyf + Fyr) / (M g) on mu. Solved by bisection.
double steady_safe_speed(const leanguard::model::VehicleParameters& v, double radius, double mu) {
  const double mr = v.main_body.mass_kg, mc = v.chest.mass_kg, m = mr + mc;
  const double arm = v.chest.joint_height_m + v.chest.cog_above_joint_m;
  const double a_moment = mr * v.main_body.cog_height_m + mc * arm;
  const double k = mr * v.main_body.cog_height_m * v.main_body.cog_height_m + mc * arm * arm +
                   v.main_body.inertia.yy_kgm2 - v.main_body.inertia.zz_kgm2 +
                   v.chest.inertia.yy_kgm2 - v.chest.inertia.zz_kgm2;
  auto utilization = [&](double u) {
    const double a = u * u / radius, r = u / radius;
    auto roll = [&](double phi) {
      return kG * a_moment * std::sin(phi) + a * a_moment * std::cos(phi) +
             r * r * k * std::sin(phi) * std::cos(phi);
    };
    double lo = -1.5, hi = 0.0;  // left turn: phi < 0; roll(lo) < 0 < roll(hi)
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (roll(mid) < 0.0 ? lo : hi) = mid;
    }
    const double phi = 0.5 * (lo + hi);
    return std::abs(m * a + a_moment * std::sin(phi) * r * r) / (m * kG * mu);
  };
  double lo = 1.0, hi = 60.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (utilization(mid) > 1.0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

TEST(RiskPreview, ExceedanceDistanceShrinksByUDtAndSafeSpeedIsSteadyState) {
  const leanguard::model::VehicleParameters par = risk_test::point_mass_vehicle();
  const lr::RiskVehicle v(par);
  const double radius = 60.0, mu = 0.4, circle_start = 100.0;
  const std::vector<lr::HorizonPoint> h = straight_then_circle(circle_start, radius, mu, 300.0);
  const double u = 22.0, dt = 0.02;  // 79 km/h where the circle allows about 55
  const double steady = steady_safe_speed(par, radius, mu);
  double previous = -1.0;
  int samples = 0;
  for (int j = 0; j < 200; ++j) {
    lr::PreviewState s;
    s.s_m = 0.3 + j * u * dt;
    s.speed_mps = u;
    const lr::PreviewResult r = lr::preview(v, s, h);
    ASSERT_EQ(r.status, lr::RiskStatus::kOk);
    ASSERT_TRUE(r.exceedance_found) << j;
    EXPECT_DOUBLE_EQ(r.exceedance_s_m, circle_start);
    EXPECT_NEAR(r.exceedance_distance_m, circle_start - s.s_m, 1e-9);
    EXPECT_NEAR(r.exceedance_time_s, r.exceedance_distance_m / u, 1e-12);
    if (previous >= 0.0) {
      EXPECT_NEAR(previous - r.exceedance_distance_m, u * dt, 1e-9) << j;
    }
    previous = r.exceedance_distance_m;
    EXPECT_GT(r.peak_utilization, 1.0);
    EXPECT_DOUBLE_EQ(r.peak_s_m, circle_start);  // the first sample of the arc binds
    EXPECT_NEAR(r.safe_speed_mps * kKmh, steady * kKmh, 0.1);
    EXPECT_NEAR(r.required_deceleration_mps2,
                (u * u - r.safe_speed_mps * r.safe_speed_mps) / (2.0 * r.peak_distance_m), 1e-9);
    ++samples;
  }
  EXPECT_EQ(samples, 200);
  // The rigid-body steady state differs from the point-mass sqrt(mu g R) by the r^2 terms
  // (docs/model.md section 7): here by well under 1 km/h.
  EXPECT_NEAR(steady, std::sqrt(mu * kG * radius), 1.0 / kKmh);
  std::printf(
      "safe speed on R %.0f m at mu %.1f: %.4f km/h (rigid steady state %.4f, point mass "
      "%.4f)\n",
      radius, mu, lr::preview(v, {0.0, u, 0.0, 0.0}, h).safe_speed_mps * kKmh, steady * kKmh,
      std::sqrt(mu * kG * radius) * kKmh);
}

TEST(RiskPreview, LargeRadiusSafeSpeedIsThePointMassFormula) {
  const lr::RiskVehicle v(risk_test::point_mass_vehicle());
  for (double mu : {0.3, 0.6, 0.9}) {
    const double radius = 800.0;  // the r^2 terms fall as 1 / sqrt(R) in km/h
    const std::vector<lr::HorizonPoint> h = straight_then_circle(50.0, radius, mu, 150.0);
    const lr::PreviewResult r = lr::preview(v, {0.0, 60.0, 0.0, 0.0}, h);
    ASSERT_EQ(r.status, lr::RiskStatus::kOk);
    EXPECT_NEAR(r.safe_speed_mps * kKmh, std::sqrt(mu * kG * radius) * kKmh, 0.1) << mu;
  }
}

TEST(RiskPreview, BrakingAheadLowersPredictedUtilizationAndTimesAreKinematic) {
  const lr::RiskVehicle v(risk_test::point_mass_vehicle());
  const std::vector<lr::HorizonPoint> h = straight_then_circle(100.0, 60.0, 0.4, 300.0);
  const lr::PreviewResult cruise = lr::preview(v, {0.0, 22.0, 0.0, 0.0}, h);
  // Braking hard enough to reach the circle below its safe speed: no exceedance predicted.
  const lr::PreviewResult braking = lr::preview(v, {0.0, 22.0, -1.5, 0.0}, h);
  EXPECT_TRUE(cruise.exceedance_found);
  EXPECT_FALSE(braking.exceedance_found);
  EXPECT_LT(braking.peak_utilization, cruise.peak_utilization);
  // Mild braking: exceedance still at the arc, reached at the kinematic time.
  const lr::PreviewResult mild = lr::preview(v, {0.0, 22.0, -0.5, 0.0}, h);
  ASSERT_TRUE(mild.exceedance_found);
  const double t = mild.exceedance_time_s;
  EXPECT_NEAR(22.0 * t - 0.25 * t * t, 100.0, 1e-9);
  // Stopping before the arc: the samples beyond the stopping point are not assessed.
  const lr::PreviewResult stop = lr::preview(v, {0.0, 10.0, -1.0, 0.0}, h);
  EXPECT_EQ(stop.points_assessed, 51u);  // 0..50 m, standstill at 50 m
  EXPECT_FALSE(stop.exceedance_found);
  // On a straight nothing limits the speed.
  const std::vector<lr::HorizonPoint> straight = straight_then_circle(1e9, 60.0, 0.4, 300.0);
  const lr::PreviewResult free_road = lr::preview(v, {0.0, 30.0, 0.0, 0.0}, straight);
  EXPECT_TRUE(std::isinf(free_road.safe_speed_mps));
  EXPECT_EQ(free_road.required_deceleration_mps2, 0.0);
}
