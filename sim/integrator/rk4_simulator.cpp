#include "sim/integrator/rk4_simulator.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace leanguard::integrator {

Rk4Simulator::Rk4Simulator(model::DipModel dip_model, const model::DipState& initial_state,
                           double initial_time_s, double max_step_s)
    : model_(std::move(dip_model)),
      x_(initial_state.to_vector()),
      time_s_(initial_time_s),
      max_step_s_(max_step_s) {
  if (!(max_step_s > 0.0) || !std::isfinite(max_step_s)) {
    throw std::invalid_argument("RK4 step must be positive and finite");
  }
}

void Rk4Simulator::advance_to(double t_out_s, const model::DipInputs& inputs) {
  if (!model::is_finite(inputs)) throw std::invalid_argument("inputs must be finite");
  if (!(t_out_s >= time_s_)) throw std::invalid_argument("advance_to: output time in the past");
  const double span = t_out_s - time_s_;
  if (span == 0.0) return;
  // Small tolerance so that an interval that is a whole number of steps is not split further.
  const long steps = std::max(1L, static_cast<long>(std::ceil(span / max_step_s_ - 1e-9)));
  const double h = span / static_cast<double>(steps);
  for (long i = 0; i < steps; ++i) {
    const model::StateVector k1 = model_.derivative(x_, inputs);
    const model::StateVector k2 = model_.derivative(x_ + 0.5 * h * k1, inputs);
    const model::StateVector k3 = model_.derivative(x_ + 0.5 * h * k2, inputs);
    const model::StateVector k4 = model_.derivative(x_ + h * k3, inputs);
    x_ += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  rhs_evaluations_ += 4 * steps;
  time_s_ = t_out_s;
}

}  // namespace leanguard::integrator
