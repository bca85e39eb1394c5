#include "harness/batch/pipeline.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "components/arbiter/arbiter_config.hpp"
#include "components/common/config/node_config.hpp"
#include "components/common/config/yaml_reader.hpp"
#include "components/common/tracking/lockstep_gate.hpp"
#include "components/risk_estimator/risk_estimator_config.hpp"
#include "components/risk_estimator/risk_estimator_core.hpp"
#include "components/risk_estimator/risk_estimator_wire.hpp"
#include "components/road_map/road_map_config.hpp"
#include "components/road_map/road_map_core.hpp"
#include "components/road_map/road_map_wire.hpp"
#include "components/warning_arbiter/warning_arbiter_core.hpp"
#include "components/wire/trace_columns.hpp"
#include "harness/plant/plant_core.hpp"
#include "harness/plant/plant_wire.hpp"
#include "leanguard_idl/RoadHorizon.h"
#include "leanguard_idl/RoadPosition.h"
#include "leanguard_idl/VehicleState.h"
#include "sim/scenario/scenario_stepper.hpp"

namespace leanguard::scenario {
namespace {

// A node config file read as dds::run_node reads it: the common keys, the node's own keys,
// then no key left unread.
template <class Read>
auto read_node_file(const std::string& file, Read&& read) {
  config::YamlMap map = config::YamlMap::load_file(file);
  (void)config::read_common_node_keys(map);
  auto result = read(map);
  map.finish();
  return result;
}

}  // namespace

PipelineConfig default_pipeline_config(const std::string& config_dir) {
  PipelineConfig c;
  c.road_map_config = config_dir + "/nodes/road_map.yaml";
  c.risk_config = config_dir + "/nodes/risk_estimator.yaml";
  c.arbiter_config = config_dir + "/nodes/warning_arbiter.yaml";
  return c;
}

RunResult run_pipeline(const Scenario& sc, const PipelineConfig& config,
                       const RunOptions& options, const PipelineSink& sink) {
  // Every config first: a bad file ends the run before anything is simulated.
  const road_map::RoadMapNodeConfig road_config =
      read_node_file(config.road_map_config, [&](config::YamlMap& map) {
        return road_map::read_road_map_config(map, sc.road_file, msg::HORIZON_MAX_SAMPLES,
                                              sc.route_file);
      });
  const risk_estimator::RiskEstimatorNodeConfig risk_config =
      read_node_file(config.risk_config, [&](config::YamlMap& map) {
        return risk_estimator::read_risk_estimator_config(map, sc.vehicle_file, sc.vehicle_file);
      });
  const warning_arbiter::NodeConfig arbiter_config =
      read_node_file(config.arbiter_config,
                     [&](config::YamlMap& map) { return warning_arbiter::read_node_config(map); });

  road_map::CoreConfig road_core_config;
  road_core_config.horizon = road_config.horizon;
  road_map::RoadMapCore road_map(road_map::load_configured_road(road_config), road_core_config);
  risk_estimator::RiskEstimatorCore risk(risk_config.core);
  // The warning_arbiter node as it runs in lockstep; the wall clock reaches no trace cell.
  warning_arbiter::WarningArbiterCore arbiter(warning_arbiter::core_config(arbiter_config, true));
  warning_arbiter::AssessmentOutcome outcome;

  ScenarioStepper stepper(sc, options);
  RunResult result;
  tracking::LockstepGate gate;
  msg::VehicleState state;
  msg::RoadPosition position;
  msg::RoadHorizon horizon;
  msg::RiskAssessment assessment;
  risk_estimator::HorizonInput horizon_input;
  // The node's wall clocks are not part of any trace cell; zero keeps the run reproducible.
  msg::Stamp stamp;

  // Assessments and decisions by the seq they answer (sample k has seq k + 1).
  std::map<std::uint64_t, msg::RiskAssessment> assessed;
  std::map<std::uint64_t, msg::RiderWarning> decided;
  const auto decide_all = [&](const std::vector<risk_estimator::Assessment>& out) {
    for (const risk_estimator::Assessment& a : out) {
      risk_estimator::to_message(a, assessment);
      assessed[a.seq] = assessment;
      arbiter.on_assessment(assessment, 0, outcome);
      // One decision per assessment: the first published answers it (the trace's cells).
      if (outcome.decision_published()) {
        decided.emplace(a.seq, outcome.publications.front().message);
      }
      for (const warning_arbiter::Publication& p : outcome.publications) {
        // As the plant node's lockstep take_inputs(): valid, answers the pending state.
        const plant::WarningSample s = plant::to_sample(p.message);
        if (!plant::invalid_field(s).empty()) continue;
        if (s.vehicle_id != config.vehicle_id) continue;
        if (!gate.settle(s.vehicle_id, s.seq)) continue;
        if (config.feed_warnings) stepper.set_warning(plant::rider_warning(s));
      }
    }
  };

  // Sample k goes to the sink one sample late, so that whatever the cores answer it with has
  // come in whichever sample's work it came; then everything up to its seq is forgotten.
  struct Pending {
    wire::TraceRow row;
    msg::VehicleState state;
    std::optional<msg::RoadPosition> position;
  };
  std::optional<Pending> pending;
  const auto emit_pending = [&] {
    if (!pending) return;
    const std::uint64_t seq = pending->state.header().source_seq();
    const auto a = assessed.find(seq);
    const auto w = decided.find(seq);
    const std::optional<msg::RiskAssessment> a_cell =
        a == assessed.end() ? std::nullopt : std::optional(a->second);
    const std::optional<msg::RiderWarning> w_cell =
        w == decided.end() ? std::nullopt : std::optional(w->second);
    sink(PipelineSample{pending->row, pending->state, pending->position, a_cell, w_cell});
    assessed.erase(assessed.begin(), assessed.upper_bound(seq));
    decided.erase(decided.begin(), decided.upper_bound(seq));
    pending.reset();
  };
  for (;;) {
    stamp.sim_time_s(stepper.time_s());
    plant::to_state_message(stepper, config.vehicle_id, stamp, state);
    gate.expect(config.vehicle_id, state.header().source_seq());
    // The plant's state reaches road_map and risk_estimator; road_map writes the horizon
    // before the position (RiskEstimatorCore does not depend on the order it takes them).
    decide_all(risk.on_state(risk_estimator::to_sample(state)));
    const road_map::StepResult step = road_map.process(road_map::to_sample(state));
    std::optional<msg::RoadPosition> kept_position;
    if (step.accepted()) {
      if (step.horizon) {
        road_map::to_message(*step.horizon, state, horizon);
        risk_estimator::to_input(horizon, horizon_input);
        decide_all(risk.on_horizon(horizon_input));
      }
      road_map::to_message(step.position, state, position);
      kept_position = position;
      decide_all(risk.on_position(risk_estimator::to_sample(position)));
    }
    emit_pending();
    if (options.keep_rows || stepper.index() == stepper.last_index()) {
      pending = Pending{stepper.row(), state, kept_position};
    }
    ++result.samples;
    if (stepper.done()) break;
    stepper.advance();
  }
  emit_pending();
  result.first_event = stepper.first_event();
  if (options.integrator == Integrator::kCvode) result.statistics = stepper.statistics();
  return result;
}

PipelineResult run_pipeline(const Scenario& sc, const PipelineConfig& config,
                            const RunOptions& options) {
  PipelineResult result;
  std::vector<wire::TraceRow> rows;
  RunResult run = run_pipeline(sc, config, options, [&](const PipelineSample& sample) {
    rows.push_back(sample.row);
    result.states.push_back(sample.state);
    result.positions.push_back(sample.position);
    result.assessments.push_back(sample.assessment);
    result.warnings.push_back(sample.warning);
  });
  result.run = std::move(run);
  result.run.rows = std::move(rows);
  return result;
}

std::vector<std::string> pipeline_trace_columns() {
  std::vector<std::string> columns = wire::kTraceColumns;
  for (const auto* list :
       {&wire::kExtraTraceColumns, &wire::risk_column_names(), &wire::warning_column_names()}) {
    columns.insert(columns.end(), list->begin(), list->end());
  }
  return columns;
}

void write_pipeline_trace_header(std::ostream& out) {
  const std::vector<std::string> columns = pipeline_trace_columns();
  for (std::size_t i = 0; i < columns.size(); ++i) out << (i ? "," : "") << columns[i];
  out << '\n';
}

void write_pipeline_trace_row(std::ostream& out, const wire::TraceRow& row,
                              const std::optional<msg::RiskAssessment>& assessment,
                              const std::optional<msg::RiderWarning>& warning) {
  // The plant's columns exactly as the plant-only trace writes them, newline dropped.
  std::ostringstream plant;
  wire::write_trace_row(plant, row);
  std::string text = std::move(plant).str();
  text.pop_back();
  out << text;
  const auto cells = [&](const std::vector<std::string>& values, std::size_t count) {
    for (std::size_t i = 0; i < count; ++i) out << ',' << (values.empty() ? "" : values[i]);
  };
  cells(assessment ? wire::risk_cells(*assessment) : std::vector<std::string>{},
        wire::risk_column_names().size());
  cells(warning ? wire::warning_cells(*warning) : std::vector<std::string>{},
        wire::warning_column_names().size());
  out << '\n';
}

PipelineTraceFile::PipelineTraceFile(const std::string& directory) {
  std::filesystem::create_directories(directory);
  path_ = (std::filesystem::path(directory) / "trace.csv").string();
  out_.open(path_);
  if (!out_) throw std::runtime_error("cannot write " + path_);
  write_pipeline_trace_header(out_);
}

void PipelineTraceFile::write(const PipelineSample& sample) {
  write_pipeline_trace_row(out_, sample.row, sample.assessment, sample.warning);
  if (!out_) throw std::runtime_error("write failed: " + path_);
}

void PipelineTraceFile::close() {
  out_.close();
  if (!out_) throw std::runtime_error("write failed: " + path_);
}

void write_pipeline_trace_csv(const std::string& directory, const PipelineResult& result) {
  PipelineTraceFile file(directory);
  for (std::size_t i = 0; i < result.run.rows.size(); ++i) {
    file.write(PipelineSample{result.run.rows[i], result.states[i], result.positions[i],
                              result.assessments[i], result.warnings[i]});
  }
  file.close();
}

}  // namespace leanguard::scenario
