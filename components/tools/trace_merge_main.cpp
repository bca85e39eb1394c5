// trace_merge: a distributed run's trace.csv from the recorder's CSVs (docs/operations.md).
// Joins vehicle_state, road_position, plant_truth, risk and warning by (vehicle_id, source_seq)
// and writes the batch runner's columns (wire::kTraceColumns, kExtraTraceColumns, then
// wire::risk_column_names() and wire::warning_column_names()); the plant's columns come from the
// recorded files wire::kTraceColumnTable names. The risk and warning cells are parsed back into
// msg::RiskAssessment / msg::RiderWarning through their field tables (every field re-formatted
// and checked against the recorded text, so the round trip is exact) and formatted by
// components/wire/trace_columns.hpp, the same code the batch runner uses.
//   trace_merge --recorded DIR --out trace.csv [--mode lockstep|realtime] [--summary FILE]
//               [--plot-data FILE] [--vehicles-dir DIR]
// --vehicles-dir: also each vehicle's rows alone in DIR/ID/trace.csv (a fleet's, as the batch
// runner writes them) and a row per vehicle in DIR/vehicles.csv (its warnings and its loss of
// control).
// Prints the summary (warning level changes with lead times, loss-of-control events, missing
// samples). Exit 0 done, 1 unreadable or inconsistent recording, 2 bad flags.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "components/wire/csv_reader.hpp"
#include "components/wire/plant_trace.hpp"
#include "components/wire/trace_columns.hpp"
#include "components/wire/wire_fields.hpp"

namespace leanguard {
namespace {

using wire::CsvRow;
using wire::CsvTable;

using Key = std::pair<std::uint32_t, std::uint64_t>;  // (vehicle_id, source_seq)

Key key_of(const CsvRow& r) {
  return {r.as<std::uint32_t>("vehicle_id"), r.u("source_seq")};
}

// Row index of each (vehicle, seq); a repeated key keeps the last row (the newest sample).
std::map<Key, std::size_t> index_rows(const CsvTable& t) {
  std::map<Key, std::size_t> index;
  for (std::size_t i = 0; i < t.rows.size(); ++i) index[key_of(CsvRow(t, i))] = i;
  return index;
}

// The batch trace's event cell (integrator::kind_name) for PlantTruth's first event.
std::string event_name(const std::string& loc) {
  if (loc == "LOC_CAPSIZE") return "lowside";
  if (loc == "LOC_SLIDE_FRONT" || loc == "LOC_SLIDE_REAR") return "slide";
  if (loc == "LOC_ROAD_DEPARTURE") return "road_departure";
  return "";
}

int level_number(msg::WarningLevel level) {
  switch (level) {
    case msg::WARNING_NONE:
      return 0;
    case msg::WARNING_LOW:
      return 1;
    case msg::WARNING_MEDIUM:
      return 2;
    case msg::WARNING_STRONG:
      return 3;
    case msg::WARNING_UNAVAILABLE:
      return -1;
  }
  return -1;
}

std::string fixed(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

int run(int argc, char** argv) {
  CLI::App app{"trace_merge: trace.csv from a recorder's CSVs (batch runner's columns)"};
  std::string recorded, out, summary_path, plot_path, mode = "lockstep";
  bool print_columns = false;
  app.add_option("--recorded", recorded, "the recorder's --out folder");
  app.add_option("--out", out, "trace.csv to write");
  app.add_flag("--print-risk-warning-columns", print_columns,
               "print the risk and warning column names (comma separated) and exit");
  app.add_option("--mode", mode, "the run's timing mode")
      ->check(CLI::IsMember({"lockstep", "realtime"}));
  app.add_option("--summary", summary_path, "also write the summary here");
  app.add_option("--plot-data", plot_path, "numeric columns for gnuplot (whitespace separated)");
  std::string vehicles_dir;
  app.add_option("--vehicles-dir", vehicles_dir,
                 "also DIR/ID/trace.csv per vehicle and DIR/vehicles.csv, a row per vehicle");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (print_columns) {
    std::string line;
    for (const auto* names : {&wire::risk_column_names(), &wire::warning_column_names()}) {
      for (const auto& n : *names) line += (line.empty() ? "" : ",") + n;
    }
    std::cout << line << '\n';
    return 0;
  }
  if (recorded.empty() || out.empty()) {
    std::cerr << "trace_merge: --recorded and --out are required (try --help)\n";
    return 2;
  }
  const bool realtime = mode == "realtime";

  const CsvTable states = wire::read_csv(recorded + "/vehicle_state.csv");
  const CsvTable positions = wire::read_csv(recorded + "/road_position.csv");
  const CsvTable truths = wire::read_csv(recorded + "/plant_truth.csv");
  const CsvTable risks = wire::read_csv(recorded + "/risk.csv");
  const CsvTable warnings_table = wire::read_csv(recorded + "/warning.csv");

  const auto position_of = index_rows(positions);
  const auto truth_of = index_rows(truths);
  std::map<Key, msg::RiskAssessment> risk_of;
  for (std::size_t i = 0; i < risks.rows.size(); ++i) {
    const CsvRow r(risks, i);
    risk_of[key_of(r)] = wire::read_sample<msg::RiskAssessment>(r);
  }
  // Decisions (heartbeats are liveliness, not part of the trace). A warning carries the header
  // of the newest assessment decided on for its vehicle. Realtime: the newest warning of a key
  // is the one in force. Lockstep: the first is the decision on that state; a later one is
  // supervision at a later simulation time (the vehicle's inputs stopped, e.g. its ride ended
  // before the others' in a fleet), counted, and kept out of that state's row as the batch
  // keeps it.
  std::map<Key, msg::RiderWarning> warning_of;
  std::size_t heartbeats = 0;
  std::map<std::uint32_t, std::size_t> supervised_after;  // lockstep, per vehicle
  for (std::size_t i = 0; i < warnings_table.rows.size(); ++i) {
    const CsvRow r(warnings_table, i);
    msg::RiderWarning w = wire::read_sample<msg::RiderWarning>(r);
    if (w.heartbeat()) {
      ++heartbeats;
      continue;
    }
    if (realtime) {
      warning_of[key_of(r)] = w;
    } else if (!warning_of.emplace(key_of(r), w).second) {
      ++supervised_after[w.vehicle_id()];
    }
  }

  // Columns: the batch runner's, then the risk and warning cells (unless already among them).
  std::vector<std::string> columns = wire::kTraceColumns;
  columns.insert(columns.end(), wire::kExtraTraceColumns.begin(), wire::kExtraTraceColumns.end());
  const auto add_missing = [&](const std::vector<std::string>& names) {
    for (const auto& n : names) {
      if (std::find(columns.begin(), columns.end(), n) == columns.end()) columns.push_back(n);
    }
  };
  add_missing(wire::risk_column_names());
  add_missing(wire::warning_column_names());

  // State rows by (vehicle, seq).
  std::map<Key, std::size_t> state_rows = index_rows(states);

  const auto write_header = [&](std::ostream& os) {
    for (std::size_t i = 0; i < columns.size(); ++i) os << (i ? "," : "") << columns[i];
    os << '\n';
  };
  std::ofstream trace(out);
  if (!trace) throw std::runtime_error(out + ": cannot write");
  write_header(trace);
  std::ofstream plot;
  if (!plot_path.empty()) {
    plot.open(plot_path);
    if (!plot) throw std::runtime_error(plot_path + ": cannot write");
    plot << "# vehicle t_s x_m y_m roll_deg phi_min_deg phi_max_deg util_front util_rear "
            "util_now_max util_equ_max speed_kph recommended_kph level\n";
  }

  std::ostringstream summary;
  std::size_t n_states = 0, miss_position = 0, miss_risk = 0, miss_warning = 0;
  std::size_t own_warning = 0, off_map = 0;
  std::uint32_t vehicle = UINT32_MAX;
  std::string last_event;
  std::optional<msg::RiderWarning> in_force;  // realtime: the decision in force
  int last_level = -2;
  int max_level = 0;
  std::optional<double> first_strong_s;
  std::optional<double> first_at_level[4];  // first LOW, MEDIUM, STRONG (index = level)
  std::size_t level_changes = 0;
  std::vector<std::string> events;
  std::vector<std::string> unknown_columns;

  // --vehicles-dir: each vehicle's own trace, and its account.
  struct VehicleAccount {
    std::size_t states = 0;
    int max_level = 0;
    std::optional<double> first_at_level[4];
    std::size_t level_changes = 0;
    std::string loss_of_control;  // its first event's kind
    std::optional<double> loss_of_control_s;
  };
  std::ofstream vehicle_trace;
  std::ofstream accounts;
  VehicleAccount account;
  const auto open_file = [](std::ofstream& file, const std::filesystem::path& path) {
    std::filesystem::create_directories(path.parent_path());
    file.open(path);
    if (!file) throw std::runtime_error(path.string() + ": cannot write");
  };
  const auto close_vehicle = [&] {
    if (!accounts.is_open() || vehicle == UINT32_MAX) return;
    vehicle_trace.close();
    if (!vehicle_trace)
      throw std::runtime_error("vehicle " + std::to_string(vehicle) + ": trace write failed");
    const auto cell = [](const std::optional<double>& v) {
      return v ? fixed(*v, 3) : std::string();
    };
    accounts << vehicle << ',' << account.states << ',' << account.max_level << ','
             << cell(account.first_at_level[1]) << ',' << cell(account.first_at_level[2]) << ','
             << cell(account.first_at_level[3]) << ',' << account.loss_of_control << ','
             << cell(account.loss_of_control_s) << ','
             << (account.loss_of_control_s && account.first_at_level[3]
                     ? fixed(*account.loss_of_control_s - *account.first_at_level[3], 3)
                     : std::string())
             << ',' << account.level_changes << '\n';
  };
  if (!vehicles_dir.empty()) {
    open_file(accounts, std::filesystem::path(vehicles_dir) / "vehicles.csv");
    accounts << "vehicle_id,states,max_level,first_low_s,first_medium_s,first_strong_s,"
                "loss_of_control,loss_of_control_s,strong_lead_s,level_changes\n";
  }

  for (const auto& [key, state_index] : state_rows) {
    const CsvRow s(states, state_index);
    if (key.first != vehicle) {
      close_vehicle();
      vehicle = key.first;
      in_force.reset();
      last_level = -2;
      last_event.clear();
      account = {};
      if (accounts.is_open()) {
        open_file(vehicle_trace,
                  std::filesystem::path(vehicles_dir) / std::to_string(vehicle) / "trace.csv");
        write_header(vehicle_trace);
      }
    }
    ++account.states;
    ++n_states;
    const auto pos_it = position_of.find(key);
    const auto truth_it = truth_of.find(key);
    const auto risk_it = risk_of.find(key);
    const auto warn_it = warning_of.find(key);
    std::optional<CsvRow> pos, truth;
    if (pos_it != position_of.end()) pos.emplace(positions, pos_it->second);
    if (truth_it != truth_of.end()) truth.emplace(truths, truth_it->second);
    if (!pos) ++miss_position;
    if (pos && pos->cell("status") != "MATCH_ON_MAP") ++off_map;
    if (risk_it == risk_of.end()) ++miss_risk;
    const msg::RiderWarning* warning = nullptr;
    if (warn_it != warning_of.end()) {
      ++own_warning;
      in_force = warn_it->second;
      warning = &warn_it->second;
    } else if (realtime) {
      // Realtime publishes on change: the decision in force, newest with seq <= this state's.
      auto it = warning_of.upper_bound(key);
      if (it != warning_of.begin()) {
        --it;
        if (it->first.first == key.first) warning = &it->second;
      }
    }
    // A state lacks a decision when none answers its seq (lockstep) or when the arbiter had
    // nothing to decide on for it or no decision is in force (realtime).
    if (warning == nullptr || (realtime && risk_it == risk_of.end())) ++miss_warning;

    std::string event;
    if (truth) {
      const std::string& loc = truth->cell("first_event");
      const std::string name = event_name(loc);
      if (!name.empty() && last_event.empty()) {
        event = name;
        account.loss_of_control = name;
        account.loss_of_control_s = truth->d("first_event_time_s");
        std::string line = "loss of control: vehicle " + std::to_string(key.first) + " " + loc +
                           " at t = " + fixed(truth->d("first_event_time_s"), 3) + " s";
        // This vehicle's own first STRONG.
        if (const auto& strong_s = account.first_at_level[3]) {
          line += " (first STRONG warning " + fixed(truth->d("first_event_time_s") - *strong_s, 3) +
                  " s before)";
        } else {
          line += " (no STRONG warning before it)";
        }
        events.push_back(line);
      }
      last_event = name.empty() ? last_event : name;
    }

    std::vector<std::string> risk_cells, warning_cells;
    if (risk_it != risk_of.end()) risk_cells = wire::risk_cells(risk_it->second);
    if (warning != nullptr) warning_cells = wire::warning_cells(*warning);

    std::map<std::string, std::string> cells;
    for (const wire::TraceColumn& c : wire::kTraceColumnTable) {
      const std::string name(c.name), from(c.recorded);
      switch (c.from) {
        case wire::Recorded::kVehicleState:
          cells[name] = s.cell(from);
          break;
        case wire::Recorded::kRoadPosition:
          cells[name] = pos ? pos->cell(from) : "";
          break;
        case wire::Recorded::kPlantTruth:
          if (truth) cells[name] = truth->cell(from);
          break;
        case wire::Recorded::kNothing:
          cells[name] = "";
          break;
      }
    }
    cells["event"] = event;
    for (std::size_t i = 0; i < wire::risk_column_names().size(); ++i) {
      cells[wire::risk_column_names()[i]] = risk_cells.empty() ? "" : risk_cells[i];
    }
    for (std::size_t i = 0; i < wire::warning_column_names().size(); ++i) {
      cells[wire::warning_column_names()[i]] = warning_cells.empty() ? "" : warning_cells[i];
    }
    std::string line;
    for (std::size_t i = 0; i < columns.size(); ++i) {
      const auto it = cells.find(columns[i]);
      if (it == cells.end() && std::find(unknown_columns.begin(), unknown_columns.end(),
                                         columns[i]) == unknown_columns.end()) {
        unknown_columns.push_back(columns[i]);
      }
      line += (i ? "," : "") + (it == cells.end() ? std::string() : it->second);
    }
    line += '\n';
    trace << line;
    if (vehicle_trace.is_open()) vehicle_trace << line;

    const double t = s.d("source_sim_time_s");
    const double speed = s.d("speed_mps");
    if (warning != nullptr) {
      const int level = level_number(warning->level());
      max_level = std::max(max_level, level);
      if (level == 3 && !first_strong_s) first_strong_s = t;
      if (level >= 1 && !first_at_level[level]) first_at_level[level] = t;
      if (level != last_level && last_level != -2) ++level_changes;
      account.max_level = std::max(account.max_level, level);
      if (level >= 1 && !account.first_at_level[level]) account.first_at_level[level] = t;
      if (level != last_level && last_level != -2) ++account.level_changes;
      if (level != last_level) {
        summary << "warning: vehicle " << key.first << " t = " << fixed(t, 3) << " s  "
                << wire::to_string(warning->level()) << "  " << wire::to_string(warning->cause());
        if (warning->level() == msg::WARNING_UNAVAILABLE) {
          summary << "  " << wire::to_string(warning->unavailable_reason());
        }
        if (warning->has_recommendation()) {
          // The lead: time to the hazard's start at the present speed.
          const double lead = speed > 0.0 ? warning->hazard_distance_m() / speed : 0.0;
          summary << "  lead " << fixed(lead, 2) << " s before the hazard ("
                  << fixed(warning->hazard_distance_m(), 1)
                  << " m ahead, s = " << fixed(warning->hazard_start_s_m(), 1) << " .. "
                  << fixed(warning->hazard_end_s_m(), 1) << " m), recommended "
                  << fixed(warning->recommended_speed_mps() * 3.6, 1) << " km/h at "
                  << fixed(speed * 3.6, 1) << " km/h";
        } else if (warning->level() != msg::WARNING_NONE &&
                   warning->level() != msg::WARNING_UNAVAILABLE) {
          summary << "  no hazard ahead (the present state itself)";
        }
        summary << '\n';
        last_level = level;
      }
    }
    if (plot.is_open()) {
      const double deg = 180.0 / M_PI;
      const auto* a = risk_it != risk_of.end() ? &risk_it->second : nullptr;
      const auto nan = std::string("NaN");
      const auto num = [](double v) { return wire::format_double(v); };
      plot << key.first << ' ' << num(t) << ' ' << s.cell("x_m") << ' ' << s.cell("y_m") << ' '
           << num(s.d("roll_rad") * deg) << ' ' << (a ? num(a->phi_min_rad() * deg) : nan) << ' '
           << (a ? num(a->phi_max_rad() * deg) : nan) << ' '
           << (truth ? truth->cell("front_utilization") : nan) << ' '
           << (truth ? truth->cell("rear_utilization") : nan) << ' '
           << (a ? num(std::max(a->util_now_front(), a->util_now_rear())) : nan) << ' '
           << (a ? num(std::max(a->util_equ_front(), a->util_equ_rear())) : nan) << ' '
           << num(speed * 3.6) << ' '
           << (warning && warning->has_recommendation()
                   ? num(warning->recommended_speed_mps() * 3.6)
                   : nan)
           << ' ' << (warning ? std::to_string(level_number(warning->level())) : nan) << '\n';
    }
  }
  close_vehicle();
  if (accounts.is_open()) {
    accounts.close();
    if (!accounts) throw std::runtime_error(vehicles_dir + "/vehicles.csv: write failed");
  }
  if (!trace) throw std::runtime_error(out + ": write failed");

  const auto pct = [&](std::size_t n) {
    return n_states ? fixed(100.0 * static_cast<double>(n) / static_cast<double>(n_states), 3)
                    : std::string("0");
  };
  std::ostringstream head;
  head << "states: " << n_states << " (" << mode << ")\n";
  head << "missing: position " << miss_position << " (" << pct(miss_position) << " %), assessment "
       << miss_risk << " (" << pct(miss_risk) << " %), warning " << miss_warning << " ("
       << pct(miss_warning) << " %)\n";
  head << "warning decisions: " << own_warning << " answering their own seq, " << heartbeats
       << " heartbeats skipped\n";
  for (const auto& [id, count] : supervised_after) {
    head << "supervision after a decision: vehicle " << id << ", " << count
         << " later warning(s) naming a decided state (its assessments stopped while the "
            "simulation went on; not in the trace)\n";
  }
  if (off_map) head << "off the map: " << off_map << " positions\n";
  const char* level_names[] = {"WARNING_NONE", "WARNING_LOW", "WARNING_MEDIUM", "WARNING_STRONG"};
  head << "max warning level: " << level_names[std::clamp(max_level, 0, 3)] << '\n';
  for (int level = 1; level <= 2; ++level) {
    if (first_at_level[level]) {
      head << "first " << (level == 1 ? "LOW" : "MEDIUM")
           << " warning at t = " << fixed(*first_at_level[level], 3) << " s\n";
    }
  }
  if (first_strong_s) head << "first STRONG warning at t = " << fixed(*first_strong_s, 3) << " s\n";
  head << "level changes: " << level_changes << '\n';
  std::string text = head.str() + summary.str();
  for (const auto& e : events) text += e + '\n';
  if (events.empty()) text += "loss of control: none\n";
  for (const auto& c : unknown_columns) {
    text += "note: column '" + c + "' has no distributed source; left empty\n";
  }
  std::cout << text;
  if (!summary_path.empty()) {
    std::ofstream file(summary_path);
    file << text;
    if (!file) throw std::runtime_error(summary_path + ": cannot write");
  }
  return 0;
}

}  // namespace
}  // namespace leanguard

int main(int argc, char** argv) {
  try {
    return leanguard::run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "trace_merge: %s\n", e.what());
    return 1;
  }
}
