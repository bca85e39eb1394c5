#include "sim/scenario/scenario_stepper.hpp"

#include <cmath>
#include <stdexcept>

namespace leanguard::scenario {
namespace {

model::DipState initial_state(const Scenario& sc, const rider::VirtualRider& rider) {
  const road::CurvePoint lane = rider::lane_point(*sc.road, sc.initial_s_m);
  model::DipState s;
  s.x_m = lane.x_m - sc.initial_lateral_offset_m * std::sin(lane.heading_rad);
  s.y_m = lane.y_m + sc.initial_lateral_offset_m * std::cos(lane.heading_rad);
  s.yaw_rad = lane.heading_rad;
  s.speed_mps = sc.initial_speed_mps;
  // Start in the steady turn of the local curvature (zero on the usual straight start).
  const double ay = lane.curvature_1pm * s.speed_mps * s.speed_mps;
  s.yaw_rate_radps = lane.curvature_1pm * s.speed_mps;
  s.roll_rad = rider.steady_roll(ay, 0.0) - rider::surface_at(*sc.road, sc.initial_s_m).bank_rad;
  return s;
}

const Scenario& checked(const Scenario& sc) {
  if (!sc.road) throw std::invalid_argument("scenario without a road");
  return sc;
}

}  // namespace

ScenarioStepper::ScenarioStepper(const Scenario& sc, const RunOptions& options)
    : scenario_(checked(sc)),
      model_(sc.vehicle),
      rider_(sc.vehicle, sc.rider, sc.road, sc.speed_profile_mps, sc.chest_lean_profile_rad) {
  rider_.reset({}, sc.initial_s_m);
  state_ = initial_state(sc, rider_);

  // Road departure margin for CVODE's roots: lane half width minus |offset|, tracked from the
  // rider's last s (continuous in the state).
  const rider::VirtualRider* rider_ptr = &rider_;
  integrator::RoadMarginFunction margin = [rider_ptr](const model::DipState& s) {
    const rider::LanePosition lane = rider_ptr->locate(s);
    const double width = rider::surface_at(rider_ptr->road(), lane.s_m).width_m;
    return 0.5 * width - std::abs(lane.lateral_offset_m);
  };
  if (options.integrator == Integrator::kCvode) {
    cvode_ = std::make_unique<integrator::CvodeSimulator>(
        model_, state_, 0.0, cvode_settings(sc), integrator::LossOfControlLimits{}, margin);
  } else {
    rk4_ = std::make_unique<integrator::Rk4Simulator>(model_, state_, 0.0, options.rk4_max_step_s);
  }
  period_s_ = 1.0 / sc.output_rate_hz;
  last_index_ = static_cast<long>(std::floor(sc.duration_s * sc.output_rate_hz + 1e-9));
  sample();
}

void ScenarioStepper::sample() {
  // t_k from k, never accumulated: sample times carry no rounding drift.
  time_s_ = static_cast<double>(index_) * period_s_;
  inputs_ = rider_.step(time_s_, state_);
}

void ScenarioStepper::set_inputs(const model::DipInputs& inputs) {
  if (!model::is_finite(inputs)) throw std::invalid_argument("non-finite plant inputs");
  inputs_ = inputs;
}

model::DipEvaluation ScenarioStepper::evaluation() const {
  return model_.evaluate(state_, inputs_);
}

wire::TraceRow ScenarioStepper::row() const {
  const rider::LanePosition& lane = rider_.last_lane();
  const rider::RiderCommand& c = rider_.last_command();
  const model::DipEvaluation e = evaluation();
  const road::RoadSurface surface = rider::surface_at(rider_.road(), lane.s_m);
  const model::DipState& st = state_;
  const model::DipInputs& in = inputs_;
  wire::TraceRow r;
  r.t_s = time_s_;
  r.x_m = st.x_m;
  r.y_m = st.y_m;
  r.yaw_rad = st.yaw_rad;
  r.s_m = lane.s_m;
  r.lateral_offset_m = lane.lateral_offset_m;
  r.speed_mps = st.speed_mps;
  r.lateral_speed_mps = st.lateral_speed_mps;
  r.yaw_rate_radps = st.yaw_rate_radps;
  r.ax_mps2 = e.longitudinal_acceleration_mps2;
  r.roll_rad = st.roll_rad;
  r.roll_rate_radps = st.roll_rate_radps;
  r.chest_lean_rad = st.chest_lean_rad;
  r.chest_lean_rate_radps = st.chest_lean_rate_radps;
  r.steer_rad = in.steer_rad;
  r.curvature_1pm = lane.lane.curvature_1pm;
  r.dcurvature_1pm2 = lane.lane.dcurvature_ds_1pm2;
  r.bank_rad = surface.bank_rad;
  r.mu_x_true = surface.mu_x;
  r.mu_y_true = surface.mu_y;
  r.util_front = e.front.utilization;
  r.util_rear = e.rear.utilization;
  r.event = pending_event_;
  r.desired_roll_rad = c.desired_roll_rad;
  r.target_speed_mps = c.target_speed_mps;
  r.front_force_n = in.front_longitudinal_force_n;
  r.rear_force_n = in.rear_longitudinal_force_n;
  r.rider_torque_nm = in.rider_torque_nm;
  return r;
}

bool ScenarioStepper::done() const {
  return index_ >= last_index_ || (!pending_event_.empty() && scenario_.stop_at_first_event);
}

void ScenarioStepper::advance() {
  if (done()) throw std::logic_error("ScenarioStepper::advance past the final sample");
  pending_event_.clear();
  const double t_next = static_cast<double>(index_ + 1) * period_s_;
  if (cvode_) {
    const integrator::AdvanceResult r = cvode_->advance_to(t_next, inputs_);
    state_ = cvode_->state();
    if (r.event) {
      pending_event_ = integrator::kind_name(r.event->kind);
      if (!first_event_) first_event_ = r.event;
    }
  } else {
    rk4_->advance_to(t_next, inputs_);
    state_ = rk4_->state();
  }
  rider_.advance(period_s_);
  ++index_;
  sample();
}

integrator::IntegratorStatistics ScenarioStepper::statistics() const {
  return cvode_ ? cvode_->statistics() : integrator::IntegratorStatistics{};
}

}  // namespace leanguard::scenario
