#pragma once
// From every ride's two runs to the score: classification (dangerous, safe), the suite's
// figures, the targets beside them, floors, and the files (summary.md, rides.csv, the
// plots' data and gnuplot script). docs/score.md defines each figure.

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "harness/score/metrics.hpp"
#include "harness/score/rides.hpp"
#include "harness/score/suite.hpp"

namespace leanguard::score {

struct RideOutcome {
  const RideSpec* spec = nullptr;
  RunMetrics open;    // no warning reaches the rider
  RunMetrics closed;  // the rider reacts
  std::string error;  // non-empty: the ride did not run (counted, never scored)
};

// Per-ride classification (docs/score.md).
bool dangerous(const RideOutcome& r);        // loses control open loop
bool safe(const RideOutcome& r);             // no loss open loop, open-loop peak utilization <= 0.7
bool saved(const RideOutcome& r);            // dangerous and no loss closed loop
double strong_lead_s(const RideOutcome& r);  // open loop: loss time - first STRONG; NaN none
double medium_lead_s(const RideOutcome& r);  // open loop: loss time - first MEDIUM or above
double changes_per_hazard(const RideOutcome& r);  // closed loop
// Why no warning could save a dangerous ride ("" when one could): the loss comes within
// min_loss_time_s of the start, or the start speed is above the braking envelope of the true
// hazard (SavabilityLimits).
std::string unsavable_reason(const RideOutcome& r, const SavabilityLimits& limits);
// A dangerous ride not saved: the unsavable reason, else no_warning / warned_but_lost.
std::string not_saved_reason(const RideOutcome& r, const SavabilityLimits& limits);

struct Figure {
  std::string metric;  // the name floors use
  double value = 0.0;  // NaN: not measured (no ride it applies to)
  std::string text;    // what it is
};

struct Target {
  std::string metric;
  bool at_least = true;  // value >= threshold, else value <= threshold
  double threshold = 0.0;
  std::string text;  // the wording
};

struct Score {
  std::vector<Figure> figures;
  const Figure* find(const std::string& metric) const;
};

Score compute_score(const Suite& suite, const std::vector<RideOutcome>& rides);
// The targets for the rider names the suite has.
std::vector<Target> targets(const Suite& suite);
bool passes(double value, bool at_least, double threshold);

struct FloorResult {
  const Floor* floor = nullptr;
  double value = 0.0;
  bool known = false;  // the metric exists
  bool pass = false;
};
std::vector<FloorResult> check_floors(const Score& score, const std::vector<Floor>& floors);

struct ReportContext {
  const Suite* suite = nullptr;
  const Generation* generation = nullptr;
  double wall_s = 0.0;
  int jobs = 1;
  long runs = 0;  // pipeline runs actually made (open loops shared between riders)
  double simulated_s = 0.0;
  double cpu_s = 0.0;  // process CPU time over the runs (all threads)
};

// The summary (markdown: the same text on stdout and in summary.md).
void write_summary(std::ostream& out, const ReportContext& context,
                   const std::vector<RideOutcome>& rides, const Score& score,
                   const std::vector<FloorResult>& floors);
void write_rides_csv(std::ostream& out, const std::vector<RideOutcome>& rides,
                     const SavabilityLimits& limits);
// DIR/lead_times.dat, DIR/saved_vs_ratio.dat, DIR/plots.gp (gnuplot writes DIR/*.png).
void write_plot_files(const std::string& directory, const Suite& suite,
                      const std::vector<RideOutcome>& rides);

}  // namespace leanguard::score
