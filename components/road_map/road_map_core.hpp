#pragma once
// The road_map node's logic without DDS: validates each vehicle state, map-matches it with one
// MapMatcher per vehicle, answers it with a position (road quantities at the matched s) and,
// when the vehicle has used up half of its last horizon, with a new horizon on the absolute s
// grid. Plain value types in and out, so the node main, the unit tests and the batch runner
// all drive the same code; the main converts to and from the wire types.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>

#include "components/common/tracking/source_freshness.hpp"
#include "components/common/tracking/vehicle_table.hpp"
#include "components/fields/road_position.hpp"
#include "components/fields/vehicle_state.hpp"
#include "components/road/horizon.hpp"
#include "components/road/map_matcher.hpp"
#include "components/road/road.hpp"

namespace leanguard::road_map {

// A VehicleState as the core takes it (components/fields): every field is checked, the map reads
// the position and yaw.
using StateSample = fields::VehicleState;

enum class DropReason {
  kNone,
  kNonFinite,       // NaN or infinity in a field
  kOutOfRange,      // a physically impossible magnitude
  kStaleSeq,        // the vehicle's newest seq again, or an older one (tracking::Freshness)
  kImplausibleSeq,  // a seq jump beyond the bound within one writer incarnation
};

const char* to_string(DropReason reason);

// Checks one state against its field table (components/fields/vehicle_state.hpp, the bounds of
// fields::ValidationLimits: magnitudes no powered two-wheeler reaches); returns the first
// offending field's name, or nullptr when it is valid.
const char* find_invalid_field(const StateSample& state, DropReason* reason = nullptr);

struct CoreConfig {
  road::HorizonConfig horizon;  // ds, length and the wire bound (max_samples)
  road::MatchConfig match;
  tracking::VehicleTableConfig vehicles;  // capacity and idle expiry
};

// The answer to one state: the RoadPosition message's content (the field table's struct, zero
// road fields off the map: a consumer must never mistake a guess for the map), and why it is
// off the map.
struct PositionResult : fields::RoadPosition {
  road::OffMapReason off_map_reason = road::OffMapReason::kNone;
  bool on_map() const { return status == fields::MatchStatus::kOnMap; }
};

struct HorizonResult {
  std::uint32_t vehicle_id = 0;
  std::uint64_t seq = 0;  // the state that triggered it
  double sim_time_s = 0.0;
  std::uint64_t horizon_seq = 0;  // 1, 2, ... per vehicle
  double road_length_m = 0.0;
  road::Horizon horizon;
};

struct StepResult {
  DropReason dropped = DropReason::kNone;  // != kNone: nothing to publish for this state
  const char* invalid_field = nullptr;     // the field that made it invalid
  PositionResult position;
  std::optional<HorizonResult> horizon;  // publish before the position that names it

  bool accepted() const { return dropped == DropReason::kNone; }
};

class RoadMapCore {
 public:
  // Throws std::invalid_argument for a null road or an invalid horizon/match configuration.
  RoadMapCore(std::shared_ptr<const road::Road> road, CoreConfig config = {});

  // One state taken at now_ns (CLOCK_MONOTONIC; only expire_idle compares it). A state is
  // answered when it is fresh for its vehicle (tracking::SourceFreshness); a new writer
  // incarnation restarts the vehicle's map matching and sends it a horizon of its own.
  StepResult process(const StateSample& state, std::int64_t now_ns = 0);

  // Forgets the vehicles whose last state is older than the idle expiry; returns how many.
  std::size_t expire_idle(std::int64_t now_ns) { return vehicles_.expire_idle(now_ns); }
  // When expire_idle next forgets a vehicle, if no input comes first (kNever: none tracked);
  // and when it would forget one whose last state came at now_ns. The node sleeps until it.
  std::int64_t next_expiry_ns() const { return vehicles_.next_expiry_ns(); }
  std::int64_t expiry_after_input_ns(std::int64_t now_ns) const {
    return vehicles_.expiry_ns(now_ns);
  }

  std::size_t vehicle_count() const { return vehicles_.size(); }
  // Vehicles forgotten to make room for a newcomer, and for being idle.
  std::uint64_t evictions() const { return vehicles_.evictions(); }
  std::uint64_t expirations() const { return vehicles_.expirations(); }
  // Stops tracking a vehicle (its instance was disposed); its horizon count restarts.
  void forget(std::uint32_t vehicle_id) { vehicles_.erase(vehicle_id); }
  const road::Road& road() const { return *road_; }
  const CoreConfig& config() const { return config_; }

 private:
  struct VehicleTrack {
    explicit VehicleTrack(road::MapMatcher m) : matcher(std::move(m)) {}
    road::MapMatcher matcher;
    tracking::SourceFreshness freshness;
    bool horizon_owed = true;       // none sent yet in the writer's present incarnation
    std::uint64_t horizon_seq = 0;  // 0: no horizon sent yet
    double horizon_begin_m = 0.0;
    double horizon_end_m = 0.0;
    bool horizon_reaches_end = false;
  };

  bool horizon_due(const VehicleTrack& track, double s_m, double speed_mps) const;

  std::shared_ptr<const road::Road> road_;
  CoreConfig config_;
  tracking::VehicleTable<VehicleTrack> vehicles_;
};

}  // namespace leanguard::road_map
