#pragma once
// The warning_arbiter node's logic without DDS (docs/arbiter.md): what the node publishes for
// each RiskAssessment it takes and at each wake-up. On top of arbiter::Arbiter (the decision,
// hysteresis and input supervision) it validates the samples, picks the arbiter's clock for the
// timing mode, publishes on change (realtime) or every decision (lockstep), repeats each
// vehicle's warning as a heartbeat when nothing was published for heartbeat_period_s
// (realtime), and
// gives every warning the header of the newest assessment decided on for its vehicle.
//
// Nothing here reads a clock or touches the bus: the caller passes CLOCK_MONOTONIC and writes
// what comes back, in order. The node main and the in-process batch (harness/batch) drive this
// same code, so a lockstep run and the batch decide and publish alike.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "components/arbiter/arbiter.hpp"
#include "components/arbiter/arbiter_config.hpp"
#include "components/common/config/yaml_reader.hpp"
#include "components/common/tracking/source_freshness.hpp"
#include "components/common/tracking/vehicle_table.hpp"
#include "leanguard_idl/RiderWarning.h"
#include "leanguard_idl/RiskAssessment.h"

namespace leanguard::warning_arbiter {

struct CoreConfig {
  arbiter::ArbiterConfig arbiter;
  // A vehicle's warning is published again (heartbeat true) once nothing was published for it
  // for this long [s]; > 0.
  double heartbeat_period_s = 0.1;
  // Lockstep: decide on the assessment's simulation time and publish every decision, then
  // supervise at the newest simulation time (bit-identical to the batch); on_tick publishes
  // nothing. A stalled simulation is the plant's bounded wait to report, not a warning, and
  // every decision is published anyway: heartbeats, paced by the wall clock, would only add one
  // sample per vehicle per period to every step that lasts longer than it, which is what
  // stalled a 1000-vehicle fleet (10 000 heartbeats a second, each slower to write than the
  // last). Realtime: decide and supervise on CLOCK_MONOTONIC (hold times and deadlines in the
  // rider's seconds) and publish a decision only when it tells the rider something new
  // (arbiter::same_message).
  bool lockstep = false;
  // Capacity and idle expiry of the vehicles followed. An expired vehicle (silent for
  // idle_expiry_s, long UNAVAILABLE by then) gets no more heartbeats; one evicted to make room
  // for a newcomer is told UNAVAILABLE (risk_missing: its assessments are no longer followed)
  // unless it was already.
  tracking::VehicleTableConfig vehicles;
  // Realtime: the node also reads VehicleState, and a vehicle whose states come but no
  // assessment of it within the risk deadline of its first state is told UNAVAILABLE
  // (risk_missing): no risk_estimator serves it (a slice nobody took, docs/system.md "Sharding by
  // vehicle"), or none runs. Off: vehicles are known from their assessments only.
  bool report_unserved = false;
};

// The node's config file: the arbiter's keys (arbiter::read_arbiter_node_config) and the
// vehicle table's (max_vehicles, vehicle_idle_expiry_s).
struct NodeConfig {
  arbiter::ArbiterNodeConfig arbiter;
  tracking::VehicleTableConfig vehicles;
  // The processes upstream of the warnings, by their health topic component names: one that is
  // LOST (killed, hung, cut off) with no other process of its name serving makes this node
  // DEGRADED, naming it, until one of that name is heard again.
  std::vector<std::string> supervised_components = {"road_map", "risk_estimator"};
  bool report_unserved_vehicles = false;  // CoreConfig::report_unserved
};
// Reads the node keys from `map` (the common keys are read by the caller); throws
// config::ConfigError located at the offending key.
NodeConfig read_node_config(config::YamlMap& map);

// The node's parameters from its config file.
CoreConfig core_config(const NodeConfig& node_config, bool lockstep);
CoreConfig core_config(const arbiter::ArbiterNodeConfig& node_config, bool lockstep);

enum class PublicationKind {
  kDecision,   // the decision on the assessment just taken
  kChange,     // supervision changed a vehicle's warning (UNAVAILABLE, or back)
  kHeartbeat,  // unchanged, repeated
};

struct Publication {
  PublicationKind kind = PublicationKind::kDecision;
  arbiter::Warning warning;
  // What to write: the warning, heartbeat flag set for kHeartbeat, with the header of the
  // newest assessment decided on for its vehicle and publish_stamp.sim_time_s the warning's
  // source time (the writer stamps the wall clocks).
  msg::RiderWarning message;
};

struct AssessmentOutcome {
  // Non-null: the sample was dropped (nothing decided, nothing to publish): the offending
  // field and why.
  const char* invalid_field = nullptr;
  const char* invalid_reason = nullptr;
  arbiter::Warning decision;  // the decision, published or not
  // To write, in this order: the decision first when it is published, then supervision's
  // changes (lockstep).
  std::vector<Publication> publications;

  bool dropped() const { return invalid_field != nullptr; }
  bool decision_published() const {
    return !publications.empty() && publications.front().kind == PublicationKind::kDecision;
  }
};

class WarningArbiterCore {
 public:
  // Throws std::invalid_argument for an invalid arbiter config or a heartbeat period that is
  // not positive and finite.
  explicit WarningArbiterCore(CoreConfig config);

  // One assessment taken from the bus at now_ns (CLOCK_MONOTONIC). Fills `out` (its storage is
  // reused between calls). Its freshness is judged by writer incarnation and seq
  // (tracking::SourceFreshness): an implausible seq is dropped; the arbiter's supervision sees
  // the vehicle's source advance exactly when a fresh assessment came, whatever the seqs'
  // values, so a restarted plant or a forged seq never reads as a stopped state.
  void on_assessment(const msg::RiskAssessment& in, std::int64_t now_ns, AssessmentOutcome& out);

  // A VehicleState of `vehicle_id` (its header) taken at now_ns, with report_unserved in
  // realtime (ignored otherwise). Fills `out` (cleared first) with the UNAVAILABLE of a vehicle
  // evicted to make room, if any.
  void on_state(std::uint32_t vehicle_id, const msg::SampleHeader& header, std::int64_t now_ns,
                std::vector<Publication>& out);

  // The node's periodic work at now_ns (realtime; nothing in lockstep): vehicles idle beyond
  // the expiry forgotten, supervision's changes, then the heartbeats due. Fills `out` (cleared
  // first).
  void on_tick(std::int64_t now_ns, std::vector<Publication>& out);

  // When on_tick next has something to do if no input comes first (CLOCK_MONOTONIC [ns]): the
  // first heartbeat due, supervision deadline passed, unserved vehicle's deadline passed or
  // vehicle expired; kNothingDue when none (no vehicle, or lockstep). The node sleeps until it.
  static constexpr std::int64_t kNothingDue = std::numeric_limits<std::int64_t>::max();
  std::int64_t next_due_ns() const;
  // The earliest an input taken at now_ns can make on_tick's work due (the shortest of the
  // deadlines, heartbeat period and idle expiry after it): a node whose loop sleeps past it
  // wakes to plan again (a vehicle's first sample, or one after its warning went UNAVAILABLE).
  std::int64_t earliest_due_after_input_ns(std::int64_t now_ns) const;
  // How many vehicles' last published warning is UNAVAILABLE (unavailable_summary's count,
  // without its pass over the vehicles).
  std::size_t unavailable_count() const { return unavailable_sent_; }

  std::size_t vehicle_count() const { return arbiter_.vehicle_count(); }
  // What the node's health says of the warnings it publishes: empty while every vehicle's last
  // published warning is available; otherwise how many are UNAVAILABLE and why, naming the
  // lowest vehicle id ("UNAVAILABLE for 2 of 5 vehicles; vehicle 3: risk_missing").
  std::string unavailable_summary() const;
  std::uint64_t evictions() const { return out_.evictions(); }
  std::uint64_t expirations() const { return out_.expirations(); }
  const CoreConfig& config() const { return config_; }

 private:
  // What was last published for one vehicle, and the provenance of the assessment decided on.
  struct VehicleOut {
    msg::SampleHeader source;  // header of the newest assessment decided on
    arbiter::Warning sent;
    bool ever_sent = false;
    std::int64_t sent_ns = 0;
    tracking::SourceFreshness freshness;
    std::uint64_t fresh_count = 0;  // fresh assessments: the seq the arbiter supervises
    bool assessed = false;          // an assessment of it came (report_unserved)
    std::int64_t first_state_ns = 0;  // when its first state came, before any assessment

    // What unavailable_count counts: its last published warning is UNAVAILABLE.
    bool told_unavailable() const {
      return ever_sent && sent.level == arbiter::Level::kUnavailable;
    }
  };

  // Appends the publication of `w` and records it as sent at now_ns.
  void publish(PublicationKind kind, const arbiter::Warning& w, std::int64_t now_ns,
               std::vector<Publication>& out);
  void publish_changes(double arbiter_now_s, std::int64_t now_ns, std::vector<Publication>& out);
  // report_unserved: vehicles seen by their states that no assessment came for in time.
  void report_unserved(std::int64_t now_ns, std::vector<Publication>& out);
  // A vehicle leaves the table to make room: UNAVAILABLE unless it is already, then forgotten.
  void evict(std::uint32_t vehicle_id, std::int64_t now_ns, std::vector<Publication>& out);
  // The arbiter forgets the vehicle as the table does.
  void forget(std::uint32_t vehicle_id, const VehicleOut& o);

  CoreConfig config_;
  arbiter::Arbiter arbiter_;
  std::int64_t heartbeat_ns_ = 0;
  std::int64_t shortest_due_ns_ = 0;  // earliest_due_after_input_ns's interval
  std::size_t unavailable_sent_ = 0;
  tracking::VehicleTable<VehicleOut> out_;
  std::vector<Publication> evicted_;  // reused
  double newest_sim_s_ = 0.0;         // lockstep: the simulation clock, from the assessments
  std::optional<double> supervised_sim_s_;  // lockstep: the simulation time last supervised at
};

}  // namespace leanguard::warning_arbiter
