// Closed-loop stability of the virtual rider on every shipped vehicle (docs/model.md section 6):
// the rider-vehicle loop linearized about straight running at 3-60 m/s (central-difference
// Jacobian of the continuous closed loop, eigenvalues by Eigen::EigenSolver) has every
// eigenvalue in the open left half-plane, except the x position's own zero (x feeds nothing
// back on a straight road: its row and column are removed); the oscillatory steer-roll modes
// (above 5 rad/s) moreover decay with a time constant of at most 2 s. The roll step is in
// roll_step_test.cpp.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <iostream>

#include "sim/integrator/rk4_simulator.hpp"
#include "tests/unit/rider/closed_loop.hpp"

namespace lm = leanguard::model;
namespace lr = leanguard::rider;
using lr::test::ClosedLoop;
using lr::test::ClosedLoopVector;
using lr::test::kClosedLoopSize;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// Straight running at speed u: every state zero but x and u, the speed integrator at whatever
// holds u_dot = 0 (the feedforward already cancels the resistances; one Newton step checks).
ClosedLoopVector straight_equilibrium(const ClosedLoop& loop, double speed_mps) {
  ClosedLoopVector z = ClosedLoopVector::Zero();
  z[lm::kX] = 500.0;
  z[lm::kSpeed] = speed_mps;
  for (int i = 0; i < 3; ++i) {
    const double f = loop.derivative(0.0, z)[lm::kSpeed];
    ClosedLoopVector dz = z;
    dz[lm::kStateSize] += 1e-3;
    const double slope = (loop.derivative(0.0, dz)[lm::kSpeed] - f) / 1e-3;
    z[lm::kStateSize] -= f / slope;
  }
  return z;
}

Eigen::VectorXcd closed_loop_eigenvalues(const std::string& vehicle_name, double speed_mps,
                                         double* residual) {
  const lm::DipModel model(lr::test::vehicle(vehicle_name));
  const auto road = lr::test::straight_road();
  const lr::VirtualRider rider(model.parameters(), lr::test::default_rider(), road,
                               lr::Profile(speed_mps));
  const ClosedLoop loop(model, rider, 500.0);
  const ClosedLoopVector z = straight_equilibrium(loop, speed_mps);
  ClosedLoopVector f = loop.derivative(0.0, z);
  f[lm::kX] = 0.0;  // x_dot = u: running, not a residual
  *residual = f.lpNorm<Eigen::Infinity>();
  const auto j = loop.jacobian(0.0, z);
  // Drop x (index 0).
  const Eigen::MatrixXd reduced = j.bottomRightCorner(kClosedLoopSize - 1, kClosedLoopSize - 1);
  Eigen::EigenSolver<Eigen::MatrixXd> solver(reduced, false);
  return solver.eigenvalues();
}

class StraightRunningStability : public ::testing::TestWithParam<std::string> {};

TEST_P(StraightRunningStability, EveryEigenvalueInTheOpenLeftHalfPlane) {
  const std::string name = GetParam();
  double worst_overall = -1e9;
  double worst_oscillatory = -1e9, worst_oscillatory_speed = 0.0;
  for (double u = 3.0; u <= 60.0 + 1e-9; u += 1.0) {
    double residual = 0.0;
    const Eigen::VectorXcd ev = closed_loop_eigenvalues(name, u, &residual);
    ASSERT_LT(residual, 1e-9) << name << " at " << u << " m/s is not an equilibrium";
    double worst = -1e9;
    for (int i = 0; i < ev.size(); ++i) {
      worst = std::max(worst, ev[i].real());
      // The steer-roll ("weave") modes above ~1 Hz: the schedule must keep them damped, not
      // merely stable (time constant <= 2 s), or the roll step rings.
      if (std::abs(ev[i].imag()) > 5.0) {
        EXPECT_LT(ev[i].real(), -0.5) << name << " at " << u << " m/s: " << ev[i];
        if (ev[i].real() > worst_oscillatory) {
          worst_oscillatory = ev[i].real();
          worst_oscillatory_speed = u;
        }
      }
    }
    worst_overall = std::max(worst_overall, worst);
    EXPECT_LT(worst, 0.0) << name << " at " << u << " m/s: eigenvalues\n" << ev;
    if (std::fmod(u, 10.0) < 1e-9 || u == 3.0) {
      std::cout << "[ " << name << " " << u << " m/s: largest real part " << worst << " ]\n";
    }
  }
  std::cout << "[ " << name << ": largest real part over 3-60 m/s " << worst_overall
            << "; least damped mode above 5 rad/s " << worst_oscillatory << " at "
            << worst_oscillatory_speed << " m/s ]\n";
}

INSTANTIATE_TEST_SUITE_P(ShippedVehicles, StraightRunningStability,
                         ::testing::Values("sport_tourer", "scooter", "paper"));

}  // namespace
