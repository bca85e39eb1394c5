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
#include <unordered_map>

#include "components/road/horizon.hpp"
#include "components/road/map_matcher.hpp"
#include "components/road/road.hpp"

namespace leanguard::road_map {

// The fields of a VehicleState the map needs, and those that are checked for plausibility.
struct StateSample {
  std::uint32_t vehicle_id = 0;
  std::uint64_t seq = 0;  // the state's own sequence number, echoed in every answer
  double sim_time_s = 0.0;
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
  double speed_mps = 0.0;
  double lateral_speed_mps = 0.0;
  double yaw_rate_radps = 0.0;
  double ax_mps2 = 0.0;
  double ay_mps2 = 0.0;
  double roll_rad = 0.0;
  double roll_rate_radps = 0.0;
  double chest_lean_rad = 0.0;
  double chest_lean_rate_radps = 0.0;
  double steer_rad = 0.0;
};

// Magnitudes no powered two-wheeler reaches: a state beyond them comes from a broken
// estimator or a corrupted sample and is dropped, never matched.
struct ValidationLimits {
  double max_abs_position_m = 1.0e7;  // map frame coordinates (10 000 km)
  double max_abs_yaw_rad = 1.0e4;     // estimators may unwrap yaw; this is > 1500 turns
  double max_abs_speed_mps = 150.0;   // 540 km/h
  double max_abs_lateral_speed_mps = 50.0;
  double max_abs_yaw_rate_radps = 20.0;
  double max_abs_accel_mps2 = 100.0;  // ~10 g, beyond any tyre force
  double max_abs_roll_rad = 3.141592653589793;
  double max_abs_roll_rate_radps = 50.0;
  double max_abs_chest_lean_rad = 3.141592653589793;
  double max_abs_chest_lean_rate_radps = 50.0;
  double max_abs_steer_rad = 1.5707963267948966;
};

enum class DropReason {
  kNone,
  kNonFinite,        // NaN or infinity in a field
  kOutOfRange,       // a physically impossible magnitude
  kTooManyVehicles,  // a new vehicle beyond max_vehicles (bounded memory)
};

const char* to_string(DropReason reason);

// Checks one state; returns the first offending field's name, or nullptr when it is valid.
const char* find_invalid_field(const StateSample& state, const ValidationLimits& limits,
                               DropReason* reason = nullptr);

struct CoreConfig {
  road::HorizonConfig horizon;  // ds, length and the wire bound (max_samples)
  road::MatchConfig match;
  ValidationLimits limits;
  std::size_t max_vehicles = 1024;  // the QoS profiles' max_instances
};

// The answer to one state (the RoadPosition message's content). Off the map every numeric
// field is zero: a consumer must never mistake a guess for the map.
struct PositionResult {
  std::uint32_t vehicle_id = 0;
  std::uint64_t seq = 0;
  double sim_time_s = 0.0;
  bool on_map = false;
  road::OffMapReason off_map_reason = road::OffMapReason::kNone;
  double s_m = 0.0;
  double lateral_offset_m = 0.0;
  double heading_error_rad = 0.0;
  double curvature_1pm = 0.0;  // of the driving lane, as in the horizon
  double dcurvature_ds_1pm2 = 0.0;
  double bank_rad = 0.0;
  double grade_rad = 0.0;
  double mu_x = 0.0;
  double mu_y = 0.0;
  double speed_limit_mps = 0.0;
  double width_m = 0.0;
  std::uint64_t horizon_seq = 0;  // newest horizon of this vehicle (0: none yet)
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

  StepResult process(const StateSample& state);

  std::size_t vehicle_count() const { return vehicles_.size(); }
  // Stops tracking a vehicle (its instance was disposed); its horizon count restarts.
  void forget(std::uint32_t vehicle_id) { vehicles_.erase(vehicle_id); }
  const road::Road& road() const { return *road_; }
  const CoreConfig& config() const { return config_; }

 private:
  struct VehicleTrack {
    explicit VehicleTrack(road::MapMatcher m) : matcher(std::move(m)) {}
    road::MapMatcher matcher;
    std::uint64_t horizon_seq = 0;  // 0: no horizon sent yet
    double horizon_begin_m = 0.0;
    double horizon_end_m = 0.0;
    bool horizon_reaches_end = false;
  };

  bool horizon_due(const VehicleTrack& track, double s_m, double speed_mps) const;

  std::shared_ptr<const road::Road> road_;
  CoreConfig config_;
  std::unordered_map<std::uint32_t, VehicleTrack> vehicles_;
};

}  // namespace leanguard::road_map
