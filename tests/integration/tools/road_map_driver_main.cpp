// road_map_driver: drives a real road_map process (lockstep QoS) and checks its answers.
// Publishes VehicleStates at known (s, lateral offset) of the road, computed with the road
// library, for several vehicles interleaved, one step at a time (it waits for every vehicle's
// RoadPosition of step k before step k+1). Checks:
//   - every state gets exactly one RoadPosition: same vehicle and seq, source stamp = the
//     state's publish stamp, s and offset within 1 mm, road quantities = the library's at s;
//   - horizons arrive per vehicle with horizon_seq 1, 2, ..., on the absolute grid
//     (first_index * ds at or behind the triggering state), the first at the first match and
//     each next one at the first state past half of the previous, sample for sample equal to
//     the road library, and bit for bit equal to the previous horizon on their overlap;
//   - invalid states get no answer and show in the node's samples_dropped; an off-map
//     vehicle gets MATCH_OFF_MAP with zero road fields.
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
#include <set>
#include <string>
#include <vector>

#include "components/common/dds/clock.hpp"
#include "components/common/dds/endpoints.hpp"
#include "components/common/dds/node.hpp"
#include "components/road/horizon.hpp"
#include "components/road/road_file.hpp"
#include "components/wire/wire_fields.hpp"
#include "tests/integration/tools/driver_support.hpp"

namespace leanguard {
namespace {

constexpr std::uint32_t invalid_vehicle_id = 900;  // only ever sends invalid states
constexpr std::uint32_t off_map_vehicle_id = 901;  // one state far beside the road

struct Expected {
  double s_m = 0.0;
  double offset_m = 0.0;
  msg::Stamp publish_stamp;
  double sim_time_s = 0.0;
  bool answered = false;
};

struct VehicleRun {
  double s0_m = 0.0;
  double step_m = 0.0;
  double offset_amplitude_m = 0.0;
  std::map<std::uint64_t, Expected> states;  // by seq
  std::vector<msg::RoadHorizon> horizons;    // in arrival order
};

using testing::to_wire;

// Every field of the two samples has the same bits (the field table's comparison).
bool same_sample(const msg::HorizonSample& a, const msg::HorizonSample& b) {
  return wire::first_difference(a, b) == nullptr;
}

class Driver {
 public:
  Driver(const road::Road& road, double ds_m, double length_m)
      : road_(road), ds_m_(ds_m), length_m_(length_m) {}

  int failures() const { return failures_; }
  std::vector<double>& latencies_us() { return latencies_us_; }

  void fail(const std::string& what) {
    if (++failures_ <= 30) std::fprintf(stderr, "road_map_driver: FAIL: %s\n", what.c_str());
  }

  msg::VehicleState state(std::uint32_t vehicle, std::uint64_t seq, double s_m, double offset_m,
                          double heading_error_rad) const {
    const road::CurvePoint lane = road_.lane(s_m);
    msg::VehicleState st;
    st.vehicle_id(vehicle);
    st.header().source_seq(seq);
    st.header().source_stamp(dds::stamp_now(0.01 * static_cast<double>(seq)));
    st.header().publish_stamp().sim_time_s(0.01 * static_cast<double>(seq));
    st.x_m(lane.x_m - offset_m * std::sin(lane.heading_rad));
    st.y_m(lane.y_m + offset_m * std::cos(lane.heading_rad));
    st.yaw_rad(lane.heading_rad + heading_error_rad);
    st.speed_mps(14.0);
    st.roll_rad(0.1);
    return st;
  }

  void check_position(const msg::RoadPosition& p, std::map<std::uint32_t, VehicleRun>& runs,
                      bool& off_map_seen) {
    const std::string id = "vehicle " + std::to_string(p.vehicle_id()) + " seq " +
                           std::to_string(p.header().source_seq());
    latencies_us_.push_back(
        static_cast<double>(dds::monotonic_ns() - p.header().source_stamp().monotonic_ns()) * 1e-3);
    if (p.vehicle_id() == invalid_vehicle_id) return fail(id + ": answered an invalid state");
    if (p.vehicle_id() == off_map_vehicle_id) {
      off_map_seen = true;
      const bool zeros = p.s_m() == 0.0 && p.lateral_offset_m() == 0.0 &&
                         p.heading_error_rad() == 0.0 && p.curvature_1pm() == 0.0 &&
                         p.dcurvature_1pm2() == 0.0 && p.bank_rad() == 0.0 &&
                         p.grade_rad() == 0.0 && p.mu_x_map() == 0.0 && p.mu_y_map() == 0.0 &&
                         p.speed_limit_mps() == 0.0 && p.road_width_m() == 0.0;
      if (p.status() != msg::MATCH_OFF_MAP) fail(id + ": expected MATCH_OFF_MAP");
      if (!zeros) fail(id + ": off-map position carries non-zero road fields");
      if (p.horizon_seq() != 0) fail(id + ": off-map vehicle names a horizon");
      return;
    }
    auto run = runs.find(p.vehicle_id());
    if (run == runs.end()) return fail(id + ": unknown vehicle");
    auto it = run->second.states.find(p.header().source_seq());
    if (it == run->second.states.end()) return fail(id + ": no such state was sent");
    Expected& e = it->second;
    if (e.answered) return fail(id + ": answered twice");
    e.answered = true;
    ++positions_;
    if (p.status() != msg::MATCH_ON_MAP) return fail(id + ": not MATCH_ON_MAP");
    const auto& src = p.header().source_stamp();
    if (src.monotonic_ns() != e.publish_stamp.monotonic_ns() ||
        src.realtime_ns() != e.publish_stamp.realtime_ns() || src.sim_time_s() != e.sim_time_s) {
      fail(id + ": source_stamp is not the state's publish stamp");
    }
    const double s_error_m = std::fabs(p.s_m() - e.s_m);
    max_s_error_m_ = std::max(max_s_error_m_, s_error_m);
    if (!(s_error_m <= 1e-3)) {
      fail(id + ": s " + std::to_string(p.s_m()) + " expected " + std::to_string(e.s_m));
    }
    if (!(std::fabs(p.lateral_offset_m() - e.offset_m) <= 1e-3)) {
      fail(id + ": lateral offset " + std::to_string(p.lateral_offset_m()) + " expected " +
           std::to_string(e.offset_m));
    }
    // The road quantities at the node's s are the library's, to the bit.
    const msg::HorizonSample at = to_wire(road::horizon_sample(road_, p.s_m()));
    msg::HorizonSample got;
    got.curvature_1pm(p.curvature_1pm());
    got.dcurvature_1pm2(p.dcurvature_1pm2());
    got.bank_rad(p.bank_rad());
    got.grade_rad(p.grade_rad());
    got.mu_x_map(p.mu_x_map());
    got.mu_y_map(p.mu_y_map());
    got.speed_limit_mps(p.speed_limit_mps());
    got.road_width_m(p.road_width_m());
    if (!same_sample(at, got)) fail(id + ": road quantities differ from the road at s");
    if (p.horizon_seq() == 0) fail(id + ": on the map but names no horizon");
    needed_horizon_[p.vehicle_id()] = std::max(needed_horizon_[p.vehicle_id()], p.horizon_seq());
  }

  void check_horizon(const msg::RoadHorizon& h, std::map<std::uint32_t, VehicleRun>& runs) {
    const std::string id =
        "vehicle " + std::to_string(h.vehicle_id()) + " horizon " + std::to_string(h.horizon_seq());
    auto run = runs.find(h.vehicle_id());
    if (run == runs.end()) return fail(id + ": horizon for an untracked vehicle");
    VehicleRun& r = run->second;
    const std::uint64_t expected_seq = r.horizons.size() + 1;
    if (h.horizon_seq() != expected_seq) {
      fail(id + ": expected horizon_seq " + std::to_string(expected_seq));
    }
    if (h.ds_m() != ds_m_) fail(id + ": ds " + std::to_string(h.ds_m()));
    if (h.road_length_m() != road_.length_m()) fail(id + ": wrong road_length_m");
    auto trigger = r.states.find(h.header().source_seq());
    if (trigger == r.states.end()) return fail(id + ": triggered by an unknown state");
    const double s_trigger = trigger->second.s_m;
    const double begin_m = static_cast<double>(h.first_index()) * h.ds_m();
    // On the grid, and covering the vehicle: the grid point at or just behind it.
    if (!(begin_m <= s_trigger + 1e-3 && s_trigger - begin_m < h.ds_m() + 1e-3)) {
      fail(id + ": first_index " + std::to_string(h.first_index()) + " does not start at s " +
           std::to_string(s_trigger));
    }
    const auto full = static_cast<std::size_t>(std::floor(length_m_ / ds_m_)) + 1;
    const bool at_road_end = begin_m + length_m_ > road_.length_m();
    if (h.samples().size() > msg::HORIZON_MAX_SAMPLES ||
        (!at_road_end && h.samples().size() != full)) {
      fail(id + ": " + std::to_string(h.samples().size()) + " samples, expected " +
           std::to_string(full));
    }
    // Each sample is the road's own at (first_index + i) * ds.
    std::size_t mismatches = 0;
    for (std::size_t i = 0; i < h.samples().size(); ++i) {
      const double s = static_cast<double>(h.first_index() + static_cast<std::int64_t>(i)) * ds_m_;
      if (!same_sample(h.samples()[i], to_wire(road::horizon_sample(road_, s)))) ++mismatches;
    }
    if (mismatches) fail(id + ": " + std::to_string(mismatches) + " samples differ from the road");
    if (!r.horizons.empty()) {
      const msg::RoadHorizon& before = r.horizons.back();
      // Triggered at half use: this state is past half of the previous horizon, the state
      // before it was not.
      const double before_begin = static_cast<double>(before.first_index()) * before.ds_m();
      const double before_end =
          static_cast<double>(before.first_index() +
                              static_cast<std::int64_t>(before.samples().size()) - 1) *
          before.ds_m();
      const double half = before_begin + 0.5 * (before_end - before_begin);
      auto previous = r.states.find(h.header().source_seq() - 1);
      if (s_trigger < half - 1e-3 ||
          (previous != r.states.end() && previous->second.s_m >= half + 1e-3)) {
        fail(id + ": not triggered at half use (s " + std::to_string(s_trigger) + ", half " +
             std::to_string(half) + ")");
      }
      // Bit for bit on the overlap.
      const std::int64_t first = h.first_index();
      const std::int64_t last =
          before.first_index() + static_cast<std::int64_t>(before.samples().size()) - 1;
      if (last - first < 1) fail(id + ": no overlap with the previous horizon");
      std::int64_t compared = 0;
      for (std::int64_t k = first; k <= last; ++k) {
        const auto& a = before.samples()[static_cast<std::size_t>(k - before.first_index())];
        const auto& b = h.samples()[static_cast<std::size_t>(k - first)];
        if (!same_sample(a, b)) {
          fail(id + ": overlap differs at grid index " + std::to_string(k));
          break;
        }
        ++compared;
      }
      overlap_samples_ += compared;
    } else if (h.header().source_seq() != r.states.begin()->first) {
      fail(id + ": the first horizon did not come with the first match");
    }
    r.horizons.push_back(h);
  }

  bool horizons_complete(const std::map<std::uint32_t, VehicleRun>& runs) const {
    for (const auto& [vehicle, needed] : needed_horizon_) {
      if (runs.at(vehicle).horizons.size() < needed) return false;
    }
    return true;
  }

  std::size_t positions() const { return positions_; }
  double max_s_error_m() const { return max_s_error_m_; }
  std::int64_t overlap_samples() const { return overlap_samples_; }

 private:
  const road::Road& road_;
  double ds_m_;
  double length_m_;
  int failures_ = 0;
  std::size_t positions_ = 0;
  double max_s_error_m_ = 0.0;
  std::int64_t overlap_samples_ = 0;
  std::map<std::uint32_t, std::uint64_t> needed_horizon_;
  std::vector<double> latencies_us_;
};

int run(int argc, char** argv) {
  std::string road_file;
  std::uint32_t vehicles = 2;
  std::uint64_t samples = 400;
  double ds_m = 1.0;
  double length_m = 300.0;
  double timeout_s = 10.0;
  dds::NodeSpec spec{"road_map_driver", "test tool: drives road_map and checks its answers"};
  spec.add_options = [&](CLI::App& app) {
    app.add_option("--road", road_file, "the road the node serves")
        ->required()
        ->check(CLI::ExistingFile);
    app.add_option("--vehicles", vehicles, "vehicles driven at once")->check(CLI::Range(1u, 8u));
    app.add_option("--samples", samples, "states per vehicle")->check(CLI::Range(2ull, 100000ull));
    app.add_option("--ds", ds_m, "the node's horizon_ds_m");
    app.add_option("--length", length_m, "the node's horizon_length_m");
    app.add_option("--timeout", timeout_s, "seconds to wait for each answer");
  };
  return dds::run_node(argc, argv, spec, [&](dds::NodeContext& node) {
    using namespace std::chrono;
    const road::Road road = road::load_road_file(road_file);
    Driver driver(road, ds_m, length_m);
    std::map<std::uint32_t, VehicleRun> runs;
    for (std::uint32_t v = 1; v <= vehicles; ++v) {
      VehicleRun r;
      r.step_m = 0.6 + 0.7 * static_cast<double>(v);
      r.s0_m = 3.0 + (road.length_m() - 10.0) * static_cast<double>(v - 1) / vehicles;
      r.offset_amplitude_m = 0.4 * static_cast<double>(v);
      // Stay on the road: cut the run where it would pass the end.
      const double room_m = road.length_m() - 2.0 - r.s0_m;
      samples = std::min<std::uint64_t>(samples, static_cast<std::uint64_t>(room_m / r.step_m));
      runs.emplace(v, std::move(r));
    }

    dds::Writer<msg::VehicleState> states(node.participant, &node.counters);
    dds::Reader<msg::RoadPosition> positions(node.participant, &node.counters);
    dds::Reader<msg::RoadHorizon> horizons(node.participant, &node.counters);
    dds::Reader<msg::ComponentHealth> health(node.participant, &node.counters);
    node.counters.set_state(health::ProcessState::kRunning);
    if (!states.wait_for_readers(1, seconds(20)) || !positions.wait_for_writers(1, seconds(20)) ||
        !horizons.wait_for_writers(1, seconds(20))) {
      std::fprintf(stderr, "road_map_driver: road_map did not match within 20 s\n");
      return 1;
    }
    eprosima::fastdds::dds::WaitSet waitset;
    waitset.attach_condition(positions.data_condition());
    waitset.attach_condition(horizons.data_condition());
    bool off_map_seen = false;
    const auto take_all = [&] {
      positions.take_each([&](const msg::RoadPosition& p, const auto&) {
        driver.check_position(p, runs, off_map_seen);
      });
      horizons.take_each(
          [&](const msg::RoadHorizon& h, const auto&) { driver.check_horizon(h, runs); });
    };
    // Waits until done() holds, taking and checking whatever arrives.
    const auto wait_until = [&](auto done) {
      return testing::wait_until(waitset, node.loop, timeout_s, take_all, done);
    };

    // One vehicle far beside the road first, sent every 100 ms until its answer comes: the
    // samples after it must find every endpoint matched both ways, whatever this side's matched
    // status says (a reader drops what a writer it has not matched yet sends, and road_map's
    // writer sends nothing to a reader it has not matched). Then invalid states (never
    // answered).
    {
      for (std::uint64_t k = 1; k <= 100 && !off_map_seen; ++k) {
        msg::VehicleState off = driver.state(off_map_vehicle_id, k, 50.0, 0.0, 0.0);
        off.x_m(off.x_m() + 5000.0);  // far from every part of the road
        if (!states.write(off)) driver.fail("write refused");
        const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(100);
        wait_until([&] { return off_map_seen || std::chrono::steady_clock::now() > until; });
      }
      if (!off_map_seen) driver.fail("no answer for the off-map vehicle within 10 s");
      msg::VehicleState bad = driver.state(invalid_vehicle_id, 1, 50.0, 0.0, 0.0);
      bad.x_m(std::numeric_limits<double>::quiet_NaN());
      states.write(bad);
      bad = driver.state(invalid_vehicle_id, 2, 50.0, 0.0, 0.0);
      bad.speed_mps(200.0);
      states.write(bad);
      bad = driver.state(invalid_vehicle_id, 3, 50.0, 0.0, 0.0);
      bad.roll_rad(-std::numeric_limits<double>::infinity());
      states.write(bad);
    }

    for (std::uint64_t k = 1; k <= samples && !node.loop.stop_requested(); ++k) {
      for (auto& [vehicle, r] : runs) {
        const double s = r.s0_m + r.step_m * static_cast<double>(k - 1);
        const double offset = r.offset_amplitude_m * std::sin(static_cast<double>(k) / 25.0);
        msg::VehicleState st = driver.state(vehicle, k, s, offset, 0.03);
        if (!states.write(st)) driver.fail("write refused");
        Expected e;
        e.s_m = s;
        e.offset_m = offset;
        e.publish_stamp = st.header().publish_stamp();
        e.sim_time_s = st.header().source_stamp().sim_time_s();
        r.states.emplace(k, e);
      }
      const bool answered = wait_until([&] {
        for (const auto& [vehicle, r] : runs) {
          if (!r.states.at(k).answered) return false;
        }
        return driver.horizons_complete(runs);
      });
      if (!answered) {
        driver.fail("step " + std::to_string(k) + ": positions or horizons missing after " +
                    std::to_string(timeout_s) + " s");
        break;
      }
    }

    // The node's own account: the invalid states were counted, every vehicle is tracked. Only
    // a health sample published after the last answer counts: it holds the whole run.
    const std::optional<msg::ComponentHealth> last_health =
        testing::health_after(health, "road_map", dds::monotonic_ns());
    if (!last_health) driver.fail("no health sample from road_map after the run");
    const std::uint64_t dropped = last_health ? last_health->samples_dropped() : 0;
    const std::uint32_t tracked = last_health ? last_health->vehicles() : 0;
    if (dropped != 3)
      driver.fail("road_map reports " + std::to_string(dropped) + " dropped, expected 3");
    if (tracked != vehicles + 1) {
      driver.fail("road_map reports " + std::to_string(tracked) + " vehicles, expected " +
                  std::to_string(vehicles + 1));
    }

    const std::size_t expected_positions = vehicles * samples;
    if (driver.positions() != expected_positions) {
      driver.fail(std::to_string(driver.positions()) + " positions for " +
                  std::to_string(expected_positions) + " states");
    }
    std::size_t horizon_count = 0;
    std::string per_vehicle;
    for (const auto& [vehicle, r] : runs) {
      horizon_count += r.horizons.size();
      per_vehicle += " " + std::to_string(vehicle) + ":" + std::to_string(r.horizons.size());
      if (r.horizons.size() < 2)
        driver.fail("vehicle " + std::to_string(vehicle) + ": fewer than 2 horizons");
    }
    std::printf(
        "road_map_driver: %u vehicles x %llu states -> %zu positions (max |s error| %.3g m), "
        "%zu horizons (per vehicle%s), %lld overlap samples identical\n",
        vehicles, static_cast<unsigned long long>(samples), driver.positions(),
        driver.max_s_error_m(), horizon_count, per_vehicle.c_str(),
        static_cast<long long>(driver.overlap_samples()));
    testing::print_latency("road_map_driver", "position", driver.latencies_us(), last_health);
    std::printf("road_map_driver: %d failures\n", driver.failures());
    return driver.failures() == 0 ? 0 : 1;
  });
}

}  // namespace
}  // namespace leanguard

int main(int argc, char** argv) {
  return leanguard::run(argc, argv);
}
