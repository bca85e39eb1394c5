#pragma once
// The other LeanGuard processes on the domain, as the health topic tells of them: the last
// sample heard from each health writer (one per process), and a verdict once a writer goes
// (its liveliness lost, or unmatched while alive): ENDED when its last word was STOPPING, LOST
// otherwise (killed, hung, or cut off beyond the topic's liveliness lease). health_monitor
// prints these; warning_arbiter's supervision reports a lost pipeline process in its own health.
// A sample whose contract (contract.hpp) is not this build's is refused: never remembered as
// its writer's, never handed to on_sample (its members past the stable prefix may be shifted),
// only to on_refused, once per writer.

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
    bool refused = false;       // its contract was not ours: only `last`'s stable prefix holds
  };
  using OnSample = std::function<void(const msg::ComponentHealth&)>;
  // The sample and the refusal's text (contract_refusal), once per writer.
  using OnRefused = std::function<void(const msg::ComponentHealth&, const std::string&)>;

  // `this_process`: the reader's own component name, for the refusals' text. `on_gone`: called
  // in Fast DDS's thread when a writer goes (Reader::watch_writer_liveliness).
  explicit PeerHealth(Participant& participant, health::HealthCounters* counters = nullptr,
                      std::string this_process = "", std::function<void()> on_gone = {});

  Reader<msg::ComponentHealth>& reader() { return reader_; }
  // Takes every new sample, remembering it as its writer's last, and hands each to on_sample;
  // a refused one goes to on_refused instead, the first of its writer only.
  void take(const OnSample& on_sample, const OnRefused& on_refused = {});
  // The writers gone since the last call, each once (refused ones too, marked so); writers
  // never heard from are left out.
  std::vector<Gone> take_gone();
  // Whether a writer heard and not gone is of `component`, from a process other than `pid`.
  bool serving(const std::string& component, std::uint32_t other_than_pid) const;

 private:
  struct Heard {
    msg::ComponentHealth health;
    std::chrono::steady_clock::time_point at;
    bool refused = false;
  };
  Reader<msg::ComponentHealth> reader_;
  std::string this_process_;
  std::map<eprosima::fastdds::dds::InstanceHandle_t, Heard> heard_;  // by writer
};

const char* state_name(msg::HealthState state);

}  // namespace leanguard::dds
