#pragma once
// Map matching for one vehicle: world pose -> (s, lateral offset, heading error) on the
// driving lane. A tracker, not a nearest-point lookup: it keeps the last s and searches a
// window around it, so a bend of the same road passing close by (a hairpin's other leg)
// is never picked. Global search only on the first fix or after the track is lost.

#include <memory>

#include "components/road/pose.hpp"
#include "components/road/road.hpp"

namespace leanguard::road {

struct MatchConfig {
  double search_back_m = 5.0;    // how far s may go back between two samples
  double search_ahead_m = 40.0;  // how far s may advance between two samples
  double search_step_m = 0.5;    // bracketing grid; finer than any bend's half-length
  // Candidates whose direction differs more than this from the vehicle's heading belong to a
  // leg that runs the other way.
  double max_heading_error_rad = 1.5707963267948966;
  // Farther than this from the lane centre the vehicle is off the map.
  double max_lateral_offset_m = 8.0;
  // Cost per metre of s away from the last match, used to rank candidates of equal distance.
  double continuity_weight = 0.1;
};

enum class MatchStatus { kOnMap, kOffMap };

enum class OffMapReason {
  kNone,
  kInvalidInput,   // non-finite pose: ignored, track unchanged
  kBeforeStart,    // the foot point would lie before s = 0
  kBeyondEnd,      // ... after the road's end
  kTooFarLateral,  // farther than max_lateral_offset_m from the lane centre
  kNoCandidate,    // nothing near with a compatible heading
};

struct MatchResult {
  MatchStatus status = MatchStatus::kOffMap;
  OffMapReason reason = OffMapReason::kNoCandidate;
  double s_m = 0.0;                 // reference-line arc length of the foot point
  double lateral_offset_m = 0.0;    // from the driving-lane centre, > 0 left
  double reference_offset_m = 0.0;  // from the reference line, > 0 left
  double heading_error_rad = 0.0;   // vehicle heading minus lane heading, (-pi, pi]
  bool reacquired = false;          // found by a global search (first fix or lost track)
};

class MapMatcher {
 public:
  // Throws std::invalid_argument for a null road or a non-positive/non-finite config value.
  explicit MapMatcher(std::shared_ptr<const Road> road, MatchConfig config = {});

  MatchResult update(const Pose2& pose);
  // Forget the track: the next update searches the whole road.
  void reset() { tracking_ = false; }
  bool tracking() const { return tracking_; }
  double last_s_m() const { return last_s_m_; }
  const Road& road() const { return *road_; }

 private:
  struct Candidate {
    double s_m;
    double reference_offset_m;
    double lateral_offset_m;
    double heading_error_rad;
    OffMapReason end_reason;
  };

  bool search(const Pose2& pose, double s_from, double s_to, bool global, Candidate& best) const;
  Candidate describe(const Pose2& pose, double s_m, OffMapReason end_reason) const;
  double foot_residual(const Pose2& pose, double s_m) const;
  double refine(const Pose2& pose, double lo, double hi) const;
  MatchResult to_result(const Candidate& c, bool reacquired);

  std::shared_ptr<const Road> road_;
  MatchConfig config_;
  bool tracking_ = false;
  double last_s_m_ = 0.0;
};

}  // namespace leanguard::road
