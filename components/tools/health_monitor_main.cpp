// health_monitor: prints the ComponentHealth of every LeanGuard process on the domain, and
// waits for a given set of them to be RUNNING (launch scripts and tests use it to know that a
// deployment is up, instead of sleeping and hoping).
//   health_monitor --expect plant,road_map@12345 --timeout 10     exit 0 once all are RUNNING
//   health_monitor --follow                                        print until SIGINT/SIGTERM
// A process whose health writer is gone is printed once more: ENDED when its last word was
// STOPPING, LOST otherwise (killed, or silent beyond the health topic's liveliness lease), so
// that a dead process's last RUNNING sample is never taken for a live one.
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "components/common/dds/endpoints.hpp"
#include "components/common/dds/node.hpp"
#include "components/common/dds/peer_health.hpp"

namespace leanguard {
namespace {

struct Expectation {
  std::string component;
  std::uint32_t pid = 0;  // 0: any instance
  bool running = false;
};

std::vector<Expectation> parse_expectations(const std::string& text) {
  std::vector<Expectation> expected;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    if (item.empty()) continue;
    Expectation e;
    const auto at = item.find('@');
    e.component = item.substr(0, at);
    if (at != std::string::npos)
      e.pid = static_cast<std::uint32_t>(std::stoul(item.substr(at + 1)));
    expected.push_back(e);
  }
  return expected;
}

using dds::state_name;

void print_refused(const std::string& refusal) {
  std::printf("REFUSED: %s\n", refusal.c_str());
  std::fflush(stdout);
}

void print_gone(const dds::PeerHealth::Gone& gone) {
  const msg::ComponentHealth& h = gone.last;
  if (gone.refused) {  // only the stable prefix is ours to read
    std::printf("%-16s instance %-7u REFUSED   gone after %.1f s of silence\n",
                h.component_name().c_str(), h.instance_id(), gone.silent_s);
    std::fflush(stdout);
    return;
  }
  std::printf("%-16s pid %-7u %-9s silent for %.1f s; last state %s\n", h.component_name().c_str(),
              h.pid(), gone.lost ? "LOST" : "ENDED", gone.silent_s, state_name(h.state()));
  std::fflush(stdout);
}

void print(const msg::ComponentHealth& h) {
  std::printf(
      "%-16s pid %-7u %-9s up %7.1f s  vehicles %u  in %llu  out %llu  dropped %llu  deadline "
      "misses %llu  latency p50/p99/max %.0f/%.0f/%.0f us%s%s\n",
      h.component_name().c_str(), h.pid(), state_name(h.state()), h.uptime_s(), h.vehicles(),
      static_cast<unsigned long long>(h.samples_in()),
      static_cast<unsigned long long>(h.samples_out()),
      static_cast<unsigned long long>(h.samples_dropped()),
      static_cast<unsigned long long>(h.deadline_misses()), h.latency_p50_us(), h.latency_p99_us(),
      h.latency_max_us(), h.detail().size() == 0 ? "" : "  | ", h.detail().c_str());
  std::fflush(stdout);
}

int run(int argc, char** argv) {
  std::string expect_text;
  double timeout_s = 10.0;
  bool follow = false;
  dds::NodeSpec spec{"health_monitor", "LeanGuard health monitor: shows every process's health"};
  spec.add_options = [&](CLI::App& app) {
    app.add_option("--expect", expect_text,
                   "comma-separated components (name or name@pid) that must reach RUNNING");
    app.add_option("--timeout", timeout_s, "seconds to wait for --expect")
        ->check(CLI::Range(0.1, 3600.0));
    app.add_flag("--follow", follow, "print every health sample until stopped");
  };
  return dds::run_node(argc, argv, spec, [&](dds::NodeContext& node) {
    auto expected = parse_expectations(expect_text);
    dds::PeerHealth peers(node.participant, &node.counters, "health_monitor",
                          [&] { node.loop.wake_now(); });
    const bool printing = follow || expect_text.empty();
    const auto start = std::chrono::steady_clock::now();
    const auto all_running = [&] {
      for (const auto& e : expected) {
        if (!e.running) return false;
      }
      return true;
    };
    node.loop.on_condition(peers.reader().data_condition(), [&] {
      peers.take(
          [&](const msg::ComponentHealth& h) {
            if (printing) print(h);
            for (auto& e : expected) {
              if (e.running || e.component != h.component_name() ||
                  (e.pid != 0 && e.pid != h.pid()))
                continue;
              if (h.state() == msg::HEALTH_RUNNING || h.state() == msg::HEALTH_DEGRADED) {
                e.running = true;
                if (!follow) print(h);
              }
            }
          },
          [&](const msg::ComponentHealth&, const std::string& refusal) { print_refused(refusal); });
      if (!expected.empty() && !follow && all_running()) node.loop.request_stop();
    });
    // Woken by health samples, a writer that went, and --expect's timeout.
    const std::int64_t timeout_ns =
        dds::monotonic_ns() + static_cast<std::int64_t>(timeout_s * 1e9);
    node.loop.on_wake([&] {
      for (const auto& gone : peers.take_gone()) {
        if (printing) print_gone(gone);
      }
      if (follow || expected.empty()) return dds::EventLoop::kNothingDue;
      if (dds::monotonic_ns() > timeout_ns) node.loop.request_stop();
      return timeout_ns + 1;
    });
    node.counters.set_state(health::ProcessState::kRunning);
    node.loop.run();
    if (expected.empty() || follow) return 0;
    const double waited_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (all_running()) {
      std::printf("health_monitor: all %zu expected components RUNNING after %.2f s\n",
                  expected.size(), waited_s);
      std::fflush(stdout);  // seen even if the shutdown that follows fails
      return 0;
    }
    for (const auto& e : expected) {
      if (!e.running) {
        std::fprintf(stderr, "health_monitor: %s%s not RUNNING after %.1f s\n", e.component.c_str(),
                     e.pid ? ("@" + std::to_string(e.pid)).c_str() : "", timeout_s);
      }
    }
    return 1;
  });
}

}  // namespace
}  // namespace leanguard

int main(int argc, char** argv) {
  return leanguard::run(argc, argv);
}
