#pragma once
// ASAM OpenDRIVE 1.4-1.8 import: one road (or a chain of linked roads) and one driving lane.
// Read: planView (line, arc, spiral, poly3, paramPoly3), elevationProfile (grade),
// lateralProfile superelevation (bank; OpenDRIVE's roll about s has docs/model.md's sign, so
// bank_rad = superelevation), laneOffset and lane widths (the lane centre's offset and the
// lane's width), lane material friction (mu_x = mu_y = friction), road type / lane speed.
// Everything else (objects, signals, junction geometry, road marks) is ignored.
// Every problem is a config::ConfigError naming file, line and element/attribute.

#include <string>
#include <vector>

#include "components/road/road.hpp"

namespace leanguard::road {

struct OpenDriveSelection {
  // One road id, or several roads in driving order, each linked to the next (successor of
  // road k is road k+1, or predecessor of road k+1 is road k; junction connecting roads
  // included). Empty: the file must contain exactly one road.
  std::vector<std::string> road_ids;
  // Driving lane (OpenDRIVE lane id, != 0). It is driven in the direction of increasing s;
  // -1 is the first lane right of the reference line, the usual choice under RHT.
  int lane_id = -1;
  // Used where the file gives no friction or speed.
  double default_mu = 0.8;
  double default_speed_limit_mps = 100.0 / 3.6;
};

Road load_opendrive(const std::string& path, const OpenDriveSelection& selection);
Road parse_opendrive(const std::string& xml_text, const std::string& file_name,
                     const OpenDriveSelection& selection);

}  // namespace leanguard::road
