#pragma once
// The test side's independent truth for the quasi-static balance: at roll phi (and the given
// roll rate) the plant's own lateral, yaw and roll rows (sim/model mass matrix and right-hand
// side, M a = Q - h with a = (ax, a_y - u r, r_dot, 0, 0)) solved numerically for a_y, Fyf and
// Fyr. Q is affine in the tyre force states, so unit forces give its columns. Nothing of the
// risk library's closed-form balance is used.

#include <Eigen/Dense>

#include "components/risk/risk.hpp"
#include "sim/model/dip_model.hpp"

namespace risk_test {

struct PlantBalance {
  double ay_mps2 = 0.0;
  double front_lateral_force_n = 0.0;
  double rear_lateral_force_n = 0.0;
  leanguard::model::DipState state;  // the quasi-static state the rows were evaluated in
  double ax_mps2 = 0.0;
};

inline PlantBalance plant_balance(const leanguard::model::DipModel& plant,
                                  const leanguard::risk::OperatingPoint& p, double roll_rate_radps,
                                  double phi) {
  namespace lm = leanguard::model;
  PlantBalance out;
  lm::DipState& s = out.state;
  s.speed_mps = p.speed_mps;
  s.yaw_rate_radps = p.curvature_1pm * p.speed_mps;
  s.roll_rad = phi;
  s.chest_lean_rad = p.chest_lean_rad;
  s.roll_rate_radps = roll_rate_radps;
  s.chest_lean_rate_radps = p.chest_lean_rate_radps;
  lm::DipInputs in;
  in.bank_rad = p.bank_rad;
  const double ax = p.longitudinal_acceleration_mps2;
  out.ax_mps2 = ax;
  const double r_dot = p.dcurvature_ds_1pm2 * p.speed_mps * p.speed_mps + p.curvature_1pm * ax;
  const lm::Matrix5 m = plant.mass_matrix(s);
  const lm::Vector5 f0 = plant.right_hand_side(s, in, ax);
  lm::DipState sf = s, sr = s;
  sf.front_lateral_force_n = 1.0;
  sr.rear_lateral_force_n = 1.0;
  const lm::Vector5 df = plant.right_hand_side(sf, in, ax) - f0;
  const lm::Vector5 dr = plant.right_hand_side(sr, in, ax) - f0;
  lm::Vector5 a0;
  a0 << ax, -p.speed_mps * s.yaw_rate_radps, r_dot, 0.0, 0.0;
  // Rows Y, yaw, roll: M[:,v] a_y - df Fyf - dr Fyr = f0 - M a0.
  Eigen::Matrix3d a;
  Eigen::Vector3d b;
  const lm::Vector5 rhs = f0 - m * a0;
  for (int i = 0; i < 3; ++i) {
    const int row = lm::kRowY + i;
    a(i, 0) = m(row, lm::kRowY);
    a(i, 1) = -df[row];
    a(i, 2) = -dr[row];
    b[i] = rhs[row];
  }
  const Eigen::Vector3d z = a.fullPivLu().solve(b);
  out.ay_mps2 = z[0];
  out.front_lateral_force_n = z[1];
  out.rear_lateral_force_n = z[2];
  return out;
}

}  // namespace risk_test
