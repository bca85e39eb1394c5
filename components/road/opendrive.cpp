#include "components/road/opendrive.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "components/common/config/config_error.hpp"
#include "components/common/config/config_file.hpp"
#include "components/road/map_matcher.hpp"
#include "components/road/road_limits.hpp"

namespace leanguard::road {
namespace {

using config::ConfigError;
using tinyxml2::XMLElement;

// Joints of one road's geometries (position and s): up to kSilentJoint_m is the rounding of the
// file's printed digits; up to kMaxJoint_m is accepted with a warning, as other tools do; a
// larger gap is a broken file. Headings likewise, up to kMaxJointKink_rad (the chain limit).
constexpr double kSilentJoint_m = 1e-3;
constexpr double kMaxJoint_m = 0.05;
constexpr double kSilentJointKink_rad = 1e-3;
constexpr double kMaxJointKink_rad = 0.01;
// A geometry shorter than this is a zero-length record (tools write them at joints): skipped.
constexpr double kZeroLength_m = 1e-6;
constexpr double kClosedLane_m = kRoadLimits.closed_lane_width_m;
// Records whose s are this close are at the same s.
constexpr double kSameS_m = 1e-9;
constexpr double kPi = 3.141592653589793;

std::string number(double value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

// Locates every error at an element: "file:line: road[7]/planView/geometry@length: reason".
class Reader {
 public:
  Reader(std::string file, LoadWarnings* warnings) : file_(std::move(file)), warnings_(warnings) {}

  [[noreturn]] void fail(const XMLElement* element, const std::string& key,
                         const std::string& reason) const {
    throw ConfigError(file_, element ? element->GetLineNum() : 0, 0, key, reason);
  }

  void warn(const XMLElement* element, const std::string& key, const std::string& reason) const {
    warnings_->push_back({file_, element ? element->GetLineNum() : 0, key, reason});
  }

  // A required number inside [lo, hi].
  double bounded(const XMLElement* e, const char* attribute, const std::string& path, double lo,
                 double hi) const {
    const double value = required(e, attribute, path);
    if (!(value >= lo && value <= hi)) {
      fail(e, path + "@" + attribute,
           "must lie in [" + number(lo) + ", " + number(hi) + "], found " + number(value));
    }
    return value;
  }

  double required(const XMLElement* e, const char* attribute, const std::string& path) const {
    const std::optional<double> value = optional(e, attribute, path);
    if (!value)
      fail(e, path + "@" + attribute, "missing attribute '" + std::string(attribute) + "'");
    return *value;
  }

  std::optional<double> optional(const XMLElement* e, const char* attribute,
                                 const std::string& path) const {
    const char* text = e->Attribute(attribute);
    if (!text) return std::nullopt;
    double value = 0.0;
    if (e->QueryDoubleAttribute(attribute, &value) != tinyxml2::XML_SUCCESS ||
        !std::isfinite(value)) {
      fail(e, path + "@" + attribute,
           "expected a finite number, found '" + std::string(text) + "'");
    }
    // Below the smallest normal double: no tool writes a physical value like that, a corrupted
    // or hostile file does (and it would turn into 0 or infinity in the first division).
    if (std::fpclassify(value) == FP_SUBNORMAL) {
      fail(e, path + "@" + attribute,
           "'" + std::string(text) + "' is a subnormal number, not a physical value");
    }
    return value;
  }

  std::string required_text(const XMLElement* e, const char* attribute,
                            const std::string& path) const {
    const char* text = e->Attribute(attribute);
    if (!text)
      fail(e, path + "@" + attribute, "missing attribute '" + std::string(attribute) + "'");
    return text;
  }

  const XMLElement* required_child(const XMLElement* e, const char* name,
                                   const std::string& path) const {
    const XMLElement* child = e->FirstChildElement(name);
    if (!child) fail(e, path, "missing element <" + std::string(name) + ">");
    return child;
  }

  // A record's s (or sOffset) on a road: within the road length bound.
  double record_s(const XMLElement* e, const char* attribute, const std::string& path) const {
    const double bound = kRoadLimits.max_road_length_m;
    return bounded(e, attribute, path, std::strcmp(attribute, "sOffset") == 0 ? 0.0 : -bound,
                   bound);
  }

  CubicRecord cubic(const XMLElement* e, const char* s_attribute, const std::string& path,
                    double s_shift) const {
    return {record_s(e, s_attribute, path) + s_shift, required(e, "a", path),
            required(e, "b", path), required(e, "c", path), required(e, "d", path)};
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
  LoadWarnings* warnings_;
};

bool is_named(const XMLElement* e, const char* name) {
  return std::strcmp(e->Name(), name) == 0;
}

template <typename Fn>
void for_each_child(const XMLElement* parent, const char* name, Fn&& fn) {
  if (!parent) return;
  for (const XMLElement* e = parent->FirstChildElement(name); e; e = e->NextSiblingElement(name)) {
    fn(e);
  }
}

// Records in file order with their elements: s must not decrease; a record at the same s as
// the one before replaces it (the last one wins, as in other OpenDRIVE tools), with a warning.
template <typename Record>
void drop_repeated_s(const Reader& reader, std::vector<Record>& records,
                     std::vector<const XMLElement*>& elements, const std::string& path) {
  std::vector<Record> kept;
  std::vector<const XMLElement*> kept_elements;
  for (std::size_t i = 0; i < records.size(); ++i) {
    if (!kept.empty() && std::abs(records[i].s_m - kept.back().s_m) <= kSameS_m) {
      reader.warn(elements[i], path,
                  "a second record at s=" + number(records[i].s_m) +
                      " m: it replaces the one on line " +
                      std::to_string(kept_elements.back()->GetLineNum()));
      kept.back() = records[i];
      kept_elements.back() = elements[i];
      continue;
    }
    if (!kept.empty() && records[i].s_m < kept.back().s_m)
      reader.fail(elements[i], path, "s must increase from one record to the next");
    kept.push_back(records[i]);
    kept_elements.push_back(elements[i]);
  }
  records = std::move(kept);
  elements = std::move(kept_elements);
}

// What a cubic record describes, with its physical range (kRoadLimits).
struct CubicKind {
  const char* what;
  int order;  // 0: the value is bounded, 1: its slope
  double lo, hi;
  double scale;  // for the message
  const char* unit;
};

const CubicKind kBankKind{"bank",
                          0,
                          -kRoadLimits.max_abs_bank_rad,
                          kRoadLimits.max_abs_bank_rad,
                          180.0 / 3.141592653589793,
                          "deg"};
const CubicKind kGradeKind{"grade", 1,  -kRoadLimits.max_abs_grade, kRoadLimits.max_abs_grade,
                           100.0,   "%"};
const CubicKind kElevationKind{
    "elevation", 0, -kRoadLimits.max_abs_elevation_m, kRoadLimits.max_abs_elevation_m, 1.0, "m"};
const CubicKind kOffsetKind{
    "lane offset", 0,  -kRoadLimits.max_abs_lane_offset_m, kRoadLimits.max_abs_lane_offset_m,
    1.0,           "m"};
const CubicKind kWidthKind{"lane width", 0, -kClosedLane_m, kRoadLimits.max_lane_width_m, 1.0, "m"};

// Each record over the s range where it applies, inside [begin, end]: the first record from
// begin (a profile extrapolates it backwards), each up to the next record's start.
void check_records(const Reader& reader, const std::vector<CubicRecord>& records,
                   const std::vector<const XMLElement*>& elements, const std::string& path,
                   double begin, double end, const CubicKind& kind) {
  for (std::size_t i = 0; i < records.size(); ++i) {
    const double from = i == 0 ? begin : std::max(begin, records[i].s_m);
    const double to = i + 1 < records.size() ? std::min(end, records[i + 1].s_m) : end;
    if (from > to) continue;
    const CubicExtremes e = cubic_extremes(records[i], from, to, kind.order);
    for (const auto& [value, at] : {std::pair{e.min, e.s_at_min_m}, {e.max, e.s_at_max_m}}) {
      if (value >= kind.lo && value <= kind.hi) continue;
      reader.fail(elements[i], path,
                  std::string(kind.what) + " " + number(value * kind.scale) + " " + kind.unit +
                      " at s=" + number(at) + " m is outside [" + number(kind.lo * kind.scale) +
                      ", " + number(kind.hi * kind.scale) + "] " + kind.unit);
    }
  }
}

// Piecewise cubic from the records; out-of-order s is the file's error at that element.
// Each record is checked against `kinds` where it applies inside [begin, end].
CubicProfile cubic_profile(const Reader& reader, std::vector<CubicRecord> records,
                           std::vector<const XMLElement*> elements, const std::string& path,
                           double fallback, double begin, double end,
                           std::initializer_list<const CubicKind*> kinds) {
  drop_repeated_s(reader, records, elements, path);
  if (records.empty()) return CubicProfile(fallback);
  for (const CubicKind* kind : kinds)
    check_records(reader, records, elements, path, begin, end, *kind);
  try {
    return CubicProfile(records);
  } catch (const std::invalid_argument& e) {
    reader.fail(elements.front(), path, e.what());
  }
}

Geometry read_shape(const Reader& reader, const XMLElement* geometry, const std::string& path,
                    double length) {
  const XMLElement* shape = nullptr;
  for (const XMLElement* e = geometry->FirstChildElement(); e; e = e->NextSiblingElement()) {
    if (is_named(e, "userData") || is_named(e, "include") || is_named(e, "dataQuality")) continue;
    if (shape) reader.fail(e, path, "a geometry holds exactly one shape element");
    shape = e;
  }
  if (!shape) reader.fail(geometry, path, "geometry has no shape element (line, arc, spiral, ...)");
  const std::string p = path + "/" + shape->Name();
  const double k_max = kRoadLimits.max_abs_curvature_1pm;
  // A cubic term reaching beyond the map's coordinates within the geometry is not a road.
  const auto check_reach = [&](std::initializer_list<double> coefficients, double p_end,
                               const char* which) {
    double reach = 0.0;
    double power = 1.0;
    for (double c : coefficients) {
      reach += std::abs(c) * power;
      power *= p_end;
    }
    if (!(reach <= kRoadLimits.max_abs_coordinate_m)) {
      reader.fail(shape, p,
                  std::string(which) + " reaches " + number(reach) +
                      " m within the geometry, beyond the map's " +
                      number(kRoadLimits.max_abs_coordinate_m) + " m");
    }
  };
  if (is_named(shape, "line")) return LineGeometry{};
  if (is_named(shape, "arc"))
    return ArcGeometry{reader.bounded(shape, "curvature", p, -k_max, k_max)};
  if (is_named(shape, "spiral")) {
    return SpiralGeometry{reader.bounded(shape, "curvStart", p, -k_max, k_max),
                          reader.bounded(shape, "curvEnd", p, -k_max, k_max)};
  }
  if (is_named(shape, "poly3")) {
    const Poly3Geometry g{reader.required(shape, "a", p), reader.required(shape, "b", p),
                          reader.required(shape, "c", p), reader.required(shape, "d", p)};
    check_reach({g.a, g.b, g.c, g.d}, length, "v(u)");
    return g;
  }
  if (is_named(shape, "paramPoly3")) {
    ParamPoly3Geometry g;
    g.au = reader.required(shape, "aU", p);
    g.bu = reader.required(shape, "bU", p);
    g.cu = reader.required(shape, "cU", p);
    g.du = reader.required(shape, "dU", p);
    g.av = reader.required(shape, "aV", p);
    g.bv = reader.required(shape, "bV", p);
    g.cv = reader.required(shape, "cV", p);
    g.dv = reader.required(shape, "dV", p);
    const char* range = shape->Attribute("pRange");
    // OpenDRIVE's default is "normalized".
    if (!range || std::strcmp(range, "normalized") == 0) {
      g.normalized = true;
    } else if (std::strcmp(range, "arcLength") == 0) {
      g.normalized = false;
    } else {
      reader.fail(shape, p + "@pRange",
                  "expected 'arcLength' or 'normalized', found '" + std::string(range) + "'");
    }
    const double p_end = g.normalized ? 1.0 : length;
    check_reach({g.au, g.bu, g.cu, g.du}, p_end, "u(p)");
    check_reach({g.av, g.bv, g.cv, g.dv}, p_end, "v(p)");
    return g;
  }
  reader.fail(shape, p, "unknown geometry <" + std::string(shape->Name()) + ">");
}

struct PlanView {
  std::vector<Segment> segments;
  double s0 = 0.0;  // s of the first record: the road's own s starts here
};

PlanView read_plan_view(const Reader& reader, const XMLElement* road, const std::string& rpath) {
  const std::string path = rpath + "/planView";
  const XMLElement* plan = reader.required_child(road, "planView", rpath);
  const RoadLimits& limits = kRoadLimits;
  PlanView out;
  double expected_s = 0.0;
  double total_m = 0.0;
  for_each_child(plan, "geometry", [&](const XMLElement* g) {
    const std::string gp = path + "/geometry";
    const double s = reader.record_s(g, "s", gp);
    const double xy = limits.max_abs_coordinate_m;
    const Pose2 start{
        reader.bounded(g, "x", gp, -xy, xy), reader.bounded(g, "y", gp, -xy, xy),
        reader.bounded(g, "hdg", gp, -limits.max_abs_heading_rad, limits.max_abs_heading_rad)};
    const double length = reader.required(g, "length", gp);
    if (!(length >= 0.0)) reader.fail(g, gp + "@length", "must be > 0, found " + number(length));
    if (!out.segments.empty()) {
      const double s_gap = std::abs(s - expected_s);
      if (s_gap > kMaxJoint_m) {
        reader.fail(g, gp + "@s",
                    "s=" + number(s) + " does not continue the previous record, which ends at s=" +
                        number(expected_s));
      }
      if (s_gap > kSilentJoint_m) {
        reader.warn(g, gp + "@s",
                    "s=" + number(s) + " is " + number(s_gap) +
                        " m off the previous record's end: s continues from that end");
      }
      const Pose2 end = out.segments.back().end_pose();
      const double gap = std::hypot(end.x_m - start.x_m, end.y_m - start.y_m);
      const double kink = std::abs(wrap_angle(end.heading_rad - start.heading_rad));
      if (gap > kMaxJoint_m) {
        reader.fail(g, gp,
                    "starts " + number(gap) + " m away from where the previous geometry ends");
      }
      if (kink > kMaxJointKink_rad) {
        reader.fail(g, gp + "@hdg",
                    "turns " + number(kink) + " rad from the previous geometry's end heading (at " +
                        "most " + number(kMaxJointKink_rad) + " rad)");
      }
      if (gap > kSilentJoint_m || kink > kSilentJointKink_rad) {
        reader.warn(g, gp,
                    "starts " + number(gap) + " m and " + number(kink) +
                        " rad off the previous geometry's end");
      }
    }
    if (length < kZeroLength_m) {
      reader.warn(g, gp + "@length", "zero-length geometry (" + number(length) + " m): skipped");
      return;
    }
    if (out.segments.empty()) out.s0 = s;
    total_m += length;
    if (total_m > limits.max_road_length_m) {
      reader.fail(g, gp + "@length",
                  "the road reaches " + number(total_m) + " m, longer than the " +
                      number(limits.max_road_length_m) + " m a road may be");
    }
    if (out.segments.size() >= limits.max_segments) {
      reader.fail(g, gp,
                  "more than " + std::to_string(limits.max_segments) + " geometries in one road");
    }
    expected_s = s + length;
    const Geometry shape = read_shape(reader, g, gp, length);
    try {
      out.segments.emplace_back(start, length, shape);
    } catch (const std::invalid_argument& e) {
      reader.fail(g, gp, e.what());
    }
  });
  if (out.segments.empty())
    reader.fail(plan, path, "planView has no <geometry> of positive length");
  return out;
}

// A road-level list (elevation, superelevation, laneOffset), checked over the road [0, length].
CubicProfile read_cubic_list(const Reader& reader, const XMLElement* parent, const char* name,
                             const std::string& path, double s0, double length,
                             std::initializer_list<const CubicKind*> kinds) {
  std::vector<CubicRecord> records;
  std::vector<const XMLElement*> elements;
  for_each_child(parent, name, [&](const XMLElement* e) {
    records.push_back(reader.cubic(e, "s", path + "/" + name, -s0));
    elements.push_back(e);
  });
  return cubic_profile(reader, records, elements, path + "/" + name, 0.0, 0.0, length, kinds);
}

// The piece of `profile` on [begin, end), as records (first one re-expanded at begin).
void append_restricted(const CubicProfile& profile, double begin, double end,
                       std::vector<CubicRecord>& out) {
  const CubicValue v = profile.evaluate(begin);
  out.push_back({begin, v.value, v.first, 0.5 * v.second, v.third / 6.0});
  for (const auto& r : profile.records()) {
    if (r.s_m > begin && r.s_m < end) out.push_back(r);
  }
}

double speed_in_mps(const Reader& reader, const XMLElement* e, const std::string& path,
                    double fallback) {
  const char* max = e->Attribute("max");
  if (!max) reader.fail(e, path + "@max", "missing attribute 'max'");
  if (std::strcmp(max, "no limit") == 0 || std::strcmp(max, "undefined") == 0) return fallback;
  const double value = reader.required(e, "max", path);
  const char* unit = e->Attribute("unit");
  double mps = value;
  if (!unit || std::strcmp(unit, "m/s") == 0) {
  } else if (std::strcmp(unit, "km/h") == 0) {
    mps = value / 3.6;
  } else if (std::strcmp(unit, "mph") == 0) {
    mps = value * 0.44704;
  } else {
    reader.fail(e, path + "@unit", "unknown speed unit '" + std::string(unit) + "'");
  }
  if (!(mps > 0.0 && mps <= kRoadLimits.max_speed_limit_mps)) {
    reader.fail(e, path + "@max",
                "must lie in (0, " + number(kRoadLimits.max_speed_limit_mps * 3.6) +
                    "] km/h, found " + number(mps * 3.6) + " km/h");
  }
  return mps;
}

struct LaneData {
  CubicProfile lane_offset{0.0};
  CubicProfile width{3.5};
  StepProfile mu{0.8};
  std::vector<StepRecord> lane_speed;  // empty where the lane gives none
};

const XMLElement* find_lane(const XMLElement* section, int id) {
  for (const char* side : {"left", "right"}) {
    const XMLElement* group = section->FirstChildElement(side);
    for (const XMLElement* lane = group ? group->FirstChildElement("lane") : nullptr; lane;
         lane = lane->NextSiblingElement("lane")) {
      if (lane->IntAttribute("id", 0) == id) return lane;
    }
  }
  return nullptr;
}

// The lane's width over its laneSection [section_s, section_end].
CubicProfile lane_width(const Reader& reader, const XMLElement* lane, double section_s,
                        double section_end, const std::string& path) {
  std::vector<CubicRecord> records;
  std::vector<const XMLElement*> elements;
  for_each_child(lane, "width", [&](const XMLElement* w) {
    records.push_back(reader.cubic(w, "sOffset", path + "/width", section_s));
    elements.push_back(w);
  });
  if (records.empty()) {
    if (lane->FirstChildElement("border"))
      reader.fail(lane, path, "lane borders (<border>) are not supported, give <width>");
    reader.fail(lane, path, "lane has no <width>");
  }
  return cubic_profile(reader, records, elements, path + "/width", 0.0, section_s, section_end,
                       {&kWidthKind});
}

// lane_ids: the driven lane in each laneSection (after records at the same s are merged).
LaneData read_lanes(const Reader& reader, const XMLElement* road, const std::string& rpath,
                    double s0, double length, const OpenDriveSelection& selection,
                    const std::vector<int>& lane_ids) {
  const std::string path = rpath + "/lanes";
  const XMLElement* lanes = reader.required_child(road, "lanes", rpath);
  const CubicProfile offset =
      read_cubic_list(reader, lanes, "laneOffset", path, s0, length, {&kOffsetKind});
  const std::string sp = path + "/laneSection";
  std::vector<StepRecord> section_starts;  // value unused: drop_repeated_s needs s_m
  std::vector<const XMLElement*> sections;
  for_each_child(lanes, "laneSection", [&](const XMLElement* e) {
    section_starts.push_back({reader.record_s(e, "s", sp) - s0, 0.0});
    sections.push_back(e);
  });
  if (sections.empty()) reader.fail(lanes, path, "no <laneSection>");
  drop_repeated_s(reader, section_starts, sections, sp);

  if (lane_ids.size() != sections.size()) {
    reader.fail(lanes, path,
                "internal: " + std::to_string(lane_ids.size()) + " lanes chosen for " +
                    std::to_string(sections.size()) + " laneSections");
  }
  std::vector<CubicRecord> centre_records;
  std::vector<CubicRecord> width_records;
  std::vector<StepRecord> mu_records;
  LaneData out;
  for (std::size_t i = 0; i < sections.size(); ++i) {
    const XMLElement* section = sections[i];
    const int id = lane_ids[i];
    const int side = id > 0 ? 1 : -1;
    const double begin = section_starts[i].s_m;
    const double end =
        i + 1 < sections.size() ? section_starts[i + 1].s_m : std::max(length, begin) + 1.0;
    // Where the section's values are checked: its part of the road.
    const double check_end = std::max(begin, std::min(end, length));
    const XMLElement* lane = find_lane(section, id);
    if (!lane) {
      reader.fail(section, sp,
                  "no lane with id " + std::to_string(id) +
                      " in the laneSection at s=" + number(begin + s0));
    }
    const std::string lp = sp + "/lane[" + std::to_string(id) + "]";
    // Centre of the chosen lane: laneOffset, plus the full widths of the lanes between it and
    // the centre lane, plus half its own width, on its side of the reference line.
    std::vector<CubicProfile> widths;
    std::vector<double> weights;
    for (int inner = side; inner != id; inner += side) {
      const XMLElement* e = find_lane(section, inner);
      if (!e) reader.fail(section, sp, "lane " + std::to_string(inner) + " is missing");
      widths.push_back(
          lane_width(reader, e, begin, check_end, sp + "/lane[" + std::to_string(inner) + "]"));
      weights.push_back(side);
    }
    const CubicProfile own = lane_width(reader, lane, begin, check_end, lp);
    // A lane may open from (or close to) zero width; one that is closed throughout is not there.
    const CubicExtremes own_range = own.extremes(begin, check_end, 0);
    if (own_range.max <= kClosedLane_m) {
      reader.fail(lane, lp + "/width",
                  "lane " + std::to_string(id) +
                      " has zero width over its whole laneSection at s=" + number(begin + s0));
    }
    if (own_range.min <= kClosedLane_m) {
      // Located at the width record in force where the lane is closed.
      const XMLElement* record = lane->FirstChildElement("width");
      for_each_child(lane, "width", [&](const XMLElement* w) {
        if (begin + w->DoubleAttribute("sOffset") <= own_range.s_at_min_m) record = w;
      });
      reader.warn(record, lp + "/width",
                  "lane " + std::to_string(id) + " has zero width at s=" +
                      number(own_range.s_at_min_m + s0) + " m (it opens or closes there)");
    }
    widths.push_back(own);
    weights.push_back(0.5 * side);
    std::vector<std::pair<double, const CubicProfile*>> terms{{1.0, &offset}};
    for (std::size_t k = 0; k < widths.size(); ++k) terms.emplace_back(weights[k], &widths[k]);
    append_restricted(CubicProfile::sum(terms), begin, end, centre_records);
    append_restricted(own, begin, end, width_records);

    // Friction: the section starts at the default unless the lane's first material starts there.
    std::vector<StepRecord> materials;
    std::vector<const XMLElement*> material_elements;
    const std::string mp = lp + "/material";
    for_each_child(lane, "material", [&](const XMLElement* m) {
      const double at = begin + reader.record_s(m, "sOffset", mp);
      const double friction = reader.required(m, "friction", mp);
      if (!(friction > 0.0 && friction <= kRoadLimits.max_mu)) {
        reader.fail(
            m, mp + "@friction",
            "must lie in (0, " + number(kRoadLimits.max_mu) + "], found " + number(friction));
      }
      materials.push_back({at, friction});
      material_elements.push_back(m);
    });
    drop_repeated_s(reader, materials, material_elements, mp);
    if (materials.empty() || materials.front().s_m > begin) {
      mu_records.push_back({begin, selection.default_mu});
    }
    for (const auto& m : materials) mu_records.push_back(m);

    std::vector<StepRecord> speeds;
    std::vector<const XMLElement*> speed_elements;
    const std::string ep = lp + "/speed";
    for_each_child(lane, "speed", [&](const XMLElement* e) {
      speeds.push_back({begin + reader.record_s(e, "sOffset", ep),
                        speed_in_mps(reader, e, ep, selection.default_speed_limit_mps)});
      speed_elements.push_back(e);
    });
    drop_repeated_s(reader, speeds, speed_elements, ep);
    for (const auto& sp_record : speeds) out.lane_speed.push_back(sp_record);
  }
  try {
    // Each piece is range-checked already; this only guards the sums' coefficients.
    out.lane_offset = CubicProfile(centre_records);
    out.width = CubicProfile(width_records);
    out.mu = StepProfile(mu_records);
  } catch (const std::invalid_argument& e) {
    reader.fail(lanes, path, e.what());
  }
  return out;
}

Road read_road(const Reader& reader, const XMLElement* road, const std::string& id,
               const OpenDriveSelection& selection, const std::vector<int>& lane_ids) {
  const std::string rpath = "road[" + id + "]";
  const PlanView plan = read_plan_view(reader, road, rpath);
  double length = 0.0;
  for (const auto& s : plan.segments) length += s.length_m();
  // The road's own length attribute only restates the planView's; the planView is what is used.
  if (road->Attribute("length")) {
    const double stated = reader.bounded(road, "length", rpath, 0.0, kRoadLimits.max_road_length_m);
    if (std::abs(stated - length) > kSilentJoint_m) {
      reader.warn(road, rpath + "@length",
                  "states " + number(stated) + " m, its planView is " + number(length) +
                      " m long: the planView's length is used");
    }
  }

  RoadProfiles profiles;
  profiles.elevation_m =
      read_cubic_list(reader, road->FirstChildElement("elevationProfile"), "elevation",
                      rpath + "/elevationProfile", plan.s0, length, {&kGradeKind, &kElevationKind});
  profiles.bank_rad =
      read_cubic_list(reader, road->FirstChildElement("lateralProfile"), "superelevation",
                      rpath + "/lateralProfile", plan.s0, length, {&kBankKind});
  const LaneData lanes = read_lanes(reader, road, rpath, plan.s0, length, selection, lane_ids);
  profiles.lane_offset_m = lanes.lane_offset;
  profiles.width_m = lanes.width;
  profiles.mu_x = lanes.mu;
  profiles.mu_y = lanes.mu;

  // Speed: the road type's limit, overridden where the lane states its own.
  const std::string tp = rpath + "/type";
  std::vector<StepRecord> types;
  std::vector<const XMLElement*> type_elements;
  for_each_child(road, "type", [&](const XMLElement* t) {
    const double at = reader.record_s(t, "s", tp) - plan.s0;
    const XMLElement* sp = t->FirstChildElement("speed");
    types.push_back(
        {at, sp ? speed_in_mps(reader, sp, tp + "/speed", selection.default_speed_limit_mps)
                : selection.default_speed_limit_mps});
    type_elements.push_back(t);
  });
  drop_repeated_s(reader, types, type_elements, tp);
  std::vector<StepRecord> speed{{0.0, selection.default_speed_limit_mps}};
  for (const auto& t : types) {
    if (t.s_m <= 0.0) {
      speed.back().value = t.value;  // a type from the road's start on replaces the default
    } else {
      speed.push_back(t);
    }
  }
  StepProfile speed_profile(speed);
  for (std::size_t i = 0; i < lanes.lane_speed.size(); ++i) {
    const double to = i + 1 < lanes.lane_speed.size() ? lanes.lane_speed[i + 1].s_m : length + 1.0;
    if (to > lanes.lane_speed[i].s_m)
      speed_profile.set_range(lanes.lane_speed[i].s_m, to, lanes.lane_speed[i].value);
  }
  profiles.speed_limit_mps = speed_profile;

  try {
    return Road(id, plan.segments, profiles);
  } catch (const std::invalid_argument& e) {
    reader.fail(road, rpath, e.what());
  }
}

// ---- The road network: what a route needs to know of its roads and junctions ----

struct LinkTarget {
  std::string type;  // "road" or "junction" (anything else is refused where it is used)
  std::string id;
  std::string contact;  // "start", "end" or "" (roads only)
  const XMLElement* element = nullptr;
};

std::optional<LinkTarget> link_of(const XMLElement* road, const char* which) {
  const XMLElement* link = road->FirstChildElement("link");
  const XMLElement* e = link ? link->FirstChildElement(which) : nullptr;
  if (!e) return std::nullopt;
  const char* type = e->Attribute("elementType");
  const char* id = e->Attribute("elementId");
  const char* contact = e->Attribute("contactPoint");
  return LinkTarget{type ? type : "", id ? id : "", contact ? contact : "", e};
}

struct LaneLinks {
  std::optional<int> predecessor, successor;
  const XMLElement* element = nullptr;
};

struct SectionLanes {
  double s_m = 0.0;  // from the road's start
  const XMLElement* element = nullptr;
  std::map<int, LaneLinks> lanes;  // every lane but the centre one
};

// One road as driven by a route: which way, and the lane it is entered on.
struct Visit {
  std::string road;
  bool against_s = false;
  int lane = 0;
  bool operator<(const Visit& o) const {
    return std::tie(road, against_s, lane) < std::tie(o.road, o.against_s, o.lane);
  }
};

struct Connection {
  std::string incoming_road, connecting_road, contact;
  std::vector<std::pair<int, int>> lane_links;  // incoming road's lane -> connecting road's
  const XMLElement* element = nullptr;
};

std::string describe(const Visit& v) {
  return "road " + v.road + " lane " + std::to_string(v.lane) +
         (v.against_s ? " (against its s)" : " (with its s)");
}

// A route the map cannot drive: reported where the route file gave the value, or, for a route
// built in code, at the map.
[[noreturn]] void fail_route(const std::optional<ConfigError>& at, const std::string& file,
                             int line, const std::string& key, const std::string& reason) {
  if (at) throw ConfigError(at->file(), at->line(), at->column(), at->key(), reason);
  throw ConfigError(file, line, 0, key, reason);
}

// Roads and junctions of one file, read on demand: a road the route never touches is never
// parsed beyond its id and links.
class Network {
 public:
  Network(const Reader& reader, const Reader& quiet, const XMLElement* root)
      : reader_(reader), quiet_(quiet), root_(root) {
    for_each_child(root, "road", [&](const XMLElement* r) {
      const std::string id = reader.required_text(r, "id", "road");
      if (!roads_.emplace(id, r).second)
        reader.fail(r, "road@id", "duplicate road id '" + id + "'");
      order_.push_back(id);
    });
    for_each_child(root, "junction", [&](const XMLElement* j) {
      const std::string id = reader.required_text(j, "id", "junction");
      std::vector<Connection>& list = junctions_[id];
      const std::string jp = "junction[" + id + "]/connection";
      for_each_child(j, "connection", [&](const XMLElement* c) {
        Connection connection;
        connection.incoming_road = reader.required_text(c, "incomingRoad", jp);
        connection.connecting_road = reader.required_text(c, "connectingRoad", jp);
        const char* contact = c->Attribute("contactPoint");
        connection.contact = contact ? contact : "start";
        connection.element = c;
        for_each_child(c, "laneLink", [&](const XMLElement* l) {
          connection.lane_links.emplace_back(
              static_cast<int>(reader.bounded(l, "from", jp + "/laneLink", -100, 100)),
              static_cast<int>(reader.bounded(l, "to", jp + "/laneLink", -100, 100)));
        });
        list.push_back(std::move(connection));
      });
    });
  }

  const std::vector<std::string>& order() const { return order_; }
  std::size_t junction_count() const { return junctions_.size(); }
  bool has(const std::string& id) const { return roads_.count(id) > 0; }
  const XMLElement* element(const std::string& id) const { return roads_.at(id); }

  [[noreturn]] void fail_no_road(const std::string& id, const std::string& key,
                                 const std::optional<ConfigError>& at = std::nullopt) const {
    std::string known;
    for (const auto& r : order_) known += (known.empty() ? "" : ", ") + r;
    fail_route(at, reader_.file(), root_->GetLineNum(), key,
               "no road with id '" + id + "' in " + reader_.file() + " (it has: " + known + ")");
  }

  // Whether traffic drives the lane with the road's s: right lanes (id < 0) under the road's
  // rule="RHT" (the default), left lanes under "LHT".
  bool traffic_drives_with_s(const std::string& id, int lane) const {
    const char* rule = element(id)->Attribute("rule");
    const bool left_hand = rule && std::strcmp(rule, "LHT") == 0;
    return (lane > 0) == left_hand;
  }

  // The lane sections, as read_lanes reads them (records at the same s merged).
  const std::vector<SectionLanes>& sections(const std::string& id) {
    auto it = sections_.find(id);
    if (it != sections_.end()) return it->second;
    const XMLElement* road = element(id);
    const std::string rpath = "road[" + id + "]";
    const double s0 = plan(id).s0;  // the planView's problems first, as read_road meets them
    const XMLElement* lanes = quiet_.required_child(road, "lanes", rpath);
    const std::string sp = rpath + "/lanes/laneSection";
    std::vector<StepRecord> starts;
    std::vector<const XMLElement*> elements;
    for_each_child(lanes, "laneSection", [&](const XMLElement* e) {
      starts.push_back({quiet_.record_s(e, "s", sp) - s0, 0.0});
      elements.push_back(e);
    });
    if (elements.empty()) quiet_.fail(lanes, rpath + "/lanes", "no <laneSection>");
    drop_repeated_s(quiet_, starts, elements, sp);
    std::vector<SectionLanes> out;
    for (std::size_t i = 0; i < elements.size(); ++i) {
      SectionLanes section{starts[i].s_m, elements[i], {}};
      for (const char* side : {"left", "right"}) {
        for_each_child(elements[i]->FirstChildElement(side), "lane", [&](const XMLElement* lane) {
          const int lane_id = static_cast<int>(quiet_.bounded(lane, "id", sp + "/lane", -100, 100));
          LaneLinks links;
          links.element = lane;
          const XMLElement* link = lane->FirstChildElement("link");
          const auto linked = [&](const char* which) -> std::optional<int> {
            const XMLElement* e = link ? link->FirstChildElement(which) : nullptr;
            if (!e) return std::nullopt;
            return static_cast<int>(quiet_.bounded(
                e, "id", sp + "/lane[" + std::to_string(lane_id) + "]/link/" + which, -100, 100));
          };
          links.predecessor = linked("predecessor");
          links.successor = linked("successor");
          if (lane_id != 0) section.lanes[lane_id] = links;
        });
      }
      out.push_back(std::move(section));
    }
    return sections_.emplace(id, std::move(out)).first->second;
  }

  const PlanView& plan(const std::string& id) {
    auto it = plans_.find(id);
    if (it != plans_.end()) return it->second;
    return plans_.emplace(id, read_plan_view(quiet_, element(id), "road[" + id + "]"))
        .first->second;
  }

  double length_m(const std::string& id) {
    double length = 0.0;
    for (const auto& s : plan(id).segments) length += s.length_m();
    return length;
  }

  // How far the road's reference line turns, driven the visit's way.
  double turn_rad(const Visit& v) {
    const PlanView& p = plan(v.road);
    const double entry = p.segments.front().start().heading_rad;
    const double exit = p.segments.back().end_pose().heading_rad;
    return std::abs(wrap_angle(v.against_s ? entry - exit : exit - entry));
  }

  // The lane driven in each lane section, in file order, entering on v.lane.
  std::vector<int> lanes_through(const Visit& v) {
    const std::vector<SectionLanes>& list = sections(v.road);
    const std::size_t n = list.size();
    std::vector<int> ids(n, 0);
    const std::string sp = "road[" + v.road + "]/lanes/laneSection";
    const std::size_t first = v.against_s ? n - 1 : 0;
    if (!list[first].lanes.count(v.lane)) {
      reader_.fail(list[first].element, sp,
                   "no lane with id " + std::to_string(v.lane) +
                       " in the laneSection at s=" + number(list[first].s_m + plan(v.road).s0) +
                       ", where the route enters " + describe(v));
    }
    ids[first] = v.lane;
    for (std::size_t k = 1; k < n; ++k) {
      const std::size_t from = v.against_s ? n - k : k - 1;
      const std::size_t to = v.against_s ? n - k - 1 : k;
      const LaneLinks& links = list[from].lanes.at(ids[from]);
      const int next = (v.against_s ? links.predecessor : links.successor).value_or(ids[from]);
      if (next == 0 || !list[to].lanes.count(next)) {
        reader_.fail(links.element, sp + "/lane[" + std::to_string(ids[from]) + "]/link",
                     "lane " + std::to_string(ids[from]) + " continues as lane " +
                         std::to_string(next) + ", which the laneSection at s=" +
                         number(list[to].s_m + plan(v.road).s0) + " does not have");
      }
      ids[to] = next;
    }
    return ids;
  }

  // Where a visit can go on, leaving on exit_lane: the roads its link (or a junction's
  // connections) lead to, or, with no link, the roads that link back to it.
  std::vector<Visit> next_visits(const Visit& v, int exit_lane) {
    const XMLElement* road = element(v.road);
    const std::string rpath = "road[" + v.road + "]";
    const char* which = v.against_s ? "predecessor" : "successor";
    const std::string exit_contact = v.against_s ? "start" : "end";
    const std::vector<SectionLanes>& list = sections(v.road);
    const LaneLinks& exit_links = (v.against_s ? list.front() : list.back()).lanes.at(exit_lane);
    const std::optional<int> linked_lane =
        v.against_s ? exit_links.predecessor : exit_links.successor;
    std::vector<Visit> out;
    const std::optional<LinkTarget> link = link_of(road, which);
    if (link && link->type == "road") {
      const std::string key = rpath + "/link/" + which;
      if (!has(link->id))
        reader_.fail(link->element, key,
                     "links to road '" + link->id + "', which the file does not have");
      if (link->contact != "" && link->contact != "start" && link->contact != "end")
        reader_.fail(link->element, key + "@contactPoint",
                     "expected 'start' or 'end', found '" + link->contact + "'");
      // Without a contact point, the usual chain: a successor entered at its start.
      const bool at_end = link->contact.empty() ? v.against_s : link->contact == "end";
      const int lane = linked_lane.value_or(at_end == v.against_s ? exit_lane : -exit_lane);
      out.push_back({link->id, at_end, lane});
      return out;
    }
    if (link && link->type == "junction") {
      const auto it = junctions_.find(link->id);
      if (it == junctions_.end()) {
        reader_.fail(link->element, rpath + "/link/" + which,
                     "links to junction '" + link->id + "', which the file does not have");
      }
      for (const Connection& c : it->second) {
        if (c.incoming_road != v.road || !has(c.connecting_road)) continue;
        const bool at_end = c.contact == "end";
        std::optional<int> lane;
        for (const auto& [from, to] : c.lane_links) {
          if (from == exit_lane) lane = to;
        }
        if (!lane && c.lane_links.empty()) lane = at_end == v.against_s ? exit_lane : -exit_lane;
        if (lane) out.push_back({c.connecting_road, at_end, *lane});
      }
      return out;
    }
    if (link) {
      reader_.fail(link->element, rpath + "/link/" + std::string(which) + "@elementType",
                   "expected 'road' or 'junction', found '" + link->type + "'");
    }
    // No link of its own: roads whose links point back at this end of it.
    for (const std::string& id : order_) {
      if (id == v.road) continue;
      for (const char* back : {"predecessor", "successor"}) {
        const std::optional<LinkTarget> b = link_of(element(id), back);
        if (!b || b->type != "road" || b->id != v.road) continue;
        if (!b->contact.empty() && b->contact != exit_contact) continue;
        // Linked by its predecessor: entered at its start.
        const bool at_end = std::strcmp(back, "successor") == 0;
        out.push_back({id, at_end, at_end == v.against_s ? exit_lane : -exit_lane});
      }
    }
    return out;
  }

 private:
  const Reader& reader_;
  const Reader& quiet_;
  const XMLElement* root_;
  std::map<std::string, const XMLElement*> roads_;
  std::vector<std::string> order_;
  std::map<std::string, std::vector<Connection>> junctions_;
  std::map<std::string, std::vector<SectionLanes>> sections_;
  std::map<std::string, PlanView> plans_;
};

struct RoutePiece {
  Visit visit;
  std::vector<int> lanes;  // per lane section, file order
};

std::string list_of(const std::vector<Visit>& visits) {
  std::string out;
  for (const auto& v : visits) out += (out.empty() ? "" : ", ") + v.road;
  return out;
}

// The visits of the shortest path (by length driven) from start to a visit of road target.
std::vector<Visit> shortest_path(Network& network, const Visit& start, const std::string& target,
                                 const std::optional<ConfigError>& at, const std::string& file,
                                 int line) {
  std::map<Visit, double> cost{{start, 0.0}};
  std::map<Visit, Visit> previous;
  std::set<std::pair<double, Visit>> open{{0.0, start}};
  std::set<Visit> done;
  while (!open.empty()) {
    const auto [c, v] = *open.begin();
    open.erase(open.begin());
    if (!done.insert(v).second) continue;
    if (v.road == target) {
      std::vector<Visit> path{v};
      while (path.back().road != start.road || path.back().against_s != start.against_s ||
             path.back().lane != start.lane) {
        path.push_back(previous.at(path.back()));
      }
      std::reverse(path.begin(), path.end());
      return path;
    }
    // A road the route cannot drive (a broken lane link, a missing road) is no way through.
    std::vector<Visit> nexts;
    double through = 0.0;
    try {
      const std::vector<int> lanes = network.lanes_through(v);
      nexts = network.next_visits(v, v.against_s ? lanes.front() : lanes.back());
      through = c + network.length_m(v.road);
    } catch (const ConfigError&) {
      continue;
    }
    for (const Visit& next : nexts) {
      if (!network.has(next.road)) continue;
      const auto known = cost.find(next);
      if (known != cost.end() && known->second <= through) continue;
      cost[next] = through;
      previous[next] = v;
      open.insert({through, next});
    }
  }
  fail_route(at, file, line, "route.to_road",
             "road " + target + " of " + file + " cannot be reached from " + describe(start));
}

// The road, lane and direction a pose lies on: of every road's lanes where a route can enter
// it (driven the way its traffic rule says), the nearest to the pose among those heading within
// 60 deg of it.
Visit visit_at(Network& network, const Reader& quiet, const OpenDriveSelection& selection,
               const Pose2& pose, const std::optional<ConfigError>& at, const std::string& file,
               int line) {
  std::optional<Visit> best;
  double best_offset_m = 0.0;
  for (const std::string& id : network.order()) {
    for (const bool against_s : {false, true}) {
      std::vector<int> lanes;
      try {
        const auto& sections = network.sections(id);
        for (const auto& [lane, links] : (against_s ? sections.back() : sections.front()).lanes) {
          // Only the lanes traffic drives this way round.
          if (network.traffic_drives_with_s(id, lane) == !against_s) lanes.push_back(lane);
        }
      } catch (const ConfigError&) {
        continue;  // a road the route could not drive is no start
      }
      for (const int lane : lanes) {
        const Visit visit{id, against_s, lane};
        try {
          Road road =
              read_road(quiet, network.element(id), id, selection, network.lanes_through(visit));
          if (against_s) road = reversed_road(road, id);
          MapMatcher matcher(std::make_shared<const Road>(std::move(road)));
          const MatchResult m = matcher.update(pose);
          if (m.status != MatchStatus::kOnMap || std::abs(m.heading_error_rad) > kPi / 3.0)
            continue;
          if (!best || std::abs(m.lateral_offset_m) < best_offset_m) {
            best = visit;
            best_offset_m = std::abs(m.lateral_offset_m);
          }
        } catch (const ConfigError&) {
        } catch (const std::invalid_argument&) {
        }
      }
    }
  }
  if (!best) {
    fail_route(at, file, line, "route.start",
               "no lane of any road in " + file + " is within 8 m of the start pose (" +
                   number(pose.x_m) + ", " + number(pose.y_m) + ") heading within 60 deg of " +
                   number(pose.heading_rad * 180.0 / kPi) + " deg");
  }
  return *best;
}

std::vector<RoutePiece> walk_route(Network& network, const Route& route, const std::string& file,
                                   int line) {
  if (!network.has(route.start_road))
    network.fail_no_road(route.start_road, route.every_road_listed ? "road_id" : "route.start.road",
                         route.start_at);
  if (!route.to_road.empty() && !network.has(route.to_road))
    network.fail_no_road(route.to_road, "route.to_road", route.to_road_at);
  for (const auto& id : route.through) {
    if (!network.has(id))
      network.fail_no_road(id, route.every_road_listed ? "road_id" : "route.through",
                           route.through_at);
  }
  const bool traffic_with_s = network.traffic_drives_with_s(route.start_road, route.start_lane);
  Visit visit{route.start_road,
              route.direction == RouteDirection::kAgainstS ||
                  (route.direction == RouteDirection::kByTraffic && !traffic_with_s),
              route.start_lane};
  std::vector<Visit> path;
  if (route.at_junctions == JunctionChoice::kShortestPath)
    path = shortest_path(network, visit, route.to_road, route.to_road_at, file, line);
  const double max_length_m =
      route.max_length_m > 0.0 ? route.max_length_m : kRoadLimits.max_road_length_m;
  std::size_t listed = 0;
  std::set<std::pair<std::string, bool>> driven;
  std::vector<RoutePiece> pieces;
  double length = 0.0;
  while (true) {
    driven.insert({visit.road, visit.against_s});
    RoutePiece piece{visit, network.lanes_through(visit)};
    const int exit_lane = visit.against_s ? piece.lanes.front() : piece.lanes.back();
    pieces.push_back(std::move(piece));
    length += network.length_m(visit.road);
    if (length >= max_length_m) break;
    if (route.every_road_listed && listed == route.through.size()) break;
    if (!path.empty() && pieces.size() == path.size()) break;
    const std::vector<Visit> next = network.next_visits(visit, exit_lane);
    const auto take = [&](const std::string& id) {
      return std::find_if(next.begin(), next.end(), [&](const Visit& n) { return n.road == id; });
    };
    std::vector<Visit>::const_iterator chosen = next.end();
    if (!path.empty()) {
      chosen = std::find_if(next.begin(), next.end(), [&](const Visit& n) {
        return !(n < path[pieces.size()]) && !(path[pieces.size()] < n);
      });
    } else if (listed < route.through.size() && take(route.through[listed]) != next.end()) {
      chosen = take(route.through[listed++]);
    } else if (route.every_road_listed) {
      const XMLElement* road = network.element(visit.road);
      const XMLElement* link = road->FirstChildElement("link");
      throw ConfigError(
          file, (link ? link : road)->GetLineNum(), 0, "road[" + visit.road + "]/link",
          "road " + visit.road + " is not linked to road " + route.through[listed] +
              (next.empty()
                   ? std::string(" (driven ") + (visit.against_s ? "against" : "with") +
                         " its s, it leads nowhere from lane " + std::to_string(exit_lane) + ")"
                   : " (from lane " + std::to_string(exit_lane) + " it leads to: " + list_of(next) +
                         ")"));
    } else if (next.size() == 1) {
      chosen = next.begin();
    } else if (next.empty()) {
      break;  // a dead end
    } else if (listed < route.through.size()) {
      fail_route(route.through_at, file, network.element(visit.road)->GetLineNum(), "route.through",
                 "road " + route.through[listed] + " is not where " + describe(visit) + " of " +
                     file + " leads (from lane " + std::to_string(exit_lane) +
                     " it leads to: " + list_of(next) + ")");
    } else if (route.at_junctions == JunctionChoice::kStraightest) {
      chosen = std::min_element(next.begin(), next.end(), [&](const Visit& a, const Visit& b) {
        return network.turn_rad(a) < network.turn_rad(b);
      });
    } else {
      break;  // at_junctions: end
    }
    if (chosen == next.end()) break;
    // A route that would drive a road the same way again ends before it (a loop).
    if (driven.count({chosen->road, chosen->against_s})) break;
    visit = *chosen;
  }
  if (listed < route.through.size()) {
    if (route.every_road_listed) {
      throw ConfigError(file, line, 0, "road_id",
                        "the route ends before it reaches road " + route.through[listed]);
    }
    fail_route(route.through_at, file, line, "route.through",
               "the route in " + file + " ends before it reaches road " + route.through[listed]);
  }
  return pieces;
}

// tinyxml2's message without its "Error=XML_ERROR_... ErrorID=14 (0xe) Line number=6: " prefix:
// the location is already in front of the message.
std::string xml_error_text(const tinyxml2::XMLDocument& doc) {
  std::string what;
  switch (doc.ErrorID()) {
    case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT:
      what = "an element is closed by the wrong end tag";
      break;
    case tinyxml2::XML_ERROR_PARSING_ELEMENT:
      what = "an element is not well-formed";
      break;
    case tinyxml2::XML_ERROR_PARSING_ATTRIBUTE:
      what = "an attribute is not well-formed";
      break;
    default:
      what = doc.ErrorName();
  }
  const std::string raw = doc.ErrorStr() ? doc.ErrorStr() : "";
  const std::size_t detail = raw.find(": ", raw.find("Line number="));
  if (raw.find("Line number=") != std::string::npos && detail != std::string::npos)
    what += " (" + raw.substr(detail + 2) + ")";
  return what;
}

}  // namespace

std::string LoadWarning::what() const {
  return config::format_location(file, line, 0, key, "warning: " + reason);
}

namespace {

Road parse_collecting(const std::string& xml_text, const std::string& file_name,
                      const OpenDriveSelection& selection, LoadWarnings& warnings) {
  const Reader reader(file_name, &warnings);
  if (xml_text.find_first_not_of(" \t\r\n") == std::string::npos) {
    throw ConfigError(file_name, 1, 0, "OpenDRIVE",
                      "the file is empty: expected an <OpenDRIVE> document");
  }
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml_text.c_str(), xml_text.size()) != tinyxml2::XML_SUCCESS) {
    throw ConfigError(file_name, std::max(1, doc.ErrorLineNum()), 0, "",
                      "broken XML: " + xml_error_text(doc));
  }
  const XMLElement* root = doc.RootElement();
  if (!root || !is_named(root, "OpenDRIVE")) {
    throw ConfigError(file_name, root ? root->GetLineNum() : 1, 0, root ? root->Name() : "",
                      "the root element must be <OpenDRIVE>");
  }
  const XMLElement* header = reader.required_child(root, "header", "OpenDRIVE");
  const double major = reader.required(header, "revMajor", "header");
  const double minor = reader.required(header, "revMinor", "header");
  if (major != 1.0 || minor < 4.0 || minor > 8.0) {
    // As written (a revision far outside int's range must not be converted to one).
    std::ostringstream revision;
    revision << major << "." << minor;
    reader.fail(header, "header@revMinor",
                "OpenDRIVE " + revision.str() + " is not supported (1.4 to 1.8)");
  }
  if (selection.lane_id == 0) {
    throw ConfigError(file_name, 0, 0, "lane_id",
                      "lane 0 is the centre lane and has no width; "
                      "choose a driving lane (e.g. -1)");
  }
  if (!(selection.default_mu > 0.0 && selection.default_mu <= 2.0) ||
      !(selection.default_speed_limit_mps > 0.0)) {
    throw ConfigError(file_name, 0, 0, "default_mu",
                      "default mu must lie in (0, 2] and the "
                      "default speed limit be > 0");
  }

  // The network is read quietly: the roads the route drives are read again, with warnings.
  LoadWarnings unused;
  const Reader quiet(file_name, &unused);
  Network network(reader, quiet, root);
  Route route = selection.route;
  if (route.start_road.empty() && !route.start_pose) {
    if (selection.road_ids.empty()) {
      if (network.order().size() != 1) {
        const std::size_t junctions = network.junction_count();
        throw ConfigError(file_name, root->GetLineNum(), 0, "road_id",
                          "the file has " + std::to_string(network.order().size()) + " roads" +
                              (junctions > 0 ? " and " + std::to_string(junctions) +
                                                   (junctions == 1 ? " junction" : " junctions")
                                             : std::string()) +
                              ": give a route (a start road and lane, and the choices at "
                              "junctions), or a chain of linked roads in driving order, by id");
      }
      route.start_road = network.order().front();
    } else {
      route.start_road = selection.road_ids.front();
      route.through.assign(selection.road_ids.begin() + 1, selection.road_ids.end());
    }
    route.start_lane = selection.lane_id;
    route.every_road_listed = true;
  }
  if (route.start_pose) {
    const Visit start = visit_at(network, quiet, selection, *route.start_pose, route.start_at,
                                 file_name, root->GetLineNum());
    route.start_road = start.road;
    route.start_lane = start.lane;
    route.direction = start.against_s ? RouteDirection::kAgainstS : RouteDirection::kWithS;
  }
  const std::vector<RoutePiece> pieces = walk_route(network, route, file_name, root->GetLineNum());
  std::vector<Road> chain;
  std::string name;
  for (const RoutePiece& piece : pieces) {
    const std::string& id = piece.visit.road;
    Road road = read_road(reader, network.element(id), id, selection, piece.lanes);
    const std::string piece_name = piece.visit.against_s ? id + "(against s)" : id;
    chain.push_back(piece.visit.against_s ? reversed_road(road, piece_name) : std::move(road));
    if (chain.size() > 1) {
      // Where roads meet, the driving line may be off by the rounding of the file's digits;
      // more than that (up to chain_roads' limit) loads with a warning, as inside one road.
      const Road& before = chain[chain.size() - 2];
      const CurvePoint end = before.lane(before.length_m());
      const CurvePoint start = chain.back().lane(0.0);
      const double gap = std::hypot(end.x_m - start.x_m, end.y_m - start.y_m);
      const double kink = std::abs(wrap_angle(end.heading_rad - start.heading_rad));
      if (gap > kSilentJoint_m || kink > kSilentJointKink_rad) {
        reader.warn(network.element(id), "road[" + id + "]",
                    "the route's lane starts " + number(gap) + " m and " + number(kink) +
                        " rad off where it leaves road " + pieces[chain.size() - 2].visit.road);
      }
    }
    name += (name.empty() ? "" : "+") + piece_name;
  }
  if (chain.size() == 1 && !pieces.front().visit.against_s) return chain.front();
  try {
    return chain_roads(chain, name);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(file_name, root->GetLineNum(), 0, "route", e.what());
  }
}

}  // namespace

Road parse_opendrive(const std::string& xml_text, const std::string& file_name,
                     const OpenDriveSelection& selection, LoadWarnings* warnings) {
  // Warnings are passed on only once the road has loaded: a refused file shows its error alone.
  LoadWarnings collected;
  Road road = parse_collecting(xml_text, file_name, selection, collected);
  for (auto& warning : collected) {
    if (warnings) {
      warnings->push_back(std::move(warning));
    } else {
      std::cerr << warning.what() << "\n";
    }
  }
  return road;
}

Road load_opendrive(const std::string& path, const OpenDriveSelection& selection,
                    LoadWarnings* warnings) {
  return parse_opendrive(config::read_config_file(path), path, selection, warnings);
}

}  // namespace leanguard::road
