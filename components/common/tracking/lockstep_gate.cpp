#include "components/common/tracking/lockstep_gate.hpp"

namespace leanguard::tracking {

bool LockstepGate::settle(std::uint32_t vehicle_id, std::uint64_t seq) {
  const auto it = pending_.find(vehicle_id);
  if (it == pending_.end() || it->second != seq) return false;
  pending_.erase(it);
  return true;
}

std::string LockstepGate::describe_pending() const {
  std::string out;
  for (const auto& [vehicle, seq] : pending_) {
    if (!out.empty()) out += ", ";
    out += "vehicle " + std::to_string(vehicle) + " seq " + std::to_string(seq);
  }
  return out;
}

}  // namespace leanguard::tracking
