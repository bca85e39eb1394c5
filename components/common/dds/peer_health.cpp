#include "components/common/dds/peer_health.hpp"

#include <utility>

#include "components/common/dds/contract.hpp"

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

PeerHealth::PeerHealth(Participant& participant, health::HealthCounters* counters,
                       std::string this_process, std::function<void()> on_gone)
    : reader_(participant, counters), this_process_(std::move(this_process)) {
  reader_.watch_writer_liveliness(std::move(on_gone));
}

void PeerHealth::take(const OnSample& on_sample, const OnRefused& on_refused) {
  reader_.take_each([&](const msg::ComponentHealth& h, const auto& info) {
    Heard& heard = heard_[info.publication_handle];
    const bool known_refused = heard.refused;
    heard = {h, std::chrono::steady_clock::now(), false};
    if (const auto refusal = contract_refusal(h, this_process_)) {
      heard.refused = true;
      if (!known_refused && on_refused) on_refused(h, *refusal);
      return;
    }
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
    g.refused = it->second.refused;
    g.lost = !g.refused && g.last.state() != msg::HEALTH_STOPPING;
    gone.push_back(std::move(g));
    heard_.erase(it);
  }
  return gone;
}

bool PeerHealth::serving(const std::string& component, std::uint32_t other_than_pid) const {
  for (const auto& [writer, heard] : heard_) {
    const msg::ComponentHealth& h = heard.health;
    if (heard.refused) continue;
    if (h.component_name().to_string() == component && h.pid() != other_than_pid &&
        h.state() != msg::HEALTH_STOPPING)
      return true;
  }
  return false;
}

}  // namespace leanguard::dds
