#pragma once
// A road: a reference line made of segments joined end to end, plus its s-dependent profiles
// and the driving lane (a lateral offset from the reference line). Immutable value type;
// every query is a pure function of s, so two callers asking for the same s get the same
// bits (horizons rely on that).

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "components/road/curve_point.hpp"
#include "components/road/profile.hpp"
#include "components/road/segment.hpp"

namespace leanguard::road {

struct RoadProfiles {
  CubicProfile bank_rad{
      0.0};  // superelevation phi_d, docs/model.md section 1 sign: > 0 right side low
  CubicProfile elevation_m{0.0};    // grade is atan(d elevation / ds)
  CubicProfile lane_offset_m{0.0};  // driving-lane centre, > 0 left of the reference line
  CubicProfile width_m{3.5};        // width of the driving lane
  StepProfile mu_x{0.8};            // mapped longitudinal adhesion
  StepProfile mu_y{0.8};            // mapped lateral adhesion
  StepProfile speed_limit_mps{100.0 / 3.6};
};

// Road properties at one s.
struct RoadSurface {
  double bank_rad = 0.0;
  double grade_rad = 0.0;  // > 0 uphill in the direction of increasing s
  double elevation_m = 0.0;
  double mu_x = 0.0;
  double mu_y = 0.0;
  double speed_limit_mps = 0.0;
  double width_m = 0.0;
  double lane_offset_m = 0.0;
};

// A road whose profiles are invalid somewhere: carries the s so loaders can point at the
// segment (or record) responsible.
class InvalidRoad : public std::invalid_argument {
 public:
  InvalidRoad(const std::string& what, double s_m) : std::invalid_argument(what), s_m_(s_m) {}
  double s_m() const { return s_m_; }

 private:
  double s_m_;
};

class Road {
 public:
  // Throws std::invalid_argument for no segments or more than kRoadLimits allows, and InvalidRoad
  // for a road longer than kRoadLimits allows or any value outside kRoadLimits' ranges (bank,
  // grade, elevation, lane width and offset, adhesion, speed limit, curvature), or a lane offset
  // reaching the centre of curvature.
  Road(std::string name, std::vector<Segment> segments, RoadProfiles profiles);

  const std::string& name() const { return name_; }
  double length_m() const { return length_m_; }
  const std::vector<Segment>& segments() const { return segments_; }
  const RoadProfiles& profiles() const { return profiles_; }
  double segment_start_s(std::size_t index) const { return segment_starts_m_[index]; }
  // Segment owning s: [start, next start); the last one also owns the road's end.
  std::size_t segment_at(double s_m) const;
  bool contains(double s_m) const;

  // Exact reference-line point; throws std::out_of_range when s is outside [0, length].
  CurvePoint reference(double s_m) const;
  // Driving-lane centre line at reference s: position, heading, curvature and dkappa/ds of
  // the offset curve itself (per metre along the lane).
  CurvePoint lane(double s_m) const;
  RoadSurface surface(double s_m) const;

 private:
  void check_profiles() const;

  std::string name_;
  std::vector<Segment> segments_;
  std::vector<double> segment_starts_m_;
  double length_m_ = 0.0;
  RoadProfiles profiles_;
};

// The road driven from its end to its start, with its own s' = length - s. Directions follow the
// driver: the segments are traced backwards (curvatures change sign), the lane offset and the
// bank change sign (the reference line's left is the driver's right), and the elevation is
// read backwards, so its grade changes sign; widths, adhesion and speed limits keep their
// stretches. Exact: no value is resampled.
Road reversed_road(const Road& road, std::string name);

// Roads joined end to end into one, s continuing across; segments keep their absolute poses.
// Throws std::invalid_argument when road k's driving lane does not end where road k+1's starts,
// within max_gap_m / max_kink_rad (the reference lines may step sideways at the joint).
Road chain_roads(const std::vector<Road>& roads, std::string name, double max_gap_m = 0.05,
                 double max_kink_rad = 0.01);

}  // namespace leanguard::road
