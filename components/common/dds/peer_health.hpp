#pragma once
// The other LeanGuard processes on the domain, as the health topic tells of them: the last
// sample heard from each health writer (one per process), and a verdict once a writer goes
// (its liveliness lost, or unmatched while alive): ENDED when its last word was STOPPING, LOST
// otherwise (killed, hung, or cut off beyond the topic's liveliness lease). health_monitor
// prints these; warning_arbiter's supervision reports a lost pipeline process in its own health.

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "components/common/dds/endpoints.hpp"
#include "leanguard_idl/ComponentHealth.h"

namespace leanguard::dds {

class PeerHealth {
 public:
  struct Gone {
    msg::ComponentHealth last;  // the last sample heard from the writer
    double silent_s = 0.0;      // since that sample
    bool lost = false;          // false: ENDED (its last state was STOPPING)
  };

  explicit PeerHealth(Participant& participant, health::HealthCounters* counters = nullptr);

  Reader<msg::ComponentHealth>& reader() { return reader_; }
  // Takes every new sample, remembering it as its writer's last, and hands each to on_sample.
  void take(const std::function<void(const msg::ComponentHealth&)>& on_sample);
  // The writers gone since the last call, each once; writers never heard from are left out.
  std::vector<Gone> take_gone();
  // Whether a writer heard and not gone is of `component`, from a process other than `pid`.
  bool serving(const std::string& component, std::uint32_t other_than_pid) const;

 private:
  struct Heard {
    msg::ComponentHealth health;
    std::chrono::steady_clock::time_point at;
  };
  Reader<msg::ComponentHealth> reader_;
  std::map<eprosima::fastdds::dds::InstanceHandle_t, Heard> heard_;  // by writer
};

const char* state_name(msg::HealthState state);

}  // namespace leanguard::dds
