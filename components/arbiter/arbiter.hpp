#pragma once
// The warning arbiter's logic without DDS (docs/model.md section 9, docs/arbiter.md): one state
// machine per vehicle turns each risk assessment into a rider warning level NONE, LOW, MEDIUM,
// STRONG, or UNAVAILABLE when its inputs are missing, stale or invalid.
//
// Nothing here reads a clock: every call takes the arbiter's time `now_s` explicitly. The node
// passes the assessment's simulation time in lockstep mode (so that a lockstep run and the
// single-process batch runner decide bit for bit alike) and CLOCK_MONOTONIC in realtime mode
// (so that hold times and supervision deadlines are the rider's seconds). Plain value types in
// and out; the node converts to and from the wire types.

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "components/fields/rider_warning.hpp"
#include "components/fields/risk_assessment.hpp"

namespace leanguard::arbiter {

// The wire types' contents (components/fields): the assessment decided on and the warning, with
// their field tables. NONE < LOW < MEDIUM < STRONG; UNAVAILABLE is outside the scale.
using Level = fields::WarningLevel;
using Cause = fields::WarningCause;
using UnavailableReason = fields::UnavailableReason;
using RiskStatus = fields::RiskStatus;
using HorizonStatus = fields::HorizonStatus;
using Assessment = fields::RiskAssessment;  // decided on at its source_stamp.sim_time_s
using Warning = fields::RiderWarning;       // its provenance: the assessment decided on

const char* to_string(Level level);
const char* to_string(Cause cause);
const char* to_string(UnavailableReason reason);

// One zone of docs/model.md section 9: a level applies when any of its conditions holds.
struct LevelThresholds {
  double utilization = 0.0;        // max current utilization >= this [-]
  double exceedance_time_s = 0.0;  // predicted exceedance (current ax held) within this time [s]
  // The level's braking envelope, computed by the risk estimator (risk::EnvelopeLevel): the
  // speed is above it when a rider reacting after reaction_time_s and braking at
  // deceleration_mps2 no longer keeps the utilization ahead at hazard_utilization. The arbiter
  // compares the speed with the envelope the assessment carries; it reads these values only
  // so that one file defines a level.
  double reaction_time_s = 0.0;
  double deceleration_mps2 = 0.0;
  double hazard_utilization = 0.0;
};

struct Thresholds {
  LevelThresholds low{0.60, 5.0, 2.5, 2.5, 0.65};
  LevelThresholds medium{0.75, 3.0, 1.5, 3.5, 0.85};
  LevelThresholds strong{0.90, 1.5, 1.0, 5.0, 1.0};
  // Share of the longitudinal grip left at the lateral demand that the envelopes' rider uses
  // (risk::AdviceOptions::ellipse_share), (0, 1].
  double ellipse_share = 0.7;
  // A level is shown at least this long once it began, whatever the inputs do [s].
  double min_on_time_s = 1.5;
  // The inputs must justify a lower level for this long before the level drops [s].
  double hold_s = 1.0;
  // A current-utilization trigger at a lean below this is blamed on braking/acceleration
  // (nearly upright, the lateral part of the ellipse is small) [rad].
  double longitudinal_lean_max_rad = 0.1;
};

struct Supervision {
  // UNAVAILABLE (RISK_MISSING) once a vehicle's last assessment is older than this [s].
  double risk_deadline_s = 0.1;
  // UNAVAILABLE (STATE_MISSING) once assessments keep arriving but their source_seq has not
  // advanced for this long: the VehicleState behind them stopped [s].
  double state_deadline_s = 0.2;
};

struct ArbiterConfig {
  Thresholds thresholds;
  Supervision supervision;
};

// Throws std::invalid_argument naming the first inconsistent value (non-monotonic levels,
// negative times, non-finite numbers).
void validate(const ArbiterConfig& config);

// Whether a is what b tells the rider (level, cause, reason): the node publishes on change.
bool same_message(const Warning& a, const Warning& b);

enum class DropReason { kNone, kNonFinite, kOutOfRange };
const char* to_string(DropReason reason);

// Checks one assessment against its field table (components/fields/risk_assessment.hpp) and the
// hazard's stretch; returns the first offending field's name, or nullptr when it is valid.
// Infinities are accepted where the risk library documents them (exceed_time_s,
// safe_speed_mps, required_decel_mps2), NaN nowhere.
const char* find_invalid_field(const Assessment& assessment, DropReason* reason = nullptr);

// The level the thresholds give one assessment, before the hazard memory and hysteresis
// (exposed for tests/tools). envelope_cap limits the level the braking envelopes alone can ask
// for (Arbiter::decide lowers it while the rider's present braking already suffices).
// braking_for_advice: the rider is slowing toward the advice shown (Arbiter::decide: a hazard
// held, its warning shown, the speed above its recommended speed, ax < 0). Then a utilization
// trigger below STRONG's counts only the lean's part of the utilization (lateral_utilization).
struct RawDecision {
  Level level = Level::kNone;
  Cause cause = Cause::kNone;
  UnavailableReason reason = UnavailableReason::kNone;
  Level envelope_level = Level::kNone;  // the highest level whose envelope the speed exceeds
};
RawDecision classify(const Assessment& assessment, const Thresholds& thresholds,
                     Level envelope_cap = Level::kStrong, bool braking_for_advice = false);

// The largest of the assessment's four utilizations (now and at phi_equ, front and rear)
// without the longitudinal term of the ellipse, (ax / (g mu_x_map))^2: what the lean alone
// takes of the grip. Exact under the paper's longitudinal split; the utilization itself when
// mu_x_map is 0.
double lateral_utilization(const Assessment& assessment);

// Whether the rider's present deceleration, held, brings the speed to the hazard's safe speed
// by its binding point (no reaction time: the rider is already acting). True without a hazard
// or when the speed is already at or below the safe speed.
bool braking_suffices(const Assessment& assessment);

class Arbiter {
 public:
  // Throws std::invalid_argument for an invalid config.
  explicit Arbiter(ArbiterConfig config);

  // Decides on one (valid: see find_invalid_field) assessment at arbiter time now_s and returns
  // the vehicle's warning. Escalation is immediate; a lower level only after hold_s and once
  // the current level has been on for min_on_time_s.
  Warning decide(const Assessment& assessment, double now_s);

  // Input supervision at arbiter time now_s: every vehicle whose assessments (or the states
  // behind them) stopped for longer than their deadline turns UNAVAILABLE. Returns the
  // warnings that changed (in vehicle id order).
  std::vector<Warning> supervise(double now_s);
  // The arbiter time after which supervise() changes a warning if no input comes first (a
  // deadline's end: supervise changes it at any time past this, not at it); +infinity when
  // none can change (no vehicle, or each already UNAVAILABLE for what its silence says).
  double next_supervision_s() const;

  // The current warning of every tracked vehicle, in vehicle id order (heartbeats).
  template <class F>
  void for_each_warning(F&& f) const {
    for (const auto& [id, track] : vehicles_) f(track.warning);
  }
  const Warning* current(std::uint32_t vehicle_id) const;
  // A vehicle whose states come but no assessment of it ever did (no risk_estimator serves it):
  // tracked from now on as UNAVAILABLE (risk_missing) at arbiter time now_s, simulation time
  // sim_s. Returns its warning; nothing for a vehicle already tracked.
  std::optional<Warning> report_unassessed(std::uint32_t vehicle_id, double now_s, double sim_s);
  std::size_t vehicle_count() const { return vehicles_.size(); }
  void forget(std::uint32_t vehicle_id) { vehicles_.erase(vehicle_id); }
  const ArbiterConfig& config() const { return config_; }

 private:
  // The hazard the warning names, remembered by its stretch of s.
  struct HazardMemory {
    bool active = false;
    double start_s_m = 0.0, end_s_m = 0.0, binding_s_m = 0.0, safe_speed_mps = 0.0;
    double entry_speed_mps = 0.0;  // the speed when the hazard was taken: what a released
                                   // rider goes back to
  };
  struct Track {
    Warning warning;
    HazardMemory hazard;
    double level_began_now_s = 0.0;  // arbiter time at which the displayed level began
    bool below = false;              // the inputs have asked for less since below_since_now_s
    double below_since_now_s = 0.0;
    Level below_peak = Level::kNone;  // highest level asked for since then
    Cause below_peak_cause = Cause::kNone;
    double last_input_now_s = 0.0;    // arbiter time of the newest assessment
    double last_input_sim_s = 0.0;    // its simulation time
    double last_advance_now_s = 0.0;  // arbiter time at which source_seq last advanced
    std::uint64_t last_seq = 0;
  };

  void set_level(Track& track, Level level, Cause cause, double now_s, double sim_s);
  static void remember_hazard(Track& track, const Assessment& a, Level envelope_level);
  static void fill_advice(const Track& track, const Assessment& a, Warning& w);

  ArbiterConfig config_;
  // Ordered, so that supervise() and heartbeats visit vehicles in a reproducible order.
  std::map<std::uint32_t, Track> vehicles_;
};

}  // namespace leanguard::arbiter
