#include "components/common/tracking/lockstep_gate.hpp"

namespace leanguard::tracking {

bool LockstepGate::settle(std::uint32_t vehicle_id, std::uint64_t seq) {
  const auto it = pending_.find(vehicle_id);
  if (it == pending_.end() || it->second != seq) return false;
  pending_.erase(it);
  return true;
}

std::string LockstepGate::describe_pending() const {
  // A fleet's whole list would be a line of thousands of entries: the first few, then a count.
  constexpr std::size_t kNamed = 8;
  std::string out;
  std::size_t named = 0;
  for (const auto& [vehicle, seq] : pending_) {
    if (named == kNamed) {
      out += " and " + std::to_string(pending_.size() - kNamed) + " more";
      break;
    }
    if (!out.empty()) out += ", ";
    out += "vehicle " + std::to_string(vehicle) + " seq " + std::to_string(seq);
    ++named;
  }
  return out;
}

}  // namespace leanguard::tracking
