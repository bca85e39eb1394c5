#pragma once
// The plant node's two timing loops (docs/plant.md, "Timing modes") without DDS: one
// ScenarioStepper per vehicle, the external rider's overrides, the lockstep gate, and the
// realtime deadline schedule. What the loops need of the outside world (the bus, the clock, a
// stop request) comes through PlantIo: the node main implements it over DDS and
// CLOCK_MONOTONIC, tests with a fake bus and a fake clock.

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "components/common/health/health_counters.hpp"
#include "components/common/tracking/lockstep_gate.hpp"
#include "harness/plant/plant_core.hpp"
#include "sim/scenario/fleet.hpp"
#include "sim/scenario/scenario_stepper.hpp"

namespace leanguard::plant {

class PlantIo {
 public:
  virtual ~PlantIo() = default;
  // Publishes the stepper's current sample as vehicle `vehicle_id`'s VehicleState and
  // PlantTruth; returns the state's seq.
  virtual std::uint64_t publish(std::uint32_t vehicle_id,
                                const scenario::ScenarioStepper& stepper) = 0;
  // Hands every RiderWarning and RiderCommand waiting on the bus to the handlers, in arrival
  // order per topic (warnings first).
  virtual void take(const std::function<void(const WarningSample&)>& on_warning,
                    const std::function<void(const CommandSample&)>& on_command) = 0;
  // Blocks until an input may have arrived or a stop was requested, at most `timeout`.
  virtual void wait_for_inputs(std::chrono::nanoseconds timeout) = 0;
  // CLOCK_MONOTONIC, and an absolute sleep on it that a stop request ends early.
  virtual std::int64_t now_ns() = 0;
  virtual void sleep_until_ns(std::int64_t deadline_ns) = 0;
  virtual bool stop_requested() = 0;
  // An invalid sample was dropped (`topic`: "RiderWarning" or "RiderCommand").
  virtual void dropped(const char* topic, std::uint32_t vehicle_id, const std::string& why) = 0;
};

struct PlantVehicle {
  std::uint32_t id = 0;
  std::unique_ptr<scenario::ScenarioStepper> stepper;
  ExternalRider external;
  bool finished = false;
};

// How a run ended.
enum class RunEnd {
  kFinished,         // every vehicle reached its last sample
  kStopped,          // PlantIo::stop_requested()
  kLockstepTimeout,  // no answering RiderWarning within lockstep_timeout_s
};

class PlantRunner {
 public:
  // Realtime: at most this many late samples are published back to back after an overrun
  // (half of risk_estimator's join buffer); further behind, the newest due one alone.
  static constexpr long kMaxCatchUpSamples = 4;

  // One vehicle per fleet vehicle, each riding its own scenario from its start (`fleet` must
  // outlive the runner). Writes the vehicle count, and while running realtime the wake-up
  // lateness (loop_jitter_us) and overruns, to `counters`.
  PlantRunner(const scenario::Fleet& fleet, PlantIo& io, health::HealthCounters& counters);

  // Lockstep: publish sample k of every vehicle, wait (at most lockstep_timeout_s) for the
  // RiderWarning that answers each, feed it, step to k + 1. Inputs that do not answer the
  // pending state are taken and ignored, so the run is deterministic whatever else arrives.
  RunEnd run_lockstep(double lockstep_timeout_s);
  // Realtime: sample k published at start + (k + 1) periods of the scenario's output rate
  // (absolute deadlines, DeadlineSchedule), sample k + 1 computed half a period later with the
  // newest warning of each vehicle. After an overrun of more than kMaxCatchUpSamples periods
  // (a stall: the process descheduled or stopped), the samples already followed by a due one
  // are stepped through unpublished, and the newest due one goes out.
  RunEnd run_realtime();
  // Samples realtime stepped through without publishing them, so far.
  std::uint64_t unpublished_samples() const { return unpublished_samples_; }

  // After kLockstepTimeout: "vehicle 1 seq 42" of the warnings still awaited.
  std::string pending() const { return gate_.describe_pending(); }
  const std::vector<PlantVehicle>& vehicles() const { return vehicles_; }

 private:
  void take_inputs(bool lockstep);
  void publish_samples();
  bool advance_all();
  bool at_last_sample() const;  // no running vehicle has a sample after its current one
  bool sleep_until_or_stop(std::int64_t deadline_ns);
  PlantVehicle* find(std::uint32_t id);

  const scenario::Fleet& fleet_;
  PlantIo& io_;
  health::HealthCounters& counters_;
  std::vector<PlantVehicle> vehicles_;
  tracking::LockstepGate gate_;
  std::uint64_t unpublished_samples_ = 0;
};

}  // namespace leanguard::plant
