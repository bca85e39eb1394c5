#include "sim/integrator/cvode_simulator.hpp"

#include <cvode/cvode_ls.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace leanguard::integrator {
namespace {

using model::kStateSize;

enum RootIndex : int {
  kRootRoll = 0,
  kRootRearSlip,
  kRootFrontBand,
  kRootRearBand,
  kRootFrontTimer,
  kRootRearTimer,
  kRootRoad,
};

void check(int flag, const char* call) {
  if (flag < 0) {
    throw std::runtime_error(std::string("CVODE: ") + call +
                             " failed: " + CVodeGetReturnFlagName(flag));
  }
}

template <class T>
T* require(T* pointer, const char* what) {
  if (pointer == nullptr) throw std::runtime_error(std::string("SUNDIALS: cannot create ") + what);
  return pointer;
}

void copy_to(const model::StateVector& x, N_Vector v) {
  std::copy(x.data(), x.data() + kStateSize, N_VGetArrayPointer(v));
}

model::StateVector copy_from(N_Vector v) {
  return Eigen::Map<const model::StateVector>(N_VGetArrayPointer(v));
}

bool same_inputs(const model::DipInputs& a, const model::DipInputs& b) {
  return a.steer_rad == b.steer_rad &&
         a.front_longitudinal_force_n == b.front_longitudinal_force_n &&
         a.rear_longitudinal_force_n == b.rear_longitudinal_force_n &&
         a.rider_torque_nm == b.rider_torque_nm && a.bank_rad == b.bank_rad &&
         a.grade_rad == b.grade_rad && a.front_adhesion.mu_x == b.front_adhesion.mu_x &&
         a.front_adhesion.mu_y == b.front_adhesion.mu_y &&
         a.rear_adhesion.mu_x == b.rear_adhesion.mu_x &&
         a.rear_adhesion.mu_y == b.rear_adhesion.mu_y;
}

// Whether a root function changes sign (or touches zero) between two values: CVODE would report
// such a jump as a root just after the jump, so it needs a restart (and an explicit check).
bool crosses(double before, double after) {
  return before == 0.0 || after == 0.0 || ((before < 0.0) != (after < 0.0));
}

bool any_crossing(const LossOfControlMargins& a, const LossOfControlMargins& b) {
  return crosses(a.roll_rad2, b.roll_rad2) || crosses(a.rear_slip_rad2, b.rear_slip_rad2) ||
         crosses(a.front_saturation, b.front_saturation) ||
         crosses(a.rear_saturation, b.rear_saturation);
}

}  // namespace

model::StateVector default_absolute_tolerances() {
  model::StateVector atol;
  atol << 1e-4, 1e-4, 1e-7,  // x, y [m], yaw [rad]
      1e-7, 1e-7,            // roll, chest lean [rad]
      1e-6, 1e-6, 1e-7,      // u, v [m/s], r [rad/s]
      1e-6, 1e-6,            // roll and chest rates [rad/s]
      1e-3, 1e-3;            // tyre forces [N]
  return atol;
}

CvodeSimulator::CvodeSimulator(model::DipModel dip_model, const model::DipState& initial_state,
                               double initial_time_s, CvodeSettings settings,
                               LossOfControlLimits limits, RoadMarginFunction road_margin)
    : model_(std::move(dip_model)),
      settings_(std::move(settings)),
      limits_(limits),
      road_margin_(std::move(road_margin)),
      state_(initial_state),
      time_s_(initial_time_s) {
  if (!(settings_.relative_tolerance > 0.0) || !(settings_.absolute_tolerances.minCoeff() > 0.0)) {
    throw std::invalid_argument("CVODE tolerances must be positive");
  }
  if (!initial_state.to_vector().allFinite() || !std::isfinite(initial_time_s)) {
    throw std::invalid_argument("initial state and time must be finite");
  }
  SUNContext raw_context = nullptr;
  if (SUNContext_Create(nullptr, &raw_context) != 0) {
    throw std::runtime_error("SUNDIALS: cannot create a context");
  }
  context_.reset(raw_context);
  y_.reset(require(N_VNew_Serial(kStateSize, raw_context), "state vector"));
  absolute_tolerances_.reset(require(N_VNew_Serial(kStateSize, raw_context), "tolerances"));
  scratch_.reset(require(N_VNew_Serial(kStateSize, raw_context), "scratch vector"));
  copy_to(initial_state.to_vector(), y_.get());
  copy_to(settings_.absolute_tolerances, absolute_tolerances_.get());

  cvode_.reset(require(CVodeCreate(CV_BDF, raw_context), "CVODE memory"));
  void* cv = cvode_.get();
  check(CVodeInit(cv, &CvodeSimulator::rhs_callback, initial_time_s, y_.get()), "CVodeInit");
  check(CVodeSVtolerances(cv, settings_.relative_tolerance, absolute_tolerances_.get()),
        "CVodeSVtolerances");
  check(CVodeSetUserData(cv, this), "CVodeSetUserData");
  jacobian_.reset(require(SUNDenseMatrix(kStateSize, kStateSize, raw_context), "dense matrix"));
  linear_solver_.reset(
      require(SUNLinSol_Dense(y_.get(), jacobian_.get(), raw_context), "dense linear solver"));
  // Newton iteration is CVODE's default nonlinear solver. The dense Jacobian is CVODE's own
  // difference quotient, computed here so that it can be cached across restarts.
  check(CVodeSetLinearSolver(cv, linear_solver_.get(), jacobian_.get()), "CVodeSetLinearSolver");
  check(CVodeSetJacFn(cv, &CvodeSimulator::jacobian_callback), "CVodeSetJacFn");
  check(CVodeSetMaxNumSteps(cv, settings_.max_steps_per_interval), "CVodeSetMaxNumSteps");
  if (settings_.max_step_s > 0.0)
    check(CVodeSetMaxStep(cv, settings_.max_step_s), "CVodeSetMaxStep");

  const int root_count = road_margin_ ? 7 : 6;
  check(CVodeRootInit(cv, root_count, &CvodeSimulator::root_callback), "CVodeRootInit");
  // Safety margins fire only when falling through zero; the saturation band both ways.
  std::array<int, 7> directions = {-1, -1, 0, 0, -1, -1, -1};
  check(CVodeSetRootDirection(cv, directions.data()), "CVodeSetRootDirection");
  check(CVodeSetNoInactiveRootWarn(cv), "CVodeSetNoInactiveRootWarn");
  reset(initial_state, initial_time_s);
}

CvodeSimulator::~CvodeSimulator() = default;

void CvodeSimulator::reset(const model::DipState& state, double time_s) {
  if (cvode_) accumulate_statistics();
  state_ = state;
  time_s_ = time_s;
  copy_to(state.to_vector(), y_.get());
  check(CVodeReInit(cvode_.get(), time_s, y_.get()), "CVodeReInit");
  start_pending_ = true;
  jacobian_cache_valid_ = false;  // a new state: nothing to reuse
  served_cached_since_restart_ = false;
}

LossOfControlMargins CvodeSimulator::margins_now() const {
  const model::DipEvaluation e = model_.evaluate(state_, inputs_);
  return loss_of_control_margins(state_, inputs_, e, limits_);
}

void CvodeSimulator::update_saturation_bands(const model::DipState& state, double time_s) {
  const model::DipEvaluation e = model_.evaluate(state, inputs_);
  const LossOfControlMargins m = loss_of_control_margins(state, inputs_, e, limits_);
  front_band_entry_s_.reset();
  rear_band_entry_s_.reset();
  if (m.front_saturation >= 0.0) front_band_entry_s_ = time_s;
  if (m.rear_saturation >= 0.0) rear_band_entry_s_ = time_s;
}

int CvodeSimulator::rhs_callback(double /*t*/, N_Vector y, N_Vector y_dot, void* user_data) {
  return static_cast<CvodeSimulator*>(user_data)->rhs(y, y_dot);
}

int CvodeSimulator::root_callback(double t, N_Vector y, double* g, void* user_data) {
  return static_cast<CvodeSimulator*>(user_data)->roots(t, y, g);
}

int CvodeSimulator::jacobian_callback(double t, N_Vector y, N_Vector fy, SUNMatrix jacobian,
                                      void* user_data, N_Vector /*tmp1*/, N_Vector /*tmp2*/,
                                      N_Vector /*tmp3*/) {
  return static_cast<CvodeSimulator*>(user_data)->jacobian(t, y, fy, jacobian);
}

int CvodeSimulator::jacobian(double t, N_Vector y, N_Vector fy, SUNMatrix jacobian) {
  try {
    void* cv = cvode_.get();
    long steps = 0;
    CVodeGetNumSteps(cv, &steps);
    // CVODE asks right after every re-initialization (no steps taken yet), although the
    // matrix has barely changed over one 5 ms interval. A second request before the first
    // step means Newton failed with the cached matrix: compute a fresh one then.
    if (steps == 0 && jacobian_cache_valid_ && !served_cached_since_restart_ &&
        std::abs(t - jacobian_cache_t_) <= settings_.jacobian_reuse_s) {
      std::copy(jacobian_cache_.data(), jacobian_cache_.data() + kStateSize * kStateSize,
                SUNDenseMatrix_Data(jacobian));
      served_cached_since_restart_ = true;
      ++reused_jacobians_;
      return 0;
    }
    // CVODE's own dense difference quotient (cvLsDenseDQJac): forward differences with the
    // increment sqrt(uround) |y_j|, bounded below by a multiple of the error weight.
    N_Vector weights = scratch_.get();
    check(CVodeGetErrWeights(cv, weights), "CVodeGetErrWeights");
    double h = 0.0;
    CVodeGetCurrentStep(cv, &h);
    const Eigen::Map<const model::StateVector> w(N_VGetArrayPointer(weights));
    const Eigen::Map<const model::StateVector> f0(N_VGetArrayPointer(fy));
    const double uround = std::numeric_limits<double>::epsilon();
    const double srur = std::sqrt(uround);
    const double fnorm = std::sqrt((f0.cwiseProduct(w)).squaredNorm() / kStateSize);
    const double min_inc = fnorm != 0.0 ? 1000.0 * std::abs(h) * uround * kStateSize * fnorm : 1.0;
    model::StateVector x = copy_from(y);
    for (int j = 0; j < kStateSize; ++j) {
      const double saved = x[j];
      const double inc = std::max(srur * std::abs(saved), min_inc / w[j]);
      x[j] = saved + inc;
      const model::StateVector f = model_.derivative(x, inputs_);
      x[j] = saved;
      if (!f.allFinite()) return 1;
      jacobian_cache_.col(j) = (f - f0) / inc;
    }
    jacobian_rhs_evaluations_ += kStateSize;
    jacobian_cache_t_ = t;
    jacobian_cache_valid_ = true;
    // Eigen's default storage is column-major, as SUNDIALS' dense matrix.
    std::copy(jacobian_cache_.data(), jacobian_cache_.data() + kStateSize * kStateSize,
              SUNDenseMatrix_Data(jacobian));
    return 0;
  } catch (...) {
    return -1;
  }
}

bool CvodeSimulator::history_survives(double span_s, const model::DipEvaluation& after) {
  if (!(settings_.history_jump_threshold > 0.0)) return false;
  void* cv = cvode_.get();
  double t_cur = 0.0;
  CVodeGetCurrentTime(cv, &t_cur);
  // After a root return CVODE's history reaches beyond the time reached: restart.
  if (t_cur != time_s_) return false;
  double h = 0.0;
  CVodeGetCurrentStep(cv, &h);
  h = std::min(std::abs(h), span_s);
  // The history's idea of y' at t (its interpolating polynomial) against the new f: the local
  // error the jump adds to the next step is about h times their difference.
  N_Vector scratch = scratch_.get();
  if (CVodeGetDky(cv, time_s_, 1, scratch) < 0) return false;
  const model::StateVector history_rate = copy_from(scratch);
  check(CVodeGetErrWeights(cv, scratch), "CVodeGetErrWeights");
  const model::StateVector weights = copy_from(scratch);
  const double jump = std::sqrt(
      ((after.derivative - history_rate).cwiseProduct(weights)).squaredNorm() / kStateSize);
  return h * jump <= settings_.history_jump_threshold;
}

int CvodeSimulator::rhs(N_Vector y, N_Vector y_dot) {
  // No exception may cross CVODE's C frames.
  try {
    const model::StateVector x = copy_from(y);
    const model::StateVector dx = model_.derivative(x, inputs_);
    if (!dx.allFinite()) return 1;  // recoverable: CVODE retries with a smaller step
    copy_to(dx, y_dot);
    return 0;
  } catch (...) {
    return -1;
  }
}

int CvodeSimulator::roots(double t, N_Vector y, double* g) {
  try {
    const model::DipState s = model::DipState::from_vector(copy_from(y));
    const model::DipEvaluation e = model_.evaluate(s, inputs_);
    const LossOfControlMargins m = loss_of_control_margins(s, inputs_, e, limits_);
    root_cache_t_ = t;
    root_cache_y_ = s.to_vector();
    root_cache_margins_ = m;
    g[kRootRoll] = m.roll_rad2;
    g[kRootRearSlip] = m.rear_slip_rad2;
    g[kRootFrontBand] = m.front_saturation;
    g[kRootRearBand] = m.rear_saturation;
    // Time left in the band before it counts as a slide; outside the band a constant positive.
    const double d = limits_.saturation_duration_s;
    g[kRootFrontTimer] = front_band_entry_s_ ? *front_band_entry_s_ + d - t : 1.0;
    g[kRootRearTimer] = rear_band_entry_s_ ? *rear_band_entry_s_ + d - t : 1.0;
    if (road_margin_) g[kRootRoad] = road_margin_(s);
    for (int i = 0; i < (road_margin_ ? 7 : 6); ++i) {
      if (!std::isfinite(g[i])) return -1;
    }
    return 0;
  } catch (...) {
    return -1;
  }
}

void CvodeSimulator::record(const LossOfControlEvent& event,
                            std::optional<LossOfControlEvent>& found) {
  events_.push_back(event);
  if (!found) found = event;
}

void CvodeSimulator::handle_roots(double time_s, std::optional<LossOfControlEvent>& found) {
  std::array<int, 7> fired{};
  check(CVodeGetRootInfo(cvode_.get(), fired.data()), "CVodeGetRootInfo");
  if (fired[kRootFrontBand] > 0) front_band_entry_s_ = time_s;
  if (fired[kRootFrontBand] < 0) front_band_entry_s_.reset();
  if (fired[kRootRearBand] > 0) rear_band_entry_s_ = time_s;
  if (fired[kRootRearBand] < 0) rear_band_entry_s_.reset();
  if (fired[kRootRoll] != 0) {
    record({LossOfControlKind::kLowside, SlideCause::kNone, time_s}, found);
  }
  if (fired[kRootFrontTimer] != 0) {
    record({LossOfControlKind::kSlide, SlideCause::kFrontSaturated, time_s}, found);
  }
  if (fired[kRootRearTimer] != 0) {
    record({LossOfControlKind::kSlide, SlideCause::kRearSaturated, time_s}, found);
  }
  if (fired[kRootRearSlip] != 0) {
    record({LossOfControlKind::kSlide, SlideCause::kRearSlipAngle, time_s}, found);
  }
  if (road_margin_ && fired[kRootRoad] != 0) {
    record({LossOfControlKind::kRoadDeparture, SlideCause::kNone, time_s}, found);
  }
}

AdvanceResult CvodeSimulator::advance_to(double t_out_s, const model::DipInputs& inputs) {
  if (!model::is_finite(inputs)) throw std::invalid_argument("inputs must be finite");
  if (!(t_out_s >= time_s_)) {
    throw std::invalid_argument("advance_to: output time " + std::to_string(t_out_s) +
                                " is before the current time " + std::to_string(time_s_));
  }
  AdvanceResult result;
  result.time_s = time_s_;
  if (t_out_s == time_s_) return result;
  if (start_pending_) {
    start_pending_ = false;
    inputs_ = inputs;
    update_saturation_bands(state_, time_s_);
    // Events already present at the start cannot be found as crossings.
    const LossOfControlMargins m = margins_now();
    if (m.roll_rad2 <= 0.0) {
      record({LossOfControlKind::kLowside, SlideCause::kNone, time_s_}, result.event);
    }
    if (m.rear_slip_rad2 <= 0.0) {
      record({LossOfControlKind::kSlide, SlideCause::kRearSlipAngle, time_s_}, result.event);
    }
    if (road_margin_ && road_margin_(state_) <= 0.0) {
      record({LossOfControlKind::kRoadDeparture, SlideCause::kNone, time_s_}, result.event);
    }
  } else if (!same_inputs(inputs, inputs_)) {
    // The margins with the old inputs at this instant: usually the root function's last call.
    const LossOfControlMargins before =
        (root_cache_t_ == time_s_ && root_cache_y_ == state_.to_vector()) ? root_cache_margins_
                                                                          : margins_now();
    const model::DipEvaluation after_evaluation = model_.evaluate(state_, inputs);
    const LossOfControlMargins after =
        loss_of_control_margins(state_, inputs, after_evaluation, limits_);
    if (!any_crossing(before, after) && history_survives(t_out_s - time_s_, after_evaluation)) {
      // A small jump (a smooth rider's new steer, 5 ms later): CVODE's error test absorbs it
      // and keeps order, step size and Jacobian.
      inputs_ = inputs;
      ++kept_histories_;
    } else {
      // A large jump: restart the BDF history here (CVODE user guide, "discontinuities in the
      // RHS") rather than letting the error test grind through it. The step size that worked
      // before is a good first guess for the restart.
      double last_step_s = 0.0;
      CVodeGetLastStep(cvode_.get(), &last_step_s);
      accumulate_statistics();
      check(CVodeReInit(cvode_.get(), time_s_, y_.get()), "CVodeReInit");
      if (last_step_s > 0.0) {
        check(CVodeSetInitStep(cvode_.get(), last_step_s), "CVodeSetInitStep");
      }
      ++restarts_;
      served_cached_since_restart_ = false;
      inputs_ = inputs;
      // The jump itself may cross a threshold (bank pushes the true lean past the limit, a
      // brake force moves a tyre into the saturation band); roots only see continuous
      // crossings.
      if (before.roll_rad2 > 0.0 && after.roll_rad2 <= 0.0) {
        record({LossOfControlKind::kLowside, SlideCause::kNone, time_s_}, result.event);
      }
      if (before.front_saturation < 0.0 && after.front_saturation >= 0.0) {
        front_band_entry_s_ = time_s_;
      }
      if (after.front_saturation < 0.0) front_band_entry_s_.reset();
      if (before.rear_saturation < 0.0 && after.rear_saturation >= 0.0) {
        rear_band_entry_s_ = time_s_;
      }
      if (after.rear_saturation < 0.0) rear_band_entry_s_.reset();
    }
  }
  if (result.event && settings_.stop_at_first_event) return result;
  void* cv = cvode_.get();
  // Never step past the end of the hold interval: the next interval has other inputs.
  check(CVodeSetStopTime(cv, t_out_s), "CVodeSetStopTime");
  while (true) {
    double reached_s = time_s_;
    const int flag = CVode(cv, t_out_s, y_.get(), &reached_s, CV_NORMAL);
    if (flag < 0) {
      throw std::runtime_error(std::string("CVODE failed at t = ") + std::to_string(reached_s) +
                               " s: " + CVodeGetReturnFlagName(flag));
    }
    time_s_ = reached_s;
    state_ = model::DipState::from_vector(copy_from(y_.get()));
    result.time_s = time_s_;
    if (flag == CV_ROOT_RETURN) {
      handle_roots(reached_s, result.event);
      if (result.event && settings_.stop_at_first_event) return result;
      if (reached_s < t_out_s) continue;
    }
    break;
  }
  time_s_ = t_out_s;  // CV_TSTOP_RETURN lands on t_out exactly
  result.time_s = time_s_;
  return result;
}

std::optional<LossOfControlEvent> CvodeSimulator::first_event() const {
  if (events_.empty()) return std::nullopt;
  return events_.front();
}

void CvodeSimulator::accumulate_statistics() {
  finished_ = cvode_counters();  // CVodeReInit zeroes CVODE's own counters
}

IntegratorStatistics CvodeSimulator::cvode_counters() const {
  IntegratorStatistics s = finished_;
  void* cv = cvode_.get();
  long steps = 0, rhs = 0, jac_rhs = 0, jacobians = 0, roots = 0;
  CVodeGetNumSteps(cv, &steps);
  CVodeGetNumRhsEvals(cv, &rhs);
  CVodeGetNumLinRhsEvals(cv, &jac_rhs);
  CVodeGetNumJacEvals(cv, &jacobians);
  CVodeGetNumGEvals(cv, &roots);
  s.steps += steps;
  s.rhs_evaluations += rhs + jac_rhs;
  s.jacobian_evaluations += jacobians;
  s.root_evaluations += roots;
  return s;
}

IntegratorStatistics CvodeSimulator::statistics() const {
  IntegratorStatistics s = cvode_counters();
  s.rhs_evaluations += jacobian_rhs_evaluations_;  // our own difference quotients
  s.jacobian_evaluations -= reused_jacobians_;     // served from the cache: no work
  s.restarts = restarts_;
  s.kept_histories = kept_histories_;
  s.reused_jacobians = reused_jacobians_;
  return s;
}

}  // namespace leanguard::integrator
