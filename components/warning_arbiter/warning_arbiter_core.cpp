#include "components/warning_arbiter/warning_arbiter_core.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "components/warning_arbiter/arbiter_wire.hpp"

namespace leanguard::warning_arbiter {
namespace {

double seconds_of(std::int64_t ns) {
  return static_cast<double>(ns) * 1e-9;
}

std::int64_t ns_of(double s) {
  return static_cast<std::int64_t>(s * 1e9);
}

}  // namespace

NodeConfig read_node_config(config::YamlMap& map) {
  NodeConfig c;
  c.vehicles = tracking::read_vehicle_table_keys(map);
  c.arbiter = arbiter::read_arbiter_node_config(map);
  if (map.has("supervised_components"))
    c.supervised_components = map.optional_string_list("supervised_components");
  c.report_unserved_vehicles = map.optional_bool("report_unserved_vehicles", false);
  return c;
}

CoreConfig core_config(const arbiter::ArbiterNodeConfig& node_config, bool lockstep) {
  CoreConfig c;
  c.arbiter = node_config.arbiter;
  c.heartbeat_period_s = node_config.heartbeat_period_s;
  c.lockstep = lockstep;
  return c;
}

CoreConfig core_config(const NodeConfig& node_config, bool lockstep) {
  CoreConfig c = core_config(node_config.arbiter, lockstep);
  c.vehicles = node_config.vehicles;
  c.report_unserved = node_config.report_unserved_vehicles;
  return c;
}

WarningArbiterCore::WarningArbiterCore(CoreConfig config)
    : config_(std::move(config)), arbiter_(config_.arbiter), out_(config_.vehicles) {
  if (!std::isfinite(config_.heartbeat_period_s) || config_.heartbeat_period_s <= 0.0) {
    throw std::invalid_argument("heartbeat_period_s must be positive and finite, not " +
                                std::to_string(config_.heartbeat_period_s));
  }
  heartbeat_ns_ = ns_of(config_.heartbeat_period_s);
  const arbiter::Supervision& supervision = config_.arbiter.supervision;
  shortest_due_ns_ = std::min({heartbeat_ns_, ns_of(supervision.risk_deadline_s),
                               ns_of(supervision.state_deadline_s), out_.expiry_ns(0)});
}

std::int64_t WarningArbiterCore::next_due_ns() const {
  if (config_.lockstep) return kNothingDue;
  std::int64_t due_ns = out_.next_expiry_ns();
  const double supervision_s = arbiter_.next_supervision_s();
  // supervise() compares seconds as doubles: a microsecond past the deadline's nanosecond it
  // has certainly passed.
  if (std::isfinite(supervision_s))
    due_ns = std::min(due_ns, static_cast<std::int64_t>(std::ceil(supervision_s * 1e9)) + 1000);
  if (config_.report_unserved) {
    const std::int64_t deadline_ns = ns_of(config_.arbiter.supervision.risk_deadline_s);
    out_.for_each([&](std::uint32_t, const VehicleOut& o) {
      if (!o.assessed && o.first_state_ns != 0)
        due_ns = std::min(due_ns, o.first_state_ns + deadline_ns + 1);
    });
  }
  arbiter_.for_each_warning([&](const arbiter::Warning& w) {
    if (const VehicleOut* o = out_.find(w.vehicle_id))
      due_ns = std::min(due_ns, o->sent_ns + heartbeat_ns_);
  });
  return due_ns;
}

std::int64_t WarningArbiterCore::earliest_due_after_input_ns(std::int64_t now_ns) const {
  return config_.lockstep ? kNothingDue : now_ns + shortest_due_ns_;
}

void WarningArbiterCore::forget(std::uint32_t vehicle_id, const VehicleOut& o) {
  if (o.told_unavailable()) --unavailable_sent_;
  arbiter_.forget(vehicle_id);
}

void WarningArbiterCore::publish(PublicationKind kind, const arbiter::Warning& w,
                                 std::int64_t now_ns, std::vector<Publication>& out) {
  VehicleOut* followed = out_.find(w.vehicle_id);
  if (followed == nullptr) return;  // the arbiter and the table forget vehicles together
  VehicleOut& o = *followed;
  Publication& p = out.emplace_back();
  p.kind = kind;
  p.warning = w;
  // The arbiter counts fresh assessments in seq; the warning names the assessment's own.
  p.warning.seq = o.source.source_seq();
  p.warning.incarnation = o.source.source_incarnation();
  arbiter_wire::to_rider_warning(w, kind == PublicationKind::kHeartbeat, p.message);
  p.message.header(o.source);
  p.message.header().publish_stamp().sim_time_s(w.source_stamp.sim_time_s);
  unavailable_sent_ -= o.told_unavailable();
  o.sent = w;
  o.ever_sent = true;
  o.sent_ns = now_ns;
  unavailable_sent_ += o.told_unavailable();
}

void WarningArbiterCore::publish_changes(double arbiter_now_s, std::int64_t now_ns,
                                         std::vector<Publication>& out) {
  for (const arbiter::Warning& w : arbiter_.supervise(arbiter_now_s)) {
    publish(PublicationKind::kChange, w, now_ns, out);
  }
}

void WarningArbiterCore::on_state(std::uint32_t vehicle_id, const msg::SampleHeader& header,
                                  std::int64_t now_ns, std::vector<Publication>& out) {
  out.clear();
  if (config_.lockstep || !config_.report_unserved) return;
  VehicleOut& o = *out_.use(
                           vehicle_id, now_ns, [] { return VehicleOut{}; },
                           [&](std::uint32_t id, VehicleOut&) { evict(id, now_ns, out); })
                       .track;
  if (o.assessed || o.first_state_ns != 0) return;
  o.first_state_ns = now_ns;
  o.source = header;  // what its UNAVAILABLE will name, until an assessment comes
}

void WarningArbiterCore::report_unserved(std::int64_t now_ns, std::vector<Publication>& out) {
  const std::int64_t deadline_ns = ns_of(config_.arbiter.supervision.risk_deadline_s);
  std::vector<std::uint32_t> due;
  out_.for_each([&](std::uint32_t id, const VehicleOut& o) {
    if (!o.assessed && o.first_state_ns != 0 && now_ns - o.first_state_ns > deadline_ns)
      due.push_back(id);
  });
  for (const std::uint32_t id : due) {
    VehicleOut* o = out_.find(id);
    const auto warning =
        arbiter_.report_unassessed(id, seconds_of(now_ns), o->source.publish_stamp().sim_time_s());
    o->first_state_ns = 0;
    if (warning) publish(PublicationKind::kChange, *warning, now_ns, out);
  }
}

void WarningArbiterCore::on_assessment(const msg::RiskAssessment& in, std::int64_t now_ns,
                                       AssessmentOutcome& out) {
  out.invalid_field = nullptr;
  out.invalid_reason = nullptr;
  out.publications.clear();
  const auto converted = arbiter_wire::to_assessment(in);
  if (!converted) {
    out.invalid_field = "status";
    out.invalid_reason = "enum out of range";
    return;
  }
  arbiter::DropReason reason = arbiter::DropReason::kNone;
  if (const char* field = arbiter::find_invalid_field(*converted, &reason)) {
    out.invalid_field = field;
    out.invalid_reason = arbiter::to_string(reason);
    return;
  }

  const double arbiter_now_s =
      config_.lockstep ? converted->source_stamp.sim_time_s : seconds_of(now_ns);
  evicted_.clear();
  VehicleOut& o = *out_.use(
                           in.vehicle_id(), now_ns, [] { return VehicleOut{}; },
                           [&](std::uint32_t id, VehicleOut&) { evict(id, now_ns, evicted_); })
                       .track;
  const tracking::Freshness freshness =
      o.freshness.judge(in.header().source_incarnation(), in.header().source_seq());
  if (freshness == tracking::Freshness::kImplausible) {
    out.invalid_field = "source_seq";
    out.invalid_reason = tracking::to_string(freshness);
    out.publications = std::move(evicted_);
    evicted_.clear();
    return;
  }
  if (tracking::accepted(freshness)) ++o.fresh_count;
  o.source = in.header();
  o.assessed = true;
  arbiter::Assessment supervised = *converted;
  supervised.seq = o.fresh_count;
  out.decision = arbiter_.decide(supervised, arbiter_now_s);
  out.decision.seq = converted->seq;
  out.decision.incarnation = converted->incarnation;
  if (config_.lockstep || !o.ever_sent || !arbiter::same_message(out.decision, o.sent)) {
    publish(PublicationKind::kDecision, out.decision, now_ns, out.publications);
  }
  for (Publication& p : evicted_) out.publications.push_back(std::move(p));
  if (config_.lockstep) {
    newest_sim_s_ = std::max(newest_sim_s_, converted->source_stamp.sim_time_s);
    // Once per simulation time: later assessments of the same time only make vehicles fresher,
    // so supervising again would change nothing, and a fleet's step would cost N passes of N.
    if (!supervised_sim_s_ || newest_sim_s_ > *supervised_sim_s_) {
      publish_changes(newest_sim_s_, now_ns, out.publications);
      supervised_sim_s_ = newest_sim_s_;
    }
  }
}

void WarningArbiterCore::evict(std::uint32_t vehicle_id, std::int64_t now_ns,
                               std::vector<Publication>& out) {
  if (const arbiter::Warning* current = arbiter_.current(vehicle_id);
      current != nullptr && current->level != arbiter::Level::kUnavailable) {
    // What supervision tells a vehicle whose assessments stopped: nothing of the last decision
    // (its advice included) may stay in force once nobody follows the vehicle.
    arbiter::Warning w;
    w.vehicle_id = vehicle_id;
    w.seq = current->seq;
    w.source_stamp = current->source_stamp;
    w.level = arbiter::Level::kUnavailable;
    w.reason = arbiter::UnavailableReason::kRiskMissing;
    w.level_since_s = current->source_stamp.sim_time_s;
    w.level_changes = current->level_changes + 1;
    publish(PublicationKind::kChange, w, now_ns, out);
  }
  if (const VehicleOut* o = out_.find(vehicle_id)) forget(vehicle_id, *o);
}

void WarningArbiterCore::on_tick(std::int64_t now_ns, std::vector<Publication>& out) {
  out.clear();
  // Lockstep ticks do nothing (CoreConfig::lockstep): a stalled simulation is the plant's to
  // report.
  if (config_.lockstep) return;
  // Heartbeats stop for a vehicle nothing came for within the expiry: its warning has been
  // UNAVAILABLE since the risk deadline, and a table of phantom ids must not cost heartbeats.
  out_.expire_idle(now_ns, [&](std::uint32_t id, const VehicleOut& o) { forget(id, o); });
  publish_changes(seconds_of(now_ns), now_ns, out);
  if (config_.report_unserved) report_unserved(now_ns, out);
  arbiter_.for_each_warning([&](const arbiter::Warning& w) {
    const VehicleOut* o = out_.find(w.vehicle_id);
    if (o != nullptr && now_ns - o->sent_ns >= heartbeat_ns_)
      publish(PublicationKind::kHeartbeat, w, now_ns, out);
  });
}

std::string WarningArbiterCore::unavailable_summary() const {
  std::size_t unavailable = 0;
  const VehicleOut* first = nullptr;
  std::uint32_t first_id = 0;
  out_.for_each([&](std::uint32_t id, const VehicleOut& v) {
    if (!v.told_unavailable()) return;
    ++unavailable;
    if (!first || id < first_id) {
      first = &v;
      first_id = id;
    }
  });
  if (unavailable == 0) return {};
  return "UNAVAILABLE for " + std::to_string(unavailable) + " of " + std::to_string(out_.size()) +
         " vehicles; vehicle " + std::to_string(first_id) + ": " +
         arbiter::to_string(first->sent.reason);
}

}  // namespace leanguard::warning_arbiter
