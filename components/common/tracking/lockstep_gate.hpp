#pragma once
// Lockstep's hand-shake (docs/system.md, "Timing modes"): a state source publishes the states of
// step k, then waits until the RiderWarning answering each of them (same vehicle, same seq) has
// come, and only then moves on to step k + 1. This is the bookkeeping of which vehicles still owe
// their answer; the plant (harness/plant/plant_runner.hpp), the batch runner's in-process
// pipeline and the replay tool (components/tools/replay_main.cpp) all pace on it.

#include <cstdint>
#include <map>
#include <string>

namespace leanguard::tracking {

class LockstepGate {
 public:
  void expect(std::uint32_t vehicle_id, std::uint64_t seq) { pending_[vehicle_id] = seq; }
  // True when a warning of `vehicle_id` for `seq` answers a pending state; it is then settled.
  // Anything else (a heartbeat repeating an older decision, another vehicle) leaves it pending.
  bool settle(std::uint32_t vehicle_id, std::uint64_t seq);
  bool open() const { return pending_.empty(); }
  // "vehicle 1 seq 42, vehicle 2 seq 42" for the timeout message.
  std::string describe_pending() const;

 private:
  std::map<std::uint32_t, std::uint64_t> pending_;
};

}  // namespace leanguard::tracking
