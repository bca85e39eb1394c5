#pragma once
// The risk_estimator node's logic without DDS (docs/model.md sections 7-8 per vehicle and state
// sample): validates VehicleState, RoadPosition and RoadHorizon values, joins state and position
// by sequence number (either may come first), picks the horizon the position names and calls
// the risk library. Plain value types in and out, so that the node main, the unit tests and the
// batch runner all drive the same code and a lockstep run through the processes gives the same
// bits as the batch run (issue 6 item 6).
//
// Determinism: an assessment depends only on (state k, position k, the horizon whose
// horizon_seq position k names), never on the order in which the three topics were taken.
// A joined pair whose horizon has not arrived yet waits for it (road_map writes the horizon
// before the position, but DDS does not order samples across topics).

#include <array>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <unordered_map>
#include <vector>

#include "components/risk/risk.hpp"

namespace leanguard::risk_estimator {

// A Common.idl Stamp as values.
struct Stamp {
  double sim_time_s = 0.0;
  std::int64_t monotonic_ns = 0;
  std::int64_t realtime_ns = 0;
};

// The VehicleState fields the risk model reads, and the state's provenance.
struct StateSample {
  std::uint32_t vehicle_id = 0;
  std::uint64_t seq = 0;
  // Copied unchanged into the assessment's header.source_stamp: the state's publish stamp
  // with the state's own simulation time.
  Stamp source_stamp;
  double speed_mps = 0.0;
  double ax_mps2 = 0.0;
  double roll_rad = 0.0;
  double chest_lean_rad = 0.0;
  double chest_lean_rate_radps = 0.0;
  // Read only for plausibility (a corrupt sample is dropped as a whole).
  double lateral_speed_mps = 0.0;
  double yaw_rate_radps = 0.0;
  double ay_mps2 = 0.0;
  double roll_rate_radps = 0.0;
};

enum class MatchStatus { kOnMap, kOffMap, kNotInitialized };

// The RoadPosition fields the risk model reads (the map's quantities at the matched s).
struct PositionSample {
  std::uint32_t vehicle_id = 0;
  std::uint64_t seq = 0;  // the VehicleState matched
  MatchStatus status = MatchStatus::kOnMap;
  double s_m = 0.0;
  double curvature_1pm = 0.0;
  double dcurvature_ds_1pm2 = 0.0;
  double bank_rad = 0.0;
  double mu_x_map = 0.0;
  double mu_y_map = 0.0;
  std::uint64_t horizon_seq = 0;  // the horizon valid at this position (0: none)
};

// One RoadHorizon sample (the fields the risk model reads); its s is
// (first_index + i) * ds_m, computed exactly as road::build_horizon does.
struct HorizonSampleValue {
  double curvature_1pm = 0.0;
  double dcurvature_ds_1pm2 = 0.0;
  double bank_rad = 0.0;
  double mu_x_map = 0.0;
  double mu_y_map = 0.0;
  double speed_limit_mps = 0.0;  // 0: none mapped
};

struct HorizonInput {
  std::uint32_t vehicle_id = 0;
  std::uint64_t horizon_seq = 0;
  std::int64_t first_index = 0;
  double ds_m = 1.0;
  double road_length_m = 0.0;
  std::vector<HorizonSampleValue> samples;
};

enum class Status { kOk, kNoAdmissibleLean, kInvalidInput };
enum class HorizonStatus { kOk, kMissing, kStale, kShort };

const char* to_string(Status status);
const char* to_string(HorizonStatus status);

// The RiskAssessment message's content. Every number is finite: the risk library's unbounded
// answers are reported as the caps below (docs/risk_estimator.md).
struct Assessment {
  std::uint32_t vehicle_id = 0;
  std::uint64_t seq = 0;
  Stamp source_stamp;
  Status status = Status::kInvalidInput;
  HorizonStatus horizon_status = HorizonStatus::kMissing;
  std::uint64_t horizon_seq = 0;  // the horizon used (0: none); not on the wire
  double mu_x_map = 0.0;
  double mu_y_map = 0.0;
  double phi_equ_rad = 0.0;
  double phi_min_rad = 0.0;
  double phi_max_rad = 0.0;
  double util_equ_front = 0.0;
  double util_equ_rear = 0.0;
  double util_now_front = 0.0;
  double util_now_rear = 0.0;
  double margin_rad = 0.0;
  bool exceedance_ahead = false;
  double exceed_distance_m = 0.0;
  double exceed_time_s = 0.0;
  double peak_util = 0.0;
  double peak_distance_m = 0.0;
  double safe_speed_mps = 0.0;
  double required_decel_mps2 = 0.0;
  // Hazard-anchored advice (risk::advise). With hazard_ahead false every hazard field and
  // envelope is 0: no advice, never a sentinel.
  double s_m = 0.0;
  double speed_mps = 0.0;
  double ax_mps2 = 0.0;
  bool hazard_ahead = false;
  double hazard_start_s_m = 0.0;
  double hazard_end_s_m = 0.0;
  double hazard_binding_s_m = 0.0;
  double hazard_safe_speed_mps = 0.0;  // the recommended speed (v_safe capped at the limit)
  double envelope_low_mps = 0.0;
  double envelope_medium_mps = 0.0;
  double envelope_strong_mps = 0.0;
  double hazard_required_decel_mps2 = 0.0;
};

// Every number of an assessment, in declaration order (the one list of them: the final
// finiteness check and the tests' comparisons use it).
inline std::array<double, 27> numbers(const Assessment& a) {
  return {a.mu_x_map,
          a.mu_y_map,
          a.phi_equ_rad,
          a.phi_min_rad,
          a.phi_max_rad,
          a.util_equ_front,
          a.util_equ_rear,
          a.util_now_front,
          a.util_now_rear,
          a.margin_rad,
          a.exceed_distance_m,
          a.exceed_time_s,
          a.peak_util,
          a.peak_distance_m,
          a.safe_speed_mps,
          a.required_decel_mps2,
          a.s_m,
          a.speed_mps,
          a.ax_mps2,
          a.hazard_start_s_m,
          a.hazard_end_s_m,
          a.hazard_binding_s_m,
          a.hazard_safe_speed_mps,
          a.envelope_low_mps,
          a.envelope_medium_mps,
          a.envelope_strong_mps,
          a.hazard_required_decel_mps2};
}

// Caps for the library's infinities (the wire carries no infinity, consumers compare numbers):
// no speed up to the library's search bound reaches the target (a straight) -> that bound;
// a vehicle that never reaches the exceedance (standstill) -> a time beyond any warning;
// a binding point at the vehicle with the vehicle too fast -> a deceleration beyond any brake.
inline constexpr double kUnboundedSafeSpeed_mps = risk::kMaxSafeSpeed_mps;
inline constexpr double kUnreachedTime_s = 1.0e6;
inline constexpr double kUnreachableDeceleration_mps2 = 1.0e3;

// Magnitudes no powered two-wheeler or map produces: a sample beyond them is corrupt and is
// dropped whole. The same bounds as the road_map node's for the state fields, so that a state
// road_map accepts is accepted here. Values within them but outside the risk model's domain
// are assessed and reported as Status::kInvalidInput.
struct ValidationLimits {
  double max_abs_speed_mps = 150.0;
  double max_abs_lateral_speed_mps = 50.0;
  double max_abs_yaw_rate_radps = 20.0;
  double max_abs_accel_mps2 = 100.0;
  double max_abs_roll_rad = 3.141592653589793;
  double max_abs_roll_rate_radps = 50.0;
  double max_abs_chest_lean_rad = 3.141592653589793;
  double max_abs_chest_lean_rate_radps = 50.0;
  double max_abs_s_m = 1.0e8;            // 100 000 km of road
  double max_abs_curvature_1pm = 100.0;  // 1 cm radius
  double max_abs_dcurvature_1pm2 = 1.0e4;
  double max_abs_bank_rad = 1.5707963267948966;
  double max_mu = 10.0;  // >= 0; 0 is what an off-map answer carries
  double max_ds_m = 100.0;
  std::size_t max_horizon_samples = 1024;  // the IDL bound
};

struct CoreConfig {
  // The vehicle of every vehicle id not in `vehicle_overrides`.
  std::shared_ptr<const risk::RiskVehicle> vehicle;
  std::map<std::uint32_t, std::shared_ptr<const risk::RiskVehicle>> vehicle_overrides;
  risk::AssessmentOptions options;
  // The warning levels' braking envelopes (from the warning thresholds file, config/risk.yaml).
  risk::AdviceOptions advice;
  double preview_length_m = 150.0;
  // Unmatched states and positions kept per vehicle and topic; also bounds the joined pairs
  // waiting for their horizon.
  std::size_t join_buffer_size = 8;
  // Horizons kept per vehicle, so that a late position still finds the one it names.
  std::size_t horizon_history = 4;
  std::size_t max_vehicles = 1024;
  ValidationLimits limits;
};

// Why an input did not (or not yet) lead to an assessment. Each input sample counts once.
struct DropCounts {
  std::uint64_t invalid_state = 0;
  std::uint64_t invalid_position = 0;
  std::uint64_t invalid_horizon = 0;
  std::uint64_t unmatched_stale = 0;     // its partner can no longer come (a later seq joined)
  std::uint64_t unmatched_overflow = 0;  // the join buffer was full
  std::uint64_t duplicate = 0;           // same seq again on the same topic
  std::uint64_t too_many_vehicles = 0;
  std::uint64_t total() const {
    return invalid_state + invalid_position + invalid_horizon + unmatched_stale +
           unmatched_overflow + duplicate + too_many_vehicles;
  }
};

// Events that change no count of dropped inputs but are worth a log line.
struct CoreEvents {
  // Joined pairs released without the horizon their position names (it never came, or was
  // invalid): assessed with the newest horizon kept.
  std::uint64_t horizon_wait_forced = 0;
  // Windows whose samples are outside the risk model's domain: preview reported as missing.
  std::uint64_t horizon_unusable = 0;
};

// The horizon window one assessment previews: points of the horizon from the first at or
// ahead of s_m up to s_m + preview_length_m, s computed on the absolute grid.
struct PreviewWindow {
  HorizonStatus status = HorizonStatus::kMissing;
  std::vector<risk::HorizonPoint> points;  // empty unless kOk or kShort
};

PreviewWindow preview_window(const HorizonInput* horizon, double s_m, double preview_length_m);

// The operating point of section 7 from a state and the map at its position (the map's
// adhesion, never the plant's truth).
risk::OperatingPoint operating_point(const StateSample& state, const PositionSample& position);

// Section 7 now and section 8 over the window, mapped to the wire's content with the caps.
// What RiskEstimatorCore publishes for a joined pair whose horizon is `horizon` (nullptr: none).
Assessment assess_joined(const risk::RiskVehicle& vehicle, const risk::AssessmentOptions& options,
                         const risk::AdviceOptions& advice, double preview_length_m,
                         const StateSample& state, const PositionSample& position,
                         const HorizonInput* horizon, CoreEvents* events = nullptr);

// Returns the first offending field's name, or nullptr when the sample is plausible.
const char* find_invalid_field(const StateSample& s, const ValidationLimits& limits);
const char* find_invalid_field(const PositionSample& p, const ValidationLimits& limits);
const char* find_invalid_field(const HorizonInput& h, const ValidationLimits& limits);

class RiskEstimatorCore {
 public:
  // Throws std::invalid_argument for a missing or invalid vehicle or a bad configuration.
  explicit RiskEstimatorCore(CoreConfig config);

  // Each returns the assessments that became complete, in the order they were joined.
  std::vector<Assessment> on_state(const StateSample& state);
  std::vector<Assessment> on_position(const PositionSample& position);
  std::vector<Assessment> on_horizon(const HorizonInput& horizon);

  std::size_t vehicle_count() const { return vehicles_.size(); }
  const DropCounts& drops() const { return drops_; }
  const CoreEvents& events() const { return events_; }
  // Name of the field that made the last dropped sample invalid (nullptr if none yet).
  const char* last_invalid_field() const { return last_invalid_field_; }
  const CoreConfig& config() const { return config_; }
  const risk::RiskVehicle& vehicle_for(std::uint32_t vehicle_id) const;

 private:
  struct Joined {
    StateSample state;
    PositionSample position;
  };
  struct Track {
    std::map<std::uint64_t, StateSample> states;  // unmatched, by seq
    std::map<std::uint64_t, PositionSample> positions;
    std::deque<Joined> waiting;         // joined, waiting for their horizon (in seq order)
    std::deque<HorizonInput> horizons;  // ascending horizon_seq, newest last
    std::uint64_t last_joined_seq = 0;
    std::uint64_t highest_horizon_seq_seen = 0;  // valid or not
  };

  Track* track(std::uint32_t vehicle_id);
  void joined(Track& t, const StateSample& state, const PositionSample& position,
              std::vector<Assessment>& out);
  void release_ready(std::uint32_t vehicle_id, Track& t, std::vector<Assessment>& out);
  void drop_stale(Track& t);
  template <class Map>
  void bound(Map& unmatched);
  const HorizonInput* find_horizon(const Track& t, std::uint64_t horizon_seq) const;

  CoreConfig config_;
  std::unordered_map<std::uint32_t, Track> vehicles_;
  DropCounts drops_;
  CoreEvents events_;
  const char* last_invalid_field_ = nullptr;
};

}  // namespace leanguard::risk_estimator
