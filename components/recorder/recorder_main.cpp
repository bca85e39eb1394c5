// recorder: subscribes to every LeanGuard topic and writes one CSV per topic into --out DIR
// (vehicle_state.csv, road_position.csv, road_horizon.csv one row per horizon sample, risk.csv,
// warning.csv, plant_truth.csv, rider_command.csv, health.csv), so that a run can be replayed,
// plotted and diffed. Works against any DDS stack publishing these topics with LeanGuard's IDL.
// Column names carry their units; doubles keep every bit (%.17g).
//   recorder --out DIR [--wait-for-pipeline] [--mode realtime|lockstep] [--domain N] ...
//   (until SIGINT/SIGTERM)
#include <spdlog/spdlog.h>

#include <filesystem>
#include <string>

#include "components/common/dds/node.hpp"
#include "components/recorder/topic_csv.hpp"

namespace leanguard {
namespace {

int run(int argc, char** argv) {
  std::string out_dir;
  bool wait_for_pipeline = false;
  dds::NodeSpec spec{"recorder", "LeanGuard recorder: every topic to one CSV file each"};
  spec.add_options = [&](CLI::App& app) {
    app.add_option("--out", out_dir, "folder for the CSV files (created if missing)")->required();
    app.add_flag("--wait-for-pipeline", wait_for_pipeline,
                 "report RUNNING only once RoadPosition, RoadHorizon, RiskAssessment and "
                 "RiderWarning each have a matched writer (at most 10 s), so that a run started "
                 "on the health topic's word records from its first sample");
  };
  return dds::run_node(argc, argv, spec, [&](dds::NodeContext& node) {
    const std::filesystem::path dir(out_dir);
    std::error_code error;
    std::filesystem::create_directories(dir, error);
    if (error) throw dds::SetupError("--out: cannot create " + out_dir + ": " + error.message());

    auto& p = node.participant;
    auto& c = node.counters;
    TopicCsv<msg::VehicleState> states(p, c, dir / "vehicle_state.csv");
    TopicCsv<msg::RoadPosition> positions(p, c, dir / "road_position.csv");
    TopicCsv<msg::RoadHorizon> horizons(p, c, dir / "road_horizon.csv");
    TopicCsv<msg::RiskAssessment> risks(p, c, dir / "risk.csv");
    TopicCsv<msg::RiderWarning> warnings(p, c, dir / "warning.csv");
    TopicCsv<msg::PlantTruth> truths(p, c, dir / "plant_truth.csv");
    TopicCsv<msg::RiderCommand> commands(p, c, dir / "rider_command.csv");
    TopicCsv<msg::ComponentHealth> healths(p, c, dir / "health.csv");
    states.attach(node.loop);
    positions.attach(node.loop);
    horizons.attach(node.loop);
    risks.attach(node.loop);
    warnings.attach(node.loop);
    truths.attach(node.loop);
    commands.attach(node.loop);
    healths.attach(node.loop);
    const auto flush_all = [&] {
      states.flush();
      positions.flush();
      horizons.flush();
      risks.flush();
      warnings.flush();
      truths.flush();
      commands.flush();
      healths.flush();
    };
    // Rows reach the files at most 100 ms after they came, so that a killed recorder loses
    // little; with nothing new, the loop sleeps.
    constexpr std::int64_t kFlushPeriodNs = 100'000'000;
    const auto rows = [&] {
      return states.rows() + positions.rows() + horizons.rows() + risks.rows() + warnings.rows() +
             truths.rows() + commands.rows() + healths.rows();
    };
    std::size_t flushed_rows = 0;
    node.loop.on_wake([&] {
      if (rows() == flushed_rows) return dds::EventLoop::kNothingDue;
      flush_all();
      flushed_rows = rows();
      return dds::monotonic_ns() + kFlushPeriodNs;
    });
    node.loop.after_data([&] { node.loop.wake_by(dds::monotonic_ns() + kFlushPeriodNs); });

    if (wait_for_pipeline &&
        !dds::wait_for_upstream(node.loop, std::chrono::seconds(10), positions.reader(),
                                horizons.reader(), risks.reader(), warnings.reader()))
      spdlog::warn("--wait-for-pipeline: not every pipeline topic had a writer after 10 s");
    node.counters.set_state(health::ProcessState::kRunning, "recording to " + out_dir);
    node.loop.run();
    // Whatever is still queued when the stop came is written too.
    states.take();
    positions.take();
    horizons.take();
    risks.take();
    warnings.take();
    truths.take();
    commands.take();
    healths.take();
    flush_all();
    spdlog::info(
        "recorded {} states, {} positions, {} horizon samples, {} assessments, {} warnings, "
        "{} truths, {} commands, {} health samples into {}",
        states.rows(), positions.rows(), horizons.rows(), risks.rows(), warnings.rows(),
        truths.rows(), commands.rows(), healths.rows(), out_dir);
    return 0;
  });
}

}  // namespace
}  // namespace leanguard

int main(int argc, char** argv) {
  return leanguard::run(argc, argv);
}
