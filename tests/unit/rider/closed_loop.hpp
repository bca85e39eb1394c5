#pragma once
// The rider-vehicle closed loop as one continuous system z = (plant state, rider integrators),
// for linearization: z_dot = F(z) with the rider's laws evaluated at the same instant (no
// sampling). Shared by the rider tests.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "components/road/road_yaml.hpp"
#include "components/vehicle/vehicle_parameters_yaml.hpp"
#include "sim/model/dip_model.hpp"
#include "sim/rider/virtual_rider.hpp"

namespace leanguard::rider::test {

inline constexpr int kClosedLoopSize = model::kStateSize + RiderState::kSize;
using ClosedLoopVector = Eigen::Matrix<double, kClosedLoopSize, 1>;
using ClosedLoopMatrix = Eigen::Matrix<double, kClosedLoopSize, kClosedLoopSize>;

// Central-difference Jacobian of f: ClosedLoopVector -> ClosedLoopVector, step scaled per
// component.
template <class F>
ClosedLoopMatrix central_difference_jacobian(const F& f, const ClosedLoopVector& z) {
  ClosedLoopMatrix j;
  for (int k = 0; k < kClosedLoopSize; ++k) {
    const double h = 1e-6 * std::max(1.0, std::abs(z[k]));
    ClosedLoopVector a = z, b = z;
    a[k] += h;
    b[k] -= h;
    j.col(k) = (f(a) - f(b)) / (2.0 * h);
  }
  return j;
}

inline std::string source_path(const std::string& relative) {
  return std::string(LEANGUARD_TEST_SOURCE_DIR) + "/" + relative;
}

inline model::VehicleParameters vehicle(const std::string& name) {
  return model::load_vehicle_parameters(source_path("config/vehicles/" + name + ".yaml"));
}

inline RiderParameters default_rider() {
  return load_rider_parameters(source_path("config/riders/default.yaml"));
}

// A long straight road along +x, grip far from the limit.
inline std::shared_ptr<const road::Road> straight_road(double mu = 1.2) {
  const std::string text =
      "name: straight\nstart: {x_m: 0.0, y_m: 0.0, heading_deg: 0.0}\n"
      "defaults: {width_m: 3.5, mu_x: " +
      std::to_string(mu) + ", mu_y: " + std::to_string(mu) +
      ", speed_limit_kph: 250}\nsegments:\n  - {type: line, length_m: 20000.0}\n";
  return std::make_shared<const road::Road>(road::parse_road_yaml(text, "straight.yaml"));
}

class ClosedLoop {
 public:
  ClosedLoop(const model::DipModel& model, const VirtualRider& rider, double s_guess_m)
      : model_(model), rider_(rider), s_guess_m_(s_guess_m) {}

  ClosedLoopVector derivative(double t_s, const ClosedLoopVector& z) const {
    const model::StateVector x = z.head<model::kStateSize>();
    const model::DipState s = model::DipState::from_vector(x);
    const RiderState rs{z[model::kStateSize], z[model::kStateSize + 1]};
    const LanePosition lane = locate_on_lane(rider_.road(), s.x_m, s.y_m, s.yaw_rad, s_guess_m_);
    const RiderCommand c = rider_.command(t_s, s, lane, rs);
    const model::DipInputs in = rider_.plant_inputs(c, lane);
    const RiderState rate = rider_.state_rate(s, lane, c, rs);
    ClosedLoopVector dz;
    dz.head<model::kStateSize>() = model_.derivative(x, in);
    dz[model::kStateSize] = rate.speed_error_integral_m;
    dz[model::kStateSize + 1] = rate.offset_integral_ms;
    return dz;
  }

  ClosedLoopMatrix jacobian(double t_s, const ClosedLoopVector& z) const {
    return central_difference_jacobian(
        [&](const ClosedLoopVector& y) { return derivative(t_s, y); }, z);
  }

 private:
  const model::DipModel& model_;
  const VirtualRider& rider_;
  double s_guess_m_;
};

}  // namespace leanguard::rider::test
