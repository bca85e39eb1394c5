#pragma once
// The risk_estimator node's logic without DDS (docs/model.md sections 7-8 per vehicle and state
// sample): validates VehicleState, RoadPosition and RoadHorizon values, joins state and position
// by sequence number (either may come first), picks the horizon the position names and calls
// the risk library. Plain value types in and out, so that the node main, the unit tests and the
// batch runner all drive the same code and a lockstep run through the processes gives the same
// bits as the batch run.
//
// Determinism: an assessment depends only on (state k, position k, the horizon whose
// horizon_seq position k names), never on the order in which the three topics were taken.
// A joined pair whose horizon has not arrived yet waits for it (road_map writes the horizon
// before the position, but DDS does not order samples across topics).

#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <vector>

#include "components/common/tracking/source_freshness.hpp"
#include "components/common/tracking/vehicle_table.hpp"
#include "components/fields/risk_assessment.hpp"
#include "components/fields/road_horizon.hpp"
#include "components/fields/road_position.hpp"
#include "components/fields/vehicle_state.hpp"
#include "components/risk/risk.hpp"

namespace leanguard::risk_estimator {

// The wire types' contents (components/fields), with their field tables: the state and
// position joined, the horizon previewed. StateSample's source stamp is the state's publication
// stamp with the state's own simulation time (risk_estimator_wire.cpp): the assessment's source
// stamp, copied unchanged.
using Stamp = fields::Stamp;
using StateSample = fields::VehicleState;
using MatchStatus = fields::MatchStatus;
using PositionSample = fields::RoadPosition;
using HorizonSampleValue = fields::HorizonSample;  // its s is (first_index + i) * ds_m
using HorizonInput = fields::RoadHorizon;

using Status = fields::RiskStatus;
using HorizonStatus = fields::HorizonStatus;

const char* to_string(Status status);
const char* to_string(HorizonStatus status);

// The RiskAssessment message's content (the field table's struct), and the horizon used. Every
// number is finite: the risk library's unbounded answers are reported as the caps below
// (docs/risk_estimator.md).
struct Assessment : fields::RiskAssessment {
  std::uint64_t horizon_seq = 0;  // the horizon used (0: none); not on the wire
};

// Caps for the library's infinities (the wire carries no infinity, consumers compare numbers):
// no speed up to the library's search bound reaches the target (a straight) -> that bound;
// a vehicle that never reaches the exceedance (standstill) -> a time beyond any warning;
// a binding point at the vehicle with the vehicle too fast -> a deceleration beyond any brake.
inline constexpr double kUnboundedSafeSpeed_mps = risk::kMaxSafeSpeed_mps;
inline constexpr double kUnreachedTime_s = 1.0e6;
inline constexpr double kUnreachableDeceleration_mps2 = 1.0e3;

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
  tracking::VehicleTableConfig vehicles;  // capacity and idle expiry
};

// Why an input did not (or not yet) lead to an assessment. Each input sample counts once.
struct DropCounts {
  std::uint64_t invalid_state = 0;
  std::uint64_t invalid_position = 0;
  std::uint64_t invalid_horizon = 0;
  std::uint64_t unmatched_stale = 0;     // its partner can no longer come (a later seq joined)
  std::uint64_t unmatched_overflow = 0;  // the join buffer was full
  std::uint64_t duplicate = 0;           // same seq again on the same topic
  // A seq beyond the bound of its writer incarnation (tracking::SourceFreshness): forged or
  // corrupted, never joined.
  std::uint64_t implausible_seq = 0;
  std::uint64_t total() const {
    return invalid_state + invalid_position + invalid_horizon + unmatched_stale +
           unmatched_overflow + duplicate + implausible_seq;
  }
};

// Events that change no count of dropped inputs but are worth a log line.
struct CoreEvents {
  // Joined pairs released without the horizon their position names (it never came, or was
  // invalid): assessed with the newest horizon kept.
  std::uint64_t horizon_wait_forced = 0;
  // Windows whose samples are outside the risk model's domain: preview reported as missing.
  std::uint64_t horizon_unusable = 0;
  // A vehicle's join started over: its writer's new incarnation, or a stream re-anchored.
  std::uint64_t join_restarts = 0;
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

// Returns the first offending field's name, or nullptr when the sample is plausible: the field
// tables' checks (components/fields, the bounds of fields::ValidationLimits, the same a state
// meets at road_map), and the horizon grid's ends on a plausible road. Values within them but
// outside the risk model's domain are assessed and reported as Status::kInvalidInput.
const char* find_invalid_field(const StateSample& s);
const char* find_invalid_field(const PositionSample& p);
const char* find_invalid_field(const HorizonInput& h);

class RiskEstimatorCore {
 public:
  // Throws std::invalid_argument for a missing or invalid vehicle or a bad configuration.
  explicit RiskEstimatorCore(CoreConfig config);

  // Each returns the assessments that became complete, in the order they were joined. now_ns is
  // CLOCK_MONOTONIC (only expire_idle compares it; 0 where tracks never expire). States and
  // positions are judged per stream by writer incarnation and seq (tracking::SourceFreshness),
  // and joined within one incarnation: a new one starts the vehicle's join over at once.
  std::vector<Assessment> on_state(const StateSample& state, std::int64_t now_ns = 0);
  std::vector<Assessment> on_position(const PositionSample& position, std::int64_t now_ns = 0);
  std::vector<Assessment> on_horizon(const HorizonInput& horizon, std::int64_t now_ns = 0);

  // Forgets the vehicles no input came for within the idle expiry; returns how many.
  std::size_t expire_idle(std::int64_t now_ns) { return vehicles_.expire_idle(now_ns); }
  // When expire_idle next forgets a vehicle, if no input comes first (kNever: none tracked);
  // and when it would forget one whose last input came at now_ns. The node sleeps until it.
  std::int64_t next_expiry_ns() const { return vehicles_.next_expiry_ns(); }
  std::int64_t expiry_after_input_ns(std::int64_t now_ns) const {
    return vehicles_.expiry_ns(now_ns);
  }

  std::size_t vehicle_count() const { return vehicles_.size(); }
  // Vehicles forgotten to make room for a newcomer, and for being idle.
  std::uint64_t evictions() const { return vehicles_.evictions(); }
  std::uint64_t expirations() const { return vehicles_.expirations(); }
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
    tracking::SourceFreshness state_freshness;
    tracking::SourceFreshness position_freshness;
    std::uint64_t incarnation = 0;  // the writer incarnation the unmatched entries belong to
  };

  Track& track(std::uint32_t vehicle_id, std::int64_t now_ns);
  // Judges a state (state_stream) or a position for its stream; false (and counted) when it is
  // not fresh. A fresh sample of another incarnation than the join's starts the join over; one
  // that re-anchored its stream drops what that stream left unmatched.
  bool admit(Track& t, bool state_stream, std::uint64_t incarnation, std::uint64_t seq);
  void joined(Track& t, const StateSample& state, const PositionSample& position,
              std::vector<Assessment>& out);
  void release_ready(std::uint32_t vehicle_id, Track& t, std::vector<Assessment>& out);
  void drop_stale(Track& t);
  template <class Map>
  void bound(Map& unmatched);
  const HorizonInput* find_horizon(const Track& t, std::uint64_t horizon_seq) const;

  CoreConfig config_;
  tracking::VehicleTable<Track> vehicles_;
  DropCounts drops_;
  CoreEvents events_;
  const char* last_invalid_field_ = nullptr;
};

}  // namespace leanguard::risk_estimator
