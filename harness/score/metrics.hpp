#pragma once
// What one run of a ride shows (docs/score.md "Metrics"), computed from the pipeline's rows:
// the plant's loss-of-control event, the tyres' utilization, the speed and ax, and the warnings.
// A run's rows are reduced to RunMetrics right away so that hundreds of rides fit in memory.

#include <limits>
#include <string>
#include <vector>

namespace leanguard::score {

// One sample of a run, the fields the metrics read (taken from scenario::TraceRow and
// msg::RiderWarning; a sample without a decision has has_warning false).
struct Sample {
  double t_s = 0.0;
  double s_m = 0.0;
  double speed_mps = 0.0;
  double ax_mps2 = 0.0;
  double utilization = 0.0;  // max of front and rear, the plant's truth
  bool has_warning = false;
  int level = 0;  // 0 none, 1 low, 2 medium, 3 strong, 4 unavailable
  bool has_recommendation = false;
  double recommended_speed_mps = 0.0;
  double hazard_start_s_m = 0.0;
  double speed_limit_mps = 0.0;  // the road's at s
};

inline constexpr double kNever = std::numeric_limits<double>::quiet_NaN();

struct RunMetrics {
  bool loss_of_control = false;
  std::string loss_kind;
  double loss_time_s = kNever;
  double simulated_s = 0.0;
  double peak_utilization = 0.0;
  double min_speed_mps = 0.0;
  int max_level = 0;  // of NONE..STRONG (UNAVAILABLE counted apart)
  int unavailable_samples = 0;
  // First time each level (or a stronger one) was decided; NaN: never.
  double first_low_s = kNever, first_medium_s = kNever, first_strong_s = kNever;
  // Level changes between consecutive decisions (NONE before the first), and the distinct
  // hazards the warnings named (hazard_start_s_m of decisions with a recommendation, 1 m apart).
  int level_changes = 0;
  int hazards_named = 0;
  // Warning episodes (LOW to STRONG without a NONE between) that named no hazard: the measured
  // state's warnings, each a hazard of its own for the changes per hazard.
  int episodes_without_hazard = 0;
  // Brake-release cycles (docs/score.md): braking below -brake for at least hold, then
  // accelerating above +accel for at least hold, then braking again, all before the speed is
  // back at the profile's.
  int brake_release_cycles = 0;
  // Decisions shown to the rider (a recommendation, or level LOW-STRONG) whose recommended speed
  // is above the road's speed limit at the vehicle.
  int recommended_above_limit = 0;
  double max_recommended_over_limit_mps = 0.0;
  double wall_s = 0.0;
};

struct CycleDefinition {
  double brake_mps2 = -1.0;
  double accel_mps2 = 1.0;
  double hold_s = 0.2;            // a stretch must last this long to count (ignores ax ripple)
  double speed_margin_mps = 0.5;  // "below the profile": more than this below it
};

// profile_speed_mps: the scenario's constant speed; back at it, a reaction is over.
RunMetrics run_metrics(const std::vector<Sample>& samples, double profile_speed_mps,
                       const CycleDefinition& cycles = {});

}  // namespace leanguard::score
