#include "components/common/dds/peer_health.hpp"

#include <utility>

namespace leanguard::dds {

const char* state_name(msg::HealthState state) {
  switch (state) {
    case msg::HEALTH_STARTING:
      return "STARTING";
    case msg::HEALTH_RUNNING:
      return "RUNNING";
    case msg::HEALTH_DEGRADED:
      return "DEGRADED";
    case msg::HEALTH_STOPPING:
      return "STOPPING";
  }
  return "?";
}

PeerHealth::PeerHealth(Participant& participant, health::HealthCounters* counters)
    : reader_(participant, counters) {
  reader_.watch_writer_liveliness();
}

void PeerHealth::take(const std::function<void(const msg::ComponentHealth&)>& on_sample) {
  reader_.take_each([&](const msg::ComponentHealth& h, const auto& info) {
    heard_[info.publication_handle] = {h, std::chrono::steady_clock::now()};
    if (on_sample) on_sample(h);
  });
}

std::vector<PeerHealth::Gone> PeerHealth::take_gone() {
  std::vector<Gone> gone;
  for (const auto& writer : reader_.take_gone_writers()) {
    const auto it = heard_.find(writer);
    if (it == heard_.end()) continue;  // never heard from, or already reported
    Gone g;
    g.last = it->second.health;
    g.silent_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - it->second.at).count();
    g.lost = g.last.state() != msg::HEALTH_STOPPING;
    gone.push_back(std::move(g));
    heard_.erase(it);
  }
  return gone;
}

bool PeerHealth::serving(const std::string& component, std::uint32_t other_than_pid) const {
  for (const auto& [writer, heard] : heard_) {
    const msg::ComponentHealth& h = heard.health;
    if (h.component_name().to_string() == component && h.pid() != other_than_pid &&
        h.state() != msg::HEALTH_STOPPING)
      return true;
  }
  return false;
}

}  // namespace leanguard::dds
