#pragma once
// The plant node's own logic, pure C++ on plain value types (no DDS types; the node main
// converts): validation of what arrives from the bus, the external rider's per-channel
// overrides while fresh, and the realtime loop's absolute-deadline arithmetic (lockstep's gate
// is components/common/tracking/lockstep_gate.hpp). The simulation itself is
// scenario::ScenarioStepper, shared with the batch runner so that both step the plant alike.

#include <cstdint>
#include <optional>
#include <string>

#include "components/fields/rider_command.hpp"
#include "components/fields/rider_warning.hpp"
#include "components/vehicle/vehicle_parameters.hpp"
#include "sim/model/dip_inputs.hpp"
#include "sim/model/dip_state.hpp"
#include "sim/rider/rider_parameters.hpp"
#include "sim/rider/virtual_rider.hpp"

namespace leanguard::plant {

// What the plant takes from the bus, as the field tables' structs (components/fields): the
// warning it hands the virtual rider, the external rider's command.
using WarningSample = fields::RiderWarning;
using CommandSample = fields::RiderCommand;

inline constexpr double kMaxSpeed_mps = 85.0;  // the scenario loader's speed bound

// Empty when the sample is valid by its field table (bounds in fields::ValidationLimits: a value
// beyond them is not physical or not safe to ride), else the first offending field with the
// reason.
std::string invalid_field(const WarningSample& sample);
std::string invalid_field(const CommandSample& sample);

// What the virtual rider reacts to: UNAVAILABLE says nothing about the road, so it counts as
// no warning (the rider is not told to brake by a missing input).
rider::WarningLevel rider_level(int wire_level);
// The warning as the virtual rider takes it: rider_level() and, when it has one, the advice.
rider::WarningAdvice rider_warning(const WarningSample& sample);

// The external rider of one vehicle: the newest valid command, overriding each flagged
// channel of the virtual rider's inputs until valid_for_s after its reception (simulation
// time, which is wall time in realtime mode and deterministic in lockstep mode).
class ExternalRider {
 public:
  ExternalRider(model::VehicleParameters vehicle, rider::ChestControlParameters chest,
                double front_brake_share, double max_steer_rad);

  // Precondition: invalid_field(command) is empty.
  void accept(const CommandSample& command, double received_sim_time_s);
  bool fresh(double sim_time_s) const;
  // `inputs` with the fresh command's channels replaced:
  //   steer: the commanded angle, limited to the rider's steer saturation;
  //   longitudinal: the force for the demanded acceleration on the effective (spin-including)
  //     mass plus drag, rolling resistance and grade, split drive-rear / brake-shared;
  //   chest: the rider's chest PD to the commanded lean.
  model::DipInputs apply(const model::DipInputs& inputs, const model::DipState& state,
                         double sim_time_s) const;
  // The virtual rider's channels this command holds while fresh (their integrators freeze).
  rider::IntegratorHold held_channels(double sim_time_s) const;
  long overridden_samples() const { return overridden_samples_; }
  void count_override() { ++overridden_samples_; }

 private:
  model::VehicleParameters vehicle_;
  rider::ChestControlParameters chest_;
  double front_brake_share_;
  double max_steer_rad_;
  double effective_mass_kg_;
  std::optional<CommandSample> command_;
  double received_s_ = 0.0;
  long overridden_samples_ = 0;
};

// Realtime pacing on absolute deadlines: deadline k = start + k * period, never "now +
// period", so lateness never accumulates into drift. Sample k is published at deadline k and
// sample k + 1 computed at step_ns(k), half a period later: the integration then runs while the
// nodes that sample k woke are idle again, not beside them on the same cores.
class DeadlineSchedule {
 public:
  DeadlineSchedule(std::int64_t start_ns, std::int64_t period_ns)
      : start_ns_(start_ns), period_ns_(period_ns) {}
  std::int64_t deadline_ns(long k) const {
    return start_ns_ + static_cast<std::int64_t>(k) * period_ns_;
  }
  // Wake-up lateness of period k, in microseconds (>= 0 in practice; negative clamps to 0).
  double lateness_us(long k, std::int64_t woke_ns) const;
  // Period k overran: its work began only after the deadline of period k + 1.
  bool overrun(long k, std::int64_t woke_ns) const { return woke_ns >= deadline_ns(k + 1); }
  std::int64_t period_ns() const { return period_ns_; }
  // When to compute sample k + 1: midway between deadlines k and k + 1.
  std::int64_t step_ns(long k) const { return deadline_ns(k) + period_ns_ / 2; }
  // The newest sample due at woke_ns: the largest k whose deadline is not after it (0 before
  // the first deadline).
  long latest_due(std::int64_t woke_ns) const {
    return woke_ns <= start_ns_ ? 0 : static_cast<long>((woke_ns - start_ns_) / period_ns_);
  }

 private:
  std::int64_t start_ns_;
  std::int64_t period_ns_;
};

}  // namespace leanguard::plant
