#pragma once
// ASAM OpenDRIVE 1.4-1.8 import: one road (or a chain of linked roads) and one driving lane.
// Read: planView (line, arc, spiral, poly3, paramPoly3), elevationProfile (grade),
// lateralProfile superelevation (bank; OpenDRIVE's roll about s has docs/model.md's sign, so
// bank_rad = superelevation), laneOffset and lane widths (the lane centre's offset and the
// lane's width), lane material friction (mu_x = mu_y = friction), road type / lane speed.
// Everything else (objects, signals, junction geometry, road marks) is ignored.
// Every problem is a config::ConfigError naming file, line and element/attribute; every value is
// checked against kRoadLimits (road_limits.hpp). Irregularities other tools accept (records at
// the same s, zero-length geometries, small joint gaps, lanes opening from zero width) load with
// a LoadWarning.

#include <string>
#include <vector>

#include "components/road/road.hpp"
#include "components/road/route.hpp"

namespace leanguard::road {

struct OpenDriveSelection {
  // One road id, or several roads in driving order, each linked to the next by a road link or
  // through a junction (a chain: the route that lists every road). Empty, and no route: the
  // file must contain exactly one road.
  std::vector<std::string> road_ids;
  // Driving lane (OpenDRIVE lane id, != 0) on the first road of road_ids, driven as the road's
  // traffic rule says (route.hpp); -1 is the first lane right of the reference line.
  int lane_id = -1;
  // A route through the network (start_road not empty): replaces road_ids and lane_id.
  Route route = {};
  // Used where the file gives no friction or speed.
  double default_mu = 0.8;
  double default_speed_limit_mps = 100.0 / 3.6;
};

// An irregularity the loader accepted (docs/road.md, "OpenDRIVE import"), located like a
// ConfigError.
struct LoadWarning {
  std::string file;
  int line = 0;
  std::string key;
  std::string reason;
  // "file:line: key: warning: reason"
  std::string what() const;
};
using LoadWarnings = std::vector<LoadWarning>;

// Warnings go to `warnings`, or, when it is null, one a line to std::cerr (what a user of
// road_tool, road_map or a scenario sees); only for a road that loads (a refused file's error
// stands alone).
Road load_opendrive(const std::string& path, const OpenDriveSelection& selection,
                    LoadWarnings* warnings = nullptr);
Road parse_opendrive(const std::string& xml_text, const std::string& file_name,
                     const OpenDriveSelection& selection, LoadWarnings* warnings = nullptr);

}  // namespace leanguard::road
