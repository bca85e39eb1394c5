// The preview's fast evaluation (components/risk/balance.hpp): balance_still_chest, the phi
// derivative written out by hand for a still chest, and ay_rate_partials, the r and u partials
// formed from a few kept terms, must give the numbers of the four-direction jet (balance with
// Jet<4>, which carries d/dphi, d/dr, d/du and d/dphi_r through every operation by the jet's
// rules). Guards both against an edit of balance() that forgets them. Different operation
// orders round differently: tolerances are a few hundred ulps of the terms that cancel.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "components/risk/balance.hpp"
#include "components/risk/risk.hpp"
#include "tests/unit/risk/risk_test_support.hpp"

namespace lr = leanguard::risk;
namespace ld = leanguard::risk::detail;

namespace {

struct Draw {
  std::mt19937_64 rng{20261212};
  double operator()(double a, double b) {
    return std::uniform_real_distribution<double>(a, b)(rng);
  }
};

// The shipped vehicles have no products of inertia, which would leave the M_r,phi terms
// untested: a fourth vehicle has them (as in risk_plant_consistency_tests).
std::vector<lr::RiskVehicle> vehicles() {
  std::vector<lr::RiskVehicle> out;
  for (const char* name : {"sport_tourer", "paper", "scooter"}) {
    out.emplace_back(risk_test::vehicle(name));
  }
  leanguard::model::VehicleParameters par = risk_test::vehicle("sport_tourer");
  par.main_body.inertia.xz_kgm2 = 3.0;
  par.chest.inertia.xz_kgm2 = 0.2;
  out.emplace_back(par);
  return out;
}

lr::AssessmentOptions options_for(int i) {
  lr::AssessmentOptions options;
  if (i % 2) options.split = lr::LongitudinalSplit::kBrakeDistribution;
  if (i % 4 >= 2) options.wheel_spin = leanguard::model::WheelSpinCoupling::kLiteralLagrangian;
  return options;
}

// One random operating point of case i, within the given curvature, curvature-rate, chest and
// bank ranges (speed 0-40 m/s, ax -6..3 m/s^2, mu 0.3-1.1; some cases at exactly zero).
struct DrawnPoint {
  double u, ax, kappa, dkappa, chest, bank;
  ld::PointConstants k;
};
struct PointRanges {
  double kappa_1pm, dkappa_1pm2, chest_rad, bank_rad;
};
DrawnPoint draw_point(Draw& uniform, const lr::RiskVehicle& vehicle, int i,
                      const PointRanges& range) {
  const lr::AssessmentOptions options = options_for(i);
  const double u = uniform(0.0, 40.0);
  const double ax = i % 5 == 0 ? 0.0 : uniform(-6.0, 3.0);
  const double kappa = i % 7 == 0 ? 0.0 : uniform(-range.kappa_1pm, range.kappa_1pm);
  const double dkappa = i % 3 == 0 ? 0.0 : uniform(-range.dkappa_1pm2, range.dkappa_1pm2);
  const double chest = uniform(-range.chest_rad, range.chest_rad),
               bank = uniform(-range.bank_rad, range.bank_rad);
  const ld::PointConstants k = ld::point_constants(vehicle, u, ax, kappa, dkappa, chest, 0.0, bank,
                                                   uniform(0.3, 1.1), uniform(0.3, 1.1), options);
  return {u, ax, kappa, dkappa, chest, bank, k};
}

// |a - b| relative to the size of the terms that make b (scale), which for a_y is the gravity
// and centrifugal level, not a_y itself (near the balance a_y - kappa u^2 cancels).
void expect_close(double a, double b, double scale, double tol, const char* what, int i,
                  double& worst) {
  const double e = std::abs(a - b) / scale;
  worst = std::max(worst, e);
  EXPECT_LE(e, tol) << what << " case " << i << ": " << a << " vs " << b;
}

TEST(RiskFastPath, StillChestBalanceEqualsTheFourDirectionJet) {
  Draw uniform;
  using J4 = ld::Jet<4>;
  int compared = 0;
  double worst = 0.0;
  for (const lr::RiskVehicle& vehicle : vehicles()) {
    ASSERT_TRUE(vehicle.valid()) << vehicle.problem();
    for (int i = 0; i < 600; ++i) {
      const DrawnPoint p = draw_point(uniform, vehicle, i, {0.05, 8e-4, 0.3, 0.1});
      const ld::PointConstants& k = p.k;
      const double u = p.u, kappa = p.kappa;
      const double phi = uniform(-1.2, 1.2), rate = uniform(-1.0, 1.0), r = kappa * u;
      const ld::Balance<ld::Jet<1>> fast = ld::balance_still_chest(k, phi, rate, r, u);
      const ld::RatePartials d = ld::ay_rate_partials(k, fast, rate, r, u);
      J4 sr = J4::constant(k.sin_chest), cr = J4::constant(k.cos_chest);
      sr.d[3] = k.cos_chest;
      cr.d[3] = -k.sin_chest;
      const ld::Balance<J4> full = ld::balance<J4>(k, J4::variable(phi, 0), J4::constant(rate),
                                                   J4::variable(r, 1), J4::variable(u, 2), sr, cr);
      const double ay_scale = ld::kG + u * u * std::abs(kappa) + 1.0;
      const double force_scale = vehicle.parameters().total_mass_kg() * ay_scale;
      constexpr double kTol = 1e-13;
      expect_close(fast.ay.a, full.ay.a, ay_scale, kTol, "a_y", i, worst);
      expect_close(fast.ay.d[0], full.ay.d[0], ay_scale, kTol, "d a_y / dphi", i, worst);
      expect_close(d.d_r, full.ay.d[1], ay_scale, kTol, "d a_y / dr", i, worst);
      expect_close(d.d_u, full.ay.d[2], ay_scale, kTol, "d a_y / du", i, worst);
      expect_close(fast.fyf.a, full.fyf.a, force_scale, kTol, "Fyf", i, worst);
      expect_close(fast.fyr.a, full.fyr.a, force_scale, kTol, "Fyr", i, worst);
      expect_close(fast.fzf.d[0], full.fzf.d[0], force_scale, kTol, "d Fzf / dphi", i, worst);
      const double e_scale = 1.0 + std::abs(full.ef.a) + std::abs(full.er.a);
      expect_close(fast.ef.a, full.ef.a, e_scale, 1e-12, "E_f", i, worst);
      expect_close(fast.er.a, full.er.a, e_scale, 1e-12, "E_r", i, worst);
      expect_close(fast.ef.d[0], full.ef.d[0], e_scale + std::abs(full.ef.d[0]), 1e-12,
                   "d E_f / dphi", i, worst);
      expect_close(fast.er.d[0], full.er.d[0], e_scale + std::abs(full.er.d[0]), 1e-12,
                   "d E_r / dphi", i, worst);
      ++compared;
    }
  }
  EXPECT_EQ(compared, 2400);
  std::printf("%d evaluations: worst scaled difference to the four-direction jet %.2e\n", compared,
              worst);
}

TEST(RiskFastPath, EquilibriumEqualsTheFourDirectionJetsToItsTolerance) {
  Draw uniform;
  int compared = 0;
  double worst_phi = 0.0;
  for (const lr::RiskVehicle& vehicle : vehicles()) {
    ASSERT_TRUE(vehicle.valid()) << vehicle.problem();
    const char* name = vehicle.parameters().name.c_str();
    for (int i = 0; i < 400; ++i) {
      const DrawnPoint p = draw_point(uniform, vehicle, i, {0.02, 4e-4, 0.2, 0.08});
      const ld::PointConstants& k = p.k;
      const double u = p.u, kappa = p.kappa, dkappa = p.dkappa, chest = p.chest, bank = p.bank;
      const double guess = ld::initial_roll(vehicle.constants(), kappa * u * u, bank, chest);
      const double rate_guess = uniform(-0.1, 0.1);
      // The tight acceptance (kFull): both iterations end within ~1e-10 rad of the same root,
      // with the rate settled to 1e-7 relative.
      const ld::Equilibrium fast =
          ld::solve_equilibrium(k, u, kappa, dkappa, guess, rate_guess, ld::EquilibriumJet::kFast,
                                ld::EquilibriumCheck::kFull);
      const ld::Equilibrium full =
          ld::solve_equilibrium(k, u, kappa, dkappa, guess, rate_guess,
                                ld::EquilibriumJet::kAllDirections, ld::EquilibriumCheck::kFull);
      ASSERT_EQ(fast.found, full.found) << name << " " << i;
      worst_phi = std::max(worst_phi, std::abs(fast.phi - full.phi));
      EXPECT_NEAR(fast.phi, full.phi, 1e-8) << name << " " << i;
      EXPECT_NEAR(fast.ef, full.ef, 1e-7 * (1.0 + full.ef)) << name << " " << i;
      EXPECT_NEAR(fast.er, full.er, 1e-7 * (1.0 + full.er)) << name << " " << i;
      EXPECT_NEAR(fast.ay, full.ay, 1e-7 * (1.0 + std::abs(full.ay))) << name << " " << i;
      EXPECT_NEAR(fast.roll_rate, full.roll_rate, 1e-6 * (1.0 + std::abs(full.roll_rate)))
          << name << " " << i;
      ++compared;
    }
  }
  EXPECT_EQ(compared, 1600);
  std::printf("%d equilibria: worst |phi fast - phi four-direction| %.2e rad\n", compared,
              worst_phi);
}

}  // namespace
