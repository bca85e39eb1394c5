#pragma once
// The risk function of docs/model.md sections 7 and 8 (DIP paper sections III-IV) as a pure
// library: value types in, value types out, no state of its own (a SafeSpeedMemory is the
// caller's), no DDS, no exceptions for any input.
// docs/risk.md has the derivation as implemented.
//
//   assess_roll:  admissible roll interval [phi_min, phi_max], equilibrium roll phi_equ and
//                 friction-ellipse utilization at one operating point (section 7).
//   preview:      section 7 along the road ahead at the speed predicted with the current
//                 longitudinal acceleration held (section 8).
//   assess:       both, the unit the risk_estimator node publishes.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "components/vehicle/vehicle_parameters.hpp"
#include "components/vehicle/vehicle_physics.hpp"

namespace leanguard::risk {

enum class RiskStatus {
  kOk,
  // The set where both friction ellipses hold is empty: typically the longitudinal demand alone
  // exceeds an ellipse (RollAssessment::longitudinal_demand_exceeds_ellipse), else the yaw or
  // bank demand leaves no roll at which both tyres have grip; or no roll balances the path's
  // lateral demand at all (RollAssessment::equilibrium_found false).
  kNoAdmissibleLean,
  // A non-finite or physically impossible input; the numbers of the result are zeros.
  kInvalidInput,
};

const char* to_string(RiskStatus status);

// How the longitudinal demand M ax is shared between the tyres (docs/model.md section 7 step 3).
enum class LongitudinalSplit {
  // The paper's: mu_long,f = mu_long,r = ax / g, i.e. each tyre carries its load's share.
  kPaper,
  // Fixed brake distribution: driving on the rear only, braking front_brake_share on the front
  // (the plant's set_longitudinal_force rule); mu_long,i = Fx_i / Fz_i with the transferred loads.
  kBrakeDistribution,
};

struct AssessmentOptions {
  LongitudinalSplit split = LongitudinalSplit::kPaper;
  double front_brake_share = 0.7;  // only with kBrakeDistribution, in [0, 1]
  // Must match the plant's choice for the plant and the risk model to be one physics.
  model::WheelSpinCoupling wheel_spin = model::WheelSpinCoupling::kAngularMomentumOnly;
  // Safe speed in the preview: largest speed with max(zeta_f, zeta_r) <= this, in (0, 10].
  double utilization_target = 1.0;
};

// Everything section 7 takes about one instant. Signs as docs/model.md section 1 (phi > 0 leans
// right, kappa > 0 turns left, bank < 0 lowers the left side).
struct OperatingPoint {
  double speed_mps = 0.0;                       // u >= 0
  double longitudinal_acceleration_mps2 = 0.0;  // ax, < 0 braking
  double curvature_1pm = 0.0;                   // kappa of the path
  double dcurvature_ds_1pm2 = 0.0;              // dkappa/ds
  double chest_lean_rad = 0.0;                  // phi_r, relative to the main body
  double chest_lean_rate_radps = 0.0;           // phi_r_dot
  double bank_rad = 0.0;                        // phi_d
  double mu_x_max = 1.0;                        // longitudinal adhesion limit (map or estimate)
  double mu_y_max = 1.0;                        // lateral adhesion limit
  double measured_roll_rad = 0.0;               // phi now, for the utilization now and the margin
};

namespace detail {
// Parameter combinations of the section 7 equations, computed once per vehicle.
struct VehicleConstants {
  double mass = 0.0, mr = 0.0, mc = 0.0, h = 0.0, hc = 0.0, lc = 0.0;
  double mc_lc = 0.0, mc_hc_lc = 0.0;
  double iry = 0.0, irz = 0.0, icy = 0.0, icz = 0.0, irxz = 0.0, icxz = 0.0;
  double lf = 0.0, lr = 0.0, wheelbase = 0.0;
  // Yaw arms of the lateral forces with the aligning moments -tp Fy folded in.
  double lf_arm = 0.0, lr_arm = 0.0, arm_sum = 0.0;
  double tf = 0.0, tr = 0.0;
  double crown_weight = 0.0;      // (tf lr_arm + tr lf_arm) / arm_sum
  double crown_difference = 0.0;  // (tf - tr) / arm_sum
  double gyro = 0.0, spin_mass = 0.0;
};
}  // namespace detail

// The vehicle constants the risk model needs, taken once from the plant's parameter type.
// Immutable; invalid parameters make every assessment return kInvalidInput.
class RiskVehicle {
 public:
  explicit RiskVehicle(const model::VehicleParameters& parameters);
  bool valid() const { return valid_; }
  // First parameter problem (empty when valid).
  const std::string& problem() const { return problem_; }
  const model::VehicleParameters& parameters() const { return parameters_; }
  double gyro_coefficient_kgm() const { return constants_.gyro; }  // G = sum i_w / R_w
  double spin_mass_kg() const { return constants_.spin_mass; }     // m_w = sum i_w / R_w^2
  const detail::VehicleConstants& constants() const { return constants_; }

 private:
  model::VehicleParameters parameters_;
  bool valid_ = false;
  std::string problem_;
  detail::VehicleConstants constants_;
};

// The quasi-static state at one candidate roll (section 7 steps 1-4): v = 0, r = kappa u,
// r_dot = dkappa/ds u^2 + kappa ax, phi_ddot = phi_r_ddot = 0, roll rate roll_rate_radps.
struct RollEvaluation {
  double roll_rad = 0.0;
  double roll_rate_radps = 0.0;
  double yaw_rate_radps = 0.0;
  double yaw_acceleration_radps2 = 0.0;
  double lateral_acceleration_mps2 = 0.0;  // a_y = v_dot + u r at which roll is held
  double front_lateral_force_n = 0.0;      // Fyf, + left
  double rear_lateral_force_n = 0.0;
  double front_normal_load_n = 0.0;  // with load transfer, signed (negative: lifted)
  double rear_normal_load_n = 0.0;
  double front_longitudinal_force_n = 0.0;  // the split of M ax (paper: Fz_i ax / g)
  double rear_longitudinal_force_n = 0.0;
  double front_ellipse = 0.0;  // E_f = (Fy/Fz/mu_y)^2 + (mu_long/mu_x)^2, capped at 100
  double rear_ellipse = 0.0;
};

// Section 7 at one roll with a given roll rate; no validation (call assess_roll for that).
// Exposed for tests and tools: the plant-consistency and brute-force tests use it.
RollEvaluation evaluate_roll(const RiskVehicle& vehicle, const OperatingPoint& point,
                             double roll_rad, double roll_rate_radps,
                             const AssessmentOptions& options = {});

struct TyreUtilization {
  double front = 0.0;  // zeta = sqrt(E), capped at 10 (an unloaded wheel)
  double rear = 0.0;
  double max() const { return front > rear ? front : rear; }
};

struct RollAssessment {
  RiskStatus status = RiskStatus::kInvalidInput;
  bool longitudinal_demand_exceeds_ellipse = false;
  double phi_equ_rad = 0.0;  // a_y(phi_equ) = kappa u^2
  // phi_equ is the root of smallest |phi| on the side a_y(0) - kappa u^2 demands (the one
  // connected to phi = 0 at zero demand). False: no roll with |phi| <= 80 deg balances the
  // demand (or the roll-rate coupling did not settle); status is then kNoAdmissibleLean,
  // phi_equ the 80 deg bound on the demanded side, phi_min/phi_max the tyres' interval as usual
  // (or, if that is empty too, the roll of least utilization).
  bool equilibrium_found = false;
  // Admissible interval: connected set with E_f <= 1 and E_r <= 1 around the roll of least
  // utilization. Empty (kNoAdmissibleLean): both equal that roll.
  double phi_min_rad = 0.0;
  double phi_max_rad = 0.0;
  // phi_dot used in the quasi-static state (paper eq. 3): the rate of phi_equ along the path,
  // (dphi_equ/dkappa) (dkappa/ds) u + (dphi_equ/du) ax + (dphi_equ/dphi_r) phi_r_dot.
  double roll_rate_radps = 0.0;
  double lateral_acceleration_mps2 = 0.0;  // kappa u^2, the path's requirement
  TyreUtilization utilization_equ;
  TyreUtilization utilization_measured;
  // Distance from the measured roll to the nearer interval end, negative outside (or, when the
  // interval is empty, minus the distance to the roll of least utilization).
  double roll_margin_rad = 0.0;
};

RollAssessment assess_roll(const RiskVehicle& vehicle, const OperatingPoint& point,
                           const AssessmentOptions& options = {});

// One sample of the road ahead (the fields of road::HorizonSample the risk model needs;
// components/risk/horizon_adapter.hpp converts a road::HorizonSample).
struct HorizonPoint {
  double s_m = 0.0;
  double curvature_1pm = 0.0;
  double dcurvature_ds_1pm2 = 0.0;
  double bank_rad = 0.0;
  double mu_x = 1.0;
  double mu_y = 1.0;
  double speed_limit_mps = 0.0;  // the road's limit there; 0: none mapped
};

struct PreviewState {
  double s_m = 0.0;  // the vehicle's arc length on the horizon's s axis
  double speed_mps = 0.0;
  double longitudinal_acceleration_mps2 = 0.0;  // held over the horizon
  double chest_lean_rad = 0.0;                  // held; its rate is taken as 0 ahead
};

struct PreviewResult {
  RiskStatus status = RiskStatus::kInvalidInput;  // kOk or kInvalidInput (state or a sample)
  std::size_t points_assessed = 0;  // samples at or ahead of s and reached before standstill
  std::size_t invalid_points = 0;   // samples with non-finite or impossible values
  // First sample with max(zeta_f, zeta_r) at phi_equ >= 1 under the predicted speed.
  bool exceedance_found = false;
  double exceedance_s_m = 0.0;
  double exceedance_distance_m = 0.0;
  double exceedance_time_s = 0.0;  // with ax held; +inf if the vehicle does not move
  // Highest predicted utilization (the binding point) and where.
  double peak_utilization = 0.0;
  double peak_s_m = 0.0;
  double peak_distance_m = 0.0;
  double peak_predicted_speed_mps = 0.0;
  // At the binding point, steady (ax = 0): largest speed with utilization <= the target
  // (+inf when no speed up to kMaxSafeSpeed_mps reaches it, e.g. on a straight); and the
  // constant deceleration (>= 0, braking) that brings the current speed to it there.
  double safe_speed_mps = 0.0;
  double required_deceleration_mps2 = 0.0;
};

inline constexpr double kMaxSafeSpeed_mps = 120.0;

PreviewResult preview(const RiskVehicle& vehicle, const PreviewState& state,
                      std::span<const HorizonPoint> horizon, const AssessmentOptions& options = {});

// The largest steady speed (ax = 0) at which max utilization at phi_equ stays <= target at a
// point (curvature, dkappa/ds, bank, mu); +inf beyond kMaxSafeSpeed_mps, 0 if even standstill
// exceeds it. guess_mps seeds the bracket.
double safe_speed_mps(const RiskVehicle& vehicle, const HorizonPoint& point, double chest_lean_rad,
                      double target, double guess_mps, const AssessmentOptions& options = {});

// Hazard-anchored advice (docs/risk.md, "Speed advice"): the steady safe-speed profile
// v_safe(s_k) along the horizon at the utilization target, the hazards (stretches with v_safe
// below the current speed) and the braking envelope of each warning level. Nothing here depends
// on the current longitudinal acceleration.

// One warning level's envelope: the largest speed from which a rider who reacts after
// reaction_time_s and then brakes at deceleration_mps2 (upright; the lean-aware cap of
// AdviceOptions::ellipse_share applies on top) keeps the utilization at every point ahead at
// or below hazard_utilization.
struct EnvelopeLevel {
  double reaction_time_s = 1.5;
  double deceleration_mps2 = 3.5;
  double hazard_utilization = 0.85;
};

struct AdviceOptions {
  // The LOW level's hazard_utilization is also the advice's: its stretches are the hazards and
  // its v_safe the recommended speed. Levels must be concentric: reaction times not rising,
  // decelerations and hazard utilizations not falling from LOW to STRONG.
  EnvelopeLevel low{2.5, 2.5, 0.65};
  EnvelopeLevel medium{1.5, 3.5, 0.85};
  EnvelopeLevel strong{1.0, 5.0, 1.0};
  // Fraction of the longitudinal grip left by the lateral demand that a braking rider uses:
  // a_c = min(deceleration_mps2, ellipse_share g mu_x sqrt(1 - l^2)), l the present state's
  // lateral utilization kappa u^2 / (g mu_y), mu_x the lower of the present and the point's
  // (docs/risk.md, "Speed advice", for why not the point's lean). In (0, 1].
  double ellipse_share = 0.7;
};

// The largest speed now from which a rider reacting after t_r and braking at a_c reaches v at
// distance d (u t_r + (u^2 - v^2) / (2 a_c) = d), never below v: closer than v t_r the point is
// already reached at v, no braking needed.
double envelope_speed_mps(double v_mps, double distance_m, double reaction_time_s,
                          double deceleration_mps2);

// How far ahead the envelopes can bind at speed_mps: the LOW level's stopping distance
// u t_r + u^2 / (2 a) (upright deceleration). No point farther ahead, whatever its v_safe >= 0,
// puts the speed above LOW's envelope; a preview window must reach at least this far.
double advice_reach_m(const AdviceOptions& advice, double speed_mps);

// The lean-aware comfortable deceleration of the envelopes (docs/model.md section 8; see
// AdviceOptions).
double lean_aware_deceleration_mps2(double deceleration_mps2, double ellipse_share, double mu_x,
                                    double lateral_utilization);

struct Hazard {
  double start_s_m = 0.0;    // first horizon sample of the stretch with v_safe < speed
  double end_s_m = 0.0;      // last sample of it
  double binding_s_m = 0.0;  // where v_safe is lowest inside it (the first such sample)
  double v_safe_mps = 0.0;   // that lowest v_safe
  // v_safe capped at the lowest mapped speed limit over the stretch: what the rider is told.
  double recommended_speed_mps = 0.0;
};

struct AdviceResult {
  RiskStatus status = RiskStatus::kInvalidInput;  // kOk or kInvalidInput
  std::size_t points_assessed = 0;                // samples at or ahead of the vehicle
  std::size_t hazard_points = 0;                  // of which with v_safe below the speed
  std::size_t root_finds = 0;                     // v_safe solves (the rest passed the pre-check)
  std::size_t hinted_root_finds = 0;              // of which bracketed at a SafeSpeedMemory hint
  std::size_t hazard_count = 0;                   // stretches
  bool hazard_ahead = false;
  // The hazard whose stretch binds the MEDIUM envelope (the one a nominal rider must act on
  // first); without any MEDIUM-binding point, the one that binds the LOW envelope.
  Hazard hazard;
  // Each level's braking envelope, capped at the present speed: min(u, min over every point
  // ahead). Only the points that bind the level (v_safe at its hazard_utilization below u) are
  // solved; the others' envelopes are at or above u. u > envelope is the level's trigger; equal
  // to u: not reached. 0 with no hazard.
  double envelope_low_mps = 0.0;
  double envelope_medium_mps = 0.0;
  double envelope_strong_mps = 0.0;
  // Constant deceleration that, after the MEDIUM reaction time, brings the speed to the
  // hazard's v_safe at its binding point; +inf when the binding point comes within that
  // reaction time; 0 when no hazard.
  double required_deceleration_mps2 = 0.0;
};

// What the advice of one vehicle found at each horizon point, kept from one assessment to the
// next: consecutive samples share almost all of their horizon on the absolute s grid, and a
// point's safe speeds move little between them (the chest lean and the present speed, which
// seeds the search, change slowly). The next search at that point starts next to the previous
// answer instead of stepping down from the present speed.
//
// Only a start, never an answer: every safe speed is bracketed and solved anew from the present
// inputs, with the same acceptance as a fresh search, so a memory of another vehicle, chest lean,
// road or s grid costs time at most (a hint whose bracket does not form falls back to the full
// search). A point is matched by its s and its road; the memory starts over when the vehicle (by
// identity: a vehicle built anew at the same address costs time only) or the options change.
// Fixed size, allocated once (about 290 KB): a point takes the slot its s hashes to.
class SafeSpeedMemory {
 public:
  static constexpr std::size_t kCapacity = 1024;
  SafeSpeedMemory() : entries_(kCapacity) {}

  // A safe speed found at a point for a utilization target and chest lean (0: none kept), and
  // the balancing roll and roll rate the search ended on, the next one's warm start.
  struct Hint {
    double safe_speed_mps = 0.0;
    double roll_rad = 0.0;
    double roll_rate_radps = 0.0;
    double chest_lean_rad = 0.0;
  };
  // The start for this chest lean: the last answer moved along the secant through the last two
  // answers in the chest lean (the input that moves a point's safe speed between samples).
  Hint hint(const HorizonPoint& point, double target, double chest_lean_rad) const;
  void remember(const HorizonPoint& point, double target, const Hint& found);
  // Starts over when the vehicle or the options are not those of the hints kept.
  void bind(const RiskVehicle& vehicle, const AssessmentOptions& options,
            const AdviceOptions& advice);
  void clear();
  std::size_t size() const;  // points kept

 private:
  struct Entry {
    bool used = false;
    HorizonPoint point;
    double target[3] = {0.0, 0.0, 0.0};
    Hint last[3], before[3];
  };
  static std::size_t slot(const HorizonPoint& point);
  const RiskVehicle* vehicle_ = nullptr;
  AssessmentOptions options_;
  AdviceOptions advice_;
  std::vector<Entry> entries_;  // kCapacity, never resized
};

// point: the present state (speed, chest lean; curvature, mu_x and mu_y for the braking it
// allows); its longitudinal acceleration and measured roll are not read.
// memory: the vehicle's SafeSpeedMemory for consecutive samples (bound to vehicle, options and
// advice first), or none; with one the result equals the fresh advice's within the safe-speed
// search's tolerance (1e-7 m/s per search), not bit for bit.
AdviceResult advise(const RiskVehicle& vehicle, const OperatingPoint& point, double s_m,
                    std::span<const HorizonPoint> horizon, const AssessmentOptions& options = {},
                    const AdviceOptions& advice = {}, SafeSpeedMemory* memory = nullptr);

struct RiskAssessment {
  RollAssessment now;
  PreviewResult ahead;
  AdviceResult advice;
};

// Section 7 now plus section 8 ahead (the horizon's mu is used ahead; the point's mu now): the
// current-acceleration preview and the hazard-anchored advice.
// memory: as for advise (section 7 now and the preview do not use it).
RiskAssessment assess(const RiskVehicle& vehicle, const OperatingPoint& point, double s_m,
                      std::span<const HorizonPoint> horizon, const AssessmentOptions& options = {},
                      const AdviceOptions& advice = {}, SafeSpeedMemory* memory = nullptr);

}  // namespace leanguard::risk
