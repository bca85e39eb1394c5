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

}  // namespace

CoreConfig core_config(const arbiter::ArbiterNodeConfig& node_config, bool lockstep) {
  CoreConfig c;
  c.arbiter = node_config.arbiter;
  c.heartbeat_period_s = node_config.heartbeat_period_s;
  c.lockstep = lockstep;
  return c;
}

WarningArbiterCore::WarningArbiterCore(CoreConfig config)
    : config_(std::move(config)), arbiter_(config_.arbiter) {
  if (!std::isfinite(config_.heartbeat_period_s) || config_.heartbeat_period_s <= 0.0) {
    throw std::invalid_argument("heartbeat_period_s must be positive and finite, not " +
                                std::to_string(config_.heartbeat_period_s));
  }
  heartbeat_ns_ = static_cast<std::int64_t>(config_.heartbeat_period_s * 1e9);
}

std::chrono::nanoseconds WarningArbiterCore::tick_period() const {
  const double tick_s =
      std::min(config_.heartbeat_period_s, config_.arbiter.supervision.risk_deadline_s) / 4.0;
  return std::chrono::nanoseconds(static_cast<std::int64_t>(tick_s * 1e9));
}

void WarningArbiterCore::publish(PublicationKind kind, const arbiter::Warning& w,
                                 std::int64_t now_ns, std::vector<Publication>& out) {
  VehicleOut& o = out_[w.vehicle_id];
  Publication& p = out.emplace_back();
  p.kind = kind;
  p.warning = w;
  arbiter_wire::to_rider_warning(w, kind == PublicationKind::kHeartbeat, p.message);
  p.message.header(o.source);
  p.message.header().publish_stamp().sim_time_s(w.source_sim_time_s);
  o.sent = w;
  o.ever_sent = true;
  o.sent_ns = now_ns;
}

void WarningArbiterCore::publish_changes(double arbiter_now_s, std::int64_t now_ns,
                                         std::vector<Publication>& out) {
  for (const arbiter::Warning& w : arbiter_.supervise(arbiter_now_s)) {
    publish(PublicationKind::kChange, w, now_ns, out);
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

  const double arbiter_now_s = config_.lockstep ? converted->sim_time_s : seconds_of(now_ns);
  VehicleOut& o = out_[in.vehicle_id()];
  o.source = in.header();
  out.decision = arbiter_.decide(*converted, arbiter_now_s);
  if (config_.lockstep || !o.ever_sent || !arbiter::same_message(out.decision, o.sent)) {
    publish(PublicationKind::kDecision, out.decision, now_ns, out.publications);
  }
  if (config_.lockstep) {
    newest_sim_s_ = std::max(newest_sim_s_, converted->sim_time_s);
    publish_changes(newest_sim_s_, now_ns, out.publications);
  }
}

void WarningArbiterCore::on_tick(std::int64_t now_ns, std::vector<Publication>& out) {
  out.clear();
  if (!config_.lockstep) publish_changes(seconds_of(now_ns), now_ns, out);
  arbiter_.for_each_warning([&](const arbiter::Warning& w) {
    const VehicleOut& o = out_[w.vehicle_id];
    if (now_ns - o.sent_ns >= heartbeat_ns_) publish(PublicationKind::kHeartbeat, w, now_ns, out);
  });
}

}  // namespace leanguard::warning_arbiter
