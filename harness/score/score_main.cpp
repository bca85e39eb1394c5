// score [--suite FILE] [--jobs N] [--out DIR] [--keep-traces] [--assert-floors FILE]
// [--no-plots] [--seed N]: the effectiveness score (docs/score.md). Generates the suite's rides, writes
// each ride's road and scenario under DIR/rides/<id>/ (replayable with run_batch.sh), runs each
// ride through the in-process pipeline open loop (no warning reaches the rider) and closed loop
// on N threads, and writes DIR/summary.md (also on stdout), DIR/rides.csv and the plots.
// Exit codes: 0 done (targets are reported, not enforced), 1 a floor failed or a run could not
// be made, 2 bad suite, floors or flag (file:line:col: key: reason).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <regex>
#include <sstream>
#include <thread>

#include "components/arbiter/arbiter_config.hpp"
#include "components/common/config/config_dir.hpp"
#include "components/common/config/config_error.hpp"
#include "harness/batch/pipeline.hpp"
#include "harness/score/metrics.hpp"
#include "harness/score/report.hpp"
#include "harness/score/rides.hpp"
#include "harness/score/suite.hpp"
#include "sim/integrator/loss_of_control.hpp"
#include "sim/scenario/scenario.hpp"

namespace fs = std::filesystem;
using namespace leanguard;

namespace {

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path.string());
  f << text;
  if (!f) throw std::runtime_error("write failed: " + path.string());
}

// One pipeline run: the ride's scenario file, open or closed loop.
struct Job {
  std::size_t ride = 0;  // the ride whose scenario file it runs
  bool open_loop = false;
  score::RunMetrics metrics;
  std::string error;
};

score::RunMetrics run_one(const score::RideSpec& spec, const fs::path& ride_dir, bool open_loop,
                          const scenario::PipelineConfig& base, bool keep_trace) {
  const auto start = std::chrono::steady_clock::now();
  const scenario::Scenario sc = scenario::load_scenario((ride_dir / "scenario.yaml").string());
  scenario::PipelineConfig config = base;
  config.feed_warnings = !open_loop;
  const scenario::PipelineResult result = scenario::run_pipeline(sc, config);
  if (keep_trace) {
    scenario::write_pipeline_trace_csv((ride_dir / (open_loop ? "open" : "closed")).string(),
                                       result);
  }
  std::vector<score::Sample> samples(result.run.rows.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const auto& row = result.run.rows[i];  // the plant's trace row
    score::Sample& s = samples[i];
    s.t_s = row.t_s;
    s.s_m = row.s_m;
    s.speed_mps = row.speed_mps;
    s.ax_mps2 = row.ax_mps2;
    s.utilization = std::max(row.util_front, row.util_rear);
    s.speed_limit_mps =
        sc.road->surface(std::clamp(row.s_m, 0.0, sc.road->length_m())).speed_limit_mps;
    if (const auto& w = result.warnings[i]) {
      s.has_warning = true;
      s.level = static_cast<int>(w->level());
      s.has_recommendation = w->has_recommendation();
      s.recommended_speed_mps = w->recommended_speed_mps();
      s.hazard_start_s_m = w->hazard_start_s_m();
    }
  }
  score::RunMetrics m = score::run_metrics(samples, spec.speed_mps);
  if (result.run.first_event) {
    m.loss_of_control = true;
    m.loss_kind = integrator::kind_name(result.run.first_event->kind);
    m.loss_time_s = result.run.first_event->time_s;
  }
  m.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"LeanGuard effectiveness score: generated rides, open and closed loop"};
  const std::string config_dir = config::config_dir();
  std::string suite_path = config_dir + "/score/full.yaml";
  std::string out_dir = "out/score";
  std::string floors_path;
  std::string only;
  unsigned jobs = std::max(1u, std::thread::hardware_concurrency());
  bool keep_traces = false;
  bool no_plots = false;
  app.add_option("--suite", suite_path, "suite YAML (config/score/*.yaml)")->capture_default_str();
  app.add_option("--jobs", jobs, "worker threads (default: the number of cores)")
      ->check(CLI::Range(1u, 256u))
      ->capture_default_str();
  app.add_option("--out", out_dir, "output directory")->capture_default_str();
  app.add_flag("--keep-traces", keep_traces,
               "also write each run's trace.csv (DIR/rides/<id>/open, closed)");
  app.add_option("--assert-floors", floors_path,
                 "floors file (a floors: list); exit 1 when one fails (the suite's own floors "
                 "are always asserted)");
  app.add_option("--only", only, "run only the rides whose id matches this regular expression");
  app.add_flag("--no-plots", no_plots, "do not run gnuplot");
  std::optional<std::uint64_t> seed;
  app.add_option("--seed", seed,
                 "draw the roads with this seed instead of the suite's (rides nobody tuned on)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  try {
    score::Suite suite = score::load_suite(suite_path);
    if (seed) suite.seed = *seed;
    const scenario::PipelineConfig pipeline_config = scenario::default_pipeline_config(config_dir);
    {
      // The advice's utilization is the product's, from the thresholds file the arbiter reads.
      config::YamlMap node = config::YamlMap::load_file(pipeline_config.arbiter_config);
      suite.savability.advice_utilization =
          arbiter::load_thresholds_file(
              arbiter::resolve_thresholds_file(node, "risk_thresholds_file"))
              .low.hazard_utilization;
    }
    std::vector<score::Floor> floors = suite.floors;
    if (!floors_path.empty()) {
      const auto extra = score::load_floors(floors_path);
      floors.insert(floors.end(), extra.begin(), extra.end());
    }
    // Every floor must name a figure the score computes (a typo must not pass silently).
    {
      const score::Score names = score::compute_score(suite, {});
      for (const score::Floor& f : floors) {
        if (!names.find(f.metric)) {
          std::cerr << f.where << ": metric: unknown metric " << f.metric << " (docs/score.md)\n";
          return 2;
        }
      }
    }
    std::regex only_re;
    try {
      only_re = std::regex(only.empty() ? ".*" : only);
    } catch (const std::regex_error& e) {
      std::cerr << "score: --only: bad regular expression: " << e.what() << '\n';
      return 2;
    }

    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();  // process CPU time: the figure a busy machine keeps
    score::Generation generation = score::generate_rides(suite);
    if (!only.empty()) {
      std::erase_if(generation.rides,
                    [&](const score::RideSpec& r) { return !std::regex_search(r.id, only_re); });
    }
    const fs::path out(out_dir);
    fs::create_directories(out / "rides");
    for (const score::RideSpec& r : generation.rides) {
      fs::create_directories(out / "rides" / r.id);
      write_file(out / "rides" / r.id / "road.yaml", r.road_yaml);
      write_file(out / "rides" / r.id / "scenario.yaml", r.scenario_yaml);
    }
    // A family whose scenarios the loader does not take yet (true_adhesion) is skipped, named.
    std::map<std::string, std::string> unloadable;
    for (const score::RideSpec& r : generation.rides) {
      if (unloadable.count(r.family) || r.true_patches.empty()) continue;
      try {
        (void)scenario::load_scenario((out / "rides" / r.id / "scenario.yaml").string());
        unloadable[r.family] = "";
      } catch (const config::ConfigError& e) {
        unloadable[r.family] = std::string("the scenario loader does not take it yet: ") + e.what();
      }
    }
    for (auto& note : generation.families) {
      const auto it = unloadable.find(note.family);
      if (it == unloadable.end() || it->second.empty()) continue;
      note.skipped = it->second;
      note.rides = 0;
    }
    std::erase_if(generation.rides, [&](const score::RideSpec& r) {
      const auto it = unloadable.find(r.family);
      const bool skip = it != unloadable.end() && !it->second.empty();
      if (skip) fs::remove_all(out / "rides" / r.id);
      return skip;
    });
    for (std::size_t i = 0; i < generation.rides.size(); ++i) generation.rides[i].index = i;

    // Jobs: one closed loop per ride, one open loop per distinct open-loop key.
    std::vector<Job> work;
    std::map<std::string, std::size_t> open_job;
    std::vector<std::size_t> open_of(generation.rides.size()), closed_of(generation.rides.size());
    for (const score::RideSpec& r : generation.rides) {
      const auto [it, fresh] = open_job.emplace(r.open_loop_key, work.size());
      if (fresh) work.push_back({r.index, true, {}, {}});
      open_of[r.index] = it->second;
      closed_of[r.index] = work.size();
      work.push_back({r.index, false, {}, {}});
    }
    const scenario::PipelineConfig& base = pipeline_config;
    std::atomic<std::size_t> next{0};
    std::atomic<std::size_t> done{0};
    std::mutex progress_mutex;
    const auto worker = [&] {
      for (;;) {
        const std::size_t i = next.fetch_add(1);
        if (i >= work.size()) return;
        Job& job = work[i];
        const score::RideSpec& spec = generation.rides[job.ride];
        try {
          job.metrics = run_one(spec, out / "rides" / spec.id, job.open_loop, base, keep_traces);
        } catch (const std::exception& e) {
          job.error = e.what();
        }
        const std::size_t n = done.fetch_add(1) + 1;
        if (n % std::max<std::size_t>(1, work.size() / 20) == 0 || n == work.size()) {
          std::lock_guard lock(progress_mutex);
          const double wall =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          std::fprintf(stderr, "score: %zu / %zu runs, %.0f s\n", n, work.size(), wall);
        }
      }
    };
    std::vector<std::thread> threads;
    for (unsigned k = 0; k < jobs; ++k) threads.emplace_back(worker);
    for (std::thread& t : threads) t.join();

    std::vector<score::RideOutcome> outcomes;
    double simulated = 0.0;
    for (const Job& j : work) simulated += j.metrics.simulated_s;
    bool any_error = false;
    for (const score::RideSpec& r : generation.rides) {
      score::RideOutcome o;
      o.spec = &r;
      const Job& open = work[open_of[r.index]];
      const Job& closed = work[closed_of[r.index]];
      o.open = open.metrics;
      o.closed = closed.metrics;
      o.error = !open.error.empty()     ? "open loop: " + open.error
                : !closed.error.empty() ? "closed loop: " + closed.error
                                        : "";
      if (!o.error.empty()) {
        any_error = true;
        std::cerr << "score: ride " << r.id << ": " << o.error << '\n';
      }
      outcomes.push_back(o);
    }
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu_s = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;

    const score::Score result = score::compute_score(suite, outcomes);
    const std::vector<score::FloorResult> floor_results = score::check_floors(result, floors);
    score::ReportContext context{
        &suite,    &generation, wall_s, static_cast<int>(jobs), static_cast<long>(work.size()),
        simulated, cpu_s};
    std::ostringstream summary;
    score::write_summary(summary, context, outcomes, result, floor_results);
    std::cout << summary.str();
    write_file(out / "summary.md", summary.str());
    {
      std::ofstream csv(out / "rides.csv");
      score::write_rides_csv(csv, outcomes, suite.savability);
      if (!csv) throw std::runtime_error("write failed: " + (out / "rides.csv").string());
    }
    score::write_plot_files((out / "plots").string(), suite, outcomes);
    if (!no_plots) {
      const std::string command = "cd '" + (out / "plots").string() + "' && gnuplot plots.gp";
      if (std::system(command.c_str()) != 0) {
        std::cerr << "score: gnuplot failed; the plot data is in " << (out / "plots").string()
                  << '\n';
      }
    }
    int failed = 0;
    for (const score::FloorResult& f : floor_results) {
      if (f.pass) continue;
      ++failed;
      std::cerr << "score: floor failed: " << f.floor->metric << " = "
                << (std::isnan(f.value) ? std::string("n/a") : std::to_string(f.value))
                << (f.floor->min ? " (min " + std::to_string(*f.floor->min) + ")" : "")
                << (f.floor->max ? " (max " + std::to_string(*f.floor->max) + ")" : "") << " at "
                << f.floor->where << '\n';
    }
    if (failed > 0) return 1;
    if (any_error) return 1;
    return 0;
  } catch (const config::ConfigError& e) {
    std::cerr << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "score: " << e.what() << '\n';
    return 1;
  }
}
