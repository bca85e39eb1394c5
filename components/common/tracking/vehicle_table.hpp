#pragma once
// A node's per-vehicle tracks, bounded (docs/system.md, "Vehicle tables"): at most
// max_vehicles of them, a track idle for longer than idle_expiry_s is forgotten, and a newcomer
// to a full table takes the place of the least recently used track, never the other way
// round, so that no flood of vehicle ids can keep a real vehicle out. road_map,
// risk_estimator and warning_arbiter keep their tracks in one each.
//
// Nothing here reads a clock: the caller passes CLOCK_MONOTONIC (or nothing, 0, where tracks
// never expire: the in-process batch). Least recently used is counted in uses, not time, so
// that eviction does not depend on the clock either.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <unordered_map>
#include <utility>

#include "components/common/tracking/vehicle_table_config.hpp"

namespace leanguard::tracking {

template <class Track>
class VehicleTable {
 public:
  // Throws std::invalid_argument for a configuration outside its bounds.
  explicit VehicleTable(VehicleTableConfig config = {}) : config_(config) { validate(config_); }

  struct Admission {
    Track* track = nullptr;
    bool admitted = false;                 // the vehicle is new to the table
    std::optional<std::uint32_t> evicted;  // the vehicle whose track made room for it
  };

  // The vehicle's track, marked used at now_ns; a new vehicle gets make() (a full table evicts
  // its least recently used track first: `on_evicted(id, track)` sees it before it goes).
  template <class Make, class OnEvicted>
  Admission use(std::uint32_t vehicle_id, std::int64_t now_ns, Make&& make,
                OnEvicted&& on_evicted) {
    Admission a;
    auto it = entries_.find(vehicle_id);
    if (it == entries_.end()) {
      if (entries_.size() >= config_.max_vehicles) {
        auto oldest = entries_.begin();
        for (auto e = entries_.begin(); e != entries_.end(); ++e) {
          if (e->second.last_use < oldest->second.last_use) oldest = e;
        }
        a.evicted = oldest->first;
        on_evicted(oldest->first, oldest->second.track);
        entries_.erase(oldest);
        ++evictions_;
      }
      it = entries_.emplace(vehicle_id, Entry{make(), 0, 0}).first;
      a.admitted = true;
    }
    it->second.last_use = ++uses_;
    it->second.last_seen_ns = now_ns;
    a.track = &it->second.track;
    return a;
  }
  template <class Make>
  Admission use(std::uint32_t vehicle_id, std::int64_t now_ns, Make&& make) {
    return use(vehicle_id, now_ns, std::forward<Make>(make), [](std::uint32_t, Track&) {});
  }

  Track* find(std::uint32_t vehicle_id) {
    auto it = entries_.find(vehicle_id);
    return it == entries_.end() ? nullptr : &it->second.track;
  }
  const Track* find(std::uint32_t vehicle_id) const {
    auto it = entries_.find(vehicle_id);
    return it == entries_.end() ? nullptr : &it->second.track;
  }

  // Forgets every track not used for longer than idle_expiry_s before now_ns; `on_expired(id,
  // track)` sees each before it goes. Returns how many went.
  template <class OnExpired>
  std::size_t expire_idle(std::int64_t now_ns, OnExpired&& on_expired) {
    const double idle_ns = config_.idle_expiry_s * 1e9;
    std::size_t expired = 0;
    for (auto it = entries_.begin(); it != entries_.end();) {
      if (static_cast<double>(now_ns - it->second.last_seen_ns) > idle_ns) {
        on_expired(it->first, it->second.track);
        it = entries_.erase(it);
        ++expired;
      } else {
        ++it;
      }
    }
    expirations_ += expired;
    return expired;
  }
  std::size_t expire_idle(std::int64_t now_ns) {
    return expire_idle(now_ns, [](std::uint32_t, Track&) {});
  }

  // The instant (the callers' clock) from which expire_idle forgets the track idle longest;
  // kNever for an empty table.
  static constexpr std::int64_t kNever = std::numeric_limits<std::int64_t>::max();
  std::int64_t next_expiry_ns() const {
    if (entries_.empty()) return kNever;
    std::int64_t oldest_ns = kNever;
    for (const auto& [id, entry] : entries_) oldest_ns = std::min(oldest_ns, entry.last_seen_ns);
    return expiry_ns(oldest_ns);
  }
  // The instant from which expire_idle forgets a track last used at used_ns: the first whole
  // nanosecond more than idle_expiry_s later.
  std::int64_t expiry_ns(std::int64_t used_ns) const {
    return used_ns + static_cast<std::int64_t>(std::floor(config_.idle_expiry_s * 1e9)) + 1;
  }

  // Calls visit(id, track) for every track, in no particular order.
  template <class Visit>
  void for_each(Visit&& visit) const {
    for (const auto& [id, entry] : entries_) visit(id, entry.track);
  }

  void erase(std::uint32_t vehicle_id) { entries_.erase(vehicle_id); }
  std::size_t size() const { return entries_.size(); }
  std::uint64_t evictions() const { return evictions_; }
  std::uint64_t expirations() const { return expirations_; }
  const VehicleTableConfig& config() const { return config_; }

 private:
  struct Entry {
    Track track;
    std::uint64_t last_use = 0;
    std::int64_t last_seen_ns = 0;
  };

  VehicleTableConfig config_;
  std::unordered_map<std::uint32_t, Entry> entries_;
  std::uint64_t uses_ = 0;
  std::uint64_t evictions_ = 0;
  std::uint64_t expirations_ = 0;
};

}  // namespace leanguard::tracking
