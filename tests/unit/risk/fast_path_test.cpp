// The preview's phi-only jet with hand-formed r and u partials (components/risk/balance.hpp,
// ay_rate_partials) must give the numbers of the four-direction jet it replaces: same phi_equ,
// E and a_y to the bit, same roll rate by value (a zero may differ in sign). Guards the
// partials against an edit of balance() that forgets them.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "components/risk/balance.hpp"
#include "components/risk/risk.hpp"
#include "tests/unit/risk/risk_test_support.hpp"

namespace lr = leanguard::risk;
namespace ld = leanguard::risk::detail;

namespace {

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST(RiskFastPath, EquilibriumBitIdenticalToFourDirectionJet) {
  std::mt19937_64 rng(20261212);
  auto uniform = [&](double a, double b) {
    return std::uniform_real_distribution<double>(a, b)(rng);
  };
  int compared = 0;
  for (const char* name : {"sport_tourer", "paper", "scooter"}) {
    const lr::RiskVehicle vehicle(risk_test::vehicle(name));
    ASSERT_TRUE(vehicle.valid());
    for (int i = 0; i < 400; ++i) {
      lr::AssessmentOptions options;
      if (i % 2) options.split = lr::LongitudinalSplit::kBrakeDistribution;
      if (i % 4 >= 2) options.wheel_spin = leanguard::model::WheelSpinCoupling::kLiteralLagrangian;
      const double u = uniform(0.0, 40.0);
      const double ax = i % 5 == 0 ? 0.0 : uniform(-6.0, 3.0);
      const double kappa = i % 7 == 0 ? 0.0 : uniform(-0.02, 0.02);
      const double dkappa = i % 3 == 0 ? 0.0 : uniform(-4e-4, 4e-4);
      const double chest = uniform(-0.2, 0.2), bank = uniform(-0.08, 0.08);
      const ld::PointConstants k =
          ld::point_constants(vehicle, u, ax, kappa, dkappa, chest, 0.0, bank, uniform(0.3, 1.1),
                              uniform(0.3, 1.1), options);
      const double guess = ld::initial_roll(vehicle.constants(), kappa * u * u, bank, chest);
      const double rate_guess = uniform(-0.1, 0.1);
      const ld::Equilibrium fast =
          ld::solve_equilibrium(k, u, kappa, dkappa, guess, rate_guess, ld::EquilibriumJet::kFast);
      const ld::Equilibrium full = ld::solve_equilibrium(k, u, kappa, dkappa, guess, rate_guess,
                                                         ld::EquilibriumJet::kAllDirections);
      EXPECT_TRUE(same_bits(fast.phi, full.phi)) << name << " " << i;
      EXPECT_TRUE(same_bits(fast.ef, full.ef)) << name << " " << i;
      EXPECT_TRUE(same_bits(fast.er, full.er)) << name << " " << i;
      EXPECT_TRUE(same_bits(fast.ay, full.ay)) << name << " " << i;
      EXPECT_EQ(fast.roll_rate, full.roll_rate) << name << " " << i;
      ++compared;
    }
  }
  EXPECT_EQ(compared, 1200);
}

}  // namespace
