#pragma once
// The wire contract this build speaks (docs/system.md, "The wire contract"), and what a process
// does about a peer that speaks another. The version and the hashes have one home, the IDL:
// cmake/LeanGuardContract.cmake computes them from idl/*.idl into leanguard_idl/contract.h.
// Each process announces its contract in its ComponentHealth (contract_version, contract_hash,
// the stable prefix of that type); every process reads the health topic and refuses a peer
// whose contract differs, once per peer, by name, and is DEGRADED while such a peer is on the
// bus. DDS itself keeps the peer's samples away: each type's DDS name carries the type's hash,
// so an altered type never matches ours (topics.hpp).

#include <cstdint>
#include <mutex>
#include <optional>
#include <set>
#include <string>

#include "components/common/dds/peer_health.hpp"
#include "components/common/health/health_counters.hpp"
#include "leanguard_idl/Common.h"
#include "leanguard_idl/contract.h"

namespace leanguard::dds {

struct Contract {
  std::uint32_t version = 0;
  std::uint64_t hash = 0;
  bool operator==(const Contract&) const = default;
};

inline constexpr Contract kContract{LEANGUARD_CONTRACT_VERSION, LEANGUARD_CONTRACT_HASH};
static_assert(LEANGUARD_CONTRACT_VERSION == msg::CONTRACT_VERSION,
              "the contract header is not from this IDL");

// "v1 hash 0123456789abcdef"
std::string to_string(const Contract& contract);
// The contract a peer announces in its health.
Contract contract_of(const msg::ComponentHealth& health);
// Empty when `peer` speaks `ours`; otherwise the refusal, naming the peer by the stable prefix
// only (its other members may be shifted): "road_map (instance 4242) speaks contract v1 hash
// ..., this process (risk_estimator) v1 hash ...: refused".
std::optional<std::string> contract_refusal(const msg::ComponentHealth& peer,
                                            const std::string& this_process,
                                            const Contract& ours = kContract);

// Every node's watch over its peers' contracts (run_node starts it): a reader of the health
// topic of its own (not counted in the node's samples_in), run from Fast DDS's listener
// threads, so that it works in a node whose main thread never runs the event loop (a tool
// that only writes) as in one that does. A peer with another contract is logged once
// (spdlog error) and is a DEGRADED cause ("contract mismatch") of the node until its health
// writer is gone.
class ContractWatch {
 public:
  ContractWatch(Participant& participant, health::HealthCounters& counters,
                std::string this_process);
  ContractWatch(const ContractWatch&) = delete;
  ContractWatch& operator=(const ContractWatch&) = delete;

  // Peers refused so far (each once). Thread-safe.
  std::uint64_t refused() const;

 private:
  void take();       // new health samples
  void take_gone();  // writers gone
  void update_cause();

  mutable std::mutex mutex_;  // the listener threads' calls; guards what follows and peers_
  health::HealthCounters& counters_;
  std::string this_process_;
  std::set<std::string> refused_now_;  // the refused peers still on the bus, short
  std::uint64_t refused_total_ = 0;
  PeerHealth peers_;  // last: its listener may call in as soon as it exists
};

}  // namespace leanguard::dds
