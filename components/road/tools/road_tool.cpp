// road_tool: inspect a road file. Prints the segments, the sampled profile along s (CSV),
// or map-matches one world pose. Exit 2 on a bad file, like every LeanGuard process.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>

#include "components/common/config/config_error.hpp"
#include "components/road/horizon.hpp"
#include "components/road/map_matcher.hpp"
#include "components/road/road_file.hpp"

namespace {

using namespace leanguard::road;

void print_summary(const Road& road) {
  std::printf("road '%s': %.6f m, %zu segments\n", road.name().c_str(), road.length_m(),
              road.segments().size());
  for (std::size_t k = 0; k < road.segments().size(); ++k) {
    const Segment& seg = road.segments()[k];
    const CurvePoint a = seg.evaluate(0.0);
    const CurvePoint b = seg.evaluate(seg.length_m());
    std::printf(
        "  %3zu %-10s s=%10.3f len=%9.3f start=(%.3f, %.3f, %.5f rad) end=(%.3f, %.3f, %.5f rad) "
        "kappa %.6f -> %.6f 1/m%s\n",
        k, seg.kind(), road.segment_start_s(k), seg.length_m(), a.x_m, a.y_m, a.heading_rad, b.x_m,
        b.y_m, b.heading_rad, a.curvature_1pm, b.curvature_1pm,
        seg.is_reversed() ? " (traced against the file's s)" : "");
  }
}

void print_profile(const Road& road, double from, double to, double ds) {
  std::printf(
      "s_m,x_m,y_m,heading_rad,curvature_1pm,dcurvature_ds_1pm2,bank_rad,grade_rad,mu_x,mu_y,"
      "speed_limit_mps,width_m,lane_offset_m\n");
  const auto first = static_cast<long long>(std::ceil(from / ds));
  for (long long k = first; static_cast<double>(k) * ds <= to; ++k) {
    const double s = static_cast<double>(k) * ds;
    const HorizonSample h = horizon_sample(road, s);
    std::printf("%.3f,%.6f,%.6f,%.9f,%.9g,%.9g,%.9g,%.9g,%.4g,%.4g,%.4g,%.4g,%.6f\n", s, h.x_m,
                h.y_m, h.heading_rad, h.curvature_1pm, h.dcurvature_ds_1pm2, h.bank_rad,
                h.grade_rad, h.mu_x, h.mu_y, h.speed_limit_mps, h.width_m,
                road.surface(s).lane_offset_m);
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Inspect a LeanGuard road (YAML or OpenDRIVE): segments, profile along s, or a "
      "map-matching query."};
  std::string file;
  OpenDriveSelection selection;
  double ds = 1.0;
  double from = 0.0;
  double to = -1.0;
  bool summary = false;
  std::vector<double> match;
  app.add_option("road", file, "road file (.yaml or .xodr)")->required();
  std::string route_file;
  std::string at_junctions = "end";
  app.add_option("--road-id", selection.road_ids,
                 "OpenDRIVE road id(s), in driving order (a chain: every road listed)");
  app.add_option("--lane", selection.lane_id, "OpenDRIVE driving lane id (default -1)");
  app.add_option("--route", route_file, "OpenDRIVE route file (docs/road.md, \"Routes\")");
  app.add_option("--start-road", selection.route.start_road,
                 "OpenDRIVE route: start road (on --lane, driven as its traffic rule says)");
  std::vector<double> start_pose;
  app.add_option("--start-pose", start_pose,
                 "OpenDRIVE route: start on the lane this pose lies on (x_m y_m heading_deg)")
      ->expected(3);
  app.add_option("--through", selection.route.through,
                 "OpenDRIVE route: roads to take where the network branches, in order");
  app.add_option("--at-junctions", at_junctions,
                 "OpenDRIVE route: past the --through roads, end or straightest (default end)")
      ->check(CLI::IsMember({"end", "straightest"}));
  app.add_option("--to-road", selection.route.to_road,
                 "OpenDRIVE route: the shortest path to this road, ending with it");
  app.add_option("--max-length", selection.route.max_length_m,
                 "OpenDRIVE route: end once the route is this long, in m")
      ->check(CLI::PositiveNumber);
  app.add_option("--ds", ds, "profile step in m (default 1)")->check(CLI::PositiveNumber);
  app.add_option("--from", from, "profile start s in m");
  app.add_option("--to", to, "profile end s in m (default: road end)");
  app.add_flag("--summary", summary, "list the segments only");
  app.add_option("--match", match, "map-match x_m y_m heading_deg")->expected(3);
  CLI11_PARSE(app, argc, argv);
  const bool route_flags = !selection.route.through.empty() || !selection.route.to_road.empty() ||
                           selection.route.max_length_m > 0.0 || app.count("--at-junctions") > 0;
  if (!start_pose.empty()) {
    selection.route.start_pose =
        Pose2{start_pose[0], start_pose[1], start_pose[2] * std::numbers::pi / 180.0};
  }
  const bool route_start = !selection.route.start_road.empty() || !start_pose.empty();
  if (route_start || route_flags) {
    if (!route_file.empty() || !selection.road_ids.empty() || !route_start ||
        (!start_pose.empty() && (!selection.route.start_road.empty() || app.count("--lane") > 0))) {
      std::cerr << "road_tool: a route is --route FILE, or --start-road with --lane (or "
                   "--start-pose) with --through, --at-junctions, --to-road, --max-length; not "
                   "with --road-id\n";
      return 2;
    }
    selection.route.start_lane = selection.lane_id;
    selection.route.at_junctions = !selection.route.to_road.empty() ? JunctionChoice::kShortestPath
                                   : at_junctions == "straightest"  ? JunctionChoice::kStraightest
                                                                    : JunctionChoice::kEnd;
  }

  try {
    if (!route_file.empty()) {
      if (!selection.road_ids.empty() || app.count("--lane") > 0) {
        std::cerr << "road_tool: --route FILE names its start road and lane; drop --road-id and "
                     "--lane\n";
        return 2;
      }
      selection.route = load_route_file(route_file);
    }
    const auto road = std::make_shared<const Road>(load_road_file(file, selection));
    if (summary) {
      print_summary(*road);
    } else if (!match.empty()) {
      MapMatcher matcher(road);
      const MatchResult r =
          matcher.update({match[0], match[1], match[2] * std::numbers::pi / 180.0});
      std::printf("%s s=%.6f lateral_offset=%.6f reference_offset=%.6f heading_error=%.6f rad\n",
                  r.status == MatchStatus::kOnMap ? "on-map" : "off-map", r.s_m, r.lateral_offset_m,
                  r.reference_offset_m, r.heading_error_rad);
    } else {
      print_profile(*road, std::max(0.0, from),
                    to < 0.0 ? road->length_m() : std::min(to, road->length_m()), ds);
    }
  } catch (const leanguard::config::ConfigError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "road_tool: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
