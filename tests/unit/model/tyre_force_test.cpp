// The tyre of docs/model.md section 4: saturation properties (within 1 % of linear below 60 % of
// the capacity, never above it, C1), the friction ellipse, and finiteness in degenerate cases.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "components/vehicle/vehicle_parameters_yaml.hpp"
#include "sim/model/dip_model.hpp"
#include "sim/model/tyre_force.hpp"

namespace lm = leanguard::model;

TEST(TyreSaturation, NearlyLinearBelowSixtyPercentNeverAboveCap) {
  const double cap = 1500.0;
  for (double x = -3.0; x <= 3.0; x += 1e-3) {
    const double y = lm::saturate_lateral_force(x * cap, cap);
    EXPECT_LE(std::abs(y), cap);
    EXPECT_EQ(std::signbit(y), std::signbit(x));
    if (std::abs(x) <= 0.6 && x != 0.0) {
      EXPECT_LT(std::abs(y / (x * cap) - 1.0), 0.01);
    }
  }
  EXPECT_NEAR(lm::saturate_lateral_force(1e12, cap), cap, 1e-9);
  EXPECT_EQ(lm::saturate_lateral_force(100.0, 0.0), 0.0);
  EXPECT_EQ(lm::saturate_lateral_force(100.0, -5.0), 0.0);
}

TEST(TyreSaturation, ContinuouslyDifferentiable) {
  const double cap = 1.0;
  auto slope = [&](double x, double h) {
    return (lm::saturate_lateral_force(x + h, cap) - lm::saturate_lateral_force(x - h, cap)) /
           (2 * h);
  };
  // Slope continuous through 0 and through the branch switch at |x| = 1.
  EXPECT_NEAR(slope(0.0, 1e-6), 1.0, 1e-9);
  EXPECT_NEAR(slope(1.0 - 1e-7, 1e-8), slope(1.0 + 1e-7, 1e-8), 1e-5);
  // Analytic derivative of x (1 + x^8)^(-1/8) at x = 1: 2^(-9/8).
  EXPECT_NEAR(slope(1.0, 1e-6), std::pow(2.0, -9.0 / 8.0), 1e-8);
}

TEST(TyreCapacity, FrictionEllipse) {
  const lm::TyreAdhesion mu{0.8, 1.0};
  EXPECT_DOUBLE_EQ(lm::lateral_capacity(2000.0, 0.0, mu), 2000.0);
  // Half the longitudinal limit used: sqrt(1 - 0.25) of the lateral one left.
  EXPECT_NEAR(lm::lateral_capacity(2000.0, 800.0, mu), 2000.0 * std::sqrt(0.75), 1e-9);
  EXPECT_EQ(lm::lateral_capacity(2000.0, 1700.0, mu), 0.0);
  EXPECT_EQ(lm::lateral_capacity(-10.0, 0.0, mu), 0.0);
  EXPECT_EQ(lm::lateral_capacity(2000.0, 0.0, {0.0, 0.0}), 0.0);
  // On the ellipse the utilization is 1.
  const double cap = lm::lateral_capacity(2000.0, 800.0, mu);
  EXPECT_NEAR(lm::friction_utilization(2000.0, 800.0, cap, mu), 1.0, 1e-12);
  EXPECT_EQ(lm::friction_utilization(0.0, 0.0, 0.0, mu), 0.0);
  EXPECT_EQ(lm::friction_utilization(0.0, 0.0, 10.0, mu), lm::kMaxUtilization);
}

TEST(TyreForce, CamberThrustPushesTowardTheLean) {
  // phi > 0 leans right: the camber force points right (negative y).
  EXPECT_LT(lm::linear_lateral_force(1000.0, 0.0, 0.2, 16.0, 0.85), 0.0);
  EXPECT_EQ(lm::linear_lateral_force(-1000.0, 0.1, 0.2, 16.0, 0.85), 0.0);  // lifted wheel
}

// Degenerate states and inputs never give NaN or infinity: standstill, wheel lifted by hard
// braking, no adhesion, upside down.
TEST(DipModel, FiniteInDegenerateCases) {
  const lm::DipModel model(lm::load_vehicle_parameters(std::string(LEANGUARD_TEST_SOURCE_DIR) +
                                                       "/config/vehicles/sport_tourer.yaml"));
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < 500; ++i) {
    lm::DipState s;
    s.speed_mps = i % 5 == 0 ? 0.0 : 40.0 * unit(rng);
    s.lateral_speed_mps = 5.0 * unit(rng);
    s.yaw_rate_radps = 3.0 * unit(rng);
    s.roll_rad = 3.5 * unit(rng);
    s.chest_lean_rad = unit(rng);
    s.roll_rate_radps = 10.0 * unit(rng);
    s.front_lateral_force_n = 1e4 * unit(rng);
    lm::DipInputs in;
    in.front_longitudinal_force_n = -2e4 * std::abs(unit(rng));  // up to a stoppie
    in.rear_longitudinal_force_n = 5e3 * unit(rng);
    in.front_adhesion = {i % 3 == 0 ? 0.0 : 1.0, 1.0};
    in.steer_rad = 0.5 * unit(rng);
    const lm::DipEvaluation e = model.evaluate(s, in);
    ASSERT_TRUE(e.derivative.allFinite()) << i;
    ASSERT_TRUE(std::isfinite(e.front.utilization) && std::isfinite(e.rear.utilization));
    ASSERT_TRUE(std::isfinite(e.front.slip_angle_rad) && std::isfinite(e.rear.lateral_capacity_n));
  }
}

TEST(DipModel, RejectsInvalidParameters) {
  lm::VehicleParameters p = lm::load_vehicle_parameters(std::string(LEANGUARD_TEST_SOURCE_DIR) +
                                                        "/config/vehicles/scooter.yaml");
  p.chest.mass_kg = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(lm::DipModel{p}, std::invalid_argument);
}
