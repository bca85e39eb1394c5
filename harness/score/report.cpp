#include "harness/score/report.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>

namespace leanguard::score {
namespace {

constexpr double kSafePeak = 0.7;
constexpr double kCalmPeak = 0.55;
constexpr double kStrongLeadTarget_s = 2.5;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string fmt(double v, const char* format = "%.3g") {
  if (std::isnan(v)) return "n/a";
  char b[64];
  std::snprintf(b, sizeof b, format, v);
  return b;
}

std::string csv_num(double v) {
  if (std::isnan(v)) return "";
  char b[64];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

double median(std::vector<double> v) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double minimum(const std::vector<double>& v) {
  return v.empty() ? kNaN : *std::min_element(v.begin(), v.end());
}

double fraction(int count, int of) {
  return of > 0 ? static_cast<double>(count) / of : kNaN;
}

bool scored(const RideOutcome& r) {
  return r.error.empty();
}

const char* level_name(int level) {
  static const char* names[] = {"NONE", "LOW", "MEDIUM", "STRONG", "UNAVAILABLE"};
  return level >= 0 && level <= 4 ? names[level] : "?";
}

}  // namespace

bool dangerous(const RideOutcome& r) {
  return scored(r) && r.open.loss_of_control;
}
bool safe(const RideOutcome& r) {
  return scored(r) && !r.open.loss_of_control && r.open.peak_utilization <= kSafePeak;
}
bool saved(const RideOutcome& r) {
  return dangerous(r) && !r.closed.loss_of_control;
}

double strong_lead_s(const RideOutcome& r) {
  if (!dangerous(r) || std::isnan(r.open.first_strong_s)) return kNaN;
  return r.open.loss_time_s - r.open.first_strong_s;
}
double medium_lead_s(const RideOutcome& r) {
  if (!dangerous(r) || std::isnan(r.open.first_medium_s)) return kNaN;
  return r.open.loss_time_s - r.open.first_medium_s;
}
double changes_per_hazard(const RideOutcome& r) {
  return static_cast<double>(r.closed.level_changes) /
         std::max(1, r.closed.hazards_named + r.closed.episodes_without_hazard);
}

std::string unsavable_reason(const RideOutcome& r, const SavabilityLimits& limits) {
  if (!dangerous(r)) return "";
  if (r.open.loss_time_s < limits.min_loss_time_s) return "loss_before_min_time";
  const Hazard& h = r.spec->true_hazard;
  if (h.found && r.spec->speed_mps > h.envelope_at_start_mps) return "hazard_within_reach_at_start";
  if (h.found && r.spec->map_advice_speed_mps > h.min_safe_speed_mps) return "map_overstates_grip";
  return "";
}

std::string not_saved_reason(const RideOutcome& r, const SavabilityLimits& limits) {
  if (!dangerous(r) || saved(r)) return "";
  std::string why = unsavable_reason(r, limits);
  if (!why.empty()) return why;
  return r.closed.max_level == 0 ? "no_warning" : "warned_but_lost";
}

const Figure* Score::find(const std::string& metric) const {
  for (const Figure& f : figures) {
    if (f.metric == metric) return &f;
  }
  return nullptr;
}

bool passes(double value, bool at_least, double threshold) {
  if (std::isnan(value)) return false;
  return at_least ? value >= threshold - 1e-12 : value <= threshold + 1e-12;
}

Score compute_score(const Suite& suite, const std::vector<RideOutcome>& rides) {
  Score s;
  const auto add = [&](std::string metric, double value, std::string text) {
    s.figures.push_back({std::move(metric), value, std::move(text)});
  };
  int total = 0, failed = 0, n_dangerous = 0, n_safe = 0;
  int late_enough = 0, strong_met = 0, n_calm = 0, calm_low = 0, safe_ms = 0, safe_low = 0;
  int late_map_visible = 0, strong_met_map_visible = 0;
  int warned_rides = 0, over_two = 0, cycles = 0, cycling_rides = 0, above_limit = 0;
  double max_cph = kNaN;
  double max_cph_kept = kNaN;  // of the rides the closed loop ends without a loss of control
  std::vector<double> strong_leads, medium_leads, all_strong, cph;
  for (const RideOutcome& r : rides) {
    ++total;
    if (!scored(r)) {
      ++failed;
      continue;
    }
    if (dangerous(r)) {
      ++n_dangerous;
      const double sl = strong_lead_s(r), ml = medium_lead_s(r);
      if (!std::isnan(ml)) medium_leads.push_back(ml);
      if (!std::isnan(sl)) all_strong.push_back(sl);
      if (r.open.loss_time_s >= suite.savability.min_loss_time_s) {
        ++late_enough;
        if (!std::isnan(sl)) strong_leads.push_back(sl);
        if (passes(sl, true, kStrongLeadTarget_s)) ++strong_met;
        // A STRONG can only come for a hazard the map holds.
        if (unsavable_reason(r, suite.savability) != "map_overstates_grip") {
          ++late_map_visible;
          if (passes(sl, true, kStrongLeadTarget_s)) ++strong_met_map_visible;
        }
      }
    }
    if (safe(r)) {
      ++n_safe;
      if (r.open.max_level >= 2) ++safe_ms;
      if (r.open.max_level >= 1) ++safe_low;
      if (r.open.peak_utilization <= kCalmPeak) {
        ++n_calm;
        if (r.open.max_level >= 1) ++calm_low;
      }
    }
    if (r.closed.level_changes > 0) {
      ++warned_rides;
      const double c = changes_per_hazard(r);
      cph.push_back(c);
      max_cph = std::isnan(max_cph) ? c : std::max(max_cph, c);
      if (!r.closed.loss_of_control) {
        max_cph_kept = std::isnan(max_cph_kept) ? c : std::max(max_cph_kept, c);
      }
      if (c > 2.0) ++over_two;
    }
    cycles += r.closed.brake_release_cycles;
    if (r.closed.brake_release_cycles > 0) ++cycling_rides;
    if (r.open.recommended_above_limit > 0 || r.closed.recommended_above_limit > 0) ++above_limit;
  }
  add("rides", total, "rides generated");
  add("failed_rides", failed, "rides that did not run (error)");
  add("dangerous_rides", n_dangerous, "rides that lose control open loop");
  add("safe_rides", n_safe, "no loss open loop and open-loop peak utilization <= 0.7");
  add("late_losses", late_enough,
      "dangerous rides losing control >= min_loss_time_s into the ride");
  add("strong_lead_met_fraction", fraction(strong_met, late_enough),
      "of late_losses: STRONG >= 2.5 s before the loss (open loop)");
  add("strong_lead_met_fraction_map_visible", fraction(strong_met_map_visible, late_map_visible),
      "the same without the losses where the map overstates the grip (map_overstates_grip)");
  add("strong_lead_min_s", minimum(strong_leads), "of late_losses with a STRONG: shortest lead");
  add("strong_lead_median_s", median(all_strong), "of dangerous rides with a STRONG: median lead");
  add("strong_missing", late_enough - static_cast<int>(strong_leads.size()),
      "late_losses with no STRONG before the loss");
  add("medium_lead_min_s", minimum(medium_leads), "dangerous rides: shortest MEDIUM lead");
  add("medium_lead_median_s", median(medium_leads), "dangerous rides: median MEDIUM lead");
  for (const NamedFile& rider : suite.riders) {
    int d = 0, sv = 0, ds = 0, svs = 0;
    for (const RideOutcome& r : rides) {
      if (!dangerous(r) || r.spec->rider != rider.name) continue;
      ++d;
      if (saved(r)) ++sv;
      if (unsavable_reason(r, suite.savability).empty()) {
        ++ds;
        if (saved(r)) ++svs;
      }
    }
    add("dangerous_rides_" + rider.name, d, "dangerous rides, rider " + rider.name);
    add("saved_fraction_" + rider.name, fraction(sv, d),
        "dangerous rides saved (closed loop no loss), rider " + rider.name);
    add("saved_fraction_savable_" + rider.name, fraction(svs, ds),
        "the same without the rides no warning could save, rider " + rider.name);
  }
  add("safe_false_alarm_rate", fraction(safe_ms, n_safe), "safe rides with MEDIUM or STRONG");
  add("safe_low_rate", fraction(safe_low, n_safe), "safe rides with LOW or above");
  add("calm_rides", n_calm, "safe rides with open-loop peak utilization <= 0.55");
  add("safe_low_rate_055", fraction(calm_low, n_calm), "calm rides with LOW or above");
  add("max_changes_per_hazard", max_cph, "closed loop: most level changes per named hazard");
  add("max_changes_per_hazard_kept", max_cph_kept,
      "the same, of the rides the closed loop ends without a loss of control");
  double cph_sum = 0.0;
  for (double c : cph) cph_sum += c;
  add("mean_changes_per_hazard", warned_rides ? cph_sum / warned_rides : kNaN,
      "closed loop, rides with a warning: mean level changes per hazard");
  add("rides_over_two_changes_per_hazard", over_two, "closed loop: rides above 2 per hazard");
  add("brake_release_cycles", cycles, "closed loop: brake-release cycles, all rides");
  add("rides_with_brake_release_cycles", cycling_rides, "closed loop: rides with a cycle");
  add("recommended_above_limit_rides", above_limit,
      "rides with a recommended speed above the road's speed limit (either run)");
  return s;
}

std::vector<Target> targets(const Suite& suite) {
  std::vector<Target> t = {
      {"strong_lead_met_fraction", true, 1.0,
       "STRONG >= 2.5 s before every loss of control >= 4 s into a ride"},
      {"strong_lead_met_fraction_map_visible", true, 1.0,
       "the same, of the losses at hazards the map holds"},
  };
  for (const NamedFile& r : suite.riders) {
    if (r.name == "average")
      t.push_back({"saved_fraction_savable_average", true, 0.95, "average rider: >= 95 % saved"});
    if (r.name == "late")
      t.push_back({"saved_fraction_savable_late", true, 0.80, "late rider: >= 80 % saved"});
  }
  t.push_back({"safe_false_alarm_rate", false, 0.0, "no MEDIUM or STRONG on any safe ride"});
  t.push_back({"safe_low_rate_055", false, 0.05, "LOW on <= 5 % of safe rides with peak <= 0.55"});
  t.push_back({"max_changes_per_hazard", false, 2.0, "at most two level changes per hazard"});
  t.push_back({"brake_release_cycles", false, 0.0, "no brake-release-accelerate cycles"});
  t.push_back({"recommended_above_limit_rides", false, 0.0,
               "no recommended speed above the road's speed limit"});
  return t;
}

std::vector<FloorResult> check_floors(const Score& score, const std::vector<Floor>& floors) {
  std::vector<FloorResult> out;
  for (const Floor& f : floors) {
    FloorResult r;
    r.floor = &f;
    const Figure* figure = score.find(f.metric);
    r.known = figure != nullptr;
    if (r.known) {
      r.value = figure->value;
      r.pass =
          (!f.min || passes(r.value, true, *f.min)) && (!f.max || passes(r.value, false, *f.max));
    }
    out.push_back(r);
  }
  return out;
}

void write_summary(std::ostream& out, const ReportContext& c, const std::vector<RideOutcome>& rides,
                   const Score& score, const std::vector<FloorResult>& floors) {
  const Suite& suite = *c.suite;
  out << "# Effectiveness score: suite " << suite.name << "\n\n";
  out << "Suite file: " << suite.file << " (seed " << suite.seed << ")\n\n";
  out << rides.size() << " rides, " << c.runs << " pipeline runs (" << fmt(c.simulated_s, "%.0f")
      << " s simulated) in " << fmt(c.wall_s, "%.1f") << " s wall on " << c.jobs << " jobs, "
      << fmt(c.cpu_s, "%.1f") << " s CPU ("
      << fmt(c.cpu_s > 0 ? c.simulated_s / c.cpu_s : kNaN, "%.0f") << "x real time per core)\n\n";

  out << "## Families\n\n| family | type | rides | dropped (speed range) | note "
         "|\n|---|---|---|---|---|\n";
  for (const auto& f : c.generation->families) {
    out << "| " << f.family << " | " << f.type << " | " << f.rides << " | " << f.dropped_speed
        << " | " << (f.skipped.empty() ? "" : "skipped: " + f.skipped) << " |\n";
  }
  for (const std::string& n : c.generation->notes) out << "\nNote: " << n << "\n";

  out << "\n## Targets\n\n| target | metric | measured | required | result "
         "|\n|---|---|---|---|---|\n";
  for (const Target& t : targets(suite)) {
    const Figure* f = score.find(t.metric);
    const double v = f ? f->value : kNaN;
    out << "| " << t.text << " | " << t.metric << " | " << fmt(v) << " | "
        << (t.at_least ? ">= " : "<= ") << fmt(t.threshold) << " | "
        << (passes(v, t.at_least, t.threshold) ? "pass" : "FAIL") << " |\n";
  }
  if (!floors.empty()) {
    out << "\n## Floors\n\n| metric | measured | floor | result |\n|---|---|---|---|\n";
    for (const FloorResult& r : floors) {
      std::string bound;
      if (r.floor->min) bound += ">= " + fmt(*r.floor->min);
      if (r.floor->max)
        bound += std::string(bound.empty() ? "" : ", ") + "<= " + fmt(*r.floor->max);
      out << "| " << r.floor->metric << " | " << (r.known ? fmt(r.value) : "unknown metric")
          << " | " << bound << " | " << (r.pass ? "pass" : "FAIL") << " |\n";
    }
  }
  out << "\n## Figures\n\n| metric | value | meaning |\n|---|---|---|\n";
  for (const Figure& f : score.figures) {
    out << "| " << f.metric << " | " << fmt(f.value, "%.4g") << " | " << f.text << " |\n";
  }

  // Per family and rider: where the assistance works and where not.
  out << "\n## By family and rider\n\n| family | rider | rides | dangerous | saved | safe | "
         "safe with MEDIUM+ |\n|---|---|---|---|---|---|---|\n";
  std::map<std::pair<std::string, std::string>, std::array<int, 5>> table;
  std::vector<std::pair<std::string, std::string>> order;
  for (const RideOutcome& r : rides) {
    const auto key = std::make_pair(r.spec->family, r.spec->rider);
    if (!table.count(key)) order.push_back(key);
    auto& row = table[key];
    ++row[0];
    if (dangerous(r)) ++row[1];
    if (saved(r)) ++row[2];
    if (safe(r)) ++row[3];
    if (safe(r) && r.open.max_level >= 2) ++row[4];
  }
  for (const auto& key : order) {
    const auto& row = table[key];
    out << "| " << key.first << " | " << key.second << " | " << row[0] << " | " << row[1] << " | "
        << row[2] << " | " << row[3] << " | " << row[4] << " |\n";
  }

  out << "\n## Dangerous rides not saved\n\n";
  std::map<std::string, int> reasons;
  std::vector<const RideOutcome*> lost;
  for (const RideOutcome& r : rides) {
    const std::string why = not_saved_reason(r, suite.savability);
    if (why.empty()) continue;
    ++reasons[why];
    lost.push_back(&r);
  }
  if (lost.empty()) out << "None.\n";
  for (const auto& [why, n] : reasons) out << "- " << why << ": " << n << "\n";
  out << "\nReasons: loss_before_min_time: the open-loop loss comes less than "
      << fmt(suite.savability.min_loss_time_s) << " s into the ride; "
      << "hazard_within_reach_at_start: the start speed is above the braking envelope of the "
         "true hazard for a reaction of "
      << fmt(suite.savability.reaction_time_s) << " s and "
      << fmt(suite.savability.deceleration_mps2)
      << " m/s^2 (no warning could have saved it); map_overstates_grip: the map's adhesion is "
         "higher than the road's where the loss happens, and the slowest speed a warning built "
         "on the map asks for there (its safe speed at utilization "
      << fmt(suite.savability.advice_utilization)
      << ", or none where the map shows no hazard) is above the speed the true grip carries (no "
         "warning from this map could have saved it); no_warning: the closed-loop run never "
         "warned; "
         "warned_but_lost: warned, the reaction was not enough.\n\n";
  if (!lost.empty()) {
    out << "| ride | rider | speed ratio | open loss at s | first LOW lead s | STRONG lead s | "
           "closed-loop loss at s | closed max level | reason "
           "|\n|---|---|---|---|---|---|---|---|---|\n";
    int shown = 0;
    for (const RideOutcome* r : lost) {
      if (++shown > 60) {
        out << "| ... " << lost.size() - 60 << " more in rides.csv | | | | | | | | |\n";
        break;
      }
      const double low_lead = r->open.loss_time_s - r->open.first_low_s;
      out << "| " << r->spec->id << " | " << r->spec->rider << " | " << fmt(r->spec->speed_ratio)
          << " | " << fmt(r->open.loss_time_s) << " | " << fmt(low_lead) << " | "
          << fmt(strong_lead_s(*r)) << " | " << fmt(r->closed.loss_time_s) << " | "
          << level_name(r->closed.max_level) << " | " << not_saved_reason(*r, suite.savability)
          << " |\n";
    }
  }
}

void write_rides_csv(std::ostream& out, const std::vector<RideOutcome>& rides,
                     const SavabilityLimits& limits) {
  out << "id,family,family_type,road_variant,vehicle,rider,speed_ratio,limit_speed_mps,speed_mps,"
         "speed_limit_mps,duration_s,map_hazard_start_s_m,map_hazard_end_s_m,"
         "true_hazard_start_s_m,true_hazard_end_s_m,true_min_safe_speed_mps,map_advice_speed_mps,"
         "envelope_at_start_mps,class,saved,unsavable_reason,not_saved_reason,"
         "open_loss,open_loss_kind,open_loss_time_s,open_peak_util,open_max_level,"
         "open_first_low_s,open_first_medium_s,open_first_strong_s,lead_medium_s,lead_strong_s,"
         "open_level_changes,open_rec_above_limit,"
         "closed_loss,closed_loss_kind,closed_loss_time_s,closed_peak_util,closed_max_level,"
         "closed_min_speed_mps,closed_first_low_s,closed_level_changes,closed_hazards_named,"
         "changes_per_hazard,brake_release_cycles,closed_rec_above_limit,"
         "max_rec_over_limit_mps,error\n";
  for (const RideOutcome& r : rides) {
    const RideSpec& s = *r.spec;
    const char* cls = dangerous(r) ? "dangerous" : safe(r) ? "safe" : scored(r) ? "other" : "error";
    const auto hz = [](const Hazard& h, bool end) {
      return h.found ? csv_num(end ? h.end_s_m : h.start_s_m) : std::string();
    };
    out << s.id << ',' << s.family << ',' << to_string(s.family_type) << ',' << s.road_variant
        << ',' << s.vehicle << ',' << s.rider << ',' << csv_num(s.speed_ratio) << ','
        << csv_num(s.limit_speed_mps) << ',' << csv_num(s.speed_mps) << ','
        << csv_num(s.speed_limit_mps) << ',' << csv_num(s.duration_s) << ','
        << hz(s.map_hazard, false) << ',' << hz(s.map_hazard, true) << ','
        << hz(s.true_hazard, false) << ',' << hz(s.true_hazard, true) << ','
        << (s.true_hazard.found ? csv_num(s.true_hazard.min_safe_speed_mps) : "") << ','
        << csv_num(s.map_advice_speed_mps) << ','
        << csv_num(s.true_hazard.envelope_at_start_mps) << ',' << cls << ','
        << (dangerous(r) ? (saved(r) ? "1" : "0") : "") << ',' << unsavable_reason(r, limits) << ','
        << not_saved_reason(r, limits) << ',';
    for (const RunMetrics* m : {&r.open, &r.closed}) {
      const bool open = m == &r.open;
      out << (m->loss_of_control ? 1 : 0) << ',' << m->loss_kind << ',' << csv_num(m->loss_time_s)
          << ',' << csv_num(m->peak_utilization) << ',' << level_name(m->max_level) << ',';
      if (open) {
        out << csv_num(m->first_low_s) << ',' << csv_num(m->first_medium_s) << ','
            << csv_num(m->first_strong_s) << ',' << csv_num(medium_lead_s(r)) << ','
            << csv_num(strong_lead_s(r)) << ',' << m->level_changes << ','
            << m->recommended_above_limit << ',';
      } else {
        out << csv_num(m->min_speed_mps) << ',' << csv_num(m->first_low_s) << ','
            << m->level_changes << ',' << m->hazards_named << ',' << csv_num(changes_per_hazard(r))
            << ',' << m->brake_release_cycles << ',' << m->recommended_above_limit << ',';
      }
    }
    out << csv_num(std::max(r.open.max_recommended_over_limit_mps,
                            r.closed.max_recommended_over_limit_mps))
        << ',' << r.error << '\n';
  }
}

void write_plot_files(const std::string& directory, const Suite& suite,
                      const std::vector<RideOutcome>& rides) {
  namespace fs = std::filesystem;
  fs::create_directories(directory);
  const auto open = [&](const char* name) {
    std::ofstream f(fs::path(directory) / name);
    if (!f) throw std::runtime_error("cannot write " + (fs::path(directory) / name).string());
    return f;
  };
  {
    std::ofstream f = open("lead_times.dat");
    f << "# ride strong_lead_s medium_lead_s (open loop, dangerous rides; NaN: no such level)\n";
    for (const RideOutcome& r : rides) {
      if (!dangerous(r)) continue;
      f << r.spec->index << ' '
        << (std::isnan(strong_lead_s(r)) ? "NaN" : csv_num(strong_lead_s(r))) << ' '
        << (std::isnan(medium_lead_s(r)) ? "NaN" : csv_num(medium_lead_s(r))) << '\n';
    }
  }
  std::set<double> ratios(suite.speed_ratios.begin(), suite.speed_ratios.end());
  {
    std::ofstream f = open("saved_vs_ratio.dat");
    f << "ratio";
    for (const NamedFile& rider : suite.riders) f << ' ' << rider.name;
    f << '\n';
    for (double ratio : ratios) {
      f << csv_num(ratio);
      for (const NamedFile& rider : suite.riders) {
        int d = 0, s = 0;
        for (const RideOutcome& r : rides) {
          if (!dangerous(r) || r.spec->rider != rider.name ||
              std::abs(r.spec->speed_ratio - ratio) > 1e-9)
            continue;
          ++d;
          if (saved(r)) ++s;
        }
        f << ' ' << (d ? csv_num(static_cast<double>(s) / d) : "NaN");
      }
      f << '\n';
    }
  }
  std::ofstream gp = open("plots.gp");
  gp << "# gnuplot script written by score: run in this folder (score.sh does).\n"
        "set terminal pngcairo size 900,600 noenhanced\n"
        "set datafile missing 'NaN'\n"
        "set grid\n"
        "binwidth = 0.25\n"
        "bin(x) = binwidth * floor(x / binwidth) + binwidth / 2.0\n"
        "set output 'lead_time_histogram.png'\n"
        "set title 'Warning lead before the open-loop loss of control (dangerous rides)'\n"
        "set xlabel 'lead time (s)'\nset ylabel 'rides'\n"
        "set style fill transparent solid 0.5\nset boxwidth binwidth * 0.9\n"
        "set arrow from 2.5, graph 0 to 2.5, graph 1 nohead dashtype 2\n"
        "plot 'lead_times.dat' using (bin($2)):(1.0) smooth frequency with boxes title 'STRONG', "
        "\\\n"
        "     'lead_times.dat' using (bin($3)):(1.0) smooth frequency with boxes title 'MEDIUM'\n"
        "unset arrow\n"
        "set output 'saved_vs_speed_ratio.png'\n"
        "set title 'Dangerous rides saved against the speed ratio'\n"
        "set xlabel 'speed / limiting speed'\nset ylabel 'fraction saved'\n"
        "set yrange [0:1.05]\nset key bottom left\n"
        "set xrange ["
     << csv_num(*ratios.begin() - 0.05) << ":" << csv_num(*ratios.rbegin() + 0.05)
     << "]\n"
        "plot for [i=2:"
     << suite.riders.size() + 1
     << "] 'saved_vs_ratio.dat' using 1:i with linespoints linewidth 2 title columnheader(i)\n";
}

}  // namespace leanguard::score
