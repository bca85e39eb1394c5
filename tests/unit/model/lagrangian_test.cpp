// The model's M and f against an independent numerical Lagrangian (reference_lagrangian.hpp):
// at hundreds of random states and inputs, for three vehicles (one with products of inertia)
// and both wheel-spin couplings, the accelerations agree to 1e-8 relative, and so do M, T, V.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "components/vehicle/vehicle_parameters_yaml.hpp"
#include "sim/model/dip_model.hpp"
#include "tests/unit/model/reference_lagrangian.hpp"

namespace lm = leanguard::model;
namespace lt = leanguard::model::testing;

namespace {

lm::VehicleParameters vehicle(const std::string& name) {
  return lm::load_vehicle_parameters(std::string(LEANGUARD_TEST_SOURCE_DIR) + "/config/vehicles/" +
                                     name + ".yaml");
}

// Every parameter that enters T, exercised: non-zero products of inertia on both bodies.
lm::VehicleParameters with_products_of_inertia() {
  lm::VehicleParameters p = vehicle("sport_tourer");
  p.name = "sport_tourer_xz";
  p.main_body.inertia.xz_kgm2 = 3.5;
  p.chest.inertia.xz_kgm2 = 0.15;
  return p;
}

struct Sample {
  lm::DipState state;
  lm::DipInputs inputs;
};

Sample random_sample(std::mt19937_64& rng) {
  auto uniform = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  Sample s;
  s.state.x_m = uniform(-100, 100);
  s.state.y_m = uniform(-100, 100);
  s.state.yaw_rad = uniform(-3, 3);
  s.state.roll_rad = uniform(-1.2, 1.2);
  s.state.chest_lean_rad = uniform(-0.5, 0.5);
  s.state.speed_mps = uniform(1.0, 50.0);
  s.state.lateral_speed_mps = uniform(-3, 3);
  s.state.yaw_rate_radps = uniform(-1.5, 1.5);
  s.state.roll_rate_radps = uniform(-3, 3);
  s.state.chest_lean_rate_radps = uniform(-3, 3);
  s.state.front_lateral_force_n = uniform(-3000, 3000);
  s.state.rear_lateral_force_n = uniform(-3000, 3000);
  s.inputs.steer_rad = uniform(-0.3, 0.3);
  s.inputs.front_longitudinal_force_n = uniform(-3000, 500);
  s.inputs.rear_longitudinal_force_n = uniform(-1500, 2500);
  s.inputs.rider_torque_nm = uniform(-150, 150);
  s.inputs.bank_rad = uniform(-0.3, 0.3);
  s.inputs.grade_rad = uniform(-0.15, 0.15);
  s.inputs.front_adhesion = {uniform(0.1, 1.2), uniform(0.1, 1.2)};
  s.inputs.rear_adhesion = {uniform(0.1, 1.2), uniform(0.1, 1.2)};
  return s;
}

double relative_error(const Eigen::VectorXd& value, const Eigen::VectorXd& truth) {
  return (value - truth).lpNorm<Eigen::Infinity>() /
         std::max(truth.lpNorm<Eigen::Infinity>(), 1e-300);
}

struct Case {
  const char* name;
  lm::WheelSpinCoupling spin;
  bool tyres;
  bool resistance;
};

class LagrangianAgreement : public ::testing::TestWithParam<Case> {};

TEST_P(LagrangianAgreement, AccelerationsMassMatrixAndEnergiesAgree) {
  const Case& c = GetParam();
  const std::vector<lm::VehicleParameters> vehicles = {with_products_of_inertia(),
                                                       vehicle("scooter"), vehicle("paper")};
  std::mt19937_64 rng(20240611);
  double worst_acceleration = 0.0;
  int samples = 0;
  for (const auto& p : vehicles) {
    const lm::DipModel model(p, {c.tyres, c.resistance, c.spin});
    for (int i = 0; i < 100; ++i, ++samples) {
      const Sample s = random_sample(rng);
      const lt::ReferenceResult truth =
          lt::reference_accelerations(p, s.state, s.inputs, c.tyres, c.resistance,
                                      c.spin == lm::WheelSpinCoupling::kLiteralLagrangian);
      const lm::DipEvaluation e = model.evaluate(s.state, s.inputs);
      const double err = relative_error(e.accelerations, truth.accelerations);
      worst_acceleration = std::max(worst_acceleration, err);
      ASSERT_LT(err, 1e-8) << p.name << " sample " << i << "\nmodel " << e.accelerations.transpose()
                           << "\ntruth " << truth.accelerations.transpose();
      const Eigen::Matrix<double, 5, 5> m = model.mass_matrix(s.state);
      ASSERT_LT((m - truth.mass).lpNorm<Eigen::Infinity>(),
                1e-10 * truth.mass.lpNorm<Eigen::Infinity>())
          << p.name << "\nmodel\n"
          << m << "\ntruth\n"
          << truth.mass;
      ASSERT_NEAR(model.kinetic_energy(s.state), truth.kinetic, 1e-10 * std::abs(truth.kinetic));
      ASSERT_NEAR(model.potential_energy(s.state, s.inputs.bank_rad), truth.potential,
                  1e-10 * (1.0 + std::abs(truth.potential)));
      // The derivative's kinematic rows (docs/model.md section 2: O moves with (u, v) in the yaw
      // frame).
      const double c_yaw = std::cos(s.state.yaw_rad), s_yaw = std::sin(s.state.yaw_rad);
      ASSERT_NEAR(e.derivative[lm::kX],
                  s.state.speed_mps * c_yaw - s.state.lateral_speed_mps * s_yaw, 1e-12);
      ASSERT_NEAR(e.derivative[lm::kY],
                  s.state.speed_mps * s_yaw + s.state.lateral_speed_mps * c_yaw, 1e-12);
      ASSERT_EQ(e.derivative[lm::kYaw], s.state.yaw_rate_radps);
      ASSERT_EQ(e.derivative[lm::kRoll], s.state.roll_rate_radps);
    }
  }
  EXPECT_GE(samples, 300);
  std::cout << "[ worst relative acceleration error " << worst_acceleration << " over " << samples
            << " samples ]\n";
}

INSTANTIATE_TEST_SUITE_P(
    Models, LagrangianAgreement,
    ::testing::Values(
        Case{"full_angular_momentum_spin", lm::WheelSpinCoupling::kAngularMomentumOnly, true, true},
        Case{"full_literal_spin", lm::WheelSpinCoupling::kLiteralLagrangian, true, true},
        Case{"free_angular_momentum_spin", lm::WheelSpinCoupling::kAngularMomentumOnly, false,
             false},
        Case{"free_literal_spin", lm::WheelSpinCoupling::kLiteralLagrangian, false, false}),
    [](const ::testing::TestParamInfo<Case>& param_info) {
      return std::string(param_info.param.name);
    });

TEST(MassMatrix, IsSymmetricPositiveDefiniteEverywhere) {
  std::mt19937_64 rng(7);
  for (const auto& p : {with_products_of_inertia(), vehicle("scooter")}) {
    const lm::DipModel model(p);
    for (int i = 0; i < 200; ++i) {
      const Sample s = random_sample(rng);
      const Eigen::Matrix<double, 5, 5> m = model.mass_matrix(s.state);
      EXPECT_LT((m - m.transpose()).norm(), 1e-12 * m.norm());
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 5, 5>> eig(m);
      EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
    }
  }
}

}  // namespace

namespace {

// The comparison above can see terms of the size in question: the two wheel-spin couplings,
// which differ only by r dT_spin/du and -v dT_spin/du, differ far beyond its 1e-8 tolerance.
TEST(LagrangianAgreement, DetectsTheWheelSpinFrameTerms) {
  const lm::VehicleParameters p = vehicle("sport_tourer");
  const lm::DipModel physical(p, {true, true, lm::WheelSpinCoupling::kAngularMomentumOnly});
  const lm::DipModel literal(p, {true, true, lm::WheelSpinCoupling::kLiteralLagrangian});
  std::mt19937_64 rng(3);
  for (int i = 0; i < 20; ++i) {
    const Sample s = random_sample(rng);
    const auto a = physical.evaluate(s.state, s.inputs).accelerations;
    const auto b = literal.evaluate(s.state, s.inputs).accelerations;
    EXPECT_GT(relative_error(a, b), 1e-5);
  }
}

}  // namespace
