// Invalid input is a status, never NaN and never an exception; any finite input in the
// accepted ranges gives finite outputs.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <vector>

#include "components/risk/risk.hpp"
#include "tests/unit/risk/risk_test_support.hpp"

namespace lr = leanguard::risk;

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

bool finite(const lr::RollAssessment& a) {
  return std::isfinite(a.phi_equ_rad) && std::isfinite(a.phi_min_rad) &&
         std::isfinite(a.phi_max_rad) && std::isfinite(a.roll_rate_radps) &&
         std::isfinite(a.lateral_acceleration_mps2) && std::isfinite(a.utilization_equ.front) &&
         std::isfinite(a.utilization_equ.rear) && std::isfinite(a.utilization_measured.front) &&
         std::isfinite(a.utilization_measured.rear) && std::isfinite(a.roll_margin_rad);
}

bool not_nan(const lr::PreviewResult& p) {
  for (double x : {p.exceedance_s_m, p.exceedance_distance_m, p.exceedance_time_s,
                   p.peak_utilization, p.peak_s_m, p.peak_distance_m, p.peak_predicted_speed_mps,
                   p.safe_speed_mps, p.required_deceleration_mps2}) {
    if (std::isnan(x)) return false;
  }
  return true;
}

lr::OperatingPoint nominal() {
  lr::OperatingPoint p;
  p.speed_mps = 20.0;
  p.curvature_1pm = 0.01;
  p.mu_x_max = p.mu_y_max = 0.8;
  return p;
}

}  // namespace

TEST(RiskBadInput, EachBadFieldIsInvalidInput) {
  const lr::RiskVehicle v(risk_test::vehicle("sport_tourer"));
  std::vector<std::function<void(lr::OperatingPoint&)>> corruptions = {
      [](auto& p) { p.speed_mps = kNan; },
      [](auto& p) { p.speed_mps = kInf; },
      [](auto& p) { p.speed_mps = -1.0; },
      [](auto& p) { p.speed_mps = 500.0; },
      [](auto& p) { p.longitudinal_acceleration_mps2 = kNan; },
      [](auto& p) { p.longitudinal_acceleration_mps2 = -kInf; },
      [](auto& p) { p.longitudinal_acceleration_mps2 = 100.0; },
      [](auto& p) { p.curvature_1pm = kNan; },
      [](auto& p) { p.curvature_1pm = 5.0; },
      [](auto& p) { p.dcurvature_ds_1pm2 = kInf; },
      [](auto& p) { p.chest_lean_rad = kNan; },
      [](auto& p) { p.chest_lean_rad = 2.0; },
      [](auto& p) { p.chest_lean_rate_radps = kNan; },
      [](auto& p) { p.bank_rad = kNan; },
      [](auto& p) { p.bank_rad = 1.2; },
      [](auto& p) { p.mu_x_max = kNan; },
      [](auto& p) { p.mu_x_max = -0.5; },
      [](auto& p) { p.mu_x_max = 0.0; },
      [](auto& p) { p.mu_y_max = -0.1; },
      [](auto& p) { p.mu_y_max = kInf; },
      [](auto& p) { p.mu_y_max = 40.0; },
      [](auto& p) { p.measured_roll_rad = kNan; },
      [](auto& p) { p.measured_roll_rad = 3.0; },
  };
  for (std::size_t i = 0; i < corruptions.size(); ++i) {
    lr::OperatingPoint p = nominal();
    corruptions[i](p);
    const lr::RollAssessment a = lr::assess_roll(v, p);
    EXPECT_EQ(a.status, lr::RiskStatus::kInvalidInput) << "corruption " << i;
    EXPECT_TRUE(finite(a)) << "corruption " << i;
    const lr::RiskAssessment full = lr::assess(v, p, 0.0, {});
    EXPECT_EQ(full.now.status, lr::RiskStatus::kInvalidInput);
    EXPECT_TRUE(not_nan(full.ahead));
  }
  EXPECT_EQ(lr::assess_roll(v, nominal()).status, lr::RiskStatus::kOk);

  lr::AssessmentOptions o;
  o.front_brake_share = kNan;
  EXPECT_EQ(lr::assess_roll(v, nominal(), o).status, lr::RiskStatus::kInvalidInput);
  o = {};
  o.utilization_target = -1.0;
  EXPECT_EQ(lr::assess_roll(v, nominal(), o).status, lr::RiskStatus::kInvalidInput);
}

TEST(RiskBadInput, InvalidVehicleIsInvalidInput) {
  leanguard::model::VehicleParameters par = risk_test::vehicle("sport_tourer");
  par.main_body.mass_kg = kNan;
  const lr::RiskVehicle v(par);
  EXPECT_FALSE(v.valid());
  EXPECT_FALSE(v.problem().empty());
  const lr::RollAssessment a = lr::assess_roll(v, nominal());
  EXPECT_EQ(a.status, lr::RiskStatus::kInvalidInput);
  EXPECT_TRUE(finite(a));
}

TEST(RiskBadInput, BadHorizonSampleOrStateMakesThePreviewInvalid) {
  const lr::RiskVehicle v(risk_test::vehicle("sport_tourer"));
  std::vector<lr::HorizonPoint> h(50);
  for (std::size_t i = 0; i < h.size(); ++i) {
    h[i].s_m = static_cast<double>(i);
    h[i].curvature_1pm = 0.02;
    h[i].mu_x = h[i].mu_y = 0.8;
  }
  lr::PreviewState s;
  s.speed_mps = 20.0;
  EXPECT_EQ(lr::preview(v, s, h).status, lr::RiskStatus::kOk);
  const std::vector<std::function<void(lr::HorizonPoint&)>> corruptions = {
      [](auto& x) { x.s_m = kNan; },
      [](auto& x) { x.curvature_1pm = kInf; },
      [](auto& x) { x.dcurvature_ds_1pm2 = kNan; },
      [](auto& x) { x.bank_rad = kNan; },
      [](auto& x) { x.mu_x = -0.3; },
      [](auto& x) { x.mu_y = 0.0; },
      [](auto& x) { x.mu_y = kNan; }};
  for (std::size_t i = 0; i < corruptions.size(); ++i) {
    std::vector<lr::HorizonPoint> bad = h;
    corruptions[i](bad[17]);
    const lr::PreviewResult r = lr::preview(v, s, bad);
    EXPECT_EQ(r.status, lr::RiskStatus::kInvalidInput) << i;
    EXPECT_EQ(r.invalid_points, 1u) << i;
    EXPECT_TRUE(not_nan(r)) << i;
  }
  for (double bad_speed : {kNan, -3.0, kInf}) {
    lr::PreviewState bs = s;
    bs.speed_mps = bad_speed;
    const lr::PreviewResult r = lr::preview(v, bs, h);
    EXPECT_EQ(r.status, lr::RiskStatus::kInvalidInput);
    EXPECT_TRUE(not_nan(r));
  }
}

// Random finite inputs over (and at the edges of) the accepted ranges: never NaN, never a throw.
TEST(RiskBadInput, RandomFiniteInputsGiveFiniteOutputs) {
  std::mt19937_64 rng(7);
  auto uni = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  for (const char* name : {"sport_tourer", "paper", "scooter"}) {
    const lr::RiskVehicle v(risk_test::vehicle(name));
    for (int i = 0; i < 3000; ++i) {
      lr::OperatingPoint p;
      p.speed_mps = i % 10 == 0 ? 0.0 : uni(0.0, 120.0);
      p.longitudinal_acceleration_mps2 = uni(-30.0, 30.0);
      p.curvature_1pm = i % 7 == 0 ? uni(-1.0, 1.0) : uni(-0.1, 0.1);
      p.dcurvature_ds_1pm2 = uni(-10.0, 10.0) * (i % 3 == 0 ? 1.0 : 0.001);
      p.chest_lean_rad = uni(-1.0, 1.0);
      p.chest_lean_rate_radps = uni(-20.0, 20.0);
      p.bank_rad = uni(-0.6, 0.6);
      p.mu_x_max = uni(1e-3, 3.0);
      p.mu_y_max = uni(1e-3, 3.0);
      p.measured_roll_rad = uni(-1.57, 1.57);
      lr::AssessmentOptions o;
      o.split = i % 2 ? lr::LongitudinalSplit::kPaper : lr::LongitudinalSplit::kBrakeDistribution;
      o.front_brake_share = uni(0.0, 1.0);
      const lr::RollAssessment a = lr::assess_roll(v, p, o);
      ASSERT_NE(a.status, lr::RiskStatus::kInvalidInput) << i;
      ASSERT_TRUE(finite(a)) << name << " " << i;
      ASSERT_LE(a.phi_min_rad, a.phi_max_rad);
    }
  }
}
