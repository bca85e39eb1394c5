// plant_override_check: reads the states plant_driver recorded for a vehicle that an external
// rider drove for a while (RiderCommand, tests/integration/plant_override.sh) and for a vehicle
// of the same plant that got no command, and checks the override against the physics, not
// against the plant's own numbers. No DDS: it reads the two CSV files and the scenario.
//   1. Until the first command the two vehicles are the same ride, bit for bit.
//   2. Longitudinal override (accel A): the plant turns the demanded acceleration into a force
//      on the vehicle's mass plus drag and rolling resistance at the sample's speed, which are
//      exactly the model's resistance terms at that speed, so the measured ax = u_dot - r v
//      equals A up to what the straight-ahead ride leaves of the steer and lateral-force
//      couplings (Fyf sin(delta) / M, |delta| < 0.01 rad, |Fyf| < 0.05 Fz: < 0.005 m/s^2):
//      bound 0.01 m/s^2; the speed falls by A times the time.
//   3. valid_for_s after the last command the virtual rider has the channel back: ax leaves A
//      within the window [t_last + valid, t_last + valid + 2 dt] (a command is applied from the
//      sample after it is taken, which is the sample it answers or the next), and the rider,
//      now below its profile speed, accelerates back: within 3 / P of the release it is within
//      15 % of the gap, and settles (its speed integrator kept integrating during the override,
//      so it overshoots a little: < 15 % of the gap, halved by the end).
//   4. Chest override (lean C): docs/model.md section 3's steady equations (paper vehicle: no crown
//      radius, no wheel spin) with the rider's chest PD torque -k (phi_r - C):
//        roll   A ay + g (A phi + Mc lc phi_r) = 0
//        chest  Mc lc ay + Mc g lc (phi + phi_r) = k (phi_r - C)
//      Straight ahead (ay = 0) they give phi_r = C k / (k - Mc g lc (1 - Mc lc / A)) and
//      phi = -Mc lc phi_r / A; with the measured phi and ay the chest equation alone gives
//      phi_r = (k C + Mc g lc phi + Mc lc ay) / (k - Mc g lc). After the window the chest goes
//      back to the scenario's profile (upright).
//   5. The plant's count of overridden samples matches the windows.
//   plant_override_check --scenario F --commanded CSV --reference CSV --accel A --accel-from T
//     --accel-until T --chest C --chest-from T --chest-until T --valid-for S --overridden N
// Exit 0 when every check passes, 1 otherwise, 2 for bad arguments or files.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "sim/scenario/scenario.hpp"

namespace {

constexpr double kG = 9.80665;
constexpr double kDeg = std::numbers::pi / 180.0;

struct Table {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  std::map<std::string, std::size_t> column;
  double at(std::size_t row, const std::string& name) const { return rows[row][column.at(name)]; }
};

Table read_csv(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file + ": cannot read");
  Table t;
  std::string line, cell;
  if (!std::getline(in, line)) throw std::runtime_error(file + ": empty");
  std::stringstream header(line);
  while (std::getline(header, cell, ',')) {
    t.column[cell] = t.names.size();
    t.names.push_back(cell);
  }
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::vector<double> values;
    while (std::getline(row, cell, ',')) values.push_back(std::stod(cell));
    if (values.size() != t.names.size()) throw std::runtime_error(file + ": ragged row");
    t.rows.push_back(std::move(values));
  }
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"plant_override_check: an external rider's override against the physics"};
  std::string scenario_file, commanded_file, reference_file;
  double accel = 0.0, accel_from = 0.0, accel_until = 0.0;
  double chest = 0.0, chest_from = 0.0, chest_until = 0.0, valid_for = 0.0;
  long overridden = -1;
  app.add_option("--scenario", scenario_file)->required();
  app.add_option("--commanded", commanded_file)->required();
  app.add_option("--reference", reference_file)->required();
  app.add_option("--accel", accel)->required();
  app.add_option("--accel-from", accel_from)->required();
  app.add_option("--accel-until", accel_until)->required();
  app.add_option("--chest", chest)->required();
  app.add_option("--chest-from", chest_from)->required();
  app.add_option("--chest-until", chest_until)->required();
  app.add_option("--valid-for", valid_for)->required();
  app.add_option("--overridden", overridden, "the plant's count of overridden samples");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  Table cmd, ref;
  leanguard::scenario::Scenario sc;
  try {
    sc = leanguard::scenario::load_scenario(scenario_file);
    cmd = read_csv(commanded_file);
    ref = read_csv(reference_file);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "plant_override_check: %s\n", e.what());
    return 2;
  }
  int failures = 0;
  const auto check = [&](bool ok, const std::string& what) {
    std::printf("%s: %s\n", ok ? "ok" : "FAIL", what.c_str());
    if (!ok) ++failures;
  };
  const double dt = 1.0 / sc.output_rate_hz;
  const std::size_t n = std::min(cmd.rows.size(), ref.rows.size());
  check(n > 0 && cmd.rows.size() == ref.rows.size(),
        "both vehicles recorded alike (" + std::to_string(cmd.rows.size()) + " / " +
            std::to_string(ref.rows.size()) + " states)");
  if (n == 0) return 1;
  const auto t = [&](std::size_t i) { return cmd.at(i, "t_s"); };
  // First and last samples on which the driver sent each command (sim time in [from, until]).
  const auto first_at = [&](double from) {
    std::size_t i = 0;
    while (i < n && t(i) < from) ++i;
    return i;
  };
  const auto last_at = [&](double until) {
    std::size_t i = first_at(0.0);
    std::size_t last = 0;
    for (; i < n && t(i) <= until; ++i) last = i;
    return last;
  };
  const std::size_t a_first = first_at(accel_from), a_last = last_at(accel_until);
  const std::size_t c_first = first_at(chest_from), c_last = last_at(chest_until);
  if (!(a_first < a_last && a_last < c_first && c_first < c_last && c_last + 1 < n)) {
    std::fprintf(stderr, "plant_override_check: windows outside the ride or overlapping\n");
    return 2;
  }

  // 1. The same ride up to the first command.
  std::size_t differing = 0;
  for (std::size_t i = 0; i <= a_first; ++i) {
    if (cmd.rows[i] != ref.rows[i]) ++differing;
  }
  check(differing == 0, "until the first command (t " + std::to_string(t(a_first)) +
                            " s) both vehicles ride alike bit for bit (" +
                            std::to_string(differing) + " rows differ)");

  // 2. ax follows the demanded acceleration while the command is fresh.
  const double t_hold_from = t(a_first) + 2.0 * dt;
  const double t_hold_until = t(a_last) + valid_for - dt;
  double worst = 0.0, u_from = 0.0, u_until = 0.0, t_from = 0.0, t_until = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (t(i) < t_hold_from - 1e-9 || t(i) > t_hold_until + 1e-9) continue;
    worst = std::max(worst, std::abs(cmd.at(i, "ax_mps2") - accel));
    if (t_from == 0.0) {
      t_from = t(i);
      u_from = cmd.at(i, "speed_mps");
    }
    t_until = t(i);
    u_until = cmd.at(i, "speed_mps");
  }
  char text[512];
  std::snprintf(text, sizeof text,
                "override %.2f m/s^2 over [%.3f, %.3f] s: |ax - command| <= %.2e m/s^2 "
                "(bound 0.01)",
                accel, t_hold_from, t_hold_until, worst);
  check(worst <= 0.01, text);
  const double du = u_until - u_from, du_expected = accel * (t_until - t_from);
  std::snprintf(text, sizeof text, "speed change %.4f m/s, command x time %.4f m/s (bound 0.02)",
                du, du_expected);
  check(std::abs(du - du_expected) <= 0.02, text);

  // 3. The virtual rider takes over valid_for_s after the last command.
  std::size_t release = a_last + 1;
  while (release < n && std::abs(cmd.at(release, "ax_mps2") - accel) <= 0.5) ++release;
  const double t_release = release < n ? t(release) : 1e9;
  const double lo = t(a_last) + valid_for, hi = t(a_last) + valid_for + 2.0 * dt;
  std::snprintf(text, sizeof text,
                "last command at %.3f s, valid %.3f s: the rider's own ax from %.3f s (window "
                "[%.3f, %.3f] s), %.3f m/s^2 there",
                t(a_last), valid_for, t_release, lo, hi,
                release < n ? cmd.at(release, "ax_mps2") : 0.0);
  check(t_release >= lo - 1e-9 && t_release <= hi + 1e-9 && cmd.at(release, "ax_mps2") > 1.0, text);
  // The rider closes the gap: at its acceleration limit while P x error exceeds it, then on
  // its P time constant, so within 3 / P of the release the error is down to a few percent of
  // the deficit. Its speed integrator is frozen while the external rider has the channel
  // (bumpless transfer, VirtualRider::hold_integrators), so what is left is the PI's own
  // response on the speed, e'' + P e' + I e = 0: with P^2 > 4 I both poles are real, so after
  // the one overshoot the error decays monotonically on the slow pole, never crossing back.
  const double gain = sc.rider.speed.proportional_gain_1ps;
  const double profile_mps = sc.speed_profile_mps.value(t(n - 1), 0.0);
  const double deficit = profile_mps - cmd.at(release - 1, "speed_mps");
  std::size_t later = release;
  while (later < n && t(later) < t_release + 3.0 / gain) ++later;
  const double err_later = later < n ? std::abs(cmd.at(later, "speed_mps") - profile_mps) : 1e9;
  std::snprintf(text, sizeof text,
                "the rider closes the %.3f m/s gap: %.3f m/s off the profile 3 / P = %.2f s after "
                "the release (bound 15 %% of the gap)",
                deficit, err_later, 3.0 / gain);
  check(deficit > 1.0 && err_later <= 0.15 * deficit, text);
  const double integral_gain = sc.rider.speed.integral_gain_1ps2;
  double overshoot = 0.0;
  std::size_t peak = release;
  for (std::size_t i = release; i < n; ++i) {
    if (cmd.at(i, "speed_mps") - profile_mps > overshoot) {
      overshoot = cmd.at(i, "speed_mps") - profile_mps;
      peak = i;
    }
  }
  // After the peak: never rising again (beyond integration noise), never below the profile.
  double worst_rise = 0.0, lowest = overshoot;
  for (std::size_t i = peak + 1; i < n; ++i) {
    const double e = cmd.at(i, "speed_mps") - profile_mps;
    worst_rise = std::max(worst_rise, e - (cmd.at(i - 1, "speed_mps") - profile_mps));
    lowest = std::min(lowest, e);
  }
  const double err_end = cmd.at(n - 1, "speed_mps") - profile_mps;
  std::snprintf(text, sizeof text,
                "then settling (P^2 = %.3f > 4 I = %.3f: real poles): overshoot %.3f m/s at %.2f "
                "s (bound 10 %% of the gap), then monotonic (largest rise %.1e m/s), never below "
                "the profile (lowest %+.4f m/s), %.3f m/s off at the end",
                gain * gain, 4.0 * integral_gain, overshoot, t(peak), worst_rise, lowest, err_end);
  check(gain * gain > 4.0 * integral_gain && overshoot <= 0.10 * deficit && worst_rise <= 1e-3 &&
            lowest >= -1e-3 && err_end < overshoot,
        text);

  // 4. Chest lean: docs/model.md section 3's steady balance with the rider's PD.
  const auto& p = sc.vehicle;
  const double mc = p.chest.mass_kg, lc = p.chest.cog_above_joint_m;
  const double a =
      p.main_body.mass_kg * p.main_body.cog_height_m + mc * (p.chest.joint_height_m + lc);
  const double k = sc.rider.chest.stiffness_nmprad;
  const double straight = chest * k / (k - mc * kG * lc * (1.0 - mc * lc / a));
  double mean_chest = 0.0, mean_law = 0.0, mean_roll = 0.0;
  int count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (t(i) < t(c_last) - 0.5 || t(i) > t(c_last)) continue;
    const double roll = cmd.at(i, "roll_rad"), ay = cmd.at(i, "ay_mps2");
    mean_chest += cmd.at(i, "chest_lean_rad");
    mean_law += (k * chest + mc * kG * lc * roll + mc * lc * ay) / (k - mc * kG * lc);
    mean_roll += roll;
    ++count;
  }
  mean_chest /= count;
  mean_law /= count;
  mean_roll /= count;
  std::snprintf(text, sizeof text,
                "chest command %.3f deg: held %.3f deg over the last 0.5 s, straight-ahead "
                "balance %.3f deg (bound 0.05)",
                chest / kDeg, mean_chest / kDeg, straight / kDeg);
  check(std::abs(mean_chest - straight) <= 0.05 * kDeg, text);
  std::snprintf(text, sizeof text,
                "chest equation with the measured roll and ay: %.4f deg, held %.4f deg (bound "
                "0.01)",
                mean_law / kDeg, mean_chest / kDeg);
  check(std::abs(mean_chest - mean_law) <= 0.01 * kDeg, text);
  std::snprintf(text, sizeof text,
                "the vehicle leans against the chest: roll %.3f deg, straight-ahead balance "
                "%.3f deg",
                mean_roll / kDeg, -mc * lc * straight / a / kDeg);
  check(mean_roll * chest < 0.0 && std::abs(mean_roll) < 2.0 * mc * lc * std::abs(straight) / a,
        text);
  const double chest_end = cmd.at(n - 1, "chest_lean_rad");
  std::snprintf(text, sizeof text, "chest back upright by the end: %.3f deg", chest_end / kDeg);
  check(std::abs(chest_end) < 0.1 * kDeg, text);

  // 5. The plant's own count of overridden samples: from the sample after each first command
  //    to valid_for after the last, give or take one sample at each end.
  if (overridden >= 0) {
    const double windows =
        (t(a_last) + valid_for - t(a_first)) + (t(c_last) + valid_for - t(c_first));
    const long expected = std::lround(windows / dt);
    std::snprintf(text, sizeof text, "plant counted %ld overridden samples, windows give %ld +- 4",
                  overridden, expected);
    check(std::abs(overridden - expected) <= 4, text);
  }
  std::printf("plant_override_check: %d failures\n", failures);
  return failures == 0 ? 0 : 1;
}
