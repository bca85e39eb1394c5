#include "harness/score/metrics.hpp"

#include <algorithm>
#include <cmath>

namespace leanguard::score {

RunMetrics run_metrics(const std::vector<Sample>& samples, double profile_speed_mps,
                       const CycleDefinition& cycles) {
  RunMetrics m;
  if (samples.empty()) return m;
  m.min_speed_mps = samples.front().speed_mps;
  m.simulated_s = samples.back().t_s;
  int previous_level = 0;
  std::vector<double> hazards;
  // Warning episodes (LOW..STRONG shown without a break) and whether one named a hazard.
  bool in_episode = false, episode_named = false;
  // Brake-release state: braked (a braking stretch of at least hold_s), released (then an
  // accelerating one below the profile); a further braking stretch closes the cycle.
  enum class Phase { kCruising, kBraked, kReleased } phase = Phase::kCruising;
  double brake_since = kNever, accel_since = kNever;
  for (const Sample& s : samples) {
    m.peak_utilization = std::max(m.peak_utilization, s.utilization);
    m.min_speed_mps = std::min(m.min_speed_mps, s.speed_mps);
    if (s.has_warning) {
      if (s.level == 4) {
        ++m.unavailable_samples;
      } else {
        m.max_level = std::max(m.max_level, s.level);
        if (s.level >= 1 && std::isnan(m.first_low_s)) m.first_low_s = s.t_s;
        if (s.level >= 2 && std::isnan(m.first_medium_s)) m.first_medium_s = s.t_s;
        if (s.level >= 3 && std::isnan(m.first_strong_s)) m.first_strong_s = s.t_s;
      }
      if (s.level != previous_level) ++m.level_changes;
      previous_level = s.level;
      const bool warning = s.level >= 1 && s.level <= 3;
      if (warning && !in_episode) episode_named = false;
      if (!warning && in_episode && !episode_named) ++m.episodes_without_hazard;
      in_episode = warning;
      if (s.has_recommendation) {
        episode_named = true;
        const bool known = std::any_of(hazards.begin(), hazards.end(), [&](double h) {
          return std::abs(h - s.hazard_start_s_m) < 1.0;
        });
        if (!known) hazards.push_back(s.hazard_start_s_m);
      }
      // What a rider is shown: a recommendation, or any warning's speed (a sentinel leaks there).
      const bool shown = s.has_recommendation || warning;
      if (shown && s.recommended_speed_mps > s.speed_limit_mps + 1e-6) {
        ++m.recommended_above_limit;
        m.max_recommended_over_limit_mps =
            std::max(m.max_recommended_over_limit_mps, s.recommended_speed_mps - s.speed_limit_mps);
      }
    }

    // Back at the profile's speed the reaction is over, whatever came before.
    if (s.speed_mps >= profile_speed_mps - cycles.speed_margin_mps) phase = Phase::kCruising;
    if (s.ax_mps2 < cycles.brake_mps2) {
      if (std::isnan(brake_since)) brake_since = s.t_s;
      if (s.t_s - brake_since >= cycles.hold_s) {
        if (phase == Phase::kReleased) ++m.brake_release_cycles;
        phase = Phase::kBraked;
      }
    } else {
      brake_since = kNever;
    }
    if (s.ax_mps2 > cycles.accel_mps2 && phase != Phase::kCruising) {
      if (std::isnan(accel_since)) accel_since = s.t_s;
      if (phase == Phase::kBraked && s.t_s - accel_since >= cycles.hold_s) {
        phase = Phase::kReleased;
      }
    } else {
      accel_since = kNever;
    }
  }
  if (in_episode && !episode_named) ++m.episodes_without_hazard;
  m.hazards_named = static_cast<int>(hazards.size());
  return m;
}

}  // namespace leanguard::score
