#include "components/road/profile.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace leanguard::road {
namespace {

template <typename Record>
std::size_t record_index(const std::vector<Record>& records, double s_m) {
  // Last record starting at or before s; records are right-continuous at their start.
  const auto it = std::upper_bound(records.begin(), records.end(), s_m,
                                   [](double s, const Record& r) { return s < r.s_m; });
  return it == records.begin() ? 0 : static_cast<std::size_t>(it - records.begin()) - 1;
}

template <typename Record>
void check_sorted(const std::vector<Record>& records) {
  if (records.empty()) throw std::invalid_argument("a profile needs at least one record");
  for (std::size_t i = 0; i < records.size(); ++i) {
    if (!std::isfinite(records[i].s_m))
      throw std::invalid_argument("profile record s must be finite");
    if (i > 0 && !(records[i].s_m > records[i - 1].s_m)) {
      throw std::invalid_argument("profile records must have increasing s (record " +
                                  std::to_string(i) + " at s=" + std::to_string(records[i].s_m) +
                                  ")");
    }
  }
}

// Real roots of c0 + c1 x + c2 x^2 (the cancellation-free form of the quadratic formula).
std::vector<double> quadratic_roots(double c0, double c1, double c2) {
  if (c2 == 0.0) return c1 == 0.0 ? std::vector<double>{} : std::vector<double>{-c0 / c1};
  const double discriminant = c1 * c1 - 4.0 * c2 * c0;
  if (!(discriminant >= 0.0)) return {};
  const double q = -0.5 * (c1 + std::copysign(std::sqrt(discriminant), c1));
  if (q == 0.0) return {0.0};
  return {q / c2, c0 / q};
}

}  // namespace

CubicExtremes cubic_extremes(const CubicRecord& r, double s_begin_m, double s_end_m, int order) {
  const auto at = [&](double s) {
    const double x = s - r.s_m;
    return order == 0 ? r.a + x * (r.b + x * (r.c + x * r.d))
                      : r.b + x * (2.0 * r.c + 3.0 * r.d * x);
  };
  // Stationary points of the value (roots of the slope) or of the slope (the vertex).
  std::vector<double> local = order == 0   ? quadratic_roots(r.b, 2.0 * r.c, 3.0 * r.d)
                              : r.d != 0.0 ? std::vector<double>{-r.c / (3.0 * r.d)}
                                           : std::vector<double>{};
  std::vector<double> candidates{s_begin_m, s_end_m};
  for (double x : local) {
    const double s = r.s_m + x;
    if (s > s_begin_m && s < s_end_m) candidates.push_back(s);
  }
  CubicExtremes out;
  out.min = out.max = at(s_begin_m);
  out.s_at_min_m = out.s_at_max_m = s_begin_m;
  for (double s : candidates) {
    const double v = at(s);
    // NaN (an overflowing polynomial) is reported as the extreme: no range contains it.
    if (v < out.min || std::isnan(v)) out = {v, out.max, s, out.s_at_max_m};
    if (v > out.max || std::isnan(v)) out = {out.min, v, out.s_at_min_m, s};
  }
  return out;
}

CubicExtremes CubicProfile::extremes(double s_begin_m, double s_end_m, int order) const {
  CubicExtremes out;
  bool first = true;
  for (std::size_t i = 0; i < records_.size(); ++i) {
    const double begin = i == 0 ? s_begin_m : std::max(s_begin_m, records_[i].s_m);
    const double end = i + 1 < records_.size() ? std::min(s_end_m, records_[i + 1].s_m) : s_end_m;
    if (begin > end) continue;
    const CubicExtremes piece = cubic_extremes(records_[i], begin, end, order);
    if (first || piece.min < out.min || std::isnan(piece.min)) {
      out.min = piece.min;
      out.s_at_min_m = piece.s_at_min_m;
    }
    if (first || piece.max > out.max || std::isnan(piece.max)) {
      out.max = piece.max;
      out.s_at_max_m = piece.s_at_max_m;
    }
    first = false;
  }
  return out;
}

CubicProfile::CubicProfile(double constant) : records_{{0.0, constant, 0.0, 0.0, 0.0}} {
  if (!std::isfinite(constant)) throw std::invalid_argument("profile value must be finite");
}

CubicProfile::CubicProfile(std::vector<CubicRecord> records) : records_(std::move(records)) {
  check_sorted(records_);
  for (const auto& r : records_) {
    if (!std::isfinite(r.a) || !std::isfinite(r.b) || !std::isfinite(r.c) || !std::isfinite(r.d))
      throw std::invalid_argument("profile coefficients must be finite");
  }
}

CubicValue CubicProfile::evaluate(double s_m) const {
  const CubicRecord& r = records_[record_index(records_, s_m)];
  const double x = s_m - r.s_m;
  return {r.a + x * (r.b + x * (r.c + x * r.d)), r.b + x * (2.0 * r.c + 3.0 * r.d * x),
          2.0 * r.c + 6.0 * r.d * x, 6.0 * r.d};
}

CubicProfile CubicProfile::joined(const CubicProfile& next, double s_join_m) const {
  std::vector<CubicRecord> out;
  for (const auto& r : records_) {
    if (r.s_m < s_join_m) out.push_back(r);
  }
  // next's polynomial at its own s = 0 (possibly its first record extrapolated backwards),
  // re-expanded there so that the join carries next's exact values.
  const CubicValue v = next.evaluate(0.0);
  out.push_back({s_join_m, v.value, v.first, 0.5 * v.second, v.third / 6.0});
  for (auto r : next.records_) {
    if (r.s_m > 0.0) out.push_back({r.s_m + s_join_m, r.a, r.b, r.c, r.d});
  }
  return CubicProfile(std::move(out));
}

CubicProfile CubicProfile::reflected(double length_m, double sign) const {
  std::vector<double> breaks{0.0};
  for (const auto& r : records_) {
    if (r.s_m > 0.0 && r.s_m < length_m) breaks.push_back(r.s_m);
  }
  breaks.push_back(length_m);
  std::vector<CubicRecord> out;
  for (std::size_t j = breaks.size() - 1; j-- > 0;) {
    // The piece on [breaks[j], breaks[j + 1]] starts, read backwards, at its far end.
    const CubicRecord& r = records_[record_index(records_, breaks[j])];
    const double x = breaks[j + 1] - r.s_m;
    const double value = r.a + x * (r.b + x * (r.c + x * r.d));
    const double first = r.b + x * (2.0 * r.c + 3.0 * r.d * x);
    const double half_second = r.c + 3.0 * r.d * x;
    out.push_back(
        {length_m - breaks[j + 1], sign * value, -sign * first, sign * half_second, -sign * r.d});
  }
  return CubicProfile(std::move(out));
}

CubicProfile CubicProfile::sum(const std::vector<std::pair<double, const CubicProfile*>>& terms) {
  std::vector<double> breaks;
  for (const auto& [weight, profile] : terms) {
    for (const auto& r : profile->records_) breaks.push_back(r.s_m);
  }
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
  if (breaks.empty()) return CubicProfile(0.0);
  std::vector<CubicRecord> out;
  for (double s : breaks) {
    CubicRecord r{s, 0.0, 0.0, 0.0, 0.0};
    for (const auto& [weight, profile] : terms) {
      // A cubic piece is its own Taylor expansion, so the re-expansion is exact.
      const CubicValue v = profile->evaluate(s);
      r.a += weight * v.value;
      r.b += weight * v.first;
      r.c += weight * v.second / 2.0;
      r.d += weight * v.third / 6.0;
    }
    out.push_back(r);
  }
  return CubicProfile(std::move(out));
}

StepProfile::StepProfile(double constant) : records_{{0.0, constant}} {
  if (!std::isfinite(constant)) throw std::invalid_argument("profile value must be finite");
}

StepProfile::StepProfile(std::vector<StepRecord> records) : records_(std::move(records)) {
  check_sorted(records_);
  for (const auto& r : records_) {
    if (!std::isfinite(r.value)) throw std::invalid_argument("profile value must be finite");
  }
}

double StepProfile::value(double s_m) const {
  return records_[record_index(records_, s_m)].value;
}

void StepProfile::set_range(double s_begin_m, double s_end_m, double value) {
  if (!(s_end_m > s_begin_m) || !std::isfinite(value))
    throw std::invalid_argument("a profile range needs s_end > s_begin and a finite value");
  const double after = this->value(s_end_m);
  std::vector<StepRecord> out;
  for (const auto& r : records_) {
    if (r.s_m < s_begin_m) out.push_back(r);
  }
  out.push_back({s_begin_m, value});
  out.push_back({s_end_m, after});
  for (const auto& r : records_) {
    if (r.s_m > s_end_m) out.push_back(r);
  }
  records_ = std::move(out);
}

StepProfile StepProfile::joined(const StepProfile& next, double s_join_m) const {
  std::vector<StepRecord> out;
  for (const auto& r : records_) {
    if (r.s_m < s_join_m) out.push_back(r);
  }
  out.push_back({s_join_m, next.value(0.0)});
  for (const auto& r : next.records_) {
    if (r.s_m > 0.0) out.push_back({r.s_m + s_join_m, r.value});
  }
  return StepProfile(std::move(out));
}

StepProfile StepProfile::reflected(double length_m) const {
  // The value just below s: the step that covers the stretch before it.
  const auto value_below = [&](double s_m) {
    std::size_t i = record_index(records_, s_m);
    if (i > 0 && records_[i].s_m >= s_m) --i;
    return records_[i].value;
  };
  std::vector<StepRecord> out{{0.0, value_below(length_m)}};
  for (std::size_t i = records_.size(); i-- > 0;) {
    const double s = records_[i].s_m;
    if (s > 0.0 && s < length_m) out.push_back({length_m - s, value_below(s)});
  }
  return StepProfile(std::move(out));
}

}  // namespace leanguard::road
