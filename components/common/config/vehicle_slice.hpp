#pragma once
// A set of vehicle ids, written as ascending ranges and single ids: "1-100,200,300-399". A
// sharded process serves the vehicles of its slice (docs/system.md, "Sharding by vehicle");
// the empty text is every vehicle.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace leanguard::config {

class VehicleSlice {
 public:
  // Every vehicle.
  VehicleSlice() = default;

  // "1-100,200": ranges and ids in ascending order, not overlapping, each within 0-4294967295.
  // Nothing (and `error` says why, naming the part) for anything else.
  static std::optional<VehicleSlice> parse(std::string_view text, std::string& error);
  // The slice of exactly these ids (any order, repeats allowed), runs of consecutive ids as
  // ranges; every vehicle for none.
  static VehicleSlice of(std::vector<std::uint32_t> ids);

  bool all() const { return ranges_.empty(); }
  bool contains(std::uint32_t vehicle_id) const;
  // The canonical text ("1-100,200"; "all" for every vehicle).
  std::string text() const;
  const std::vector<std::pair<std::uint32_t, std::uint32_t>>& ranges() const { return ranges_; }

 private:
  std::vector<std::pair<std::uint32_t, std::uint32_t>> ranges_;  // closed, ascending, disjoint
};

}  // namespace leanguard::config
