// plant_driver: stands in for the rest of the pipeline around a real plant process.
//   - answers every VehicleState with a RiderWarning of the same vehicle and seq (what the
//     warning_arbiter will do), unless --no-answer;
//   - records the states of one vehicle to CSV with %.17g (every double round-trips), with the
//     batch trace's column names (wire::kTraceColumnTable), so a lockstep run can be compared
//     byte for byte with trace.csv;
//   - checks: seq 1, 2, 3, ... (lockstep: no gap; realtime: increasing, gaps counted), sim time
//     increasing, every state's PlantTruth (same seq, finite), and the plant's last health
//     (samples_dropped as expected, jitter);
//   - --bad-samples first sends one invalid RiderWarning and one invalid RiderCommand, which
//     the plant must drop and count;
//   - --command "vehicle=2,from=2,until=4,accel=-2,valid=0.25" (repeatable; keys accel, chest,
//     steer pick the overridden channels): an external rider that sends that RiderCommand once
//     per sample while the sample's sim time is in [from, until], before answering the state;
//   - --record ID=FILE (repeatable): also records vehicle ID's states, with ay and PlantTruth's
//     first event appended (for tests/integration/plant_override.sh).
// Ends when the plant's health says STOPPING (or its writer goes away); exit 0 when every
// check passed, 1 otherwise.
#include <fastdds/dds/core/condition/WaitSet.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "components/common/dds/endpoints.hpp"
#include "components/common/dds/node.hpp"
#include "components/wire/plant_trace.hpp"
#include "components/wire/trace_columns.hpp"
#include "components/wire/wire_fields.hpp"

namespace leanguard {
namespace {

struct PerVehicle {
  std::uint64_t last_seq = 0;
  std::uint64_t states = 0;
  std::uint64_t first_seq = 0;
  std::uint64_t gaps = 0;  // missing seqs after the first one received
  double last_t_s = -1.0;
  std::map<std::uint64_t, double> state_times;  // seq -> sim time, of states and truths alike
  std::map<std::uint64_t, double> truth_times;
  std::uint64_t truths = 0;
  msg::PlantTruth last_truth;
};

// The columns VehicleState shares with trace.csv, in trace.csv's order (wire::kTraceColumnTable),
// each as the index of its recorded column among VehicleState's fields.
struct StateColumns {
  std::string header;
  std::vector<std::size_t> fields;

  StateColumns() {
    const std::vector<std::string>& recorded = wire::column_names(fields::kVehicleStateFields);
    for (const wire::TraceColumn& c : wire::kTraceColumnTable) {
      if (c.from != wire::Recorded::kVehicleState) continue;
      header += (header.empty() ? "" : ",") + std::string(c.name);
      fields.push_back(static_cast<std::size_t>(
          std::find(recorded.begin(), recorded.end(), c.recorded) - recorded.begin()));
    }
  }

  // One state's cells (%.17g, every double round-trips), comma-separated.
  std::string row(const msg::VehicleState& s) const {
    std::vector<double> values;
    wire::visit_fields(
        s, [&](const std::string&, const auto& v) { values.push_back(static_cast<double>(v)); });
    std::string line;
    for (std::size_t i : fields) line += (line.empty() ? "" : ",") + wire::format_double(values[i]);
    return line;
  }
};

// One --command plan: the channels it overrides and when it is sent.
struct CommandPlan {
  msg::RiderCommand command;
  double from_s = 0.0, until_s = 0.0;
};

// "vehicle=2,from=2,until=4,accel=-2,valid=0.25": throws std::invalid_argument naming the key.
CommandPlan parse_plan(const std::string& text) {
  CommandPlan plan;
  plan.command.valid_for_s(0.25);
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos) throw std::invalid_argument("--command: '" + item + "': no '='");
    const std::string key = item.substr(0, eq);
    const double value = std::stod(item.substr(eq + 1));
    if (key == "vehicle") {
      plan.command.vehicle_id(static_cast<std::uint32_t>(value));
    } else if (key == "from") {
      plan.from_s = value;
    } else if (key == "until") {
      plan.until_s = value;
    } else if (key == "valid") {
      plan.command.valid_for_s(value);
    } else if (key == "accel") {
      plan.command.override_longitudinal(true);
      plan.command.longitudinal_accel_mps2(value);
    } else if (key == "chest") {
      plan.command.override_chest(true);
      plan.command.chest_lean_cmd_rad(value);
    } else if (key == "steer") {
      plan.command.override_steer(true);
      plan.command.steer_rad(value);
    } else {
      throw std::invalid_argument("--command: unknown key '" + key + "'");
    }
  }
  return plan;
}

int run(int argc, char** argv) {
  std::string csv_file;
  std::uint32_t record_vehicle = 1;
  bool no_answer = false;
  bool bad_samples = false;
  int answer_level = 0;
  long long expect_dropped = -1;
  long long expect_states = -1;
  double timeout_s = 300.0;
  bool expect_jitter = false;
  std::vector<std::string> plan_texts;
  std::vector<std::string> record_texts;
  dds::NodeSpec spec{"plant_driver", "test tool: answers and records a plant's states"};
  spec.add_options = [&](CLI::App& app) {
    app.add_option("--csv", csv_file, "record the states of --record-vehicle here");
    app.add_option("--record-vehicle", record_vehicle, "vehicle whose states go to --csv");
    app.add_flag("--no-answer", no_answer, "publish a RiderWarning writer but never answer");
    app.add_option("--level", answer_level, "warning level of the answers (0-4)")
        ->check(CLI::Range(0, 4));
    app.add_flag("--bad-samples", bad_samples, "send one invalid warning and one invalid command");
    app.add_option("--expect-dropped", expect_dropped, "the plant's final samples_dropped");
    app.add_option("--expect-states", expect_states, "states expected per vehicle (lockstep)");
    app.add_flag("--expect-jitter", expect_jitter, "the plant must report loop jitter");
    app.add_option("--timeout", timeout_s, "seconds before giving up");
    app.add_option("--command", plan_texts,
                   "vehicle=N,from=S,until=S[,accel=A][,chest=RAD][,steer=RAD][,valid=S]: send "
                   "that RiderCommand once per sample in [from, until]");
    app.add_option("--record", record_texts, "ID=FILE: also record vehicle ID's states there");
  };
  return dds::run_node(argc, argv, spec, [&](dds::NodeContext& node) {
    using namespace std::chrono;
    const bool lockstep = node.options.mode == dds::TimingMode::kLockstep;
    const StateColumns state_columns;
    int failures = 0;
    const auto fail = [&](const std::string& what) {
      if (++failures <= 20) std::fprintf(stderr, "plant_driver: FAIL: %s\n", what.c_str());
    };
    std::FILE* csv = nullptr;
    if (!csv_file.empty()) {
      csv = std::fopen(csv_file.c_str(), "w");
      if (!csv) {
        std::fprintf(stderr, "plant_driver: cannot write %s\n", csv_file.c_str());
        return 1;
      }
      std::fprintf(csv, "%s\n", state_columns.header.c_str());
    }

    std::vector<CommandPlan> plans;
    std::map<std::uint32_t, std::FILE*> records;
    try {
      for (const std::string& t : plan_texts) plans.push_back(parse_plan(t));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "plant_driver: %s\n", e.what());
      return 2;
    }
    for (const std::string& t : record_texts) {
      const auto eq = t.find('=');
      std::FILE* f = eq == std::string::npos ? nullptr : std::fopen(t.substr(eq + 1).c_str(), "w");
      if (!f) {
        std::fprintf(stderr, "plant_driver: --record %s: need ID=FILE, writable\n", t.c_str());
        return 2;
      }
      std::fprintf(f, "%s,ay_mps2\n", state_columns.header.c_str());
      records[static_cast<std::uint32_t>(std::stoul(t.substr(0, eq)))] = f;
    }
    double last_command_t_s = -1.0;
    std::uint64_t commands_sent = 0;

    dds::Reader<msg::VehicleState> states(node.participant, &node.counters);
    dds::Reader<msg::PlantTruth> truths(node.participant, &node.counters);
    dds::Reader<msg::ComponentHealth> health(node.participant, &node.counters);
    dds::Writer<msg::RiderWarning> warnings(node.participant, &node.counters);
    dds::Writer<msg::RiderCommand> commands(node.participant, &node.counters);
    node.counters.set_state(health::ProcessState::kRunning);

    const auto start = steady_clock::now();
    const auto give_up = start + duration_cast<nanoseconds>(duration<double>(timeout_s));
    // The plant waits for this process's warning writer only: make sure the commands have a
    // reader before the first state is answered, or the first ones would go nowhere.
    if (!plans.empty() && !commands.wait_for_readers(1, seconds(20)))
      fail("the plant's RiderCommand reader did not match within 20 s");
    if (bad_samples) {
      if (!warnings.wait_for_readers(1, seconds(20)) || !commands.wait_for_readers(1, seconds(20)))
        fail("the plant's readers did not match within 20 s");
      msg::RiderWarning bad;
      bad.vehicle_id(77);  // its own instance: no keep-last overwrites it
      bad.header().source_seq(1);
      bad.recommended_speed_mps(std::numeric_limits<double>::quiet_NaN());
      warnings.write(bad);
      msg::RiderCommand cmd;
      cmd.vehicle_id(record_vehicle);
      cmd.override_steer(true);
      cmd.steer_rad(std::numeric_limits<double>::infinity());
      cmd.valid_for_s(1.0);
      commands.write(cmd);
    }

    eprosima::fastdds::dds::WaitSet waitset;
    waitset.attach_condition(states.data_condition());
    waitset.attach_condition(truths.data_condition());
    waitset.attach_condition(health.data_condition());
    std::map<std::uint32_t, PerVehicle> vehicles;
    msg::ComponentHealth last_health;
    bool health_seen = false, stopping = false, plant_matched = false;
    std::int64_t first_ns = 0, last_ns = 0;
    msg::RiderWarning answer;
    answer.level(static_cast<msg::WarningLevel>(answer_level));

    // Topics are not ordered with each other: the last states may arrive after the STOPPING
    // health. Once it is seen, go on reading until the plant's writer goes away (it exits after
    // its last word) or a second has passed.
    std::optional<steady_clock::time_point> drain_until;
    while (!node.loop.stop_requested()) {
      if (drain_until && steady_clock::now() > *drain_until) break;
      if (steady_clock::now() > give_up) {
        fail("no STOPPING health from the plant within " + std::to_string(timeout_s) + " s");
        break;
      }
      eprosima::fastdds::dds::ConditionSeq active;
      waitset.wait(active, eprosima::fastrtps::Duration_t(0, 50'000'000));
      states.take_each([&](const msg::VehicleState& s, const auto&) {
        const std::int64_t now = dds::monotonic_ns();
        if (first_ns == 0) first_ns = now;
        last_ns = now;
        PerVehicle& v = vehicles[s.vehicle_id()];
        const std::uint64_t seq = s.header().source_seq();
        const double t = s.header().source_stamp().sim_time_s();
        if (seq <= v.last_seq) {
          fail("vehicle " + std::to_string(s.vehicle_id()) + ": seq " + std::to_string(seq) +
               " after " + std::to_string(v.last_seq));
        } else if (v.first_seq == 0) {
          // Seqs before the first one received were sent before this reader had matched the
          // writer (discovery runs one way at a time), not lost on the way.
          v.first_seq = seq;
          if (lockstep && seq != 1) fail("lockstep: first seq " + std::to_string(seq));
        } else if (seq != v.last_seq + 1) {
          v.gaps += seq - v.last_seq - 1;
          if (lockstep)
            fail("lockstep: seq " + std::to_string(seq) + " after " + std::to_string(v.last_seq));
        }
        if (!(t > v.last_t_s)) fail("sim time not increasing at seq " + std::to_string(seq));
        v.last_seq = std::max(v.last_seq, seq);
        v.last_t_s = t;
        ++v.states;
        v.state_times.emplace(seq, t);
        if (csv && s.vehicle_id() == record_vehicle)
          std::fprintf(csv, "%s\n", state_columns.row(s).c_str());
        if (const auto rec = records.find(s.vehicle_id()); rec != records.end()) {
          std::fprintf(rec->second, "%s,%s\n", state_columns.row(s).c_str(),
                       wire::format_double(s.ay_mps2()).c_str());
        }
        // The external rider: once per sample, before the answer that lets the plant step on.
        if (t > last_command_t_s) {
          last_command_t_s = t;
          for (CommandPlan& plan : plans) {
            if (t < plan.from_s || t > plan.until_s) continue;
            plan.command.header().source_seq(seq);
            plan.command.header().source_stamp(s.header().publish_stamp());
            if (!commands.write(plan.command)) fail("command write refused");
            ++commands_sent;
          }
        }
        if (!no_answer) {
          answer.vehicle_id(s.vehicle_id());
          answer.header().source_seq(seq);
          answer.header().source_stamp(s.header().publish_stamp());
          answer.header().publish_stamp().sim_time_s(t);
          answer.level_since_s(0.0);
          if (!warnings.write(answer)) fail("warning write refused");
        }
      });
      truths.take_each([&](const msg::PlantTruth& p, const auto&) {
        PerVehicle& v = vehicles[p.vehicle_id()];
        // Topics are not ordered with each other: a truth may overtake its state.
        v.truth_times.emplace(p.header().source_seq(), p.header().source_stamp().sim_time_s());
        for (const msg::TyreTruth* t : {&p.front(), &p.rear()}) {
          if (!std::isfinite(t->vertical_load_n()) || !std::isfinite(t->lateral_force_n()) ||
              !std::isfinite(t->slip_angle_rad()) || !(t->utilization() >= 0.0) ||
              !(t->mu_y_true() > 0.0)) {
            fail("truth seq " + std::to_string(p.header().source_seq()) + ": implausible tyre");
          }
        }
        ++v.truths;
        v.last_truth = p;
      });
      health.take_each([&](const msg::ComponentHealth& h, const auto&) {
        if (std::string(h.component_name().c_str()) != "plant") return;
        last_health = h;
        health_seen = true;
        if (h.state() == msg::HEALTH_STOPPING && !stopping) {
          stopping = true;
          drain_until = steady_clock::now() + seconds(1);
        }
      });
      const int matched = states.matched_writers();
      if (matched > 0) plant_matched = true;
      if (plant_matched && matched == 0) {
        // The plant gone without a last word still ends the run (a crash shows as its exit
        // code); after its last word, its going is the end of the drain.
        if (!stopping) std::fprintf(stderr, "plant_driver: the plant's writer went away\n");
        break;
      }
    }
    if (csv) std::fclose(csv);
    for (auto& [id, f] : records) std::fclose(f);
    if (!plans.empty()) {
      std::printf("plant_driver: %llu commands sent\n",
                  static_cast<unsigned long long>(commands_sent));
    }

    const double span_s = static_cast<double>(last_ns - first_ns) * 1e-9;
    for (auto& [id, v] : vehicles) {
      // Lockstep: one truth per state, same seq and sim time; realtime: the truths received
      // agree with the states received.
      std::uint64_t unmatched = 0;
      for (const auto& [seq, t] : v.state_times) {
        const auto it = v.truth_times.find(seq);
        if (it == v.truth_times.end()) {
          if (lockstep) ++unmatched;
        } else if (it->second != t) {
          fail("truth seq " + std::to_string(seq) + ": sim time differs from its state's");
        }
      }
      if (lockstep && (unmatched || v.truth_times.size() != v.state_times.size()))
        fail("vehicle " + std::to_string(id) + ": " + std::to_string(unmatched) +
             " states without truth, " + std::to_string(v.truth_times.size()) + " truths");
      if (expect_states >= 0 && v.states != static_cast<std::uint64_t>(expect_states))
        fail("vehicle " + std::to_string(id) + ": " + std::to_string(v.states) +
             " states, expected " + std::to_string(expect_states));
      const auto loc = v.last_truth.first_event();
      std::printf(
          "plant_driver: vehicle %u: %llu states (seq %llu to %llu, %llu missing between = %.3f "
          "%%), %llu truths, last t %.3f s, first event %d at %.4f s; %.0f states/s over %.3f s\n",
          id, static_cast<unsigned long long>(v.states),
          static_cast<unsigned long long>(v.first_seq), static_cast<unsigned long long>(v.last_seq),
          static_cast<unsigned long long>(v.gaps),
          v.last_seq > v.first_seq ? 100.0 * static_cast<double>(v.gaps) /
                                         static_cast<double>(v.last_seq - v.first_seq + 1)
                                   : 0.0,
          static_cast<unsigned long long>(v.truths), v.last_t_s, static_cast<int>(loc),
          v.last_truth.first_event_time_s(),
          span_s > 0 ? static_cast<double>(v.states) / span_s : 0.0, span_s);
    }
    if (vehicles.empty()) fail("no state received");
    if (!health_seen) {
      fail("no plant health received");
    } else {
      std::printf(
          "plant_driver: plant health %s: in %llu, out %llu, dropped %llu, deadline misses %llu, "
          "loop jitter p99 %.1f us, overruns %llu, detail '%s'\n",
          last_health.state() == msg::HEALTH_STOPPING ? "STOPPING" : "not stopping",
          static_cast<unsigned long long>(last_health.samples_in()),
          static_cast<unsigned long long>(last_health.samples_out()),
          static_cast<unsigned long long>(last_health.samples_dropped()),
          static_cast<unsigned long long>(last_health.deadline_misses()),
          last_health.loop_jitter_p99_us(),
          static_cast<unsigned long long>(last_health.loop_overruns()),
          last_health.detail().c_str());
      if (expect_dropped >= 0 &&
          last_health.samples_dropped() != static_cast<unsigned long long>(expect_dropped))
        fail("plant dropped " + std::to_string(last_health.samples_dropped()) + ", expected " +
             std::to_string(expect_dropped));
      if (expect_jitter && !(last_health.loop_jitter_p99_us() > 0.0))
        fail("plant reports no loop jitter");
    }
    std::printf("plant_driver: %d failures\n", failures);
    return failures == 0 ? 0 : 1;
  });
}

}  // namespace
}  // namespace leanguard

int main(int argc, char** argv) {
  return leanguard::run(argc, argv);
}
