#include "components/risk_estimator/risk_estimator_core.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace leanguard::risk_estimator {
namespace {

bool bounded(double x, double bound) {
  return std::isfinite(x) && std::abs(x) <= bound;
}

Status to_status(risk::RiskStatus s) {
  switch (s) {
    case risk::RiskStatus::kOk:
      return Status::kOk;
    case risk::RiskStatus::kNoAdmissibleLean:
      return Status::kNoAdmissibleLean;
    case risk::RiskStatus::kInvalidInput:
      break;
  }
  return Status::kInvalidInput;
}

double finite_or(double x, double cap) {
  return std::isfinite(x) ? x : cap;
}

// A deceleration beyond kUnreachableDeceleration_mps2 is as unreachable as an infinite one (a
// binding point just past the reaction distance gives any value up to +inf).
double deceleration_or_unreachable(double x) {
  return std::min(finite_or(x, kUnreachableDeceleration_mps2), kUnreachableDeceleration_mps2);
}

// The assessment of a sample that could not be assessed: every number zero, provenance kept.
Assessment invalid_assessment(const StateSample& state, HorizonStatus horizon_status) {
  Assessment a;
  a.vehicle_id = state.vehicle_id;
  a.seq = state.seq;
  a.incarnation = state.incarnation;
  a.source_stamp = state.source_stamp;
  a.status = Status::kInvalidInput;
  a.horizon_status = horizon_status;
  return a;
}

}  // namespace

const char* to_string(Status status) {
  switch (status) {
    case Status::kOk:
      return "ok";
    case Status::kNoAdmissibleLean:
      return "no admissible lean";
    case Status::kInvalidInput:
      return "invalid input";
  }
  return "?";
}

const char* to_string(HorizonStatus status) {
  switch (status) {
    case HorizonStatus::kOk:
      return "ok";
    case HorizonStatus::kMissing:
      return "missing";
    case HorizonStatus::kStale:
      return "stale";
    case HorizonStatus::kShort:
      return "short";
  }
  return "?";
}

const char* find_invalid_field(const StateSample& s) {
  return fields::find_invalid(fields::kVehicleStateFields, s).field;
}

const char* find_invalid_field(const PositionSample& p) {
  return fields::find_invalid(fields::kRoadPositionFields, p).field;
}

const char* find_invalid_field(const HorizonInput& h) {
  if (const char* field = fields::find_invalid(fields::kRoadHorizonFields, h).field) return field;
  // Both ends of the grid on a plausible road (this also keeps the index product exact).
  const double max_abs_s_m = fields::kLimits.max_abs_s_m;
  const double begin_m = static_cast<double>(h.first_index) * h.ds_m;
  const double end_m =
      static_cast<double>(h.first_index + static_cast<std::int64_t>(h.samples.size())) * h.ds_m;
  if (!bounded(begin_m, max_abs_s_m) || !bounded(end_m, max_abs_s_m)) return "first_index";
  return nullptr;
}

PreviewWindow preview_window(const HorizonInput* horizon, double s_m, double preview_length_m) {
  PreviewWindow w;
  if (horizon == nullptr) return w;  // kMissing
  const std::size_t n = horizon->samples.size();
  // The same expression as road::build_horizon: s depends on the grid index alone, so the
  // window is bit-identical whichever overlapping horizon it is cut from.
  const auto s_at = [&](std::size_t i) {
    return static_cast<double>(horizon->first_index + static_cast<std::int64_t>(i)) * horizon->ds_m;
  };
  if (n == 0 || !(s_m >= s_at(0)) || !(s_m <= s_at(n - 1))) {
    w.status = HorizonStatus::kStale;
    return w;
  }
  const double end_m = s_m + preview_length_m;
  w.status = s_at(n - 1) < end_m ? HorizonStatus::kShort : HorizonStatus::kOk;
  for (std::size_t i = 0; i < n; ++i) {
    const double s = s_at(i);
    if (s < s_m) continue;
    if (s > end_m) break;
    const HorizonSampleValue& h = horizon->samples[i];
    w.points.push_back({s, h.curvature_1pm, h.dcurvature_1pm2, h.bank_rad, h.mu_x_map, h.mu_y_map,
                        h.speed_limit_mps});
  }
  return w;
}

risk::OperatingPoint operating_point(const StateSample& state, const PositionSample& position) {
  risk::OperatingPoint p;
  p.speed_mps = state.speed_mps;
  p.longitudinal_acceleration_mps2 = state.ax_mps2;
  // The path is the map's at the matched s: the model's kappa is the road's, not yaw rate / u.
  p.curvature_1pm = position.curvature_1pm;
  p.dcurvature_ds_1pm2 = position.dcurvature_1pm2;
  p.chest_lean_rad = state.chest_lean_rad;
  p.chest_lean_rate_radps = state.chest_lean_rate_radps;
  p.bank_rad = position.bank_rad;
  p.mu_x_max = position.mu_x_map;
  p.mu_y_max = position.mu_y_map;
  p.measured_roll_rad = state.roll_rad;
  return p;
}

Assessment assess_joined(const risk::RiskVehicle& vehicle, const risk::AssessmentOptions& options,
                         const risk::AdviceOptions& advice, double preview_length_m,
                         const StateSample& state, const PositionSample& position,
                         const HorizonInput* horizon, CoreEvents* events) {
  // Off the map the position carries no road (zeros): nothing ahead is known either.
  const bool on_map = position.status == MatchStatus::kOnMap;
  // At speed the window reaches as far as the envelopes can bind (LOW's stopping distance).
  const double window_m = std::max(preview_length_m, risk::advice_reach_m(advice, state.speed_mps));
  const PreviewWindow window = preview_window(on_map ? horizon : nullptr, position.s_m, window_m);
  const risk::OperatingPoint point = operating_point(state, position);
  const bool previewable =
      window.status == HorizonStatus::kOk || window.status == HorizonStatus::kShort;
  risk::RiskAssessment r;
  if (previewable) {
    r = risk::assess(vehicle, point, position.s_m, window.points, options, advice);
  } else {
    r.now = risk::assess_roll(vehicle, point, options);
  }
  if (r.now.status == risk::RiskStatus::kInvalidInput)
    return invalid_assessment(state, window.status);

  Assessment a;
  a.vehicle_id = state.vehicle_id;
  a.seq = state.seq;
  a.incarnation = state.incarnation;
  a.source_stamp = state.source_stamp;
  a.status = to_status(r.now.status);
  a.horizon_status = window.status;
  a.mu_x_map = point.mu_x_max;
  a.mu_y_map = point.mu_y_max;
  a.phi_equ_rad = r.now.phi_equ_rad;
  a.phi_min_rad = r.now.phi_min_rad;
  a.phi_max_rad = r.now.phi_max_rad;
  a.util_equ_front = r.now.utilization_equ.front;
  a.util_equ_rear = r.now.utilization_equ.rear;
  a.util_now_front = r.now.utilization_measured.front;
  a.util_now_rear = r.now.utilization_measured.rear;
  a.margin_rad = r.now.roll_margin_rad;
  a.s_m = position.s_m;
  a.speed_mps = state.speed_mps;
  a.ax_mps2 = state.ax_mps2;
  if (previewable && r.ahead.status == risk::RiskStatus::kInvalidInput) {
    // Map samples outside the model's domain: no preview rather than a guess.
    a.horizon_status = HorizonStatus::kMissing;
    if (events) ++events->horizon_unusable;
  } else if (previewable) {
    a.horizon_seq = horizon->horizon_seq;
    const risk::PreviewResult& p = r.ahead;
    a.exceedance_ahead = p.exceedance_found;
    if (p.exceedance_found) {
      a.exceed_distance_m = p.exceedance_distance_m;
      a.exceed_time_s = finite_or(p.exceedance_time_s, kUnreachedTime_s);
    }
    a.peak_util = p.peak_utilization;
    a.peak_distance_m = p.peak_distance_m;
    a.safe_speed_mps = finite_or(p.safe_speed_mps, kUnboundedSafeSpeed_mps);
    a.required_decel_mps2 = deceleration_or_unreachable(p.required_deceleration_mps2);
    const risk::AdviceResult& d = r.advice;
    if (d.status == risk::RiskStatus::kOk && d.hazard_ahead) {
      a.hazard_ahead = true;
      a.hazard_start_s_m = d.hazard.start_s_m;
      a.hazard_end_s_m = d.hazard.end_s_m;
      a.hazard_binding_s_m = d.hazard.binding_s_m;
      a.hazard_safe_speed_mps = d.hazard.recommended_speed_mps;
      a.envelope_low_mps = d.envelope_low_mps;
      a.envelope_medium_mps = d.envelope_medium_mps;
      a.envelope_strong_mps = d.envelope_strong_mps;
      a.hazard_required_decel_mps2 = deceleration_or_unreachable(d.required_deceleration_mps2);
    }
  }
  // The library promises finite numbers on valid input; this keeps the wire free of NaN even if
  // that promise were ever broken.
  if (!fields::all_finite(fields::kRiskAssessmentFields, a))
    return invalid_assessment(state, a.horizon_status);
  return a;
}

RiskEstimatorCore::RiskEstimatorCore(CoreConfig config)
    : config_(std::move(config)), vehicles_(config_.vehicles) {
  const auto check_vehicle = [](const std::shared_ptr<const risk::RiskVehicle>& v,
                                const std::string& what) {
    if (!v) throw std::invalid_argument(what + ": no vehicle");
    if (!v->valid()) throw std::invalid_argument(what + ": " + v->problem());
  };
  check_vehicle(config_.vehicle, "default vehicle");
  for (const auto& [id, v] : config_.vehicle_overrides)
    check_vehicle(v, "vehicle " + std::to_string(id));
  if (!std::isfinite(config_.preview_length_m) || config_.preview_length_m <= 0.0)
    throw std::invalid_argument("preview_length_m must be finite and positive");
  if (config_.join_buffer_size == 0) throw std::invalid_argument("join_buffer_size must be >= 1");
  if (config_.horizon_history == 0) throw std::invalid_argument("horizon_history must be >= 1");
  const risk::AssessmentOptions& o = config_.options;
  if (!(o.front_brake_share >= 0.0 && o.front_brake_share <= 1.0))
    throw std::invalid_argument("front_brake_share must be in [0, 1]");
  if (!(o.utilization_target > 0.0 && o.utilization_target <= 10.0))
    throw std::invalid_argument("utilization_target must be in (0, 10]");
  // The advice's own checks (the library reports kInvalidInput for the rest).
  const risk::AdviceOptions& d = config_.advice;
  if (!(d.ellipse_share > 0.0 && d.ellipse_share <= 1.0))
    throw std::invalid_argument("ellipse_share must be in (0, 1]");
}

const risk::RiskVehicle& RiskEstimatorCore::vehicle_for(std::uint32_t vehicle_id) const {
  auto it = config_.vehicle_overrides.find(vehicle_id);
  return it != config_.vehicle_overrides.end() ? *it->second : *config_.vehicle;
}

RiskEstimatorCore::Track& RiskEstimatorCore::track(std::uint32_t vehicle_id, std::int64_t now_ns) {
  return *vehicles_.use(vehicle_id, now_ns, [] { return Track{}; }).track;
}

bool RiskEstimatorCore::admit(Track& t, bool state_stream, std::uint64_t incarnation,
                              std::uint64_t seq) {
  tracking::SourceFreshness& stream = state_stream ? t.state_freshness : t.position_freshness;
  const tracking::Freshness f = stream.judge(incarnation, seq);
  switch (f) {
    case tracking::Freshness::kRepeat:
      ++drops_.duplicate;
      return false;
    case tracking::Freshness::kOlder:
      ++drops_.unmatched_stale;
      return false;
    case tracking::Freshness::kImplausible:
      ++drops_.implausible_seq;
      return false;
    default:
      break;
  }
  if (incarnation != t.incarnation) {
    // What waits unmatched counts in the old incarnation's seqs: it can never be joined now.
    drops_.unmatched_stale += t.states.size() + t.positions.size();
    t.states.clear();
    t.positions.clear();
    t.last_joined_seq = 0;
    t.incarnation = incarnation;
    ++events_.join_restarts;
  } else if (f == tracking::Freshness::kReanchored) {
    // This stream's anchor was implausible, and so may be the seq joined last: what this stream
    // left unmatched goes, the other stream's entries may still find their partners.
    if (state_stream) {
      drops_.unmatched_stale += t.states.size();
      t.states.clear();
    } else {
      drops_.unmatched_stale += t.positions.size();
      t.positions.clear();
    }
    t.last_joined_seq = 0;
    ++events_.join_restarts;
  }
  return true;
}

template <class Map>
void RiskEstimatorCore::bound(Map& unmatched) {
  // The oldest first: with in-order delivery per topic it is the one least likely to match.
  while (unmatched.size() > config_.join_buffer_size) {
    unmatched.erase(unmatched.begin());
    ++drops_.unmatched_overflow;
  }
}

void RiskEstimatorCore::drop_stale(Track& t) {
  // Each topic arrives in seq order (one writer per vehicle), so once seq m has joined, an
  // unmatched entry below m has lost its partner for good.
  const auto erase_below = [&](auto& unmatched) {
    auto end = unmatched.lower_bound(t.last_joined_seq);
    for (auto it = unmatched.begin(); it != end; it = unmatched.erase(it)) ++drops_.unmatched_stale;
  };
  erase_below(t.states);
  erase_below(t.positions);
}

const HorizonInput* RiskEstimatorCore::find_horizon(const Track& t,
                                                    std::uint64_t horizon_seq) const {
  for (const HorizonInput& h : t.horizons) {
    if (h.horizon_seq == horizon_seq) return &h;
  }
  return nullptr;
}

void RiskEstimatorCore::joined(Track& t, const StateSample& state, const PositionSample& position,
                               std::vector<Assessment>& out) {
  t.last_joined_seq = std::max(t.last_joined_seq, state.seq);
  drop_stale(t);
  t.waiting.push_back({state, position});
  release_ready(state.vehicle_id, t, out);
}

void RiskEstimatorCore::release_ready(std::uint32_t vehicle_id, Track& t,
                                      std::vector<Assessment>& out) {
  const risk::RiskVehicle& vehicle = vehicle_for(vehicle_id);
  while (!t.waiting.empty()) {
    const Joined& j = t.waiting.front();
    const std::uint64_t named = j.position.horizon_seq;
    const HorizonInput* horizon = nullptr;
    if (j.position.status == MatchStatus::kOnMap && named != 0) {
      horizon = find_horizon(t, named);
      if (horizon == nullptr) {
        // The named horizon may still come; wait, unless it came already (invalid, or evicted
        // from the history) or the waiting queue is full.
        const bool cannot_come = named <= t.highest_horizon_seq_seen;
        if (!cannot_come && t.waiting.size() <= config_.join_buffer_size) return;
        ++events_.horizon_wait_forced;
        horizon = t.horizons.empty() ? nullptr : &t.horizons.back();
      }
    }
    out.push_back(assess_joined(vehicle, config_.options, config_.advice, config_.preview_length_m,
                                j.state, j.position, horizon, &events_));
    t.waiting.pop_front();
  }
}

std::vector<Assessment> RiskEstimatorCore::on_state(const StateSample& state, std::int64_t now_ns) {
  std::vector<Assessment> out;
  if (const char* field = find_invalid_field(state)) {
    ++drops_.invalid_state;
    last_invalid_field_ = field;
    return out;
  }
  Track* t = &track(state.vehicle_id, now_ns);
  if (!admit(*t, true, state.incarnation, state.seq)) return out;
  if (state.seq <= t->last_joined_seq) {
    ++(state.seq == t->last_joined_seq ? drops_.duplicate : drops_.unmatched_stale);
    return out;
  }
  if (auto p = t->positions.find(state.seq); p != t->positions.end()) {
    const PositionSample position = p->second;
    t->positions.erase(p);
    joined(*t, state, position, out);
    return out;
  }
  if (!t->states.emplace(state.seq, state).second) {
    ++drops_.duplicate;
    return out;
  }
  bound(t->states);
  return out;
}

std::vector<Assessment> RiskEstimatorCore::on_position(const PositionSample& position,
                                                       std::int64_t now_ns) {
  std::vector<Assessment> out;
  if (const char* field = find_invalid_field(position)) {
    ++drops_.invalid_position;
    last_invalid_field_ = field;
    return out;
  }
  Track* t = &track(position.vehicle_id, now_ns);
  if (!admit(*t, false, position.incarnation, position.seq)) return out;
  if (position.seq <= t->last_joined_seq) {
    ++(position.seq == t->last_joined_seq ? drops_.duplicate : drops_.unmatched_stale);
    return out;
  }
  if (auto s = t->states.find(position.seq); s != t->states.end()) {
    const StateSample state = s->second;
    t->states.erase(s);
    joined(*t, state, position, out);
    return out;
  }
  if (!t->positions.emplace(position.seq, position).second) {
    ++drops_.duplicate;
    return out;
  }
  bound(t->positions);
  return out;
}

std::vector<Assessment> RiskEstimatorCore::on_horizon(const HorizonInput& horizon,
                                                      std::int64_t now_ns) {
  std::vector<Assessment> out;
  const char* field = find_invalid_field(horizon);
  Track* t = &track(horizon.vehicle_id, now_ns);
  if (field != nullptr) {
    ++drops_.invalid_horizon;
    last_invalid_field_ = field;
    // A position naming this horizon must not wait for it forever.
    if (horizon.horizon_seq != 0)
      t->highest_horizon_seq_seen = std::max(t->highest_horizon_seq_seen, horizon.horizon_seq);
    release_ready(horizon.vehicle_id, *t, out);
    return out;
  }
  t->highest_horizon_seq_seen = std::max(t->highest_horizon_seq_seen, horizon.horizon_seq);
  // Kept in horizon_seq order; a repeat (transient-local redelivery) replaces the copy.
  auto it = std::find_if(t->horizons.begin(), t->horizons.end(), [&](const HorizonInput& h) {
    return h.horizon_seq >= horizon.horizon_seq;
  });
  if (it != t->horizons.end() && it->horizon_seq == horizon.horizon_seq) {
    *it = horizon;
  } else {
    t->horizons.insert(it, horizon);
  }
  while (t->horizons.size() > config_.horizon_history) t->horizons.pop_front();
  release_ready(horizon.vehicle_id, *t, out);
  return out;
}

}  // namespace leanguard::risk_estimator
