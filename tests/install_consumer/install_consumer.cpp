// The installed libraries against truths the shipped files state themselves:
//  1. LeanGuard::road loads the installed straight_circle_r60 road; at the middle of its arc the
//     curvature is 1 / radius_m as the file writes it (read here with yaml-cpp, not the loader);
//  2. LeanGuard::risk on the installed paper vehicle: the steady safe speed on that flat circle
//     at the file's mu_y is the point-mass closed form sqrt(mu g R);
//  3. LeanGuard::arbiter reads the installed warning levels, which rise from low to strong;
//  4. LeanGuard::idl: a RoadPosition carrying that curvature survives a CDR round trip.
// Prints one line per check; exit 0 when all hold, 1 otherwise.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <exception>
#include <string>

#include "components/arbiter/arbiter_config.hpp"
#include "components/risk/risk.hpp"
#include "components/road/road_file.hpp"
#include "components/vehicle/vehicle_parameters_yaml.hpp"
#include "leanguard_idl/RoadPosition.h"
#include "leanguard_idl/RoadPositionPubSubTypes.h"

namespace {

constexpr double kG_mps2 = 9.80665;
constexpr double kPi = 3.14159265358979323846;
int failures = 0;

// Nine significant digits: enough to see a mismatch in the checks below.
std::string num(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", value);
  return text;
}

void check(bool ok, const std::string& what) {
  std::printf("%s: %s\n", ok ? "ok" : "FAIL", what.c_str());
  if (!ok) ++failures;
}

}  // namespace

int main() try {
  namespace lg = leanguard;
  const std::string config = LEANGUARD_INSTALLED_CONFIG_DIR;
  const std::string road_file = config + "/roads/straight_circle_r60.yaml";

  // 1. The file's own statement of its geometry: a straight of length_m, then the arc.
  const YAML::Node file = YAML::LoadFile(road_file);
  const double straight_m = file["segments"][0]["length_m"].as<double>();
  const double radius_m = file["segments"][1]["radius_m"].as<double>();
  const double mu = file["defaults"]["mu_y"].as<double>();
  const lg::road::Road road = lg::road::load_road_file(road_file);
  const double mid_arc_s_m = straight_m + radius_m * kPi / 2.0;
  const double curvature_1pm = road.reference(mid_arc_s_m).curvature_1pm;
  check(std::abs(curvature_1pm - 1.0 / radius_m) < 1e-12,
        "road: " + road.name() + " curvature at s = " + num(mid_arc_s_m) + " m is " +
            num(curvature_1pm) + " 1/m, 1/R = " + num(1.0 / radius_m));

  // 2. The paper vehicle as the risk tests' oracle vehicle (tests/unit/risk/risk_test_support.hpp):
  // no pneumatic trail, so the lateral force splits with the loads. What remains between it and
  // the point mass are the r^2 terms of the leaned masses (tests/unit/risk/advice_test.cpp):
  // +0.33 % at R = 60 m as measured, hence the 0.5 % bound.
  lg::model::VehicleParameters parameters =
      lg::model::load_vehicle_parameters(config + "/vehicles/paper.yaml");
  parameters.front_tyre.pneumatic_trail_m = 0.0;
  parameters.rear_tyre.pneumatic_trail_m = 0.0;
  const lg::risk::RiskVehicle vehicle(parameters);
  check(vehicle.valid(), "risk: the installed paper vehicle is valid" +
                             (vehicle.valid() ? std::string() : " (" + vehicle.problem() + ")"));
  lg::risk::HorizonPoint point;
  point.s_m = mid_arc_s_m;
  point.curvature_1pm = curvature_1pm;
  point.mu_x = point.mu_y = mu;
  const double safe_mps = lg::risk::safe_speed_mps(vehicle, point, 0.0, 1.0, 1.0);
  const double closed_form_mps = std::sqrt(mu * kG_mps2 * radius_m);
  check(std::abs(safe_mps / closed_form_mps - 1.0) < 5e-3,
        "risk: safe speed " + num(safe_mps) + " m/s, sqrt(mu g R) = " + num(closed_form_mps) +
            " m/s");

  // 3. The warning levels every node shares.
  const lg::arbiter::Thresholds levels = lg::arbiter::load_thresholds_file(config + "/risk.yaml");
  check(levels.low.utilization < levels.medium.utilization &&
            levels.medium.utilization < levels.strong.utilization,
        "arbiter: installed levels rise (" + num(levels.low.utilization) + ", " +
            num(levels.medium.utilization) + ", " + num(levels.strong.utilization) + ")");

  // 4. The wire type, serialised and read back through its generated type support.
  lg::msg::RoadPosition sent;
  sent.vehicle_id(7);
  sent.s_m(mid_arc_s_m);
  sent.curvature_1pm(curvature_1pm);
  lg::msg::RoadPositionPubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&sent)());
  lg::msg::RoadPosition received;
  const bool round_trip = type.serialize(&sent, &payload) && type.deserialize(&payload, &received);
  check(round_trip && received.vehicle_id() == 7 && received.s_m() == mid_arc_s_m &&
            received.curvature_1pm() == curvature_1pm,
        "idl: RoadPosition survives a CDR round trip");

  std::printf("%d failed\n", failures);
  return failures == 0 ? 0 : 1;
} catch (const std::exception& e) {
  std::fprintf(stderr, "install_consumer: %s\n", e.what());
  return 1;
}
