#include "harness/plant/plant_runner.hpp"

#include <utility>

namespace leanguard::plant {

PlantRunner::PlantRunner(const scenario::Fleet& fleet, PlantIo& io,
                         health::HealthCounters& counters)
    : fleet_(fleet), io_(io), counters_(counters) {
  vehicles_.reserve(fleet.vehicles.size());
  for (const scenario::FleetVehicle& fv : fleet.vehicles) {
    const scenario::Scenario& sc = fv.scenario;
    PlantVehicle v{fv.id, std::make_unique<scenario::ScenarioStepper>(sc),
                   ExternalRider(sc.vehicle, sc.rider.chest, sc.rider.speed.front_brake_share,
                                 sc.rider.roll.max_steer_rad)};
    vehicles_.push_back(std::move(v));
  }
  counters_.vehicles = static_cast<std::uint32_t>(vehicles_.size());
}

PlantVehicle* PlantRunner::find(std::uint32_t id) {
  for (PlantVehicle& v : vehicles_) {
    if (v.id == id) return &v;
  }
  return nullptr;
}

// Lockstep applies only the warning that answers the pending state (deterministic: each
// decision acts at the sample it belongs to); realtime applies the newest of each vehicle.
void PlantRunner::take_inputs(bool lockstep) {
  io_.take(
      [&](const WarningSample& s) {
        if (const std::string why = invalid_field(s); !why.empty()) {
          return io_.dropped("RiderWarning", s.vehicle_id, why);
        }
        PlantVehicle* v = find(s.vehicle_id);
        if (v == nullptr || v->finished) return;
        const bool answers = gate_.settle(s.vehicle_id, s.seq);
        if (lockstep && !answers) return;
        v->stepper->set_warning(rider_warning(s));
      },
      [&](const CommandSample& s) {
        if (const std::string why = invalid_field(s); !why.empty()) {
          return io_.dropped("RiderCommand", s.vehicle_id, why);
        }
        PlantVehicle* v = find(s.vehicle_id);
        if (v == nullptr || v->finished) return;
        v->external.accept(s, v->stepper->time_s());
      });
}

// Applies the external rider and publishes sample k of every running vehicle.
void PlantRunner::publish_samples() {
  for (PlantVehicle& v : vehicles_) {
    if (v.finished) continue;
    scenario::ScenarioStepper& s = *v.stepper;
    if (v.external.fresh(s.time_s())) {
      s.set_inputs(v.external.apply(s.inputs(), s.state(), s.time_s()));
      s.hold_rider_integrators(v.external.held_channels(s.time_s()));
      v.external.count_override();
    }
    gate_.expect(v.id, io_.publish(v.id, s));
  }
}

bool PlantRunner::at_last_sample() const {
  for (const PlantVehicle& v : vehicles_) {
    if (!v.finished && !v.stepper->done()) return false;
  }
  return true;
}

// Steps every running vehicle to its next sample; false when all have finished.
bool PlantRunner::advance_all() {
  bool any = false;
  for (PlantVehicle& v : vehicles_) {
    if (v.finished) continue;
    if (v.stepper->done()) {
      v.finished = true;
      continue;
    }
    v.stepper->advance();
    any = true;
  }
  return any;
}

RunEnd PlantRunner::run_lockstep(double lockstep_timeout_s) {
  const auto timeout_ns =
      static_cast<std::int64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                    std::chrono::duration<double>(lockstep_timeout_s))
                                    .count());
  for (;;) {
    take_inputs(true);  // commands that came with the last warning act from this sample on
    publish_samples();
    const std::int64_t deadline_ns = io_.now_ns() + timeout_ns;
    for (;;) {
      take_inputs(true);
      if (gate_.open()) break;
      if (io_.stop_requested()) return RunEnd::kStopped;
      if (io_.now_ns() >= deadline_ns) return RunEnd::kLockstepTimeout;
      io_.wait_for_inputs(std::chrono::nanoseconds(deadline_ns - io_.now_ns()));
    }
    if (!advance_all()) return RunEnd::kFinished;
  }
}

RunEnd PlantRunner::run_realtime() {
  const auto period_ns = static_cast<std::int64_t>(1e9 / fleet_.output_rate_hz + 0.5);
  const DeadlineSchedule schedule(io_.now_ns() + period_ns, period_ns);
  for (long k = 0;; ++k) {
    if (!sleep_until_or_stop(schedule.deadline_ns(k))) return RunEnd::kStopped;
    const std::int64_t woke = io_.now_ns();
    counters_.loop_jitter_us.record(schedule.lateness_us(k, woke));
    if (schedule.overrun(k, woke)) {
      ++counters_.loop_overruns;
      // A short lateness is caught up, every sample published. After a stall, the missed
      // periods would reach the consumers as a burst they could only drop (risk_estimator
      // keeps 8 unjoined states a vehicle), and they are stale anyway (realtime: only the
      // newest state matters): the physics steps through them unpublished, in simulated time,
      // and the newest due sample goes out.
      const long present = schedule.latest_due(woke);
      if (present - k > kMaxCatchUpSamples) {
        for (; k < present && !at_last_sample(); ++k) {
          advance_all();
          ++unpublished_samples_;
        }
      }
    }
    take_inputs(false);
    publish_samples();
    // Sample k + 1 is computed half a period later (DeadlineSchedule), with the newest warning.
    if (!sleep_until_or_stop(schedule.step_ns(k))) return RunEnd::kStopped;
    take_inputs(false);
    if (!advance_all()) return RunEnd::kFinished;
  }
}

// False when a stop was requested, before or during the sleep (which it ends).
bool PlantRunner::sleep_until_or_stop(std::int64_t deadline_ns) {
  if (io_.stop_requested()) return false;
  io_.sleep_until_ns(deadline_ns);
  return !io_.stop_requested();
}

}  // namespace leanguard::plant
