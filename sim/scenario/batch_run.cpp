#include "sim/scenario/batch_run.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>

#include "sim/integrator/rk4_simulator.hpp"
#include "sim/rider/virtual_rider.hpp"

namespace leanguard::scenario {

const std::vector<std::string> kTraceColumns = {"t_s",
                                                "x_m",
                                                "y_m",
                                                "yaw_rad",
                                                "s_m",
                                                "lateral_offset_m",
                                                "speed_mps",
                                                "lateral_speed_mps",
                                                "yaw_rate_radps",
                                                "ax_mps2",
                                                "roll_rad",
                                                "roll_rate_radps",
                                                "chest_lean_rad",
                                                "chest_lean_rate_radps",
                                                "steer_rad",
                                                "curvature_1pm",
                                                "dcurvature_1pm2",
                                                "bank_rad",
                                                "mu_x_true",
                                                "mu_y_true",
                                                "util_front",
                                                "util_rear",
                                                "event"};

const std::vector<std::string> kExtraTraceColumns = {
    "desired_roll_rad", "target_speed_mps", "front_force_n", "rear_force_n", "rider_torque_nm"};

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

TraceRow make_row(double t_s, const model::DipState& st, const rider::VirtualRider& rider,
                  const model::DipInputs& in, const model::DipModel& model) {
  const rider::LanePosition& lane = rider.last_lane();
  const rider::RiderCommand& c = rider.last_command();
  const model::DipEvaluation e = model.evaluate(st, in);
  const road::RoadSurface surface = rider::surface_at(rider.road(), lane.s_m);
  TraceRow r;
  r.t_s = t_s;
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
  r.desired_roll_rad = c.desired_roll_rad;
  r.target_speed_mps = c.target_speed_mps;
  r.front_force_n = in.front_longitudinal_force_n;
  r.rear_force_n = in.rear_longitudinal_force_n;
  r.rider_torque_nm = in.rider_torque_nm;
  return r;
}

}  // namespace

RunResult run_scenario(const Scenario& sc, const RunOptions& options) {
  if (!sc.road) throw std::invalid_argument("scenario without a road");
  const model::DipModel model(sc.vehicle);
  rider::VirtualRider rider(sc.vehicle, sc.rider, sc.road, sc.speed_profile_mps,
                            sc.chest_lean_profile_rad);
  rider.reset({}, sc.initial_s_m);
  const model::DipState start = initial_state(sc, rider);

  // Road departure margin for CVODE's roots: lane half width minus |offset|, tracked from the
  // rider's last s (continuous in the state).
  const rider::VirtualRider* rider_ptr = &rider;
  integrator::RoadMarginFunction margin = [rider_ptr](const model::DipState& s) {
    const rider::LanePosition lane = rider_ptr->locate(s);
    const double width = rider::surface_at(rider_ptr->road(), lane.s_m).width_m;
    return 0.5 * width - std::abs(lane.lateral_offset_m);
  };
  std::unique_ptr<integrator::CvodeSimulator> cvode;
  std::unique_ptr<integrator::Rk4Simulator> rk4;
  if (options.integrator == Integrator::kCvode) {
    cvode = std::make_unique<integrator::CvodeSimulator>(model, start, 0.0, cvode_settings(sc),
                                                         integrator::LossOfControlLimits{}, margin);
  } else {
    rk4 = std::make_unique<integrator::Rk4Simulator>(model, start, 0.0, options.rk4_max_step_s);
  }

  RunResult result;
  const double dt = 1.0 / sc.output_rate_hz;
  const long samples = static_cast<long>(std::floor(sc.duration_s * sc.output_rate_hz + 1e-9));
  model::DipState state = start;
  std::string pending_event;
  for (long k = 0;; ++k) {
    const double t = static_cast<double>(k) * dt;
    const model::DipInputs inputs = rider.step(t, state);
    if (options.keep_rows || k == samples) {
      TraceRow row = make_row(t, state, rider, inputs, model);
      row.event = pending_event;
      result.rows.push_back(std::move(row));
    } else if (!pending_event.empty() && options.keep_rows) {
      result.rows.back().event = pending_event;
    }
    ++result.samples;
    if (k == samples) break;
    if (!pending_event.empty() && sc.stop_at_first_event) break;
    pending_event.clear();
    const double t_next = static_cast<double>(k + 1) * dt;
    if (cvode) {
      const integrator::AdvanceResult r = cvode->advance_to(t_next, inputs);
      state = cvode->state();
      if (r.event) {
        pending_event = integrator::kind_name(r.event->kind);
        if (!result.first_event) result.first_event = r.event;
      }
    } else {
      rk4->advance_to(t_next, inputs);
      state = rk4->state();
    }
    rider.advance(dt);
  }
  if (cvode) result.statistics = cvode->statistics();
  return result;
}

void write_trace_header(std::ostream& out) {
  bool first = true;
  for (const auto* list : {&kTraceColumns, &kExtraTraceColumns}) {
    for (const std::string& c : *list) {
      if (!first) out << ',';
      out << c;
      first = false;
    }
  }
  out << '\n';
}

void write_trace_row(std::ostream& out, const TraceRow& r) {
  // %.17g: every double round-trips, so traces can be compared byte for byte.
  const double leading[] = {r.t_s,
                            r.x_m,
                            r.y_m,
                            r.yaw_rad,
                            r.s_m,
                            r.lateral_offset_m,
                            r.speed_mps,
                            r.lateral_speed_mps,
                            r.yaw_rate_radps,
                            r.ax_mps2,
                            r.roll_rad,
                            r.roll_rate_radps,
                            r.chest_lean_rad,
                            r.chest_lean_rate_radps,
                            r.steer_rad,
                            r.curvature_1pm,
                            r.dcurvature_1pm2,
                            r.bank_rad,
                            r.mu_x_true,
                            r.mu_y_true,
                            r.util_front,
                            r.util_rear};
  char buffer[40];
  for (double v : leading) {
    std::snprintf(buffer, sizeof buffer, "%.17g,", v);
    out << buffer;
  }
  out << r.event;
  const double extra[] = {r.desired_roll_rad, r.target_speed_mps, r.front_force_n, r.rear_force_n,
                          r.rider_torque_nm};
  for (double v : extra) {
    std::snprintf(buffer, sizeof buffer, ",%.17g", v);
    out << buffer;
  }
  out << '\n';
}

void write_trace_csv(const std::string& directory, const std::vector<TraceRow>& rows) {
  std::filesystem::create_directories(directory);
  const std::string path = (std::filesystem::path(directory) / "trace.csv").string();
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  write_trace_header(out);
  for (const TraceRow& r : rows) write_trace_row(out, r);
  if (!out) throw std::runtime_error("write failed: " + path);
}

}  // namespace leanguard::scenario
