#pragma once
// One scenario advanced one output sample at a time: the stepping loop of the batch runner as a
// class, so that every runner (the in-process batch run, the plant node in realtime or lockstep
// mode) samples the plant exactly alike. Sample k at t_k = k / output_rate:
//   the rider samples the state (VirtualRider::step) -> inputs held over [t_k, t_k+1]
//   (a caller may replace them, e.g. an external rider) -> the trace row of sample k ->
//   the integrator advances to t_k+1 (zero-order hold) -> the rider's integrators advance.
// A warning fed with set_warning_level() while at sample k acts from sample k+1 on, the way a
// warning computed from state k reaches a rider who already acted on state k.

#include <memory>
#include <optional>
#include <string>

#include "components/wire/plant_trace.hpp"
#include "sim/integrator/cvode_simulator.hpp"
#include "sim/integrator/loss_of_control.hpp"
#include "sim/integrator/rk4_simulator.hpp"
#include "sim/model/dip_model.hpp"
#include "sim/rider/virtual_rider.hpp"
#include "sim/scenario/scenario.hpp"

namespace leanguard::scenario {

enum class Integrator { kCvode, kRk4 };

struct RunOptions {
  Integrator integrator = Integrator::kCvode;
  double rk4_max_step_s = 0.005;
  bool keep_rows = true;  // false: only the last row (benchmarks)
};

class ScenarioStepper {
 public:
  // Ready at sample 0. Throws std::invalid_argument for a scenario without a road.
  explicit ScenarioStepper(const Scenario& scenario, const RunOptions& options = {});
  // The integrator's road-margin function points at this object's rider: not copyable/movable.
  ScenarioStepper(const ScenarioStepper&) = delete;
  ScenarioStepper& operator=(const ScenarioStepper&) = delete;

  long index() const { return index_; }            // k of the current sample
  long last_index() const { return last_index_; }  // floor(duration * rate): the final sample
  double time_s() const { return time_s_; }        // t_k
  double period_s() const { return period_s_; }    // 1 / output rate
  const model::DipState& state() const { return state_; }
  const model::DipInputs& inputs() const { return inputs_; }  // held over [t_k, t_k+1]
  // Replaces the inputs of the current sample (before row() and advance()); throws
  // std::invalid_argument for non-finite inputs.
  void set_inputs(const model::DipInputs& inputs);
  // With set_inputs from an external rider: the virtual rider's integrators of the channels it
  // took over stay frozen over this sample's interval.
  void hold_rider_integrators(const rider::IntegratorHold& hold) { rider_.hold_integrators(hold); }
  // The model evaluated at the current state and inputs (tyre loads, forces, utilization).
  model::DipEvaluation evaluation() const;
  // The trace row of the current sample, event column included.
  wire::TraceRow row() const;
  // The kind of the first event in the interval that ended at this sample ("" for none).
  const std::string& event() const { return pending_event_; }
  const std::optional<integrator::LossOfControlEvent>& first_event() const { return first_event_; }
  // True at the final sample: the duration is reached, or an event happened and the scenario
  // stops at the first one.
  bool done() const;
  // Integrates to sample k+1 and samples the rider there. Precondition: !done().
  void advance();

  // Feeds a warning level at the current sample's time (acts from the next sample on).
  void set_warning_level(rider::WarningLevel level) { rider_.set_warning_level(level, time_s_); }
  const rider::VirtualRider& rider() const { return rider_; }
  const model::DipModel& model() const { return model_; }
  const Scenario& scenario() const { return scenario_; }
  integrator::IntegratorStatistics statistics() const;  // CVODE only (zeros for RK4)

 private:
  void sample();

  const Scenario& scenario_;
  model::DipModel model_;
  rider::VirtualRider rider_;
  std::unique_ptr<integrator::CvodeSimulator> cvode_;
  std::unique_ptr<integrator::Rk4Simulator> rk4_;
  double period_s_ = 0.0;
  long last_index_ = 0;
  long index_ = 0;
  double time_s_ = 0.0;
  model::DipState state_;
  model::DipInputs inputs_;
  std::string pending_event_;
  std::optional<integrator::LossOfControlEvent> first_event_;
};

}  // namespace leanguard::scenario
