// arbiter_driver: drives a real warning_arbiter process and checks its warnings.
//   --phase lockstep (driver and node in lockstep QoS): publishes scripted RiskAssessments for
//     several vehicles one step at a time and waits for every vehicle's warning of step k
//     before step k+1. Every step's warning must carry the step's seq and be bit for bit the
//     decision of the arbiter library run here on the same inputs (the cross-process half of
//     the determinism requirement); the levels must follow the thresholds (never below what
//     the assessment alone asks for), and every level must show up. Invalid samples (NaN,
//     infinity) get no warning and show in the node's samples_dropped.
//   --phase realtime (both in realtime QoS): 100 Hz for 2 vehicles; heartbeats must come
//     faster than the 0.5 s QoS deadline; when vehicle 2 stops, its warning must turn
//     UNAVAILABLE (risk_missing) within 3 risk deadlines while vehicle 1 stays available; when
//     vehicle 1's states stop advancing (same seq re-assessed) it must turn UNAVAILABLE
//     (state_missing) within 3 state deadlines; both recover when their inputs return.
// Exit 0 when every check passed, 1 otherwise.
#include <fastdds/dds/core/condition/WaitSet.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "components/arbiter/arbiter.hpp"
#include "components/arbiter/arbiter_config.hpp"
#include "components/common/dds/clock.hpp"
#include "components/common/dds/endpoints.hpp"
#include "components/common/dds/node.hpp"
#include "components/warning_arbiter/arbiter_wire.hpp"
#include "tests/integration/tools/driver_support.hpp"

namespace leanguard {
namespace {

constexpr std::uint32_t invalid_vehicle_id = 900;  // only ever sends invalid samples
constexpr double kDt = 0.01;

int failures = 0;
void fail(const std::string& what) {
  if (++failures <= 30) std::fprintf(stderr, "arbiter_driver: FAIL: %s\n", what.c_str());
}

// A scripted ride: utilization swings through every zone, a curve ahead comes and goes, and
// the vehicles are out of phase.
arbiter::Assessment scripted(std::uint32_t vehicle, std::uint64_t k) {
  const double t = kDt * static_cast<double>(k);
  const double phase = 2.0 * 3.141592653589793 * t / 6.0 + 1.3 * vehicle;
  arbiter::Assessment a;
  a.vehicle_id = vehicle;
  a.seq = k;
  a.source_stamp.sim_time_s = t;
  a.phi_equ_rad = 0.35 * std::sin(0.5 * phase);
  a.util_now_front = 0.5 + 0.48 * std::sin(phase);
  a.util_now_rear = 0.9 * a.util_now_front;
  a.util_equ_front = 0.95 * a.util_now_front;
  a.util_equ_rear = 0.85 * a.util_now_front;
  const double ahead_s = 8.0 + 7.0 * std::cos(0.7 * phase);
  a.exceedance_ahead = ahead_s < 6.0;
  a.exceed_time_s = a.exceedance_ahead ? ahead_s : 0.0;
  a.exceed_distance_m = a.exceedance_ahead ? 18.0 * ahead_s : 0.0;
  a.peak_util = 0.3 + 0.3 * std::cos(0.7 * phase);
  a.peak_distance_m = 6.0 + 5.0 * std::sin(phase);  // a near peak: the hazards still end
  a.safe_speed_mps = 15.0 + 5.0 * std::cos(phase);
  a.required_decel_mps2 = std::max(0.0, 3.0 * std::sin(1.7 * phase) + 1.0);
  // Moving at 20 m/s past a 30 m hazard every 200 m of road (seen when its envelopes ask, so
  // it comes and goes), the envelopes swinging around the speed, the rider braking or not.
  a.s_m = 20.0 * t;
  a.speed_mps = 20.0;
  a.ax_mps2 = -2.0 * std::sin(phase);
  double start = 200.0 * std::floor(a.s_m / 200.0) + 100.0;
  if (a.s_m > start + 30.0) start += 200.0;
  if (std::cos(0.9 * phase) > 0.0) {
    a.hazard_ahead = true;
    a.hazard_start_s_m = std::max(start, a.s_m);
    a.hazard_binding_s_m = std::max(start + 10.0, a.s_m);
    a.hazard_end_s_m = start + 30.0;
    a.hazard_safe_speed_mps = 15.0;
    a.envelope_low_mps = 20.0 - 3.0 * (1.0 + std::sin(1.3 * phase));
    a.envelope_medium_mps = std::min(20.0, a.envelope_low_mps + 1.5);
    a.envelope_strong_mps = std::min(20.0, a.envelope_low_mps + 3.0);
    a.hazard_required_decel_mps2 = 2.0;
  }
  if (k % 97 == 0) a.horizon_status = arbiter::HorizonStatus::kMissing;
  if (k % 211 == 0) a.status = arbiter::RiskStatus::kInvalidInput;
  return a;
}

std::string describe(const arbiter::Warning& w) {
  char text[256];
  std::snprintf(text, sizeof text,
                "%s/%s/%s speed %.17g dist %.17g time %.17g since %.17g changes %u",
                arbiter::to_string(w.level), arbiter::to_string(w.cause),
                arbiter::to_string(w.reason), w.recommended_speed_mps, w.binding_distance_m,
                w.time_to_binding_s, w.level_since_s, w.level_changes);
  return text;
}

// Every field of the warning, provenance included, to the bit (the field table's comparison).
bool same_warning(const arbiter::Warning& a, const arbiter::Warning& b) {
  return fields::first_difference(fields::kRiderWarningFields, a, b) == nullptr;
}

struct Received {
  msg::RiderWarning warning;
  std::int64_t received_ns = 0;
};

class Pump {
 public:
  Pump(dds::Reader<msg::RiderWarning>& warnings, dds::EventLoop& loop)
      : warnings_(warnings), loop_(loop) {
    waitset_.attach_condition(warnings_.data_condition());
  }

  // Takes whatever arrives until `deadline_ns` (monotonic) or until done() holds.
  template <class Done>
  bool until(std::int64_t deadline_ns, Done done) {
    take();
    while (!done()) {
      const std::int64_t left_ns = deadline_ns - dds::monotonic_ns();
      if (left_ns <= 0 || loop_.stop_requested()) return false;
      eprosima::fastdds::dds::ConditionSeq active;
      waitset_.wait(active, eprosima::fastrtps::Duration_t(
                                static_cast<std::int32_t>(left_ns / 1'000'000'000),
                                static_cast<std::uint32_t>(left_ns % 1'000'000'000)));
      take();
    }
    return true;
  }
  void sleep_until(std::int64_t deadline_ns) {
    until(deadline_ns, [] { return false; });
  }

  std::vector<Received>& log() { return log_; }

 private:
  void take() {
    warnings_.take_each([&](const msg::RiderWarning& w, const auto&) {
      log_.push_back({w, dds::monotonic_ns()});
    });
  }
  dds::Reader<msg::RiderWarning>& warnings_;
  dds::EventLoop& loop_;
  eprosima::fastdds::dds::WaitSet waitset_;
  std::vector<Received> log_;
};

std::uint64_t node_samples_dropped(dds::Reader<msg::ComponentHealth>& health,
                                   std::int64_t after_ns) {
  const auto fresh = testing::health_after(health, "warning_arbiter", after_ns);
  if (!fresh) fail("no health sample of warning_arbiter after the run");
  return fresh ? fresh->samples_dropped() : 0;
}

int lockstep_phase(dds::NodeContext& node, const arbiter::ArbiterConfig& config,
                   std::uint32_t vehicles, std::uint64_t steps, double timeout_s) {
  dds::Writer<msg::RiskAssessment> assessments(node.participant, &node.counters);
  dds::Reader<msg::RiderWarning> warnings(node.participant, &node.counters);
  dds::Reader<msg::ComponentHealth> health(node.participant, &node.counters);
  if (!assessments.wait_for_readers(1, std::chrono::seconds(20)) ||
      !warnings.wait_for_writers(1, std::chrono::seconds(20))) {
    fail("warning_arbiter did not match within 20 s");
    return 1;
  }
  Pump pump(warnings, node.loop);
  msg::RiskAssessment wire;

  // Invalid samples first: never answered, counted as dropped.
  {
    arbiter::Assessment bad = scripted(invalid_vehicle_id, 1);
    bad.util_now_front = std::numeric_limits<double>::quiet_NaN();
    arbiter_wire::to_risk_assessment(bad, wire);
    assessments.write(wire);
    bad.seq = 2;
    bad.util_now_front = 0.5;
    bad.source_stamp.sim_time_s = std::numeric_limits<double>::infinity();
    arbiter_wire::to_risk_assessment(bad, wire);
    assessments.write(wire);
  }

  arbiter::Arbiter reference(config);
  double newest_sim_s = 0.0;
  std::size_t levels_seen[5] = {};
  std::uint64_t compared = 0;
  for (std::uint64_t k = 1; k <= steps && !node.loop.stop_requested(); ++k) {
    std::map<std::uint32_t, arbiter::Warning> expected;
    for (std::uint32_t v = 1; v <= vehicles; ++v) {
      const arbiter::Assessment a = scripted(v, k);
      arbiter_wire::to_risk_assessment(a, wire);
      if (!assessments.write(wire)) fail("write refused");
      // The node's lockstep recipe: decide on simulation time, then supervise on it.
      expected[v] = reference.decide(a, a.source_stamp.sim_time_s);
      newest_sim_s = std::max(newest_sim_s, a.source_stamp.sim_time_s);
      for (const arbiter::Warning& w : reference.supervise(newest_sim_s))
        expected[w.vehicle_id] = w;
      const arbiter::RawDecision raw = arbiter::classify(a, config.thresholds);
      if (raw.level != arbiter::Level::kUnavailable &&
          expected[v].level != arbiter::Level::kUnavailable &&
          static_cast<int>(expected[v].level) < static_cast<int>(raw.level)) {
        fail("reference below the thresholds' level");  // the library itself is wrong
      }
    }
    std::map<std::uint32_t, bool> answered;
    const std::size_t first_new = pump.log().size();
    const auto deadline = dds::monotonic_ns() + static_cast<std::int64_t>(timeout_s * 1e9);
    const bool ok = pump.until(deadline, [&] {
      for (std::size_t i = first_new; i < pump.log().size(); ++i) {
        const msg::RiderWarning& w = pump.log()[i].warning;
        if (w.header().source_seq() == k) answered[w.vehicle_id()] = true;
      }
      return answered.size() == vehicles;
    });
    if (!ok) {
      fail("step " + std::to_string(k) + ": no warning with this seq for every vehicle after " +
           std::to_string(timeout_s) + " s");
      break;
    }
    for (std::size_t i = first_new; i < pump.log().size(); ++i) {
      const msg::RiderWarning& in = pump.log()[i].warning;
      if (in.vehicle_id() == invalid_vehicle_id) {
        fail("a warning for the vehicle that sent only invalid samples");
        continue;
      }
      if (in.header().source_seq() > k) fail("a warning for a seq not sent yet");
      if (in.header().source_seq() != k) continue;  // a late heartbeat of the step before
      const arbiter::Warning got = arbiter_wire::from_rider_warning(in);
      const arbiter::Warning& want = expected.at(in.vehicle_id());
      ++compared;
      ++levels_seen[static_cast<int>(got.level)];
      if (!same_warning(got, want)) {
        fail("vehicle " + std::to_string(in.vehicle_id()) + " seq " + std::to_string(k) + ": got " +
             describe(got) + ", library says " + describe(want));
      }
    }
    pump.log().clear();
  }
  const std::int64_t run_end_ns = dds::monotonic_ns();
  const char* names[] = {"NONE", "LOW", "MEDIUM", "STRONG", "UNAVAILABLE"};
  for (int i = 0; i < 5; ++i) {
    std::printf("arbiter_driver: %s warnings: %zu\n", names[i], levels_seen[i]);
    if (levels_seen[i] == 0) fail(std::string("the script never showed ") + names[i]);
  }
  std::printf("arbiter_driver: %llu warnings compared bit for bit with the library\n",
              static_cast<unsigned long long>(compared));
  if (compared < steps * vehicles) fail("fewer warnings than assessments");
  const std::uint64_t dropped = node_samples_dropped(health, run_end_ns);
  std::printf("arbiter_driver: node samples_dropped %llu\n",
              static_cast<unsigned long long>(dropped));
  if (dropped != 2) fail("node counted " + std::to_string(dropped) + " dropped samples, sent 2");
  return 0;
}

int realtime_phase(dds::NodeContext& node, const arbiter::ArbiterConfig& config) {
  using arbiter::Level;
  using arbiter::UnavailableReason;
  dds::Writer<msg::RiskAssessment> assessments(node.participant, &node.counters);
  dds::Reader<msg::RiderWarning> warnings(node.participant, &node.counters);
  if (!assessments.wait_for_readers(1, std::chrono::seconds(20)) ||
      !warnings.wait_for_writers(1, std::chrono::seconds(20))) {
    fail("warning_arbiter did not match within 20 s");
    return 1;
  }
  Pump pump(warnings, node.loop);
  // The arbiter's own health as it goes: it must say DEGRADED while it tells a vehicle
  // UNAVAILABLE, and RUNNING again once every vehicle is available.
  dds::Reader<msg::ComponentHealth> health(node.participant, &node.counters);
  struct HealthHeard {
    std::int64_t received_ns;
    msg::HealthState state;
    std::string detail;
  };
  std::vector<HealthHeard> arbiter_health;
  const auto take_health = [&] {
    health.take_each([&](const msg::ComponentHealth& h, const auto&) {
      if (std::string(h.component_name().c_str()) == "warning_arbiter")
        arbiter_health.push_back({dds::monotonic_ns(), h.state(), h.detail().c_str()});
    });
  };
  msg::RiskAssessment wire;
  const double risk_deadline_s = config.supervision.risk_deadline_s;
  const double state_deadline_s = config.supervision.state_deadline_s;
  const auto period_ns = static_cast<std::int64_t>(kDt * 1e9);

  std::map<std::uint32_t, std::uint64_t> seq{{1, 0}, {2, 0}};
  std::int64_t next_ns = dds::monotonic_ns();
  // Publishes for `duration_s` at 100 Hz: vehicle v only when send(v); its seq advances when
  // advance(v). Returns the monotonic time of each vehicle's last write.
  std::map<std::uint32_t, std::int64_t> last_write_ns;
  const auto ride = [&](double duration_s, auto send, auto advance) {
    const std::int64_t end_ns = next_ns + static_cast<std::int64_t>(duration_s * 1e9);
    while (next_ns < end_ns && !node.loop.stop_requested()) {
      for (std::uint32_t v = 1; v <= 2; ++v) {
        if (!send(v)) continue;
        if (advance(v) || seq[v] == 0) ++seq[v];
        arbiter::Assessment a = scripted(v, seq[v]);
        a.util_now_front = a.util_now_rear = a.util_equ_front = a.util_equ_rear = 0.3;
        a.exceedance_ahead = false;
        a.required_decel_mps2 = 0.0;
        a.horizon_status = arbiter::HorizonStatus::kOk;
        a.status = arbiter::RiskStatus::kOk;
        arbiter_wire::to_risk_assessment(a, wire);
        assessments.write(wire);
        last_write_ns[v] = dds::monotonic_ns();
      }
      next_ns += period_ns;
      pump.sleep_until(next_ns);
      take_health();
    }
  };
  const auto always = [](std::uint32_t) { return true; };
  // First warning of `vehicle` matching pred received at or after `from_ns`; -1 if none.
  const auto first = [&](std::uint32_t vehicle, std::int64_t from_ns, auto pred) -> std::int64_t {
    for (const Received& r : pump.log()) {
      if (r.received_ns >= from_ns && r.warning.vehicle_id() == vehicle && pred(r.warning))
        return r.received_ns;
    }
    return -1;
  };
  const auto unavailable = [](UnavailableReason why) {
    return [why](const msg::RiderWarning& w) {
      return w.level() == msg::WARNING_UNAVAILABLE &&
             w.unavailable_reason() == static_cast<msg::UnavailableReason>(why);
    };
  };
  const auto available = [](const msg::RiderWarning& w) {
    return w.level() != msg::WARNING_UNAVAILABLE;
  };

  // 1. Both vehicles, 1.5 s.
  const std::int64_t start_ns = dds::monotonic_ns();
  ride(1.5, always, always);
  // 2. Vehicle 2 stops; vehicle 1 goes on for 1.5 s.
  const std::int64_t v2_stop_ns = last_write_ns[2];
  ride(
      1.5, [](std::uint32_t v) { return v == 1; }, always);
  const std::int64_t v2_lost_ns =
      first(2, v2_stop_ns, unavailable(UnavailableReason::kRiskMissing));
  if (v2_lost_ns < 0) {
    fail("vehicle 2 never turned UNAVAILABLE (risk_missing) after its assessments stopped");
  } else {
    const double after_s = static_cast<double>(v2_lost_ns - v2_stop_ns) * 1e-9;
    std::printf(
        "arbiter_driver: vehicle 2 UNAVAILABLE %.3f s after its last assessment "
        "(deadline %.3f s)\n",
        after_s, risk_deadline_s);
    if (!(after_s <= 3.0 * risk_deadline_s))
      fail("vehicle 2 turned UNAVAILABLE after " + std::to_string(after_s) + " s, > 3 deadlines");
  }
  // 3. Vehicle 1's state stops advancing for 0.8 s; vehicle 2 returns.
  const std::int64_t stall_ns = dds::monotonic_ns();
  const std::int64_t v2_back_ns = stall_ns;
  ride(0.8, always, [](std::uint32_t v) { return v != 1; });
  const std::int64_t v1_stale_ns =
      first(1, stall_ns, unavailable(UnavailableReason::kStateMissing));
  if (v1_stale_ns < 0) {
    fail("vehicle 1 never turned UNAVAILABLE (state_missing) while its seq stood still");
  } else {
    const double after_s = static_cast<double>(v1_stale_ns - stall_ns) * 1e-9;
    std::printf(
        "arbiter_driver: vehicle 1 UNAVAILABLE (state_missing) %.3f s after its seq "
        "stopped (deadline %.3f s)\n",
        after_s, state_deadline_s);
    if (!(after_s <= 3.0 * state_deadline_s)) fail("state_missing came later than 3 deadlines");
  }
  const std::int64_t v2_recovered_ns = first(2, v2_back_ns, available);
  if (v2_recovered_ns < 0) fail("vehicle 2 did not recover when its assessments returned");
  // 4. Vehicle 1's state advances again.
  const std::int64_t v1_back_ns = dds::monotonic_ns();
  ride(0.5, always, always);
  if (first(1, v1_back_ns, available) < 0)
    fail("vehicle 1 did not recover when its states advanced again");
  const std::int64_t end_ns = dds::monotonic_ns();

  // The arbiter's health while vehicle 2 was silent, and at the end.
  const auto degraded_for_vehicle_2 =
      std::find_if(arbiter_health.begin(), arbiter_health.end(), [&](const HealthHeard& h) {
        return h.received_ns >= v2_stop_ns && h.received_ns < stall_ns &&
               h.state == msg::HEALTH_DEGRADED &&
               h.detail == "UNAVAILABLE for 1 of 2 vehicles; vehicle 2: risk_missing";
      });
  if (degraded_for_vehicle_2 == arbiter_health.end()) {
    fail(
        "the arbiter's health never said DEGRADED 'UNAVAILABLE for 1 of 2 vehicles; vehicle 2: "
        "risk_missing' while it told vehicle 2 UNAVAILABLE");
  } else {
    std::printf(
        "arbiter_driver: arbiter health DEGRADED '%s' %.3f s after vehicle 2's last "
        "assessment\n",
        degraded_for_vehicle_2->detail.c_str(),
        static_cast<double>(degraded_for_vehicle_2->received_ns - v2_stop_ns) * 1e-9);
  }
  if (arbiter_health.empty() || arbiter_health.back().state != msg::HEALTH_RUNNING)
    fail("the arbiter's health is not RUNNING once both vehicles are available again");

  // Vehicle 1 stayed available while vehicle 2 was silent.
  for (const Received& r : pump.log()) {
    if (r.warning.vehicle_id() == 1 && r.received_ns < stall_ns &&
        r.warning.level() == msg::WARNING_UNAVAILABLE) {
      fail("vehicle 1 turned UNAVAILABLE while its inputs were fine");
      break;
    }
  }
  // Heartbeats: no gap between two warnings of a vehicle reaches the 0.5 s QoS deadline, and
  // a silent vehicle's UNAVAILABLE is repeated too.
  for (std::uint32_t v = 1; v <= 2; ++v) {
    std::int64_t previous = -1;
    std::int64_t max_gap_ns = 0;
    std::size_t heartbeats = 0;
    for (const Received& r : pump.log()) {
      if (r.warning.vehicle_id() != v) continue;
      if (r.warning.heartbeat()) ++heartbeats;
      if (previous >= 0) max_gap_ns = std::max(max_gap_ns, r.received_ns - previous);
      previous = r.received_ns;
    }
    if (previous >= 0) max_gap_ns = std::max(max_gap_ns, end_ns - previous);
    const double gap_s = static_cast<double>(max_gap_ns) * 1e-9;
    std::printf("arbiter_driver: vehicle %u: %zu heartbeats in %.1f s, longest gap %.3f s\n", v,
                heartbeats, static_cast<double>(end_ns - start_ns) * 1e-9, gap_s);
    if (heartbeats < 10) fail("vehicle " + std::to_string(v) + ": too few heartbeats");
    if (!(gap_s < arbiter::kWarningDeadline_s))
      fail("vehicle " + std::to_string(v) + ": a gap of " + std::to_string(gap_s) +
           " s reaches the warning deadline");
  }
  return 0;
}

int run(int argc, char** argv) {
  std::string phase = "lockstep";
  std::string thresholds_file;
  std::uint32_t vehicles = 2;
  std::uint64_t steps = 1500;
  double timeout_s = 10.0;
  double risk_deadline_s = 0.1;
  double state_deadline_s = 0.2;
  dds::NodeSpec spec{"arbiter_driver", "test tool: drives warning_arbiter and checks it"};
  spec.add_options = [&](CLI::App& app) {
    app.add_option("--phase", phase, "lockstep or realtime")
        ->check(CLI::IsMember({"lockstep", "realtime"}));
    app.add_option("--thresholds", thresholds_file, "the node's thresholds file")
        ->required()
        ->check(CLI::ExistingFile);
    app.add_option("--vehicles", vehicles, "vehicles (lockstep)")->check(CLI::Range(1u, 8u));
    app.add_option("--steps", steps, "steps (lockstep)")->check(CLI::Range(1ull, 100000ull));
    app.add_option("--timeout", timeout_s, "seconds to wait for each step's warnings");
    app.add_option("--risk-deadline", risk_deadline_s, "the node's risk_deadline_s");
    app.add_option("--state-deadline", state_deadline_s, "the node's state_deadline_s");
  };
  return dds::run_node(argc, argv, spec, [&](dds::NodeContext& node) {
    node.counters.set_state(health::ProcessState::kRunning);
    arbiter::ArbiterConfig config;
    config.thresholds = arbiter::load_thresholds_file(thresholds_file);
    config.supervision.risk_deadline_s = risk_deadline_s;
    config.supervision.state_deadline_s = state_deadline_s;
    const int rc = phase == "lockstep" ? lockstep_phase(node, config, vehicles, steps, timeout_s)
                                       : realtime_phase(node, config);
    std::printf("arbiter_driver: %d failures\n", failures);
    std::fflush(stdout);
    return rc != 0 || failures != 0 ? 1 : 0;
  });
}

}  // namespace
}  // namespace leanguard

int main(int argc, char** argv) {
  return leanguard::run(argc, argv);
}
