#include "components/common/config/vehicle_slice.hpp"

#include <algorithm>
#include <charconv>

namespace leanguard::config {
namespace {

constexpr std::size_t kMaxRanges = 1024;

std::optional<std::uint32_t> id_of(std::string_view text) {
  std::uint32_t value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

}  // namespace

std::optional<VehicleSlice> VehicleSlice::parse(std::string_view text, std::string& error) {
  VehicleSlice slice;
  if (text.empty() || text == "all") return slice;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string_view part = text.substr(start, comma - start);
    const std::size_t dash = part.find('-');
    const auto lo = id_of(part.substr(0, dash));
    const auto hi = dash == std::string_view::npos ? lo : id_of(part.substr(dash + 1));
    if (!lo || !hi) {
      error = "'" + std::string(part) +
              "' is neither a vehicle id nor a range of them (0-4294967295, like 1-100)";
      return std::nullopt;
    }
    if (*hi < *lo) {
      error = "range '" + std::string(part) + "' ends below its start";
      return std::nullopt;
    }
    if (!slice.ranges_.empty() && *lo <= slice.ranges_.back().second) {
      error = "'" + std::string(part) +
              "' does not come after the ids before it (ascending, "
              "not overlapping)";
      return std::nullopt;
    }
    if (slice.ranges_.size() == kMaxRanges) {
      error = "more than " + std::to_string(kMaxRanges) + " ranges";
      return std::nullopt;
    }
    slice.ranges_.emplace_back(*lo, *hi);
    start = comma + 1;
  }
  return slice;
}

bool VehicleSlice::contains(std::uint32_t vehicle_id) const {
  if (ranges_.empty()) return true;
  const auto it =
      std::upper_bound(ranges_.begin(), ranges_.end(), vehicle_id,
                       [](std::uint32_t id, const std::pair<std::uint32_t, std::uint32_t>& r) {
                         return id < r.first;
                       });
  return it != ranges_.begin() && vehicle_id <= std::prev(it)->second;
}

VehicleSlice VehicleSlice::of(std::vector<std::uint32_t> ids) {
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  VehicleSlice slice;
  for (const std::uint32_t id : ids) {
    if (!slice.ranges_.empty() && slice.ranges_.back().second + 1 == id) {
      slice.ranges_.back().second = id;
    } else {
      slice.ranges_.emplace_back(id, id);
    }
  }
  return slice;
}

std::string VehicleSlice::text() const {
  if (ranges_.empty()) return "all";
  std::string out;
  for (const auto& [lo, hi] : ranges_) {
    if (!out.empty()) out += ",";
    out += std::to_string(lo);
    if (hi != lo) out += "-" + std::to_string(hi);
  }
  return out;
}

}  // namespace leanguard::config
