#pragma once
// The rider-vehicle closed loop in a leaned steady turn, for linearization: a circle is a
// relative equilibrium (the whole state turns about the circle's centre at the yaw rate), so in
// a frame turning with it the turn is a fixed point. There the vector field is
//   G(z) = F(z) - Omega xi(z),   xi(z) = (-(y - yc), x - xc, 1, 0, ...)
// (xi: the rotation about the centre (xc, yc), the closed loop's symmetry on a circle of
// constant bank and grip). The fixed point is found by Newton with the angular position pinned;
// the Jacobian DF - Omega Dxi then has one zero eigenvalue along xi (sliding along the circle)
// and, as its other eigenvalues, the Floquet exponents of the steady turn.

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <memory>
#include <string>

#include "tests/unit/model/steady_turn_equilibrium.hpp"
#include "tests/unit/rider/closed_loop.hpp"

namespace leanguard::rider::test {

// A left circle of radius_m after a 20 m straight, banked bank_rad (> 0: adverse, the road
// falls to the outside),
// 300 deg long: the linearization point sits 150 deg into it.
inline std::shared_ptr<const road::Road> circle_road(double radius_m, double mu,
                                                     double bank_rad = 0.0) {
  const std::string text =
      "name: circle\nstart: {x_m: 0.0, y_m: 0.0, heading_deg: 0.0}\n"
      "defaults: {width_m: 3.5, mu_x: " +
      std::to_string(mu) + ", mu_y: " + std::to_string(mu) +
      ", speed_limit_kph: 250}\nsegments:\n  - {type: line, length_m: 20.0}\n"
      "  - {type: arc, radius_m: " +
      std::to_string(radius_m) + ", direction: left, angle_deg: 300.0, bank_deg: " +
      std::to_string(bank_rad * 180.0 / 3.14159265358979323846) + "}\n";
  return std::make_shared<const road::Road>(road::parse_road_yaml(text, "circle.yaml"));
}

struct LeanedTurn {
  ClosedLoopVector z = ClosedLoopVector::Zero();  // the steady turn (plant state, integrators)
  double s_m = 0.0;                               // where on the lane it was pinned
  double plant_utilization = 0.0;  // the larger tyre's, in the plant's own steady turn
  double residual = 0.0;           // max |G| (forces' rates in kN/s)
  bool converged = false;
  Eigen::VectorXcd eigenvalues;     // of DF - Omega Dxi, the sliding mode's zero removed
  double sliding_eigenvalue = 0.0;  // |the removed one|: ~0 if the symmetry is exact
};

// Steady turn of `rider` on its circle road (circle_road) at the rider's profile speed, and
// the closed loop's eigenvalues about it.
inline LeanedTurn leaned_turn(const model::DipModel& model, const VirtualRider& rider,
                              double speed_mps, double mu) {
  const road::Road& road = rider.road();
  const double arc_start_m = 20.0;
  const double radius_guess_m = 1.0 / lane_point(road, arc_start_m + 1.0).curvature_1pm;
  const double s0 = arc_start_m + radius_guess_m * 150.0 * 3.14159265358979323846 / 180.0;
  // Centre of the lane circle: circumcentre of three lane points.
  const road::CurvePoint a = lane_point(road, s0 - 5.0), b = lane_point(road, s0),
                         c = lane_point(road, s0 + 5.0);
  const double d =
      2.0 * (a.x_m * (b.y_m - c.y_m) + b.x_m * (c.y_m - a.y_m) + c.x_m * (a.y_m - b.y_m));
  const double a2 = a.x_m * a.x_m + a.y_m * a.y_m, b2 = b.x_m * b.x_m + b.y_m * b.y_m,
               c2 = c.x_m * c.x_m + c.y_m * c.y_m;
  const double xc = (a2 * (b.y_m - c.y_m) + b2 * (c.y_m - a.y_m) + c2 * (a.y_m - b.y_m)) / d;
  const double yc = (a2 * (c.x_m - b.x_m) + b2 * (a.x_m - c.x_m) + c2 * (b.x_m - a.x_m)) / d;
  const double radius_m = std::hypot(b.x_m - xc, b.y_m - yc);
  const double theta0 = std::atan2(b.y_m - yc, b.x_m - xc);

  // Start: the plant's own steady turn on the lane circle (flat road), integrators at zero.
  const model::test::SteadyTurnEquilibrium plant = model::test::steady_turn_equilibrium(
      model, speed_mps, radius_m, false, 0.0, mu, surface_at(road, s0).bank_rad);
  model::DipState s = plant.state;
  s.x_m = b.x_m;
  s.y_m = b.y_m;
  // O runs along the lane: its course, not its heading, is the lane's.
  s.yaw_rad = b.heading_rad - std::atan2(s.lateral_speed_mps, s.speed_mps);
  LeanedTurn turn;
  turn.s_m = s0;
  {
    const model::DipEvaluation at = model.evaluate(plant.state, plant.inputs);
    turn.plant_utilization = std::max(at.front.utilization, at.rear.utilization);
  }
  ClosedLoopVector& z = turn.z;
  z.head<model::kStateSize>() = s.to_vector();
  const ClosedLoop loop(model, rider, s0);
  // Integrators: the speed integrator that supplies the plant's drive force, the offset
  // integrator that makes the rider's steer the plant's (secant on the steer).
  {
    const LanePosition lane = locate_on_lane(road, s.x_m, s.y_m, s.yaw_rad, s0);
    const auto steer_error = [&](double offset_integral) {
      return rider.command(0.0, s, lane, {0.0, offset_integral}).steer_rad - plant.inputs.steer_rad;
    };
    // Start where the rider's wanted roll is the plant's (no offset, no course error): its
    // commanded turn is the one that roll holds.
    const PathControlParameters& path = rider.parameters().path;
    const double held_ay =
        rider.lateral_acceleration_for_roll(s.roll_rad + surface_at(road, s0).bank_rad, 0.0);
    double i0 =
        (lane_point(road, s0).curvature_1pm * speed_mps * speed_mps - held_ay) /
        (path.integral_rate_1ps * path.natural_frequency_radps * path.natural_frequency_radps);
    double i1 = i0 + 1e-3, e0 = steer_error(i0), e1 = steer_error(i1);
    for (int k = 0; k < 20 && std::abs(e1) > 1e-12 && e1 != e0; ++k) {
      const double i2 = i1 - e1 * (i1 - i0) / (e1 - e0);
      i0 = i1;
      e0 = e1;
      i1 = i2;
      e1 = steer_error(i1);
    }
    z[model::kStateSize + 1] = i1;
    const double drive_error_n = [&](double speed_integral) {
      return rider.command(0.0, s, lane, {speed_integral, i1}).rear_longitudinal_force_n;
    }(0.0) - plant.inputs.rear_longitudinal_force_n;
    const double per_integral_n = rider.command(0.0, s, lane, {1.0, i1}).rear_longitudinal_force_n -
                                  rider.command(0.0, s, lane, {0.0, i1}).rear_longitudinal_force_n;
    z[model::kStateSize] = -drive_error_n / per_integral_n;
  }

  const auto residual = [&](const ClosedLoopVector& y) {
    ClosedLoopVector g = loop.derivative(0.0, y);
    const double omega = y[model::kYawRate];
    g[model::kX] += omega * (y[model::kY] - yc);
    g[model::kY] -= omega * (y[model::kX] - xc);
    // The yaw row of G vanishes identically (yaw_dot = r = Omega): pin the angular position.
    g[model::kYaw] = std::atan2(y[model::kY] - yc, y[model::kX] - xc) - theta0;
    // Forces' rates in kN/s, as in the plant's steady turn.
    g[model::kFrontLateralForce] /= 1e3;
    g[model::kRearLateralForce] /= 1e3;
    return g;
  };
  for (int iteration = 0; iteration < 100; ++iteration) {
    const ClosedLoopVector g = residual(z);
    turn.residual = g.lpNorm<Eigen::Infinity>();
    if (turn.residual < 1e-8) {
      // The plant's own steady turn is the start: the closed loop's is the same turn, so a
      // root far from it (a roll wrapped by 2 pi, the saturated tyres' far branch) is not it.
      turn.converged =
          plant.residual < 1e-8 && std::abs(z[model::kRoll] - plant.state.roll_rad) < 0.05;
      break;
    }
    const ClosedLoopMatrix j = central_difference_jacobian(residual, z);
    // Damped, within 0.01 rad of roll per step, halved until the residual falls: near the cap
    // a full step can land on another branch of steady turns (a saturated tyre, the steer at
    // its clamp), not the one the plant's turn started.
    const ClosedLoopVector step = j.fullPivLu().solve(g);
    double lambda = std::min({1.0, 0.01 / std::max(std::abs(step[model::kRoll]), 1e-12),
                              0.1 / std::max(std::abs(step[model::kStateSize]), 1e-12),
                              0.1 / std::max(std::abs(step[model::kStateSize + 1]), 1e-12)});
    while (lambda > 1e-3 && residual(z - lambda * step).lpNorm<Eigen::Infinity>() >= turn.residual)
      lambda *= 0.5;
    z -= lambda * step;
  }

  // Linearization in the turning frame: DF - Omega Dxi.
  ClosedLoopMatrix jac = loop.jacobian(0.0, z);
  const double omega = z[model::kYawRate];
  jac(model::kX, model::kY) += omega;
  jac(model::kY, model::kX) -= omega;
  Eigen::EigenSolver<Eigen::MatrixXd> solver(jac, false);
  const Eigen::VectorXcd all = solver.eigenvalues();
  int sliding = 0;
  for (int i = 1; i < all.size(); ++i) {
    if (std::abs(all[i]) < std::abs(all[sliding])) sliding = i;
  }
  turn.sliding_eigenvalue = std::abs(all[sliding]);
  turn.eigenvalues.resize(all.size() - 1);
  for (int i = 0, k = 0; i < all.size(); ++i) {
    if (i != sliding) turn.eigenvalues[k++] = all[i];
  }
  return turn;
}

}  // namespace leanguard::rider::test
