#pragma once
// Classical fixed-step fourth-order Runge-Kutta on the same right-hand side as the CVODE
// simulator, with the same zero-order hold of the inputs. Only a benchmark baseline and a
// cross-check: no error control, no event location.

#include "sim/model/dip_model.hpp"

namespace leanguard::integrator {

class Rk4Simulator {
 public:
  // max_step_s: each hold interval is split into the fewest equal steps not longer than this.
  Rk4Simulator(model::DipModel model, const model::DipState& initial_state, double initial_time_s,
               double max_step_s);

  // Integrates to t_out_s with `inputs` held constant. Throws std::invalid_argument for
  // non-finite inputs or t_out_s < time_s().
  void advance_to(double t_out_s, const model::DipInputs& inputs);

  double time_s() const { return time_s_; }
  model::DipState state() const { return model::DipState::from_vector(x_); }
  long rhs_evaluations() const { return rhs_evaluations_; }

 private:
  model::DipModel model_;
  model::StateVector x_;
  double time_s_;
  double max_step_s_;
  long rhs_evaluations_ = 0;
};

}  // namespace leanguard::integrator
