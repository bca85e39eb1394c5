#include "components/arbiter/arbiter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "components/vehicle/vehicle_physics.hpp"

namespace leanguard::arbiter {
namespace {

int rank(Level level) {
  return static_cast<int>(level);
}

bool on_scale(Level level) {
  return level != Level::kUnavailable;
}

// The highest zone whose condition `reaches` holds.
template <class Reaches>
Level zone(const Thresholds& t, Reaches reaches) {
  if (reaches(t.strong)) return Level::kStrong;
  if (reaches(t.medium)) return Level::kMedium;
  if (reaches(t.low)) return Level::kLow;
  return Level::kNone;
}

bool preview_usable(HorizonStatus status) {
  // A short horizon (the road ends) is still the map's truth about what lies ahead.
  return status == HorizonStatus::kOk || status == HorizonStatus::kShort;
}

void check_level(const LevelThresholds& l, const std::string& name) {
  if (!std::isfinite(l.utilization) || !(l.utilization > 0.0))
    throw std::invalid_argument(name + ".utilization must be finite and > 0");
  if (!std::isfinite(l.exceedance_time_s) || l.exceedance_time_s < 0.0)
    throw std::invalid_argument(name + ".exceedance_time_s must be finite and >= 0");
  if (!std::isfinite(l.reaction_time_s) || l.reaction_time_s < 0.0)
    throw std::invalid_argument(name + ".reaction_time_s must be finite and >= 0");
  if (!std::isfinite(l.deceleration_mps2) || !(l.deceleration_mps2 > 0.0))
    throw std::invalid_argument(name + ".deceleration_mps2 must be finite and > 0");
  if (!std::isfinite(l.hazard_utilization) || !(l.hazard_utilization > 0.0))
    throw std::invalid_argument(name + ".hazard_utilization must be finite and > 0");
}

void check_time(double value, const char* name, bool positive) {
  if (!std::isfinite(value) || value < 0.0 || (positive && value == 0.0)) {
    throw std::invalid_argument(std::string(name) + " must be finite and " +
                                (positive ? "> 0" : ">= 0"));
  }
}

}  // namespace

const char* to_string(Level level) {
  switch (level) {
    case Level::kNone:
      return "NONE";
    case Level::kLow:
      return "LOW";
    case Level::kMedium:
      return "MEDIUM";
    case Level::kStrong:
      return "STRONG";
    case Level::kUnavailable:
      return "UNAVAILABLE";
  }
  return "?";
}

const char* to_string(Cause cause) {
  switch (cause) {
    case Cause::kNone:
      return "none";
    case Cause::kCurrentLean:
      return "current_lean";
    case Cause::kCurveAhead:
      return "curve_ahead";
    case Cause::kLongitudinalDemand:
      return "longitudinal_demand";
  }
  return "?";
}

const char* to_string(UnavailableReason reason) {
  switch (reason) {
    case UnavailableReason::kNone:
      return "none";
    case UnavailableReason::kRiskMissing:
      return "risk_missing";
    case UnavailableReason::kStateMissing:
      return "state_missing";
    case UnavailableReason::kHorizonMissing:
      return "horizon_missing";
    case UnavailableReason::kInvalidInput:
      return "invalid_input";
  }
  return "?";
}

const char* to_string(DropReason reason) {
  switch (reason) {
    case DropReason::kNone:
      return "none";
    case DropReason::kNonFinite:
      return "non-finite value";
    case DropReason::kOutOfRange:
      return "out of range";
  }
  return "?";
}

void validate(const ArbiterConfig& config) {
  const Thresholds& t = config.thresholds;
  check_level(t.low, "low");
  check_level(t.medium, "medium");
  check_level(t.strong, "strong");
  // Concentric zones: each stronger level asks for more utilization, a nearer exceedance and
  // harder braking, or a weaker level could never be shown.
  if (!(t.low.utilization < t.medium.utilization && t.medium.utilization < t.strong.utilization))
    throw std::invalid_argument("utilization thresholds must increase from low to strong");
  if (!(t.low.exceedance_time_s > t.medium.exceedance_time_s &&
        t.medium.exceedance_time_s > t.strong.exceedance_time_s))
    throw std::invalid_argument("exceedance times must decrease from low to strong");
  // Concentric envelopes: a stronger level's rider reacts no later, brakes no softer and aims
  // at no lower utilization, so its envelope is never below a weaker one's.
  if (!(t.low.reaction_time_s >= t.medium.reaction_time_s &&
        t.medium.reaction_time_s >= t.strong.reaction_time_s))
    throw std::invalid_argument("reaction times must not increase from low to strong");
  if (!(t.low.deceleration_mps2 <= t.medium.deceleration_mps2 &&
        t.medium.deceleration_mps2 <= t.strong.deceleration_mps2))
    throw std::invalid_argument("decelerations must not decrease from low to strong");
  if (!(t.low.hazard_utilization <= t.medium.hazard_utilization &&
        t.medium.hazard_utilization <= t.strong.hazard_utilization))
    throw std::invalid_argument("hazard utilizations must not decrease from low to strong");
  if (!std::isfinite(t.ellipse_share) || !(t.ellipse_share > 0.0 && t.ellipse_share <= 1.0))
    throw std::invalid_argument("ellipse_share must be in (0, 1]");
  check_time(t.min_on_time_s, "min_on_time_s", false);
  check_time(t.hold_s, "hold_s", false);
  check_time(t.longitudinal_lean_max_rad, "longitudinal_lean_max_rad", false);
  check_time(config.supervision.risk_deadline_s, "risk_deadline_s", true);
  check_time(config.supervision.state_deadline_s, "state_deadline_s", true);
}

bool same_message(const Warning& a, const Warning& b) {
  // The advice is part of the message: a rider who holds a recommended speed must learn of a
  // lower one (or of its end) at once, not at the next heartbeat.
  return a.level == b.level && a.cause == b.cause && a.reason == b.reason &&
         a.has_recommendation == b.has_recommendation &&
         a.recommended_speed_mps == b.recommended_speed_mps;
}

const char* find_invalid_field(const Assessment& a, DropReason* reason) {
  const fields::Invalid invalid = fields::find_invalid(fields::kRiskAssessmentFields, a);
  if (invalid) {
    if (reason) {
      *reason = invalid.problem == fields::Problem::kNonFinite ? DropReason::kNonFinite
                                                               : DropReason::kOutOfRange;
    }
    return invalid.field;
  }
  // A hazard's stretch runs forward and contains its binding point.
  if (a.hazard_ahead &&
      !(a.hazard_start_s_m <= a.hazard_binding_s_m && a.hazard_binding_s_m <= a.hazard_end_s_m)) {
    if (reason) *reason = DropReason::kOutOfRange;
    return "hazard_binding_s_m";
  }
  if (reason) *reason = DropReason::kNone;
  return nullptr;
}

bool braking_suffices(const Assessment& a) {
  if (!a.hazard_ahead) return true;
  const double u = a.speed_mps, v = a.hazard_safe_speed_mps;
  if (u <= v) return true;
  const double distance = a.hazard_binding_s_m - a.s_m;
  if (!(distance > 0.0)) return false;
  return -a.ax_mps2 * 2.0 * distance >= u * u - v * v;
}

double lateral_utilization(const Assessment& a) {
  const double util_now =
      std::max({a.util_now_front, a.util_now_rear, a.util_equ_front, a.util_equ_rear});
  if (!(a.mu_x_map > 0.0)) return util_now;
  // Under the paper's split (mu_long,i = ax / g at both tyres, docs/model.md section 7) the
  // ellipse is E_i = lateral_i^2 + (ax / (g mu_x))^2 at either tyre, so the longitudinal term
  // comes off the largest utilization alike. With a brake distribution configured in
  // risk_estimator the two tyres' terms differ from this common one by the distribution's
  // deviation from the loads.
  const double longitudinal = a.ax_mps2 / (model::kGravity_mps2 * a.mu_x_map);
  return std::sqrt(std::max(0.0, util_now * util_now - longitudinal * longitudinal));
}

RawDecision classify(const Assessment& a, const Thresholds& t, Level envelope_cap,
                     bool braking_for_advice) {
  if (a.status == RiskStatus::kInvalidInput)
    return {Level::kUnavailable, Cause::kNone, UnavailableReason::kInvalidInput, Level::kNone};
  // Braking or accelerating harder than the ellipse allows even upright: no lean is safe.
  if (a.status == RiskStatus::kNoAdmissibleLean)
    return {Level::kStrong, Cause::kLongitudinalDemand, UnavailableReason::kNone, Level::kNone};

  const double util_now =
      std::max({a.util_now_front, a.util_now_rear, a.util_equ_front, a.util_equ_rear});
  Level now_level = zone(t, [&](const LevelThresholds& l) { return util_now >= l.utilization; });
  if (braking_for_advice && now_level != Level::kStrong) {
    // The rider is doing what the advice asked: the grip his braking takes is no new alarm
    // (a rider warned for braking would ease off the brake the warning asked for). Below
    // STRONG's utilization only the part the lean takes can raise the level.
    const double lateral = lateral_utilization(a);
    now_level = zone(t, [&](const LevelThresholds& l) { return lateral >= l.utilization; });
  }
  const Cause now_cause = std::fabs(a.phi_equ_rad) < t.longitudinal_lean_max_rad
                              ? Cause::kLongitudinalDemand
                              : Cause::kCurrentLean;

  if (!preview_usable(a.horizon_status)) {
    // Without a horizon only the present can be judged: a present danger is still shown (with
    // the reason, so the rider's display can say the preview is off); otherwise UNAVAILABLE,
    // because NONE would claim the road ahead is fine.
    if (now_level == Level::kNone)
      return {Level::kUnavailable, Cause::kNone, UnavailableReason::kHorizonMissing, Level::kNone};
    return {now_level, now_cause, UnavailableReason::kHorizonMissing, Level::kNone};
  }

  const Level time_level =
      a.exceedance_ahead
          ? zone(t,
                 [&](const LevelThresholds& l) { return a.exceed_time_s <= l.exceedance_time_s; })
          : Level::kNone;
  // The speed above a level's braking envelope: a rider of that level acting now is just in
  // time (an envelope equal to the speed is not reached).
  Level envelope_level = Level::kNone;
  if (a.hazard_ahead) {
    const double u = a.speed_mps;
    if (u > a.envelope_strong_mps) {
      envelope_level = Level::kStrong;
    } else if (u > a.envelope_medium_mps) {
      envelope_level = Level::kMedium;
    } else if (u > a.envelope_low_mps) {
      envelope_level = Level::kLow;
    }
  }
  const Level capped = rank(envelope_level) <= rank(envelope_cap) ? envelope_level : envelope_cap;
  const Level ahead_level = rank(time_level) >= rank(capped) ? time_level : capped;

  // Ties go to the present: it needs the rider's action first.
  if (rank(now_level) >= rank(ahead_level)) {
    return {now_level, now_level == Level::kNone ? Cause::kNone : now_cause,
            UnavailableReason::kNone, envelope_level};
  }
  return {ahead_level, Cause::kCurveAhead, UnavailableReason::kNone, envelope_level};
}

Arbiter::Arbiter(ArbiterConfig config) : config_(config) {
  validate(config_);
}

const Warning* Arbiter::current(std::uint32_t vehicle_id) const {
  auto it = vehicles_.find(vehicle_id);
  return it == vehicles_.end() ? nullptr : &it->second.warning;
}

void Arbiter::set_level(Track& track, Level level, Cause cause, double now_s, double sim_s) {
  Warning& w = track.warning;
  if (level != w.level) {
    ++w.level_changes;
    w.level = level;
    w.level_since_s = sim_s;
    track.level_began_now_s = now_s;
  }
  w.cause = cause;
  track.below = false;
}

Warning Arbiter::decide(const Assessment& a, double now_s) {
  auto [it, inserted] = vehicles_.try_emplace(a.vehicle_id);
  Track& track = it->second;
  Warning& w = track.warning;
  if (inserted) {
    w.vehicle_id = a.vehicle_id;
    w.level_since_s = a.source_stamp.sim_time_s;
    track.level_began_now_s = now_s;
  }
  if (inserted || a.seq > track.last_seq) {
    track.last_seq = a.seq;
    track.last_advance_now_s = now_s;
  }
  track.last_input_now_s = now_s;
  track.last_input_sim_s = a.source_stamp.sim_time_s;
  w.seq = a.seq;
  w.source_stamp = a.source_stamp;

  // The hazard remembered from earlier assessments is behind once the vehicle is past its end,
  // unless the vehicle is still in a curve that asks nearly the advice's utilization: a bend
  // longer than the preview ends, for the stretch, at the farthest sample seen while the speed
  // was above its v_safe, and at the advised speed the rest of it shows no hazard. Within
  // kAdviceHoldShare of the utilization (about 5 % of the speed, utilization ~ u^2) the advice
  // still binds where the vehicle is: from the hazard's start on, its end is kept at least one
  // hold time's distance ahead, so the end the rider is told is never reached while the curve
  // lasts (a rider who holds the advice until its end must not be released inside the bend).
  // The same holds for the road ahead (the preview's peak: the next bend of an S, the rest of a
  // bend after a wet patch) where it would ask as much at the speed the rider came with, the one
  // a released rider goes back to: he would speed up and brake again, or find himself too fast
  // inside the bend. Utilization grows with the square of the speed (lateral demand u^2 kappa),
  // so the peak at the present speed is scaled to the entry speed; inside the hazard the end
  // then reaches at least to that peak, and a hold time's distance ahead.
  if (track.hazard.active) {
    constexpr double kAdviceHoldShare = 0.9;
    const double hold_utilization = kAdviceHoldShare * config_.thresholds.low.hazard_utilization;
    const bool usable = preview_usable(a.horizon_status) && a.status == RiskStatus::kOk;
    const double steady = std::max(a.util_equ_front, a.util_equ_rear);
    const bool inside = a.s_m >= track.hazard.start_s_m;
    if (usable && inside && steady >= hold_utilization) {
      track.hazard.end_s_m =
          std::max(track.hazard.end_s_m, a.s_m + a.speed_mps * config_.thresholds.hold_s);
    }
    // Only while the hazard lasts: past its end the rider has been released, and the preview
    // (which holds the present acceleration) would read his speeding up as a new peak.
    const double entry_ratio =
        a.speed_mps > 0.0 ? std::max(1.0, track.hazard.entry_speed_mps / a.speed_mps) : 1.0;
    const double peak_at_entry = a.peak_util * entry_ratio * entry_ratio;
    if (usable && inside && a.s_m <= track.hazard.end_s_m && peak_at_entry >= hold_utilization) {
      track.hazard.end_s_m =
          std::max(track.hazard.end_s_m,
                   a.s_m + std::max(a.peak_distance_m, a.speed_mps * config_.thresholds.hold_s));
    }
    if (a.s_m > track.hazard.end_s_m) track.hazard = HazardMemory{};
  }

  // A rider already braking hard enough for the hazard is not escalated by the envelopes: the
  // envelopes assume a reaction still to come, and the warning shown has had its effect.
  const Level shown = on_scale(w.level) ? w.level : Level::kNone;
  const Level envelope_cap = braking_suffices(a)
                                 ? (rank(shown) >= rank(Level::kLow) ? shown : Level::kLow)
                                 : Level::kStrong;
  // Slowing toward the advice shown: a warned rider above the hazard's recommended speed who
  // decelerates.
  const bool braking_for_advice = track.hazard.active && rank(shown) >= rank(Level::kLow) &&
                                  a.speed_mps > track.hazard.safe_speed_mps && a.ax_mps2 < 0.0;
  RawDecision raw = classify(a, config_.thresholds, envelope_cap, braking_for_advice);
  if (now_s - track.last_advance_now_s > config_.supervision.state_deadline_s) {
    // Assessments still come, but of a state that no longer advances: they describe the past.
    raw = {Level::kUnavailable, Cause::kNone, UnavailableReason::kStateMissing, Level::kNone};
  }
  if (raw.level != Level::kUnavailable) {
    remember_hazard(track, a, raw.envelope_level);
    // A remembered hazard keeps at least LOW: its advice stands until it is behind. (While the
    // speed is above the shown level's envelope, the envelope itself asks for that level: the
    // cap above never goes below the level shown.)
    if (track.hazard.active && rank(raw.level) < rank(Level::kLow))
      raw = {Level::kLow, Cause::kCurveAhead, raw.reason, raw.envelope_level};
  }

  const double sim_s = a.source_stamp.sim_time_s;
  if (raw.level == Level::kUnavailable) {
    set_level(track, Level::kUnavailable, Cause::kNone, now_s, sim_s);
  } else if (!on_scale(w.level) || rank(raw.level) >= rank(w.level)) {
    // Recovery from UNAVAILABLE and escalation are immediate; the same level refreshes its
    // cause and ends any pending de-escalation.
    set_level(track, raw.level, raw.cause, now_s, sim_s);
  } else {
    // The inputs ask for less: remember the most they asked for while waiting.
    if (!track.below) {
      track.below = true;
      track.below_since_now_s = now_s;
      track.below_peak = raw.level;
      track.below_peak_cause = raw.cause;
    } else if (rank(raw.level) > rank(track.below_peak)) {
      track.below_peak = raw.level;
      track.below_peak_cause = raw.cause;
    }
    const Thresholds& t = config_.thresholds;
    if (now_s - track.below_since_now_s >= t.hold_s &&
        now_s - track.level_began_now_s >= t.min_on_time_s) {
      set_level(track, track.below_peak, track.below_peak_cause, now_s, sim_s);
      if (rank(raw.level) < rank(w.level)) {
        // Still lower than the new level: a further step waits for its own hold.
        track.below = true;
        track.below_since_now_s = now_s;
        track.below_peak = raw.level;
        track.below_peak_cause = raw.cause;
      }
    }
  }
  w.reason = w.level == Level::kUnavailable || raw.reason == UnavailableReason::kHorizonMissing
                 ? raw.reason
                 : UnavailableReason::kNone;
  fill_advice(track, a, w);
  return w;
}

void Arbiter::remember_hazard(Track& track, const Assessment& a, Level envelope_level) {
  if (!a.hazard_ahead) return;
  HazardMemory& h = track.hazard;
  const bool overlaps =
      h.active && a.hazard_start_s_m <= h.end_s_m && a.hazard_end_s_m >= h.start_s_m;
  if (!h.active) {
    // A hazard becomes the warning's once a level's envelope asks for action on it.
    if (rank(envelope_level) < rank(Level::kLow)) return;
    h = {true,          a.hazard_start_s_m,      a.hazard_end_s_m,
         a.hazard_binding_s_m, a.hazard_safe_speed_mps, a.speed_mps};
    return;
  }
  // The same hazard seen again (its stretch shrinks as the rider slows), or another one that
  // now asks for action before the first is behind: the advice covers both, so the rider is
  // never released between them at a speed the second does not allow.
  if (!overlaps && rank(envelope_level) < rank(Level::kLow)) return;
  h.start_s_m = std::min(h.start_s_m, a.hazard_start_s_m);
  h.end_s_m = std::max(h.end_s_m, a.hazard_end_s_m);
  h.entry_speed_mps = std::max(h.entry_speed_mps, a.speed_mps);
  if (a.hazard_safe_speed_mps < h.safe_speed_mps) {
    h.safe_speed_mps = a.hazard_safe_speed_mps;
    h.binding_s_m = a.hazard_binding_s_m;
  }
}

void Arbiter::fill_advice(const Track& track, const Assessment& a, Warning& w) {
  w.has_recommendation = false;
  w.recommended_speed_mps = 0.0;
  w.binding_distance_m = 0.0;
  w.time_to_binding_s = 0.0;
  w.hazard_start_s_m = 0.0;
  w.hazard_end_s_m = 0.0;
  w.hazard_distance_m = 0.0;
  w.hazard_end_distance_m = 0.0;
  if (w.level == Level::kUnavailable) return;
  const HazardMemory& h = track.hazard;
  if (h.active) {
    w.has_recommendation = true;
    w.recommended_speed_mps = h.safe_speed_mps;
    w.hazard_start_s_m = h.start_s_m;
    w.hazard_end_s_m = h.end_s_m;
    w.hazard_distance_m = std::max(0.0, h.start_s_m - a.s_m);
    w.hazard_end_distance_m = std::max(0.0, h.end_s_m - a.s_m);
    w.binding_distance_m = std::max(0.0, h.binding_s_m - a.s_m);
    if (a.speed_mps > 0.0) w.time_to_binding_s = w.binding_distance_m / a.speed_mps;
  } else if (preview_usable(a.horizon_status) && a.exceedance_ahead) {
    // No hazard at the steady safe speed, but the present course (acceleration held) runs out
    // of grip: where, and when.
    w.binding_distance_m = a.exceed_distance_m;
    if (std::isfinite(a.exceed_time_s)) w.time_to_binding_s = a.exceed_time_s;
  }
}

std::optional<Warning> Arbiter::report_unassessed(std::uint32_t vehicle_id, double now_s,
                                                  double sim_s) {
  auto [it, inserted] = vehicles_.try_emplace(vehicle_id);
  if (!inserted) return std::nullopt;
  Track& track = it->second;
  track.warning.vehicle_id = vehicle_id;
  track.warning.level_since_s = sim_s;
  track.level_began_now_s = now_s;
  track.last_input_now_s = track.last_advance_now_s = now_s;
  track.last_input_sim_s = sim_s;
  set_level(track, Level::kUnavailable, Cause::kNone, now_s, sim_s);
  track.warning.reason = UnavailableReason::kRiskMissing;
  track.warning.has_recommendation = false;
  return track.warning;
}

std::vector<Warning> Arbiter::supervise(double now_s) {
  std::vector<Warning> changed;
  for (auto& [id, track] : vehicles_) {
    UnavailableReason reason = UnavailableReason::kNone;
    if (now_s - track.last_input_now_s > config_.supervision.risk_deadline_s) {
      reason = UnavailableReason::kRiskMissing;
    } else if (now_s - track.last_advance_now_s > config_.supervision.state_deadline_s) {
      reason = UnavailableReason::kStateMissing;
    } else {
      continue;
    }
    Warning& w = track.warning;
    if (w.level == Level::kUnavailable && w.reason == reason) continue;
    // The simulation time the vehicle would have reached: the level_since_s of the silence.
    const double sim_s = track.last_input_sim_s + (now_s - track.last_input_now_s);
    set_level(track, Level::kUnavailable, Cause::kNone, now_s, sim_s);
    w.reason = reason;
    w.has_recommendation = false;
    w.recommended_speed_mps = 0.0;
    w.binding_distance_m = 0.0;
    w.time_to_binding_s = 0.0;
    w.hazard_start_s_m = w.hazard_end_s_m = 0.0;
    w.hazard_distance_m = w.hazard_end_distance_m = 0.0;
    changed.push_back(w);
  }
  return changed;
}

double Arbiter::next_supervision_s() const {
  double due_s = std::numeric_limits<double>::infinity();
  for (const auto& [id, track] : vehicles_) {
    const Warning& w = track.warning;
    // supervise() looks at the risk deadline first: once told RISK_MISSING, nothing but an
    // input changes the warning.
    if (w.level == Level::kUnavailable && w.reason == UnavailableReason::kRiskMissing) continue;
    due_s = std::min(due_s, track.last_input_now_s + config_.supervision.risk_deadline_s);
    if (w.level == Level::kUnavailable && w.reason == UnavailableReason::kStateMissing) continue;
    due_s = std::min(due_s, track.last_advance_now_s + config_.supervision.state_deadline_s);
  }
  return due_s;
}

}  // namespace leanguard::arbiter
