#pragma once
// s-dependent road properties. CubicProfile is OpenDRIVE's piecewise cubic
// (a + b ds + c ds^2 + d ds^3 from each record's start): superelevation, elevation, lane width
// and lane offset. StepProfile is piecewise constant: mapped adhesion, speed limit.

#include <vector>

namespace leanguard::road {

struct CubicRecord {
  double s_m = 0.0;
  double a = 0.0, b = 0.0, c = 0.0, d = 0.0;
};

// Smallest and largest value of a cubic (or of its slope) over an s range, and where they lie.
struct CubicExtremes {
  double min = 0.0, max = 0.0;
  double s_at_min_m = 0.0, s_at_max_m = 0.0;
};

// Of one record's polynomial over [s_begin_m, s_end_m] (absolute s, s_begin_m <= s_end_m):
// order 0 the value, order 1 the slope d/ds. Exact: the ends and the interior stationary points.
CubicExtremes cubic_extremes(const CubicRecord& record, double s_begin_m, double s_end_m,
                             int order);

struct CubicValue {
  double value = 0.0;
  double first = 0.0;   // d/ds
  double second = 0.0;  // d2/ds2
  double third = 0.0;   // d3/ds3
};

class CubicProfile {
 public:
  // Constant value everywhere.
  explicit CubicProfile(double constant = 0.0);
  // Records sorted by strictly increasing s (throws std::invalid_argument otherwise, or on
  // non-finite coefficients). Before the first record the first record's polynomial applies,
  // extrapolated, so a profile is defined for every s of the road.
  explicit CubicProfile(std::vector<CubicRecord> records);

  CubicValue evaluate(double s_m) const;
  double value(double s_m) const { return evaluate(s_m).value; }
  const std::vector<CubicRecord>& records() const { return records_; }
  // Over every piece of the profile on [s_begin_m, s_end_m] (see cubic_extremes).
  CubicExtremes extremes(double s_begin_m, double s_end_m, int order) const;

  // This profile up to s_join_m, then `next` shifted by s_join_m (chains of roads).
  CubicProfile joined(const CubicProfile& next, double s_join_m) const;
  // The profile over [0, length_m] read backwards, times sign: sign * this(length_m - s), each
  // piece re-expanded exactly at its new start (a road driven against its s).
  CubicProfile reflected(double length_m, double sign) const;
  // Exact sum of weighted profiles: re-expands every polynomial at the union of breakpoints.
  static CubicProfile sum(const std::vector<std::pair<double, const CubicProfile*>>& terms);

 private:
  std::vector<CubicRecord> records_;
};

struct StepRecord {
  double s_m = 0.0;
  double value = 0.0;
};

class StepProfile {
 public:
  explicit StepProfile(double constant = 0.0);
  explicit StepProfile(std::vector<StepRecord> records);

  double value(double s_m) const;
  const std::vector<StepRecord>& records() const { return records_; }

  // Overrides [s_begin_m, s_end_m) with value (a wet patch on a dry road).
  void set_range(double s_begin_m, double s_end_m, double value);
  StepProfile joined(const StepProfile& next, double s_join_m) const;
  // this(length_m - s) over [0, length_m]: each step keeps its value over the same stretch.
  StepProfile reflected(double length_m) const;

 private:
  std::vector<StepRecord> records_;
};

}  // namespace leanguard::road
