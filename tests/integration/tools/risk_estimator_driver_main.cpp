// risk_estimator_driver: drives a real risk_estimator process (lockstep QoS) and checks its
// answers. Plays the plant and road_map for several vehicles at once: VehicleStates at known
// operating points, RoadPositions with the road library's quantities at known s, and
// RoadHorizons cut by the road library (a new one at half use, as road_map does). Odd vehicles
// send the position before the state and a new horizon after the position that names it, so
// that the node's join and its wait for the named horizon are exercised. Checks:
//   - every state gets exactly one RiskAssessment: same vehicle and seq, source stamp = the
//     state's publish stamp (with the state's sim time), every number equal to the risk
//     library's answer computed here for the same values, to the bit; HORIZON_OK / SHORT as
//     the horizon covers the preview or not;
//   - a vehicle whose positions name no horizon, or a horizon that does not cover it, gets
//     HORIZON_MISSING / HORIZON_STALE with zero preview fields;
//   - invalid states, positions and horizons get no assessment, and the node's health shows
//     them (and the partners they orphaned) in samples_dropped.
// Exit 0 when every check passed, 1 otherwise.
#include <fastdds/dds/core/condition/WaitSet.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "components/arbiter/arbiter_config.hpp"
#include "components/common/dds/clock.hpp"
#include "components/common/dds/endpoints.hpp"
#include "components/common/dds/node.hpp"
#include "components/fields/field_table.hpp"
#include "components/risk/horizon_adapter.hpp"
#include "components/risk/risk.hpp"
#include "components/risk_estimator/risk_estimator_config.hpp"
#include "components/road/horizon.hpp"
#include "components/road/road_file.hpp"
#include "components/vehicle/vehicle_parameters_yaml.hpp"
#include "components/wire/csv_reader.hpp"
#include "components/wire/wire_fields.hpp"
#include "leanguard_idl/RiskAssessment.h"
#include "leanguard_idl/RoadHorizon.h"
#include "leanguard_idl/RoadPosition.h"
#include "leanguard_idl/VehicleState.h"
#include "tests/integration/tools/driver_support.hpp"

namespace leanguard {
namespace {

constexpr std::uint32_t kMarksVehicle = 50;     // missing, stale and short horizons
constexpr std::uint32_t kInvalidVehicle = 900;  // invalid samples, then one valid pair
// With road_map in the loop: states until the first assessment, because the driver cannot see
// whether road_map's writers have matched risk_estimator's readers (volatile topics).
constexpr std::uint32_t kWarmUpVehicle = 77;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// What the node must publish for one state: computed here from the same values.
struct Expected {
  msg::Stamp source_stamp;
  bool answered = false;
  bool expect_answer = true;
  msg::RiskStatus status = msg::RISK_INVALID_INPUT;
  msg::HorizonStatus horizon_status = msg::HORIZON_MISSING;
  double mu_x = 0.0, mu_y = 0.0;
  double s_m = 0.0, speed_mps = 0.0, ax_mps2 = 0.0;  // the assessed state's, on the horizon's axis
  risk::RiskAssessment library;                      // the library's own answer
};

struct VehicleRun {
  double s0_m = 0.0;
  double step_m = 0.0;
  double speed_mps = 0.0;
  bool position_first = false;
  std::uint64_t horizon_seq = 0;
  road::Horizon horizon;  // the newest sent
  std::map<std::uint64_t, Expected> states;
};

class Driver {
 public:
  Driver(const road::Road& road, double preview_m, risk::AdviceOptions levels)
      : road_(road), preview_m_(preview_m), levels_(levels) {}

  int failures() const { return failures_; }
  std::size_t assessments() const { return assessments_; }
  std::size_t bits_compared() const { return bits_compared_; }
  std::vector<double>& latencies_us() { return latencies_us_; }
  std::map<int, std::size_t>& horizon_marks() { return horizon_marks_; }

  void fail(const std::string& what) {
    if (++failures_ <= 30) std::fprintf(stderr, "risk_estimator_driver: FAIL: %s\n", what.c_str());
  }

  static msg::VehicleState state(std::uint32_t vehicle, std::uint64_t seq, double speed_mps,
                                 double roll_rad) {
    msg::VehicleState st;
    st.vehicle_id(vehicle);
    st.header().source_seq(seq);
    const double t = 0.01 * static_cast<double>(seq);
    st.header().source_stamp(dds::stamp_now(t));
    st.header().publish_stamp().sim_time_s(t);
    st.speed_mps(speed_mps);
    st.ax_mps2(-0.4 + 0.1 * std::sin(t));
    st.ay_mps2(1.0);
    st.roll_rad(roll_rad);
    st.roll_rate_radps(0.02);
    st.chest_lean_rad(0.05 * std::sin(3.0 * t));
    st.chest_lean_rate_radps(0.15 * std::cos(3.0 * t));
    st.yaw_rate_radps(0.1);
    return st;
  }

  msg::RoadPosition position(std::uint32_t vehicle, std::uint64_t seq, double s_m,
                             std::uint64_t horizon_seq) const {
    const road::HorizonSample at = road::horizon_sample(road_, s_m);
    msg::RoadPosition p;
    p.vehicle_id(vehicle);
    p.header().source_seq(seq);
    p.status(msg::MATCH_ON_MAP);
    p.s_m(s_m);
    p.curvature_1pm(at.curvature_1pm);
    p.dcurvature_1pm2(at.dcurvature_ds_1pm2);
    p.bank_rad(at.bank_rad);
    p.grade_rad(at.grade_rad);
    p.mu_x_map(at.mu_x);
    p.mu_y_map(at.mu_y);
    p.speed_limit_mps(at.speed_limit_mps);
    p.road_width_m(at.width_m);
    p.horizon_seq(horizon_seq);
    return p;
  }

  static msg::RoadHorizon to_wire(std::uint32_t vehicle, std::uint64_t horizon_seq,
                                  const road::Horizon& h, double road_length_m) {
    return testing::to_wire(vehicle, horizon_seq, h, road_length_m);
  }

  // The risk library's answer for a state at a position with a horizon (nullptr: none
  // named), written from docs/model.md / the IDL independently of the node's code.
  Expected expect(const risk::RiskVehicle& vehicle, const msg::VehicleState& st,
                  const msg::RoadPosition& p, const road::Horizon* h) const {
    Expected e;
    e.source_stamp = st.header().publish_stamp();
    e.source_stamp.sim_time_s(st.header().source_stamp().sim_time_s());
    risk::OperatingPoint op;
    op.speed_mps = st.speed_mps();
    op.longitudinal_acceleration_mps2 = st.ax_mps2();
    op.curvature_1pm = p.curvature_1pm();
    op.dcurvature_ds_1pm2 = p.dcurvature_1pm2();
    op.chest_lean_rad = st.chest_lean_rad();
    op.chest_lean_rate_radps = st.chest_lean_rate_radps();
    op.bank_rad = p.bank_rad();
    op.mu_x_max = p.mu_x_map();
    op.mu_y_max = p.mu_y_map();
    op.measured_roll_rad = st.roll_rad();
    const double s = p.s_m();
    // The node's window: preview_length_m, or at speed LOW's stopping distance u t_r + u^2 / 2a
    // (the node's levels: --thresholds, or the library's defaults without a thresholds file).
    const double u = std::abs(st.speed_mps());
    const double window_m = std::max(preview_m_, u * levels_.low.reaction_time_s +
                                                     u * u / (2.0 * levels_.low.deceleration_mps2));
    bool preview = false;
    if (h == nullptr) {
      e.horizon_status = msg::HORIZON_MISSING;
    } else if (h->samples.empty() || s < h->s_begin_m() || s > h->s_end_m()) {
      e.horizon_status = msg::HORIZON_STALE;
    } else {
      e.horizon_status = h->s_end_m() < s + window_m ? msg::HORIZON_SHORT : msg::HORIZON_OK;
      preview = true;
    }
    if (preview) {
      std::vector<risk::HorizonPoint> window;
      for (const road::HorizonSample& x : h->samples) {
        if (x.s_m >= s && x.s_m <= s + window_m) window.push_back(risk::to_horizon_point(x));
      }
      e.library = risk::assess(vehicle, op, s, window, {}, levels_);
    } else {
      e.library.now = risk::assess_roll(vehicle, op);
    }
    switch (e.library.now.status) {
      case risk::RiskStatus::kOk:
        e.status = msg::RISK_OK;
        break;
      case risk::RiskStatus::kNoAdmissibleLean:
        e.status = msg::RISK_NO_ADMISSIBLE_LEAN;
        break;
      case risk::RiskStatus::kInvalidInput:
        e.status = msg::RISK_INVALID_INPUT;
        break;
    }
    if (!preview) e.library.ahead = risk::PreviewResult{};
    e.mu_x = op.mu_x_max;
    e.mu_y = op.mu_y_max;
    e.s_m = s;
    e.speed_mps = st.speed_mps();
    e.ax_mps2 = st.ax_mps2();
    return e;
  }

  void check(const msg::RiskAssessment& a, std::map<std::uint32_t, VehicleRun>& runs) {
    const std::string id = "vehicle " + std::to_string(a.vehicle_id()) + " seq " +
                           std::to_string(a.header().source_seq());
    latencies_us_.push_back(
        static_cast<double>(dds::monotonic_ns() - a.header().source_stamp().monotonic_ns()) * 1e-3);
    auto run = runs.find(a.vehicle_id());
    if (run == runs.end()) return fail(id + ": unknown vehicle");
    auto it = run->second.states.find(a.header().source_seq());
    if (it == run->second.states.end()) return fail(id + ": no such state was sent");
    Expected& e = it->second;
    if (!e.expect_answer) return fail(id + ": assessed an invalid sample");
    if (e.answered) return fail(id + ": assessed twice");
    e.answered = true;
    ++assessments_;
    ++horizon_marks_[static_cast<int>(a.horizon_status())];
    const risk::RollAssessment& now = e.library.now;
    const risk::PreviewResult& ahead = e.library.ahead;
    const risk::AdviceResult& advice = e.library.advice;
    const bool valid = e.status != msg::RISK_INVALID_INPUT;
    const bool found = valid && ahead.exceedance_found;
    // The wire carries no infinity: the node's documented caps (docs/risk_estimator.md).
    const auto cap = [](double x, double c) { return std::isfinite(x) ? x : c; };
    // Decelerations: anything beyond 1e3 m/s^2 is reported as 1e3 (unreachable).
    const auto decel = [](double x) { return std::isfinite(x) ? std::min(x, 1.0e3) : 1.0e3; };
    const bool previewed =
        valid && (e.horizon_status == msg::HORIZON_OK || e.horizon_status == msg::HORIZON_SHORT);
    // The hazard-anchored advice: the library's answer, 0 everywhere without a hazard.
    const bool hazard = previewed && advice.status == risk::RiskStatus::kOk && advice.hazard_ahead;
    // What the node must send, field by field, from the library's answer: every number zero
    // for an invalid input, the preview's zero without a usable horizon.
    fields::RiskAssessment want;
    want.vehicle_id = a.vehicle_id();
    want.seq = a.header().source_seq();
    want.source_stamp = {e.source_stamp.sim_time_s(), e.source_stamp.monotonic_ns(),
                         e.source_stamp.realtime_ns()};
    want.status = static_cast<fields::RiskStatus>(e.status);
    want.horizon_status = static_cast<fields::HorizonStatus>(e.horizon_status);
    if (valid) {
      want.mu_x_map = e.mu_x;
      want.mu_y_map = e.mu_y;
      want.phi_equ_rad = now.phi_equ_rad;
      want.phi_min_rad = now.phi_min_rad;
      want.phi_max_rad = now.phi_max_rad;
      want.util_equ_front = now.utilization_equ.front;
      want.util_equ_rear = now.utilization_equ.rear;
      want.util_now_front = now.utilization_measured.front;
      want.util_now_rear = now.utilization_measured.rear;
      want.margin_rad = now.roll_margin_rad;
      want.s_m = e.s_m;
      want.speed_mps = e.speed_mps;
      want.ax_mps2 = e.ax_mps2;
    }
    want.exceedance_ahead = previewed && found;
    if (want.exceedance_ahead) {
      want.exceed_distance_m = ahead.exceedance_distance_m;
      want.exceed_time_s = cap(ahead.exceedance_time_s, 1.0e6);
    }
    if (previewed) {
      want.peak_util = ahead.peak_utilization;
      want.peak_distance_m = ahead.peak_distance_m;
      want.safe_speed_mps = cap(ahead.safe_speed_mps, risk::kMaxSafeSpeed_mps);
      want.required_decel_mps2 = decel(ahead.required_deceleration_mps2);
    }
    want.hazard_ahead = hazard;
    if (hazard) {
      want.hazard_start_s_m = advice.hazard.start_s_m;
      want.hazard_end_s_m = advice.hazard.end_s_m;
      want.hazard_binding_s_m = advice.hazard.binding_s_m;
      want.hazard_safe_speed_mps = advice.hazard.recommended_speed_mps;
      want.envelope_low_mps = advice.envelope_low_mps;
      want.envelope_medium_mps = advice.envelope_medium_mps;
      want.envelope_strong_mps = advice.envelope_strong_mps;
      want.hazard_required_decel_mps2 = decel(advice.required_deceleration_mps2);
    }
    const auto got = wire::from_message<fields::RiskAssessment>(a);
    if (!fields::all_finite(fields::kRiskAssessmentFields, got))
      fail(id + ": a number is not finite");
    if (const char* field = fields::first_difference(fields::kRiskAssessmentFields, got, want)) {
      std::string text = id + ": " + field + " differs from the library's answer:";
      wire::visit_fields(a, [&](const std::string& name, const auto& value) {
        if (name == field) text += " got " + wire::recorded_text(value);
      });
      msg::RiskAssessment expected;
      wire::to_message(want, expected);
      wire::visit_fields(expected, [&](const std::string& name, const auto& value) {
        if (name == field) text += ", expected " + wire::recorded_text(value);
      });
      fail(text);
    }
    bits_compared_ += wire::column_names(fields::kRiskAssessmentFields).size();
    if (hazard) ++hazards_;
    if (previewed && found) ++exceedances_;
  }

  std::size_t exceedances() const { return exceedances_; }
  std::size_t hazards() const { return hazards_; }

 private:
  const road::Road& road_;
  double preview_m_;
  risk::AdviceOptions levels_;
  int failures_ = 0;
  std::size_t assessments_ = 0;
  std::size_t bits_compared_ = 0;
  std::size_t exceedances_ = 0;
  std::size_t hazards_ = 0;
  std::vector<double> latencies_us_;
  std::map<int, std::size_t> horizon_marks_;
};

int run(int argc, char** argv) {
  std::string road_file;
  std::string vehicle_file;
  std::string override_file;
  std::uint32_t override_id = 0;
  std::uint32_t vehicles = 2;
  std::uint64_t samples = 300;
  double preview_m = 150.0;
  std::string thresholds_file;
  double timeout_s = 10.0;
  bool road_map_loop = false;
  dds::NodeSpec spec{"risk_estimator_driver",
                     "test tool: drives risk_estimator and checks its answers"};
  spec.add_options = [&](CLI::App& app) {
    app.add_option("--road", road_file, "the road the vehicles ride")
        ->required()
        ->check(CLI::ExistingFile);
    app.add_option("--vehicle-file", vehicle_file, "the node's vehicle_file")
        ->required()
        ->check(CLI::ExistingFile);
    app.add_option("--override-id", override_id, "a vehicle_id of the node's vehicle_overrides");
    app.add_option("--override-file", override_file, "its vehicle_file")->check(CLI::ExistingFile);
    app.add_option("--vehicles", vehicles, "vehicles driven at once")->check(CLI::Range(1u, 8u));
    app.add_option("--samples", samples, "states per vehicle")->check(CLI::Range(4ull, 100000ull));
    app.add_option("--preview", preview_m, "the node's preview_length_m");
    app.add_option("--thresholds", thresholds_file,
                   "the node's risk_thresholds_file (default: none, the library's levels)")
        ->check(CLI::ExistingFile);
    app.add_option("--timeout", timeout_s, "seconds to wait for each answer");
    app.add_flag("--road-map-loop", road_map_loop,
                 "a real road_map answers the states: send states only, check the node "
                 "against the positions and horizons road_map published");
  };
  return dds::run_node(argc, argv, spec, [&](dds::NodeContext& node) {
    using namespace std::chrono;
    const road::Road road = road::load_road_file(road_file);
    const risk::RiskVehicle default_vehicle(model::load_vehicle_parameters(vehicle_file));
    std::unique_ptr<risk::RiskVehicle> override_vehicle;
    if (!override_file.empty()) {
      override_vehicle =
          std::make_unique<risk::RiskVehicle>(model::load_vehicle_parameters(override_file));
    }
    const auto vehicle_for = [&](std::uint32_t id) -> const risk::RiskVehicle& {
      return override_vehicle && id == override_id ? *override_vehicle : default_vehicle;
    };
    road::HorizonConfig horizon_config;  // road_map's default: 1 m grid, 300 m
    const risk::AdviceOptions levels =
        thresholds_file.empty()
            ? risk::AdviceOptions{}
            : risk_estimator::advice_options(arbiter::load_thresholds_file(thresholds_file));
    Driver driver(road, preview_m, levels);
    std::map<std::uint32_t, VehicleRun> runs;
    for (std::uint32_t v = 1; v <= vehicles; ++v) {
      VehicleRun r;
      r.step_m = 0.5 + 0.4 * static_cast<double>(v);
      r.speed_mps = 14.0 + 3.0 * static_cast<double>(v);
      r.position_first = v % 2 == 1;
      // The last vehicle rides into the road's end (short horizons).
      r.s0_m = v == vehicles ? road.length_m() - 2.0 - r.step_m * static_cast<double>(samples)
                             : 5.0 + (road.length_m() - 400.0) * static_cast<double>(v - 1) /
                                         static_cast<double>(vehicles);
      r.s0_m = std::max(r.s0_m, 1.0);
      runs.emplace(v, std::move(r));
    }
    runs.emplace(kMarksVehicle, VehicleRun{});
    runs.emplace(kInvalidVehicle, VehicleRun{});

    dds::Writer<msg::VehicleState> states(node.participant, &node.counters);
    dds::Writer<msg::RoadPosition> positions(node.participant, &node.counters);
    dds::Writer<msg::RoadHorizon> horizons(node.participant, &node.counters);
    dds::Reader<msg::RiskAssessment> assessments(node.participant, &node.counters);
    dds::Reader<msg::ComponentHealth> health(node.participant, &node.counters);
    // With road_map in the loop: what it answered, to compute the expected assessments from.
    std::optional<dds::Reader<msg::RoadPosition>> map_positions;
    std::optional<dds::Reader<msg::RoadHorizon>> map_horizons;
    std::map<std::pair<std::uint32_t, std::uint64_t>, msg::RoadPosition> seen_positions;
    std::map<std::pair<std::uint32_t, std::uint64_t>, road::Horizon> seen_horizons;
    std::vector<msg::RiskAssessment> held;  // checked once road_map's answers are all in
    std::map<std::pair<std::uint32_t, std::uint64_t>, msg::VehicleState> sent_states;
    bool warmed_up = false;
    std::uint64_t warm_up_states = 0;
    if (road_map_loop) {
      map_positions.emplace(node.participant, &node.counters);
      map_horizons.emplace(node.participant, &node.counters);
      runs.erase(kMarksVehicle);
      runs.erase(kInvalidVehicle);
    }
    node.counters.set_state(health::ProcessState::kRunning);
    // States are not transient local: every reader (and, in the loop, road_map's writers)
    // must be matched before the first one is sent.
    const int state_readers = road_map_loop ? 2 : 1;
    const bool map_matched = !road_map_loop || (map_positions->wait_for_writers(1, seconds(20)) &&
                                                map_horizons->wait_for_writers(1, seconds(20)));
    if (!states.wait_for_readers(state_readers, seconds(20)) ||
        !positions.wait_for_readers(1, seconds(20)) || !horizons.wait_for_readers(1, seconds(20)) ||
        !assessments.wait_for_writers(1, seconds(20)) || !map_matched) {
      std::fprintf(stderr, "risk_estimator_driver: the nodes did not match within 20 s\n");
      return 1;
    }
    eprosima::fastdds::dds::WaitSet waitset;
    waitset.attach_condition(assessments.data_condition());
    const auto take_all = [&] {
      if (road_map_loop) {
        map_positions->take_each([&](const msg::RoadPosition& p, const auto&) {
          seen_positions[{p.vehicle_id(), p.header().source_seq()}] = p;
        });
        map_horizons->take_each([&](const msg::RoadHorizon& h, const auto&) {
          road::Horizon r;
          r.ds_m = h.ds_m();
          r.first_index = h.first_index();
          for (std::size_t i = 0; i < h.samples().size(); ++i) {
            const msg::HorizonSample& x = h.samples()[i];
            road::HorizonSample o;
            o.s_m = static_cast<double>(h.first_index() + static_cast<std::int64_t>(i)) * h.ds_m();
            o.curvature_1pm = x.curvature_1pm();
            o.dcurvature_ds_1pm2 = x.dcurvature_1pm2();
            o.bank_rad = x.bank_rad();
            o.mu_x = x.mu_x_map();
            o.mu_y = x.mu_y_map();
            r.samples.push_back(o);
          }
          seen_horizons[{h.vehicle_id(), h.horizon_seq()}] = std::move(r);
        });
        assessments.take_each([&](const msg::RiskAssessment& a, const auto&) {
          if (a.vehicle_id() == kWarmUpVehicle) {
            warmed_up = true;
            return;
          }
          runs.at(a.vehicle_id()).states[a.header().source_seq()].answered = true;
          driver.latencies_us().push_back(
              static_cast<double>(dds::monotonic_ns() - a.header().source_stamp().monotonic_ns()) *
              1e-3);
          held.push_back(a);
        });
        return;
      }
      assessments.take_each([&](const msg::RiskAssessment& a, const auto&) {
        if (a.vehicle_id() == kWarmUpVehicle) {
          warmed_up = true;
          return;
        }
        driver.check(a, runs);
      });
    };
    const auto wait_until = [&](auto done) {
      return testing::wait_until(waitset, node.loop, timeout_s, take_all, done);
    };
    const auto answered = [&](std::uint32_t vehicle, std::uint64_t seq) {
      return runs.at(vehicle).states.at(seq).answered;
    };
    // Sends one state/position pair (the horizon, if any, is the caller's) and records what
    // the node must answer.
    const auto send_pair = [&](msg::VehicleState st, msg::RoadPosition p, const road::Horizon* h,
                               bool position_first, bool expect_answer) {
      VehicleRun& r = runs.at(st.vehicle_id());
      const std::uint64_t seq = st.header().source_seq();
      if (position_first && !positions.write(p)) driver.fail("write refused");
      if (!states.write(st)) driver.fail("write refused");
      if (!position_first && !positions.write(p)) driver.fail("write refused");
      Expected e = driver.expect(vehicle_for(st.vehicle_id()), st, p, h);
      e.expect_answer = expect_answer;
      r.states[seq] = e;
    };

    // 0. The samples below must find every endpoint matched both ways, whatever this side's
    // matched status says: a reader drops what a writer it has not matched yet sends, and
    // risk_estimator's writer sends nothing to a reader it has not matched. A vehicle of its
    // own is sent, one pair every 100 ms, until its assessment comes back.
    if (!road_map_loop) {
      msg::RoadHorizon wire =
          Driver::to_wire(kWarmUpVehicle, 1, road::build_horizon(road, 50.0), road.length_m());
      if (!horizons.write(wire)) driver.fail("write refused");
      for (std::uint64_t k = 1; k <= 100 && !warmed_up; ++k) {
        msg::VehicleState st = Driver::state(kWarmUpVehicle, k, 15.0, 0.1);
        msg::RoadPosition p = driver.position(kWarmUpVehicle, k, 50.0, 1);
        if (!states.write(st) || !positions.write(p)) driver.fail("write refused");
        ++warm_up_states;
        const auto until = steady_clock::now() + milliseconds(100);
        wait_until([&] { return warmed_up || steady_clock::now() > until; });
      }
      if (!warmed_up) driver.fail("no assessment of the warm-up vehicle within 10 s");
    }

    // 1. Invalid samples of every kind: dropped and counted, never assessed. Each orphans its
    // partner, which the valid pair 4 makes stale: 3 invalid + 3 orphans + 1 horizon = 7.
    if (!road_map_loop) {
      const std::uint32_t v = kInvalidVehicle;
      msg::VehicleState st = Driver::state(v, 1, 15.0, 0.1);
      st.speed_mps(kNaN);
      send_pair(st, driver.position(v, 1, 50.0, 0), nullptr, false, false);
      msg::RoadPosition p = driver.position(v, 2, 51.0, 0);
      p.mu_y_map(kInf);
      send_pair(Driver::state(v, 2, 15.0, 0.1), p, nullptr, false, false);
      st = Driver::state(v, 3, 15.0, 0.1);
      st.speed_mps(500.0);
      send_pair(st, driver.position(v, 3, 52.0, 0), nullptr, true, false);
      msg::RoadHorizon bad =
          Driver::to_wire(v, 1, road::build_horizon(road, 50.0), road.length_m());
      bad.samples()[10].mu_x_map(kNaN);
      if (!horizons.write(bad)) driver.fail("write refused");
      send_pair(Driver::state(v, 4, 15.0, 0.1), driver.position(v, 4, 53.0, 0), nullptr, false,
                true);
      if (!wait_until([&] { return answered(v, 4); }))
        driver.fail("no assessment for the valid pair after the invalid samples");
    }

    // 2. Horizon marks: none named (MISSING), one that does not cover the vehicle (STALE),
    // one that ends before the preview (SHORT).
    if (!road_map_loop) {
      const std::uint32_t v = kMarksVehicle;
      send_pair(Driver::state(v, 1, 20.0, 0.05), driver.position(v, 1, 400.0, 0), nullptr, false,
                true);
      const road::Horizon h = road::build_horizon(road, 100.0, horizon_config);
      msg::RoadHorizon wire = Driver::to_wire(v, 1, h, road.length_m());
      if (!horizons.write(wire)) driver.fail("write refused");
      send_pair(Driver::state(v, 2, 20.0, 0.05), driver.position(v, 2, 450.0, 1), &h, false, true);
      send_pair(Driver::state(v, 3, 20.0, 0.05), driver.position(v, 3, 300.0, 1), &h, true, true);
      if (!wait_until([&] { return answered(v, 1) && answered(v, 2) && answered(v, 3); }))
        driver.fail("horizon marks: assessments missing");
    }

    if (road_map_loop) {
      const road::CurvePoint lane = road.lane(10.0);
      for (std::uint64_t k = 1; k <= 100 && !warmed_up; ++k) {
        msg::VehicleState st = Driver::state(kWarmUpVehicle, k, 10.0, 0.0);
        st.x_m(lane.x_m);
        st.y_m(lane.y_m);
        st.yaw_rad(lane.heading_rad);
        states.write(st);
        ++warm_up_states;
        const auto until = steady_clock::now() + milliseconds(100);
        wait_until([&] { return warmed_up || steady_clock::now() > until; });
      }
      if (!warmed_up) driver.fail("no assessment of the warm-up vehicle within 10 s");
    }

    // 3. The ride: every vehicle one step at a time, new horizons at half use.
    std::size_t horizons_sent = 0;
    for (std::uint64_t k = 1; k <= samples && !node.loop.stop_requested(); ++k) {
      for (auto& [vehicle, r] : runs) {
        if (vehicle == kMarksVehicle || vehicle == kInvalidVehicle) continue;
        const double s = r.s0_m + r.step_m * static_cast<double>(k - 1);
        const bool renew =
            r.horizon_seq == 0 ||
            (!r.horizon.reaches_road_end &&
             s >= r.horizon.s_begin_m() + 0.5 * (r.horizon.s_end_m() - r.horizon.s_begin_m()));
        msg::RoadHorizon wire;
        if (renew && !road_map_loop) {
          r.horizon = road::build_horizon(road, s, horizon_config);
          wire = Driver::to_wire(vehicle, ++r.horizon_seq, r.horizon, road.length_m());
          ++horizons_sent;
          // road_map's order (horizon first) for even vehicles; after the position for odd
          // ones, so that the node has to wait for the horizon the position names.
          if (!r.position_first && !horizons.write(wire)) driver.fail("write refused");
        }
        const double curvature = road::horizon_sample(road, s).curvature_1pm;
        // A roll near the steady-state one, so utilizations are those of a real ride.
        const double roll = -std::atan(curvature * r.speed_mps * r.speed_mps / 9.81) +
                            0.03 * std::sin(static_cast<double>(k) / 7.0);
        if (road_map_loop) {
          // On the lane centre at s: road_map matches it and answers with position and horizon.
          const road::CurvePoint lane = road.lane(s);
          msg::VehicleState st = Driver::state(vehicle, k, r.speed_mps, roll);
          st.x_m(lane.x_m);
          st.y_m(lane.y_m);
          st.yaw_rad(lane.heading_rad);
          if (!states.write(st)) driver.fail("write refused");
          sent_states[{vehicle, k}] = st;
          r.states[k] = Expected{};
          continue;
        }
        send_pair(Driver::state(vehicle, k, r.speed_mps, roll),
                  driver.position(vehicle, k, s, r.horizon_seq), &r.horizon, r.position_first,
                  true);
        if (renew && !road_map_loop && r.position_first && !horizons.write(wire))
          driver.fail("write refused");
      }
      const bool all = wait_until([&] {
        for (const auto& [vehicle, r] : runs) {
          if (vehicle == kMarksVehicle || vehicle == kInvalidVehicle) continue;
          if (!r.states.at(k).answered) return false;
        }
        return true;
      });
      if (!all) {
        driver.fail("step " + std::to_string(k) + ": assessments missing after " +
                    std::to_string(timeout_s) + " s");
        break;
      }
    }
    // A late duplicate or an assessment of an invalid sample would show here.
    std::this_thread::sleep_for(milliseconds(300));
    take_all();
    if (road_map_loop) {
      // Expected from what road_map said: the position of each state and the horizon it names.
      for (auto& [key, st] : sent_states) {
        auto p = seen_positions.find(key);
        if (p == seen_positions.end()) {
          driver.fail("road_map gave no position for vehicle " + std::to_string(key.first) +
                      " seq " + std::to_string(key.second));
          continue;
        }
        auto h = seen_horizons.find({key.first, p->second.horizon_seq()});
        const road::Horizon* horizon = h == seen_horizons.end() ? nullptr : &h->second;
        if (!horizon) driver.fail("road_map's named horizon never arrived");
        runs.at(key.first).states[key.second] =
            driver.expect(vehicle_for(key.first), st, p->second, horizon);
      }
      // Latency was taken on arrival; check() runs now and must not add its own.
      const std::size_t on_arrival = driver.latencies_us().size();
      for (const msg::RiskAssessment& a : held) driver.check(a, runs);
      driver.latencies_us().resize(on_arrival);
    }

    // The node's own account: the invalid samples and their orphans were counted, every
    // vehicle is tracked.
    const std::optional<msg::ComponentHealth> last_health =
        testing::health_after(health, "risk_estimator", dds::monotonic_ns());
    if (!last_health) driver.fail("no health sample from risk_estimator after the run");
    const std::uint64_t dropped = last_health ? last_health->samples_dropped() : 0;
    const std::uint32_t tracked = last_health ? last_health->vehicles() : 0;
    // In the loop only the warm-up's first states may have lost their positions.
    // Alone, the 7 below, plus at most one state and one position for each warm-up pair that
    // went unanswered (it reached the node while its partner did not).
    const std::uint64_t expected_dropped = road_map_loop ? 0 : 7;
    const std::uint32_t expected_vehicles = road_map_loop ? vehicles + 1 : vehicles + 3;
    const std::uint64_t warm_up_orphans = warm_up_states > 0 ? 2 * (warm_up_states - 1) : 0;
    if (road_map_loop ? dropped >= warm_up_states
                      : dropped < expected_dropped || dropped > expected_dropped + warm_up_orphans) {
      driver.fail("risk_estimator reports " + std::to_string(dropped) + " dropped, expected " +
                  std::to_string(expected_dropped));
    }
    if (tracked != expected_vehicles) {
      driver.fail("risk_estimator reports " + std::to_string(tracked) + " vehicles, expected " +
                  std::to_string(expected_vehicles));
    }
    std::size_t expected_answers = 0;
    for (const auto& [vehicle, r] : runs) {
      for (const auto& [seq, e] : r.states) {
        if (e.expect_answer) ++expected_answers;
        if (e.expect_answer && !e.answered) {
          driver.fail("vehicle " + std::to_string(vehicle) + " seq " + std::to_string(seq) +
                      ": never assessed");
        }
      }
    }
    if (driver.assessments() != expected_answers) {
      driver.fail(std::to_string(driver.assessments()) + " assessments for " +
                  std::to_string(expected_answers) + " valid states");
    }
    auto& marks = driver.horizon_marks();
    if (road_map_loop ? marks[msg::HORIZON_OK] == 0
                      : (!marks[msg::HORIZON_MISSING] || !marks[msg::HORIZON_STALE] ||
                         !marks[msg::HORIZON_SHORT] || !marks[msg::HORIZON_OK])) {
      driver.fail("not every horizon status was seen");
    }
    std::printf(
        "risk_estimator_driver: %u vehicles x %llu states%s -> %zu assessments "
        "(%zu numbers identical to the risk library, %zu with an exceedance ahead, %zu with a "
        "hazard), %zu horizons; horizon OK/MISSING/STALE/SHORT %zu/%zu/%zu/%zu\n",
        vehicles, static_cast<unsigned long long>(samples),
        road_map_loop ? " via road_map" : " + marks + invalid", driver.assessments(),
        driver.bits_compared(), driver.exceedances(), driver.hazards(), horizons_sent,
        marks[msg::HORIZON_OK], marks[msg::HORIZON_MISSING], marks[msg::HORIZON_STALE],
        marks[msg::HORIZON_SHORT]);
    testing::print_latency("risk_estimator_driver", "assessment", driver.latencies_us(),
                           last_health);
    std::printf("risk_estimator_driver: %d failures\n", driver.failures());
    return driver.failures() == 0 ? 0 : 1;
  });
}

}  // namespace
}  // namespace leanguard

int main(int argc, char** argv) {
  return leanguard::run(argc, argv);
}
