// docs/model.md section 3's small-angle linearization (at constant u) against the full model: the
// finite-difference Jacobian of the full residual M(q) w_dot - f near upright equals the
// coefficients of the linear equations, written here from docs/model.md. For a vehicle with wheel
// spin, the gyroscopic terms docs/model.md section 4 describes are added to the linear equations.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "components/vehicle/vehicle_parameters_yaml.hpp"
#include "sim/model/dip_model.hpp"

namespace lm = leanguard::model;

namespace {

constexpr double kG = 9.80665;
constexpr double kSpeed = 12.0;  // u, held constant by the linearization

lm::VehicleParameters vehicle(const std::string& name) {
  return lm::load_vehicle_parameters(std::string(LEANGUARD_TEST_SOURCE_DIR) + "/config/vehicles/" +
                                     name + ".yaml");
}

// y = (v, r, phi, phi_r, phi_dot, phi_r_dot, u_dot, v_dot, r_dot, phi_ddot, phi_r_ddot)
using Y = Eigen::Matrix<double, 11, 1>;
using Residual = Eigen::Matrix<double, 5, 1>;

Residual full_residual(const lm::DipModel& model, const Y& y) {
  lm::DipState s;
  s.speed_mps = kSpeed;
  s.lateral_speed_mps = y[0];
  s.yaw_rate_radps = y[1];
  s.roll_rad = y[2];
  s.chest_lean_rad = y[3];
  s.roll_rate_radps = y[4];
  s.chest_lean_rate_radps = y[5];
  const Eigen::Matrix<double, 5, 1> a = y.tail<5>();
  const double ax = a[0] - s.yaw_rate_radps * s.lateral_speed_mps;
  return model.mass_matrix(s) * a - model.right_hand_side(s, lm::DipInputs{}, ax);
}

// docs/model.md section 3 (Ixz = 0), plus (gyro != 0) the wheel-spin terms: roll moment + G u r and
// yaw term G (u_dot phi + u phi_dot), G = sum i_w / R_w, and the spin inertia in the x equation.
Residual linear_residual(const lm::VehicleParameters& p, const Y& y) {
  const double mr = p.main_body.mass_kg, mc = p.chest.mass_kg;
  const double h = p.main_body.cog_height_m, hc = p.chest.joint_height_m;
  const double lc = p.chest.cog_above_joint_m;
  const double m = mr + mc;
  const double a = mr * h + mc * (hc + lc);
  const double b11 = p.main_body.inertia.xx_kgm2 + p.chest.inertia.xx_kgm2 + mr * h * h +
                     mc * (hc + lc) * (hc + lc);
  const double b12 = p.chest.inertia.xx_kgm2 + mc * lc * (hc + lc);
  const double b22 = p.chest.inertia.xx_kgm2 + mc * lc * lc;
  double gyro = 0.0, spin_mass = 0.0;
  for (const auto* t : {&p.front_tyre, &p.rear_tyre}) {
    gyro += t->spin_inertia_kgm2 / t->rolling_radius_m;
    spin_mass += t->spin_inertia_kgm2 / (t->rolling_radius_m * t->rolling_radius_m);
  }
  const double u = kSpeed;
  const double v = y[0], r = y[1], phi = y[2], phi_r = y[3], phi_dot = y[4];
  const double u_dot = y[6], v_dot = y[7], r_dot = y[8], phi_dd = y[9], phi_r_dd = y[10];
  const double ay = v_dot + u * r;
  (void)v;
  Residual lin;
  lin[0] = (m + spin_mass) * u_dot;
  lin[1] = m * ay - a * phi_dd - mc * lc * phi_r_dd;
  lin[2] = (p.main_body.inertia.zz_kgm2 + p.chest.inertia.zz_kgm2) * r_dot +
           u_dot * (a * phi + mc * lc * phi_r) + gyro * (u_dot * phi + u * phi_dot);
  lin[3] =
      b11 * phi_dd + b12 * phi_r_dd - a * ay - kG * a * phi - mc * kG * lc * phi_r - gyro * u * r;
  lin[4] = b12 * phi_dd + b22 * phi_r_dd - mc * lc * ay - mc * kG * lc * (phi + phi_r);
  return lin;
}

template <class F>
Eigen::Matrix<double, 5, 11> jacobian(const F& f, const Y& y0, double step) {
  Eigen::Matrix<double, 5, 11> j;
  for (int k = 0; k < 11; ++k) {
    Y plus = y0, minus = y0;
    plus[k] += step;
    minus[k] -= step;
    j.col(k) = (f(plus) - f(minus)) / (2.0 * step);
  }
  return j;
}

void check_vehicle(const std::string& name) {
  const lm::VehicleParameters p = vehicle(name);
  // Tyre forces and resistances off: Q = 0 apart from the inputs, which are zero here.
  const lm::DipModel model(p, {false, false, lm::WheelSpinCoupling::kAngularMomentumOnly});
  Y y0 = Y::Zero();
  y0[6] = 0.7;  // u_dot != 0 so that the yaw equation's u_dot (A phi + Mc lc phi_r) is visible
  const auto full = [&](const Y& y) { return full_residual(model, y); };
  const auto lin = [&](const Y& y) { return linear_residual(p, y); };
  const Eigen::Matrix<double, 5, 11> j_full = jacobian(full, y0, 1e-6);
  const Eigen::Matrix<double, 5, 11> j_lin = jacobian(lin, y0, 1e-6);
  const double scale = j_lin.lpNorm<Eigen::Infinity>();
  EXPECT_LT((j_full - j_lin).lpNorm<Eigen::Infinity>(), 1e-7 * scale) << name << "\nfull\n"
                                                                      << j_full << "\nlinear\n"
                                                                      << j_lin;

  // And the residuals themselves differ only at second order near upright.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (double eps : {1e-2, 1e-3}) {
    double worst = 0.0;
    for (int i = 0; i < 50; ++i) {
      Y y = y0;
      for (int k = 0; k < 11; ++k) y[k] += eps * unit(rng);
      worst = std::max(worst, (full(y) - lin(y)).lpNorm<Eigen::Infinity>());
    }
    EXPECT_LT(worst, 20.0 * scale * eps * eps) << name << " eps " << eps;
  }
}

TEST(SmallAngleLinearization, PaperVehicleMatchesModelSection3) {
  check_vehicle("paper");
}
TEST(SmallAngleLinearization, SportTourerWithWheelSpin) {
  check_vehicle("sport_tourer");
}
TEST(SmallAngleLinearization, Scooter) {
  check_vehicle("scooter");
}

// docs/model.md section 3's steady-state check, read off the linear equations at a_y = u r:
// phi + phi_r Mc lc / A = -u r / g (no tyre width, no wheel spin).
TEST(SmallAngleLinearization, SteadyStateRollRelation) {
  const lm::VehicleParameters p = vehicle("paper");
  const lm::DipModel model(p, {false, false, lm::WheelSpinCoupling::kAngularMomentumOnly});
  const double r = 0.02;  // small turn: a_y = 0.24 m/s^2
  const double a = p.main_body.mass_kg * p.main_body.cog_height_m +
                   p.chest.mass_kg * (p.chest.joint_height_m + p.chest.cog_above_joint_m);
  // With phi_r fixed, the roll equation alone (rigid roll of both bodies) holds phi.
  for (double phi_r : {0.0, -0.05, 0.05}) {
    const double phi = -kSpeed * r / kG - phi_r * p.chest.mass_kg * p.chest.cog_above_joint_m / a;
    lm::DipState s;
    s.speed_mps = kSpeed;
    s.yaw_rate_radps = r;
    s.roll_rad = phi;
    s.chest_lean_rad = phi_r;
    // Residual of the roll row at the quasi-static accelerations (v_dot = 0, no angular accel).
    const Eigen::Matrix<double, 5, 1> f = model.right_hand_side(s, lm::DipInputs{}, 0.0);
    const double scale = kG * a * std::abs(phi) + 1.0;
    EXPECT_LT(std::abs(f[lm::kRowRoll]), 2e-3 * scale) << "phi_r " << phi_r;
  }
}

}  // namespace
