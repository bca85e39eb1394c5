// The batch runner's in-process pipeline (harness/batch/pipeline.hpp): its risk cells are the
// risk library on the operating point the wire samples carry, with the map's adhesion; its
// warning cells are the arbiter library on the assessment sequence; warning k reaches the
// rider from sample k+1; the trace header is exact.
#include "harness/batch/pipeline.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "components/arbiter/arbiter.hpp"
#include "components/arbiter/arbiter_config.hpp"
#include "components/common/config/config_error.hpp"
#include "components/common/config/node_config.hpp"
#include "components/common/config/yaml_reader.hpp"
#include "components/risk/risk.hpp"
#include "components/warning_arbiter/arbiter_wire.hpp"
#include "components/wire/trace_columns.hpp"
#include "components/wire/wire_fields.hpp"
#include "harness/plant/plant_core.hpp"
#include "harness/plant/plant_wire.hpp"
#include "sim/scenario/scenario_stepper.hpp"

namespace leanguard::scenario {
namespace {

std::string source(const std::string& p) {
  return std::string(LEANGUARD_TEST_SOURCE_DIR) + "/" + p;
}

PipelineConfig shipped() {
  return default_pipeline_config(source("config"));
}

// Bit for bit: EXPECT_EQ on doubles would pass for -0 == +0.
using fields::same_bits;

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

std::size_t column(const std::string& name) {
  const auto columns = pipeline_trace_columns();
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == name) return i;
  }
  ADD_FAILURE() << "no column " << name;
  return 0;
}

TEST(Pipeline, TraceHeaderIsExact) {
  std::ostringstream out;
  write_pipeline_trace_header(out);
  EXPECT_EQ(out.str(),
            "t_s,x_m,y_m,yaw_rad,s_m,lateral_offset_m,speed_mps,lateral_speed_mps,yaw_rate_radps,"
            "ax_mps2,roll_rad,roll_rate_radps,chest_lean_rad,chest_lean_rate_radps,steer_rad,"
            "curvature_1pm,dcurvature_1pm2,bank_rad,mu_x_true,mu_y_true,util_front,util_rear,"
            "event,desired_roll_rad,target_speed_mps,front_force_n,rear_force_n,rider_torque_nm,"
            "mu_x_map,mu_y_map,phi_equ_rad,phi_min_rad,phi_max_rad,util_equ_front,util_equ_rear,"
            "util_now_front,util_now_rear,margin_rad,risk_status,preview_exceed_distance_m,"
            "preview_exceed_time_s,preview_peak_util,safe_speed_mps,required_decel_mps2,"
            "hazard_start_s_m,hazard_end_s_m,hazard_binding_s_m,hazard_safe_speed_mps,"
            "envelope_low_mps,envelope_medium_mps,envelope_strong_mps,hazard_required_decel_mps2,"
            "warning_level,warning_cause,recommended_speed_mps,warning_hazard_start_s_m,"
            "warning_hazard_end_s_m,warning_hazard_distance_m,warning_hazard_end_distance_m\n");
}

TEST(Pipeline, RowWithoutAssessmentHasEmptyCells) {
  std::ostringstream out;
  write_pipeline_trace_row(out, wire::TraceRow{}, std::nullopt, std::nullopt);
  std::string line = out.str();
  ASSERT_EQ(line.back(), '\n');
  line.pop_back();
  const auto cells = split(line);
  ASSERT_EQ(cells.size(), pipeline_trace_columns().size());
  for (std::size_t i = column("mu_x_map"); i < cells.size(); ++i) {
    EXPECT_EQ(cells[i], "") << pipeline_trace_columns()[i];
  }
}

// The plant rides the dry straight_circle_r60 while the map is the same geometry with a wet
// patch (mapped mu 0.3 at s 150-180 m): the scenario format has no true-mu override (plant and
// map read one road file), so the plant's road is replaced in code.
TEST(Pipeline, RiskCellsAreTheRiskLibraryOnTheMapsAdhesion) {
  Scenario sc = load_scenario(source("config/scenarios/too_fast_bend.yaml"));
  sc.road_file = source("config/roads/straight_circle_r60_wet_patch.yaml");
  // 12 m/s: the bend needs 0.25 g, within the patch's 0.3, so the ride crosses it (s = 150 m
  // at 12.5 s); open loop keeps that speed whatever the warnings say.
  sc.initial_speed_mps = 12.0;
  sc.speed_profile_mps = rider::Profile(12.0);
  sc.duration_s = 16.0;
  PipelineConfig config = shipped();
  config.feed_warnings = false;
  const PipelineResult r = run_pipeline(sc, config);
  ASSERT_EQ(r.assessments.size(), r.run.rows.size());
  const risk::RiskVehicle vehicle(sc.vehicle);
  ASSERT_TRUE(vehicle.valid());
  const risk::AssessmentOptions options;  // config/nodes/risk_estimator.yaml: paper split, 1.0

  long compared = 0, in_patch = 0;
  for (std::size_t i = 0; i < r.run.rows.size(); ++i) {
    ASSERT_TRUE(r.assessments[i].has_value()) << "row " << i;
    ASSERT_TRUE(r.positions[i].has_value()) << "row " << i;
    const msg::RiskAssessment& a = *r.assessments[i];
    const msg::VehicleState& st = r.states[i];
    const msg::RoadPosition& pos = *r.positions[i];
    ASSERT_EQ(a.header().source_seq(), i + 1);
    risk::OperatingPoint p;
    p.speed_mps = st.speed_mps();
    p.longitudinal_acceleration_mps2 = st.ax_mps2();
    p.curvature_1pm = pos.curvature_1pm();
    p.dcurvature_ds_1pm2 = pos.dcurvature_1pm2();
    p.chest_lean_rad = st.chest_lean_rad();
    p.chest_lean_rate_radps = st.chest_lean_rate_radps();
    p.bank_rad = pos.bank_rad();
    p.mu_x_max = pos.mu_x_map();
    p.mu_y_max = pos.mu_y_map();
    p.measured_roll_rad = st.roll_rad();
    const risk::RollAssessment direct = risk::assess_roll(vehicle, p, options);
    ASSERT_EQ(static_cast<int>(a.status()), static_cast<int>(direct.status)) << "row " << i;
    EXPECT_TRUE(same_bits(a.mu_x_map(), pos.mu_x_map()));
    EXPECT_TRUE(same_bits(a.mu_y_map(), pos.mu_y_map()));
    EXPECT_TRUE(same_bits(a.phi_equ_rad(), direct.phi_equ_rad)) << "row " << i;
    EXPECT_TRUE(same_bits(a.phi_min_rad(), direct.phi_min_rad)) << "row " << i;
    EXPECT_TRUE(same_bits(a.phi_max_rad(), direct.phi_max_rad)) << "row " << i;
    EXPECT_TRUE(same_bits(a.util_equ_front(), direct.utilization_equ.front)) << "row " << i;
    EXPECT_TRUE(same_bits(a.util_equ_rear(), direct.utilization_equ.rear)) << "row " << i;
    EXPECT_TRUE(same_bits(a.util_now_front(), direct.utilization_measured.front)) << "row " << i;
    EXPECT_TRUE(same_bits(a.util_now_rear(), direct.utilization_measured.rear)) << "row " << i;
    EXPECT_TRUE(same_bits(a.margin_rad(), direct.roll_margin_rad)) << "row " << i;

    // The trace's cells are those numbers, formatted once (wire::format_double).
    std::ostringstream out;
    write_pipeline_trace_row(out, r.run.rows[i], r.assessments[i], r.warnings[i]);
    std::string line = out.str();
    line.pop_back();
    const auto cells = split(line);
    ASSERT_EQ(cells.size(), pipeline_trace_columns().size());
    EXPECT_EQ(cells[column("phi_equ_rad")], wire::format_double(direct.phi_equ_rad));
    EXPECT_EQ(cells[column("phi_max_rad")], wire::format_double(direct.phi_max_rad));
    EXPECT_EQ(cells[column("util_now_front")],
              wire::format_double(direct.utilization_measured.front));
    EXPECT_EQ(cells[column("mu_x_map")], wire::format_double(pos.mu_x_map()));
    ++compared;

    // Map, not truth: inside the patch the plant still has 0.8 and the risk uses 0.3.
    const double s = r.run.rows[i].s_m;
    if (s > 151.0 && s < 179.0) {
      ++in_patch;
      EXPECT_EQ(r.run.rows[i].mu_x_true, 0.8);
      EXPECT_EQ(a.mu_x_map(), 0.3);
      EXPECT_EQ(a.mu_y_map(), 0.3);
      EXPECT_EQ(cells[column("mu_y_map")], wire::format_double(0.3));
      EXPECT_EQ(cells[column("mu_y_true")], wire::format_double(0.8));
    } else if (s < 149.0 || s > 181.0) {
      EXPECT_EQ(a.mu_x_map(), 0.8);
    }
  }
  EXPECT_EQ(compared, static_cast<long>(r.run.rows.size()));
  EXPECT_GT(in_patch, 50) << "the ride must cross the wet patch";
}

// The streaming run hands on each sample once, in order, with the assessment and decision
// that answer that very state (their source seq is the state's), and keeps none of it: without
// keep_rows only the last sample comes.
TEST(Pipeline, TheStreamingRunHandsOnEachSampleWithItsOwnAnswers) {
  const Scenario sc = load_scenario(source("config/scenarios/too_fast_bend.yaml"));
  std::uint64_t expected_seq = 1;
  long answered = 0;
  const RunResult run = run_pipeline(sc, shipped(), {}, [&](const PipelineSample& sample) {
    const std::uint64_t seq = sample.state.header().source_seq();
    EXPECT_EQ(seq, expected_seq);
    expected_seq = seq + 1;
    EXPECT_TRUE(same_bits(sample.row.t_s, sample.state.header().source_stamp().sim_time_s()));
    if (sample.assessment) {
      EXPECT_EQ(sample.assessment->header().source_seq(), seq);
    }
    if (sample.warning) {
      EXPECT_EQ(sample.warning->header().source_seq(), seq);
    }
    if (sample.assessment && sample.warning) ++answered;
  });
  EXPECT_TRUE(run.rows.empty());
  EXPECT_EQ(static_cast<long>(expected_seq - 1), run.samples);
  EXPECT_EQ(answered, run.samples) << "every state of this ride is assessed and decided";

  RunOptions last_only;
  last_only.keep_rows = false;
  int calls = 0;
  std::uint64_t last_seq = 0;
  const RunResult short_run = run_pipeline(sc, shipped(), last_only, [&](const PipelineSample& s) {
    ++calls;
    last_seq = s.state.header().source_seq();
  });
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(static_cast<long>(last_seq), short_run.samples);
}

// The arbiter library on the assessment sequence, as the warning_arbiter node runs it in
// lockstep (decide at the assessment's sim time, then supervise), gives the warning cells.
TEST(Pipeline, WarningCellsAreTheArbiterOnTheAssessmentSequence) {
  const Scenario sc = load_scenario(source("config/scenarios/too_fast_bend.yaml"));
  const PipelineResult r = run_pipeline(sc, shipped());
  config::YamlMap map = config::YamlMap::load_file(shipped().arbiter_config);
  (void)config::read_common_node_keys(map);
  const arbiter::ArbiterNodeConfig node_config = arbiter::read_arbiter_node_config(map);
  (void)map.optional_string_list("supervised_components");  // the node's own (no decision)
  map.finish();
  arbiter::Arbiter arb(node_config.arbiter);
  int advised = 0;
  for (std::size_t i = 0; i < r.run.rows.size(); ++i) {
    ASSERT_TRUE(r.assessments[i].has_value()) << "row " << i;
    ASSERT_TRUE(r.warnings[i].has_value()) << "row " << i;
    const auto a = arbiter_wire::to_assessment(*r.assessments[i]);
    ASSERT_TRUE(a.has_value());
    const arbiter::Warning w = arb.decide(*a, a->source_stamp.sim_time_s);
    (void)arb.supervise(a->source_stamp.sim_time_s);
    const msg::RiderWarning& got = *r.warnings[i];
    EXPECT_EQ(static_cast<int>(got.level()), static_cast<int>(w.level)) << "row " << i;
    EXPECT_EQ(static_cast<int>(got.cause()), static_cast<int>(w.cause)) << "row " << i;
    EXPECT_TRUE(same_bits(got.recommended_speed_mps(), w.recommended_speed_mps)) << "row " << i;
    EXPECT_EQ(got.header().source_seq(), i + 1);
    const auto cells = wire::warning_cells(got);
    EXPECT_EQ(cells[0], std::string(wire::to_string(static_cast<msg::WarningLevel>(w.level))));
    EXPECT_EQ(got.has_recommendation(), w.has_recommendation) << "row " << i;
    EXPECT_EQ(cells[2], w.has_recommendation ? wire::format_double(w.recommended_speed_mps) : "");
    if (w.level != arbiter::Level::kNone && w.has_recommendation) ++advised;
  }
  // Too fast into the bend: the comparison covers warnings that name the hazard.
  EXPECT_GT(advised, 0) << "too fast into the bend must warn with a recommended speed";
}

// Warning k acts on the rider from sample k+1, as the plant node applies it in lockstep: a
// stepper fed the trace's warnings that way reproduces the closed-loop ride bit for bit; the
// open-loop ride (no warning reaches the rider) is the plain plant run and ends in the slide.
TEST(Pipeline, WarningKReachesTheRiderAtSampleKPlus1) {
  const Scenario sc = load_scenario(source("config/scenarios/too_fast_bend.yaml"));
  const PipelineResult closed = run_pipeline(sc, shipped());
  ScenarioStepper stepper(sc);
  for (std::size_t k = 0; k < closed.run.rows.size(); ++k) {
    std::ostringstream want, got;
    wire::write_trace_row(want, closed.run.rows[k]);
    wire::write_trace_row(got, stepper.row());
    ASSERT_EQ(got.str(), want.str()) << "sample " << k;
    if (closed.warnings[k]) {
      stepper.set_warning(plant::rider_warning(plant::to_sample(*closed.warnings[k])));
    }
    if (stepper.done()) {
      EXPECT_EQ(k + 1, closed.run.rows.size());
      break;
    }
    stepper.advance();
  }
  EXPECT_FALSE(closed.run.first_event.has_value()) << "warned in time, the rider brakes";

  PipelineConfig open_config = shipped();
  open_config.feed_warnings = false;
  const PipelineResult open = run_pipeline(sc, open_config);
  const RunResult plain = run_scenario(sc);
  ASSERT_EQ(open.run.rows.size(), plain.rows.size());
  for (std::size_t k = 0; k < plain.rows.size(); ++k) {
    std::ostringstream want, got;
    wire::write_trace_row(want, plain.rows[k]);
    wire::write_trace_row(got, open.run.rows[k]);
    ASSERT_EQ(got.str(), want.str()) << "sample " << k;
  }
  EXPECT_TRUE(open.run.first_event.has_value());
}

TEST(Pipeline, BadNodeConfigIsAConfigError) {
  const Scenario sc = load_scenario(source("config/scenarios/steady_circle_r60.yaml"));
  PipelineConfig c = shipped();
  c.arbiter_config = source("config/nodes/road_map.yaml");  // keys the arbiter does not know
  EXPECT_THROW(run_pipeline(sc, c), config::ConfigError);
}

}  // namespace
}  // namespace leanguard::scenario
