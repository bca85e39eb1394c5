#include "components/road/opendrive.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <optional>
#include <stdexcept>

#include "components/common/config/config_error.hpp"
#include "components/common/config/config_file.hpp"

namespace leanguard::road {
namespace {

using config::ConfigError;
using tinyxml2::XMLElement;

// Records of one road must join within this; a larger gap is a broken file, not rounding.
constexpr double kMaxGeometryGap_m = 0.05;
constexpr double kMaxSGap_m = 1e-3;

// Locates every error at an element: "file:line: road[7]/planView/geometry@length: reason".
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const XMLElement* element, const std::string& key,
                         const std::string& reason) const {
    throw ConfigError(file_, element ? element->GetLineNum() : 0, 0, key, reason);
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

  CubicRecord cubic(const XMLElement* e, const char* s_attribute, const std::string& path,
                    double s_shift) const {
    return {required(e, s_attribute, path) + s_shift, required(e, "a", path),
            required(e, "b", path), required(e, "c", path), required(e, "d", path)};
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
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

// Piecewise cubic from sorted records; out-of-order s is the file's error at that element.
CubicProfile cubic_profile(const Reader& reader, const std::vector<CubicRecord>& records,
                           const std::vector<const XMLElement*>& elements, const std::string& path,
                           double fallback) {
  if (records.empty()) return CubicProfile(fallback);
  for (std::size_t i = 1; i < records.size(); ++i) {
    if (!(records[i].s_m > records[i - 1].s_m))
      reader.fail(elements[i], path, "s must increase from one record to the next");
  }
  return CubicProfile(records);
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
  if (is_named(shape, "line")) return LineGeometry{};
  if (is_named(shape, "arc")) return ArcGeometry{reader.required(shape, "curvature", p)};
  if (is_named(shape, "spiral")) {
    return SpiralGeometry{reader.required(shape, "curvStart", p),
                          reader.required(shape, "curvEnd", p)};
  }
  if (is_named(shape, "poly3")) {
    return Poly3Geometry{reader.required(shape, "a", p), reader.required(shape, "b", p),
                         reader.required(shape, "c", p), reader.required(shape, "d", p)};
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
    (void)length;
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
  PlanView out;
  double expected_s = 0.0;
  for_each_child(plan, "geometry", [&](const XMLElement* g) {
    const std::string gp = path + "/geometry";
    const double s = reader.required(g, "s", gp);
    const Pose2 start{reader.required(g, "x", gp), reader.required(g, "y", gp),
                      reader.required(g, "hdg", gp)};
    const double length = reader.required(g, "length", gp);
    if (!(length > 0.0))
      reader.fail(g, gp + "@length", "must be > 0, found " + std::to_string(length));
    if (out.segments.empty()) {
      out.s0 = s;
    } else {
      if (std::abs(s - expected_s) > kMaxSGap_m) {
        reader.fail(g, gp + "@s",
                    "s=" + std::to_string(s) +
                        " does not continue the previous "
                        "record, which ends at s=" +
                        std::to_string(expected_s));
      }
      const Pose2 end = out.segments.back().end_pose();
      const double gap = std::hypot(end.x_m - start.x_m, end.y_m - start.y_m);
      if (gap > kMaxGeometryGap_m) {
        reader.fail(g, gp,
                    "starts " + std::to_string(gap) +
                        " m away from where the previous "
                        "geometry ends");
      }
    }
    expected_s = s + length;
    const Geometry shape = read_shape(reader, g, gp, length);
    try {
      out.segments.emplace_back(start, length, shape);
    } catch (const std::invalid_argument& e) {
      reader.fail(g, gp, e.what());
    }
  });
  if (out.segments.empty()) reader.fail(plan, path, "planView has no <geometry>");
  return out;
}

CubicProfile read_cubic_list(const Reader& reader, const XMLElement* parent, const char* name,
                             const std::string& path, double s0) {
  std::vector<CubicRecord> records;
  std::vector<const XMLElement*> elements;
  for_each_child(parent, name, [&](const XMLElement* e) {
    records.push_back(reader.cubic(e, "s", path + "/" + name, -s0));
    elements.push_back(e);
  });
  return cubic_profile(reader, records, elements, path + "/" + name, 0.0);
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
  if (!(value > 0.0)) reader.fail(e, path + "@max", "must be > 0");
  const char* unit = e->Attribute("unit");
  if (!unit || std::strcmp(unit, "m/s") == 0) return value;
  if (std::strcmp(unit, "km/h") == 0) return value / 3.6;
  if (std::strcmp(unit, "mph") == 0) return value * 0.44704;
  reader.fail(e, path + "@unit", "unknown speed unit '" + std::string(unit) + "'");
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

CubicProfile lane_width(const Reader& reader, const XMLElement* lane, double section_s,
                        const std::string& path) {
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
  return cubic_profile(reader, records, elements, path + "/width", 0.0);
}

LaneData read_lanes(const Reader& reader, const XMLElement* road, const std::string& rpath,
                    double s0, double length, const OpenDriveSelection& selection) {
  const std::string path = rpath + "/lanes";
  const XMLElement* lanes = reader.required_child(road, "lanes", rpath);
  const CubicProfile offset = read_cubic_list(reader, lanes, "laneOffset", path, s0);
  std::vector<const XMLElement*> sections;
  for_each_child(lanes, "laneSection", [&](const XMLElement* e) { sections.push_back(e); });
  if (sections.empty()) reader.fail(lanes, path, "no <laneSection>");

  const int id = selection.lane_id;
  const int side = id > 0 ? 1 : -1;
  std::vector<CubicRecord> centre_records;
  std::vector<CubicRecord> width_records;
  std::vector<StepRecord> mu_records;
  LaneData out;
  double previous_s = -1.0;
  for (std::size_t i = 0; i < sections.size(); ++i) {
    const XMLElement* section = sections[i];
    const std::string sp = path + "/laneSection";
    const double begin = reader.required(section, "s", sp) - s0;
    if (!(begin > previous_s)) reader.fail(section, sp + "@s", "laneSection s must increase");
    previous_s = begin;
    const double end = i + 1 < sections.size() ? reader.required(sections[i + 1], "s", sp) - s0
                                               : std::max(length, begin) + 1.0;
    const XMLElement* lane = find_lane(section, id);
    if (!lane) {
      reader.fail(section, sp,
                  "no lane with id " + std::to_string(id) +
                      " in the laneSection at s=" + std::to_string(begin + s0));
    }
    const std::string lp = sp + "/lane[" + std::to_string(id) + "]";
    // Centre of the chosen lane: laneOffset, plus the full widths of the lanes between it and
    // the centre lane, plus half its own width, on its side of the reference line.
    std::vector<CubicProfile> widths;
    std::vector<double> weights;
    for (int inner = side; inner != id; inner += side) {
      const XMLElement* e = find_lane(section, inner);
      if (!e) reader.fail(section, sp, "lane " + std::to_string(inner) + " is missing");
      widths.push_back(lane_width(reader, e, begin, sp + "/lane[" + std::to_string(inner) + "]"));
      weights.push_back(side);
    }
    const CubicProfile own = lane_width(reader, lane, begin, lp);
    widths.push_back(own);
    weights.push_back(0.5 * side);
    std::vector<std::pair<double, const CubicProfile*>> terms{{1.0, &offset}};
    for (std::size_t k = 0; k < widths.size(); ++k) terms.emplace_back(weights[k], &widths[k]);
    append_restricted(CubicProfile::sum(terms), begin, end, centre_records);
    append_restricted(own, begin, end, width_records);

    // Friction: the section starts at the default unless the lane's first material starts there.
    std::vector<StepRecord> materials;
    for_each_child(lane, "material", [&](const XMLElement* m) {
      const std::string mp = lp + "/material";
      const double at = begin + reader.required(m, "sOffset", mp);
      const double friction = reader.required(m, "friction", mp);
      if (!(friction > 0.0 && friction <= 2.0))
        reader.fail(m, mp + "@friction", "must lie in (0, 2], found " + std::to_string(friction));
      if (!materials.empty() && !(at > materials.back().s_m))
        reader.fail(m, mp + "@sOffset", "sOffset must increase");
      materials.push_back({at, friction});
    });
    if (materials.empty() || materials.front().s_m > begin) {
      mu_records.push_back({begin, selection.default_mu});
    }
    for (const auto& m : materials) mu_records.push_back(m);

    std::vector<StepRecord> speeds;
    for_each_child(lane, "speed", [&](const XMLElement* e) {
      const std::string ep = lp + "/speed";
      speeds.push_back({begin + reader.required(e, "sOffset", ep),
                        speed_in_mps(reader, e, ep, selection.default_speed_limit_mps)});
    });
    for (const auto& sp_record : speeds) out.lane_speed.push_back(sp_record);
  }
  out.lane_offset = CubicProfile(centre_records);
  out.width = CubicProfile(width_records);
  try {
    out.mu = StepProfile(mu_records);
  } catch (const std::invalid_argument& e) {
    reader.fail(lanes, path, e.what());
  }
  return out;
}

Road read_road(const Reader& reader, const XMLElement* road, const std::string& id,
               const OpenDriveSelection& selection) {
  const std::string rpath = "road[" + id + "]";
  const PlanView plan = read_plan_view(reader, road, rpath);
  double length = 0.0;
  for (const auto& s : plan.segments) length += s.length_m();

  RoadProfiles profiles;
  profiles.elevation_m = read_cubic_list(reader, road->FirstChildElement("elevationProfile"),
                                         "elevation", rpath + "/elevationProfile", plan.s0);
  profiles.bank_rad = read_cubic_list(reader, road->FirstChildElement("lateralProfile"),
                                      "superelevation", rpath + "/lateralProfile", plan.s0);
  const LaneData lanes = read_lanes(reader, road, rpath, plan.s0, length, selection);
  profiles.lane_offset_m = lanes.lane_offset;
  profiles.width_m = lanes.width;
  profiles.mu_x = lanes.mu;
  profiles.mu_y = lanes.mu;

  // Speed: the road type's limit, overridden where the lane states its own.
  std::vector<StepRecord> speed{{0.0, selection.default_speed_limit_mps}};
  for_each_child(road, "type", [&](const XMLElement* t) {
    const std::string tp = rpath + "/type";
    const double at = reader.required(t, "s", tp) - plan.s0;
    const XMLElement* sp = t->FirstChildElement("speed");
    const double value =
        sp ? speed_in_mps(reader, sp, tp + "/speed", selection.default_speed_limit_mps)
           : selection.default_speed_limit_mps;
    if (at <= speed.back().s_m) {
      if (at < speed.back().s_m) reader.fail(t, tp + "@s", "road type s must increase");
      speed.back().value = value;
    } else {
      speed.push_back({at, value});
    }
  });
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

struct Link {
  std::string type, id, contact;
};

std::optional<Link> link_of(const XMLElement* road, const char* which) {
  const XMLElement* link = road->FirstChildElement("link");
  const XMLElement* e = link ? link->FirstChildElement(which) : nullptr;
  if (!e) return std::nullopt;
  const char* type = e->Attribute("elementType");
  const char* id = e->Attribute("elementId");
  const char* contact = e->Attribute("contactPoint");
  return Link{type ? type : "", id ? id : "", contact ? contact : ""};
}

void check_linked(const Reader& reader, const XMLElement* from, const std::string& from_id,
                  const XMLElement* to, const std::string& to_id) {
  const auto successor = link_of(from, "successor");
  if (successor && successor->type == "road" && successor->id == to_id) {
    if (successor->contact == "end") {
      reader.fail(from, "road[" + from_id + "]/link/successor@contactPoint",
                  "road " + to_id + " is entered at its end (driven against its s): not supported");
    }
    return;
  }
  const auto predecessor = link_of(to, "predecessor");
  if (predecessor && predecessor->type == "road" && predecessor->id == from_id) {
    if (predecessor->contact == "start") {
      reader.fail(to, "road[" + to_id + "]/link/predecessor@contactPoint",
                  "road " + from_id +
                      " would be left at its start (driven against its s): not "
                      "supported");
    }
    return;
  }
  reader.fail(from, "road[" + from_id + "]/link",
              "road " + from_id + " is not linked to road " + to_id +
                  " (no successor or predecessor link between them)");
}

}  // namespace

Road parse_opendrive(const std::string& xml_text, const std::string& file_name,
                     const OpenDriveSelection& selection) {
  const Reader reader(file_name);
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml_text.c_str(), xml_text.size()) != tinyxml2::XML_SUCCESS) {
    const char* what = doc.ErrorStr();
    throw ConfigError(file_name, doc.ErrorLineNum(), 0, "",
                      std::string("broken XML: ") + (what ? what : "parse error"));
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
    reader.fail(header, "header@revMinor",
                "OpenDRIVE " + std::to_string(static_cast<int>(major)) + "." +
                    std::to_string(static_cast<int>(minor)) + " is not supported (1.4 to 1.8)");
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

  std::map<std::string, const XMLElement*> roads;
  std::vector<std::string> order;
  for_each_child(root, "road", [&](const XMLElement* r) {
    const std::string id = reader.required_text(r, "id", "road");
    if (!roads.emplace(id, r).second) reader.fail(r, "road@id", "duplicate road id '" + id + "'");
    order.push_back(id);
  });
  std::vector<std::string> ids = selection.road_ids;
  if (ids.empty()) {
    if (order.size() != 1) {
      throw ConfigError(
          file_name, root->GetLineNum(), 0, "road_id",
          "the file has " + std::to_string(order.size()) + " roads: choose one (or a chain) by id");
    }
    ids = order;
  }
  std::vector<Road> chain;
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const auto it = roads.find(ids[k]);
    if (it == roads.end()) {
      std::string known;
      for (const auto& id : order) known += (known.empty() ? "" : ", ") + id;
      throw ConfigError(file_name, root->GetLineNum(), 0, "road_id",
                        "no road with id '" + ids[k] + "' (the file has: " + known + ")");
    }
    if (k > 0) check_linked(reader, roads.at(ids[k - 1]), ids[k - 1], it->second, ids[k]);
    chain.push_back(read_road(reader, it->second, ids[k], selection));
  }
  if (chain.size() == 1) return chain.front();
  std::string name;
  for (const auto& id : ids) name += (name.empty() ? "" : "+") + id;
  try {
    return chain_roads(chain, name);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(file_name, root->GetLineNum(), 0, "road_id", e.what());
  }
}

Road load_opendrive(const std::string& path, const OpenDriveSelection& selection) {
  return parse_opendrive(config::read_config_file(path), path, selection);
}

}  // namespace leanguard::road
