#pragma once
// The plant integrator: SUNDIALS CVODE (BDF, Newton, dense direct linear solver) on the DIP
// model, driven one output interval at a time. The inputs are held constant over each interval
// (zero-order hold) and CVODE never steps past the interval's end (stop time), so the sampled
// trajectory is that of the sampled-data system, whatever the internal step sizes are; only the
// tolerances set its accuracy. Loss-of-control events (docs/model.md section 5) are located by
// CVODE's root finding.

#include <cmath>
#include <functional>
#include <optional>
#include <vector>

#include "sim/integrator/loss_of_control.hpp"
#include "sim/integrator/sundials_handles.hpp"
#include "sim/model/dip_model.hpp"

namespace leanguard::integrator {

// Scales of the state components for the absolute tolerances (what "negligible" means for each).
model::StateVector default_absolute_tolerances();

struct CvodeSettings {
  double relative_tolerance = 1e-7;
  model::StateVector absolute_tolerances = default_absolute_tolerances();
  double max_step_s = 0.0;              // 0: unlimited (CVODE chooses)
  long max_steps_per_interval = 20000;  // CVodeSetMaxNumSteps
  bool stop_at_first_event = false;     // advance_to returns at the event time
  // A new hold value makes the right-hand side jump. When h * |f_new - f_history| (CVODE's
  // weighted RMS norm, h the next step, f_history the derivative of BDF's interpolant) is at
  // most this, the jump's error on the next step is within what the local error test allows,
  // and CVODE keeps its history (order, step size, Jacobian): its error test still checks that
  // step, so accuracy stays set by the tolerances. Above it (a step input, or tight tolerances)
  // CVODE is re-initialized at the interval start, as repeated error-test failures would
  // follow otherwise. 0: always re-initialize.
  double history_jump_threshold = 1.0;
  // After a re-initialization CVODE asks for a new Jacobian; one computed within this much
  // simulated time is reused instead (it only steers Newton's iteration, not the accuracy; a
  // Newton failure with it gets a fresh one). 0: always a fresh difference quotient.
  double jacobian_reuse_s = 0.05;
};

// Half the road width minus |lateral offset| for a state (positive on the road). Road geometry
// lives in the road library; the caller supplies this. Must be continuous in the state.
using RoadMarginFunction = std::function<double(const model::DipState&)>;

struct AdvanceResult {
  double time_s = 0.0;                      // reached: t_out, or the event time when stopping
  std::optional<LossOfControlEvent> event;  // an event found during this call (the first one)
};

struct IntegratorStatistics {
  long steps = 0;
  long rhs_evaluations = 0;  // including those for difference-quotient Jacobians
  long jacobian_evaluations = 0;
  long root_evaluations = 0;
  long restarts = 0;          // CVodeReInit calls at input changes
  long kept_histories = 0;    // input changes integrated through without a restart
  long reused_jacobians = 0;  // restart Jacobians served from the cache
};

class CvodeSimulator {
 public:
  CvodeSimulator(model::DipModel model, const model::DipState& initial_state, double initial_time_s,
                 CvodeSettings settings = {}, LossOfControlLimits limits = {},
                 RoadMarginFunction road_margin = {});
  ~CvodeSimulator();
  CvodeSimulator(const CvodeSimulator&) = delete;
  CvodeSimulator& operator=(const CvodeSimulator&) = delete;

  // Integrates from time_s() to t_out_s with `inputs` held constant. Throws std::invalid_argument
  // for non-finite inputs or t_out_s < time_s(), std::runtime_error when CVODE fails (the state
  // stays at the last time reached).
  AdvanceResult advance_to(double t_out_s, const model::DipInputs& inputs);

  // Restarts from a new state (CVodeReInit); events found so far are kept. Inputs that change
  // from one interval to the next restart CVODE's history too (the RHS jumps there).
  void reset(const model::DipState& state, double time_s);

  double time_s() const { return time_s_; }
  const model::DipState& state() const { return state_; }
  const model::DipModel& model() const { return model_; }
  const std::vector<LossOfControlEvent>& events() const { return events_; }
  std::optional<LossOfControlEvent> first_event() const;
  IntegratorStatistics statistics() const;

 private:
  static int rhs_callback(double t, N_Vector y, N_Vector y_dot, void* user_data);
  static int root_callback(double t, N_Vector y, double* g, void* user_data);
  static int jacobian_callback(double t, N_Vector y, N_Vector fy, SUNMatrix jacobian,
                               void* user_data, N_Vector tmp1, N_Vector tmp2, N_Vector tmp3);
  int jacobian(double t, N_Vector y, N_Vector fy, SUNMatrix jacobian);
  // Whether CVODE's history may carry on through the switch to `inputs` at time_s_.
  bool history_survives(double span_s, const model::DipEvaluation& after);
  int rhs(N_Vector y, N_Vector y_dot);
  int roots(double t, N_Vector y, double* g);
  LossOfControlMargins margins_now() const;
  void accumulate_statistics();
  IntegratorStatistics cvode_counters() const;
  void update_saturation_bands(const model::DipState& state, double time_s);
  void handle_roots(double time_s, std::optional<LossOfControlEvent>& found);
  void record(const LossOfControlEvent& event, std::optional<LossOfControlEvent>& found);

  model::DipModel model_;
  CvodeSettings settings_;
  LossOfControlLimits limits_;
  RoadMarginFunction road_margin_;
  model::DipInputs inputs_;
  model::DipState state_;
  double time_s_ = 0.0;
  // Discrete state of the slide timers: since when each tyre has been in the saturation band.
  std::optional<double> front_band_entry_s_;
  std::optional<double> rear_band_entry_s_;
  std::vector<LossOfControlEvent> events_;
  bool start_pending_ = true;
  IntegratorStatistics finished_;  // counters of the CVODE runs before the last (re)init
  long restarts_ = 0;
  long kept_histories_ = 0;
  long reused_jacobians_ = 0;
  long jacobian_rhs_evaluations_ = 0;
  // Margins of the last root-function call, with the state and time they belong to: at a
  // stop time they are the "before" margins of the next input change (saves an evaluation).
  double root_cache_t_ = 0.0;
  model::StateVector root_cache_y_ = model::StateVector::Constant(std::nan(""));
  LossOfControlMargins root_cache_margins_;
  // Jacobian cache (row-major copy of the last difference-quotient Jacobian).
  Eigen::Matrix<double, model::kStateSize, model::kStateSize> jacobian_cache_;
  double jacobian_cache_t_ = 0.0;
  bool jacobian_cache_valid_ = false;
  bool served_cached_since_restart_ = false;

  // Declaration order is destruction order reversed: the context outlives everything using it.
  sundials::Context context_;
  sundials::Vector y_;
  sundials::Vector absolute_tolerances_;
  sundials::Vector scratch_;  // error weights, then the history's derivative
  sundials::Matrix jacobian_;
  sundials::LinearSolver linear_solver_;
  sundials::CvodeMemory cvode_;
};

}  // namespace leanguard::integrator
