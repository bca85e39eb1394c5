#pragma once
// The whole LeanGuard pipeline in one process, in the order of a lockstep run through the four
// processes (docs/scenarios.md): per output sample k the plant's VehicleState (the plant node's
// conversion) goes through RoadMapCore (the road_map node's conversions), RiskEstimatorCore
// (the risk_estimator node's) and WarningArbiterCore (the warning_arbiter node's, in lockstep:
// decide on the assessment's simulation time, then supervise at the newest one), and warning k
// reaches the rider as the plant node applies it in lockstep (from sample k+1 on). Every
// conversion and decision is the nodes' own code, so that the trace's risk and warning cells
// are the bits a lockstep run through DDS produces.

#include <cstdint>
#include <fstream>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "harness/batch/batch_run.hpp"
#include "leanguard_idl/RiderWarning.h"
#include "leanguard_idl/RiskAssessment.h"
#include "leanguard_idl/RoadPosition.h"
#include "leanguard_idl/VehicleState.h"
#include "sim/scenario/scenario.hpp"

namespace leanguard::scenario {

// The node config files the distributed run uses; the scenario's road replaces road_map's
// road_file (as road_map --road does) and the scenario's vehicle replaces risk_estimator's
// vehicle_file (as risk_estimator --vehicle does).
struct PipelineConfig {
  std::string road_map_config;   // config/nodes/road_map.yaml
  std::string risk_config;       // config/nodes/risk_estimator.yaml
  std::string arbiter_config;    // config/nodes/warning_arbiter.yaml
  std::uint32_t vehicle_id = 1;  // config/nodes/plant.yaml's vehicle_id
  // false: the rider never receives a warning (the trajectory of a warning source that always
  // answers NONE, e.g. tests/integration's plant_driver); the cells are still computed.
  bool feed_warnings = true;
};

// The shipped node configs under `config_dir` (config::config_dir(), as the nodes find theirs).
PipelineConfig default_pipeline_config(const std::string& config_dir);

struct PipelineResult {
  RunResult run;  // the plant's rows, as run_scenario gives them
  // Per row of run.rows: what the pipeline produced for that sample; nothing where it produced
  // no assessment (e.g. a dropped invalid state) or no decision.
  std::vector<msg::VehicleState> states;                    // as the plant node publishes them
  std::vector<std::optional<msg::RoadPosition>> positions;  // road_map's answers
  std::vector<std::optional<msg::RiskAssessment>> assessments;
  std::vector<std::optional<msg::RiderWarning>> warnings;
};

// What the pipeline produced for one sample: the plant's row and state, road_map's answer, and
// the assessment and decision of that state (nothing where there was none, e.g. a dropped
// invalid state).
struct PipelineSample {
  const wire::TraceRow& row;
  const msg::VehicleState& state;
  const std::optional<msg::RoadPosition>& position;
  const std::optional<msg::RiskAssessment>& assessment;
  const std::optional<msg::RiderWarning>& warning;
};
using PipelineSink = std::function<void(const PipelineSample&)>;

// Streams the run: `sink` gets every sample (only the last one without options.keep_rows) in
// order, and nothing is kept per sample, so the memory stays the same however long the ride.
// The returned RunResult has no rows. Throws config::ConfigError for a bad node config (or the
// files it names), std::runtime_error and std::invalid_argument as run_scenario does.
RunResult run_pipeline(const Scenario& scenario, const PipelineConfig& config,
                       const RunOptions& options, const PipelineSink& sink);
// The same, every sample kept.
PipelineResult run_pipeline(const Scenario& scenario, const PipelineConfig& config,
                            const RunOptions& options = {});

// The trace's columns: wire::kTraceColumns, kExtraTraceColumns, wire::risk_column_names(),
// wire::warning_column_names().
std::vector<std::string> pipeline_trace_columns();
void write_pipeline_trace_header(std::ostream& out);
void write_pipeline_trace_row(std::ostream& out, const wire::TraceRow& row,
                              const std::optional<msg::RiskAssessment>& assessment,
                              const std::optional<msg::RiderWarning>& warning);
// DIR/trace.csv written as the samples come (creates DIR); throws std::runtime_error when it
// cannot open or write it.
class PipelineTraceFile {
 public:
  explicit PipelineTraceFile(const std::string& directory);
  void write(const PipelineSample& sample);
  void close();  // flushes; throws when the data did not reach the file

 private:
  std::string path_;
  std::ofstream out_;
};
// Writes DIR/trace.csv of a whole result.
void write_pipeline_trace_csv(const std::string& directory, const PipelineResult& result);

}  // namespace leanguard::scenario
