#include "components/risk/risk.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "components/risk/balance.hpp"
#include "components/risk/validation.hpp"

namespace leanguard::risk {

using detail::Balance;
using detail::Jet;
using detail::kRollLimit_rad;
using detail::PointConstants;

const char* to_string(RiskStatus status) {
  switch (status) {
    case RiskStatus::kOk:
      return "ok";
    case RiskStatus::kNoAdmissibleLean:
      return "no_admissible_lean";
    case RiskStatus::kInvalidInput:
      return "invalid_input";
  }
  return "invalid_input";
}

RiskVehicle::RiskVehicle(const model::VehicleParameters& parameters) : parameters_(parameters) {
  const std::vector<model::ParameterProblem> problems = model::find_parameter_problems(parameters);
  valid_ = problems.empty();
  if (!valid_) {
    problem_ = problems.front().key + ": " + problems.front().reason;
    return;
  }
  const model::VehicleParameters& p = parameters_;
  detail::VehicleConstants& k = constants_;
  k.mr = p.main_body.mass_kg;
  k.mc = p.chest.mass_kg;
  k.mass = k.mr + k.mc;
  k.h = p.main_body.cog_height_m;
  k.hc = p.chest.joint_height_m;
  k.lc = p.chest.cog_above_joint_m;
  k.mc_lc = k.mc * k.lc;
  k.mc_hc_lc = k.mc * k.hc * k.lc;
  k.iry = p.main_body.inertia.yy_kgm2;
  k.irz = p.main_body.inertia.zz_kgm2;
  k.icy = p.chest.inertia.yy_kgm2;
  k.icz = p.chest.inertia.zz_kgm2;
  k.irxz = p.main_body.inertia.xz_kgm2;
  k.icxz = p.chest.inertia.xz_kgm2;
  k.lf = p.front_contact_ahead_m;
  k.lr = p.rear_contact_behind_m;
  k.wheelbase = k.lf + k.lr;
  // The plant's yaw moment is lf Fyf - lr Fyr + Mzf + Mzr with Mz = -tp Fy (docs/model.md section
  // 3): each lateral force acts a pneumatic trail behind its contact.
  k.lf_arm = k.lf - p.front_tyre.pneumatic_trail_m;
  k.lr_arm = k.lr + p.rear_tyre.pneumatic_trail_m;
  k.arm_sum = k.lf_arm + k.lr_arm;
  k.tf = p.front_tyre.crown_radius_m;
  k.tr = p.rear_tyre.crown_radius_m;
  k.crown_weight = (k.tf * k.lr_arm + k.tr * k.lf_arm) / k.arm_sum;
  k.crown_difference = (k.tf - k.tr) / k.arm_sum;
  for (const model::TyreParameters* tyre : {&p.front_tyre, &p.rear_tyre}) {
    k.gyro += tyre->spin_inertia_kgm2 / tyre->rolling_radius_m;
    k.spin_mass += tyre->spin_inertia_kgm2 / (tyre->rolling_radius_m * tyre->rolling_radius_m);
  }
}

namespace detail {

namespace {

constexpr double kRollTolerance_rad = 1e-12;
// Newton on phi converges quadratically (the balance is smooth, |F''/F'| = O(1)): a step below
// this leaves an error of order step^2, far below the 1e-10 rad the results need.
constexpr double kNewtonAcceptStep_rad = 1e-6;
// Acceptance of the Newton iteration on (phi, p). Tight: a Newton step below 1e-6 rad (error
// O(step^2)) with p settled to 1e-7 relative (moves phi_equ by < 1e-8 rad); assess_roll reports
// p, so it uses these. Loose (preview and safe-speed probes, which report only utilizations):
// a step below 1e-5 rad still leaves ~1e-10 rad, and p settled to 3e-6 relative moves phi_equ by
// < 0.05 rad per rad/s x 3e-6 (1 + |p|), i.e. < 3e-7 rad (2e-5 deg) for |p| < 1 rad/s, against
// the 0.01 deg the tests demand; it saves the second and third evaluation on most warm-started
// samples (on a clothoid the first evaluation leaves a step of ~1e-6 rad and a rate change of
// ~1e-6 rad/s).
struct NewtonTolerance {
  double step_rad;
  double rate_relative;
};
constexpr NewtonTolerance kTightNewton{kNewtonAcceptStep_rad, 1e-7};
constexpr NewtonTolerance kLooseNewton{1e-5, 3e-6};
constexpr int kMaxNewton = 60;

}  // namespace

namespace {

// F = a_y - kappa u^2 and what the iteration needs of it at one roll.
struct EquilibriumEvaluation {
  double ay = 0.0, ay_phi = 0.0, ay_r = 0.0, ay_u = 0.0, ay_chest = 0.0;
  double ef = 0.0, ef_phi = 0.0, er = 0.0, er_phi = 0.0;
};

// Grid of the bracketing scan from phi = 0 outward (about 1.1 deg): fine enough that two roots
// closer than a cell are not expected in the balance's range of curvature (|F''/F'| = O(1)),
// coarse enough that the scan of a 45 deg lean costs about 40 evaluations.
constexpr double kScanStep_rad = 0.02;
// Newton results further than this from their start are checked (kOnSuspicion): a warm start
// from the neighbouring sample lands within a fraction of a degree on a genuine continuation.
constexpr double kSuspiciousJump_rad = 0.05;
// How far the physical root may lie from the point-mass roll atan(-(kappa u^2 + g sin(bank)) /
// (g cos(bank))) before a jumped Newton result is checked: the r^2, gyroscopic and chest terms
// put it up to ~0.09 rad away at 50 deg lean (sport_tourer, the bench's safe-speed probes).
constexpr double kPointMassBand_rad = 0.15;
constexpr int kMaxRateIterations = 40;

struct EquilibriumProblem {
  const PointConstants* k;
  double speed, curvature, dcurvature_ds, target;
  double f(const EquilibriumEvaluation& b) const { return b.ay - target; }
  // p from implicit differentiation of F (paper eq. 3) at this evaluation's roll.
  double rate_of(const EquilibriumEvaluation& b) const {
    const double f_kappa = speed * b.ay_r - speed * speed;
    const double f_speed = curvature * b.ay_r + b.ay_u - 2.0 * curvature * speed;
    return std::abs(b.ay_phi) > 1e-9
               ? -(f_kappa * dcurvature_ds * speed + f_speed * k->ax + b.ay_chest * k->chest_rate) /
                     b.ay_phi
               : 0.0;
  }
};

template <class Evaluate>
Equilibrium newton_equilibrium(const EquilibriumProblem& q, double phi_guess, double rate_guess,
                               const NewtonTolerance& tolerance, Evaluate&& evaluate,
                               bool& converged, bool& rising) {
  const double target = q.target;
  double rate = std::isfinite(rate_guess) ? rate_guess : 0.0;
  double lo = -kRollLimit_rad, hi = kRollLimit_rad;
  double phi = std::clamp(std::isfinite(phi_guess) ? phi_guess : 0.0, lo, hi);
  Equilibrium e;
  converged = false;
  rising = false;
  for (int iteration = 0; iteration < kMaxNewton; ++iteration) {
    const EquilibriumEvaluation b = evaluate(phi, rate);
    const double f = b.ay - target;
    const double f_phi = b.ay_phi;
    const double next_rate = q.rate_of(b);
    e.phi = phi;
    e.ef = b.ef;
    e.er = b.er;
    e.ay = b.ay;
    rising = !(f_phi < 0.0);
    // p moves phi_equ only through second-order terms (about 0.05 rad per rad/s at most), so
    // the rate tolerance bounds its share of the error in phi_equ (kTightNewton, kLooseNewton).
    const bool rate_settled =
        std::abs(next_rate - rate) <= tolerance.rate_relative * (1.0 + std::abs(rate));
    rate = next_rate;
    e.roll_rate = rate;
    if (rate_settled) {  // the sign of F refers to the final balance only once p is settled
      if (f > 0.0) {
        lo = phi;
      } else if (f < 0.0) {
        hi = phi;
      }
    }
    if (f == 0.0 && rate_settled) {
      converged = true;
      break;
    }
    double next = f_phi < 0.0 ? phi - f / f_phi : 0.5 * (lo + hi);
    bool newton_step = f_phi < 0.0;
    if (!(next > lo && next < hi)) {
      next = 0.5 * (lo + hi);
      newton_step = false;
    }
    const double step = next - phi;
    phi = next;
    if (rate_settled && (std::abs(step) < tolerance.step_rad || hi - lo < kRollTolerance_rad)) {
      // Carry E and a_y to the accepted root to first order: error O(step^2).
      e.phi = phi;
      e.ef = std::min(b.ef + b.ef_phi * step, kMaxEllipse);
      e.er = std::min(b.er + b.er_phi * step, kMaxEllipse);
      e.ay = b.ay + f_phi * step;
      // A collapsed bracket or a small bisection step (e.g. pressed against the domain bound
      // with no root there) ends the loop too; only a small Newton step means |F| is small.
      converged = newton_step && std::abs(step) < tolerance.step_rad;
      break;
    }
  }
  return e;
}

// Whether phi is the first sign change of F(., rate) met going from phi = 0 toward the side F(0)
// demands (a_y falls with the roll: F(0) > 0 means the root lies at positive roll). Checked on
// the scan grid: no grid roll strictly between 0 and phi may have F of the other sign.
template <class Value>
bool is_first_root(const EquilibriumProblem& q, double phi, double rate, Value&& ay_value) {
  const double f0 = ay_value(0.0, rate) - q.target;
  if (f0 == 0.0) return std::abs(phi) < kNewtonAcceptStep_rad;
  const double direction = f0 > 0.0 ? 1.0 : -1.0;
  if (direction * phi < -kNewtonAcceptStep_rad) return false;  // on the wrong side of 0
  for (double x = kScanStep_rad; x < direction * phi - kNewtonAcceptStep_rad; x += kScanStep_rad) {
    if ((ay_value(direction * x, rate) - q.target) * f0 < 0.0) return false;
  }
  return true;
}

// phi_equ by bracketing: for a fixed rate, scan F from phi = 0 outward on the demanded side to
// its first sign change, solve inside that cell by Newton kept in the bracket (bisection when a
// step leaves it), then update p at the root; repeat until p settles (a fixed point of the
// rate, which reacts to the roll at second order only, so a few rounds suffice).
template <class Evaluate, class Value>
Equilibrium bracketed_equilibrium(const EquilibriumProblem& q, double rate_guess,
                                  Evaluate&& evaluate, Value&& ay_value) {
  double rate = std::isfinite(rate_guess) ? rate_guess : 0.0;
  Equilibrium e;
  e.found = false;
  for (int round = 0; round < kMaxRateIterations; ++round) {
    EquilibriumEvaluation b;
    const double f0 = ay_value(0.0, rate) - q.target;
    const double direction = f0 >= 0.0 ? 1.0 : -1.0;
    double inside = 0.0, outside = 0.0;  // F has the sign of f0 at inside, the other at outside
    bool bracketed = f0 == 0.0;
    double phi = 0.0;
    if (!bracketed) {
      for (double x = kScanStep_rad;; x += kScanStep_rad) {
        const bool at_limit = x >= kRollLimit_rad;
        const double trial = direction * (at_limit ? kRollLimit_rad : x);
        if ((ay_value(trial, rate) - q.target) * f0 <= 0.0) {
          outside = trial;
          bracketed = true;
          break;
        }
        inside = trial;
        if (at_limit) break;
      }
    }
    if (!bracketed) {  // no roll in the domain balances the demand at this rate
      b = evaluate(direction * kRollLimit_rad, rate);
      e.phi = direction * kRollLimit_rad;
      e.roll_rate = rate;
      e.ef = b.ef;
      e.er = b.er;
      e.ay = b.ay;
      e.found = false;
      return e;
    }
    if (f0 == 0.0) {
      b = evaluate(0.0, rate);
    } else {
      phi = 0.5 * (inside + outside);
      for (int iteration = 0; iteration < 100; ++iteration) {
        b = evaluate(phi, rate);
        const double f = q.f(b);
        if (f == 0.0) break;
        if (f * f0 > 0.0) {
          inside = phi;
        } else {
          outside = phi;
        }
        const double lo = std::min(inside, outside), hi = std::max(inside, outside);
        double next = b.ay_phi != 0.0 ? phi - f / b.ay_phi : 0.5 * (lo + hi);
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        const bool done = std::abs(next - phi) < kRollTolerance_rad || hi - lo < kRollTolerance_rad;
        phi = next;
        if (done) {
          b = evaluate(phi, rate);
          break;
        }
      }
    }
    const double next_rate = q.rate_of(b);
    e.phi = phi;
    e.ef = std::min(b.ef, kMaxEllipse);
    e.er = std::min(b.er, kMaxEllipse);
    e.ay = b.ay;
    e.roll_rate = next_rate;
    if (std::abs(next_rate - rate) <= 1e-7 * (1.0 + std::abs(rate))) {
      // One more pass is not needed: p moved by less than its tolerance, which moves phi_equ by
      // < 1e-8 rad (see newton_equilibrium); e.ay is the balance at phi with the previous rate.
      e.found = true;
      return e;
    }
    rate = next_rate;
  }
  return e;  // the rate did not settle: reported as not found
}

// evaluate: F and its partials (a jet); ay_value: a_y alone in plain doubles, for the scans,
// which need only signs.
template <class Evaluate>
Equilibrium solve_equilibrium_with(const PointConstants& k, double speed, double curvature,
                                   double dcurvature_ds, double phi_guess, double rate_guess,
                                   EquilibriumCheck check, Evaluate&& evaluate) {
  const double r_value = curvature * speed;
  auto ay_value = [&](double phi, double rate) {
    return balance_at(k, phi, rate, r_value, speed).ay;
  };
  const EquilibriumProblem q{&k, speed, curvature, dcurvature_ds, curvature * speed * speed};
  bool converged = false, rising = false;
  Equilibrium e = newton_equilibrium(q, phi_guess, rate_guess,
                                     check == EquilibriumCheck::kFull ? kTightNewton : kLooseNewton,
                                     evaluate, converged, rising);
  // A jump from the (warm) start is normal in the safe-speed search, whose probes are far apart
  // in speed; it is suspicious only if the result is far from the point-mass roll on the banked
  // road too (kPointMassBand_rad; the glitch of docs/paper_studies.md was 11.6 deg off). The atan2
  // is formed only after a jump: rare.
  const bool suspicious = !converged || rising ||
                          (!(std::abs(e.phi - phi_guess) <= kSuspiciousJump_rad) &&
                           !(std::abs(e.phi - std::atan2(-(q.target + kG * k.sin_bank),
                                                         kG * k.cos_bank)) <= kPointMassBand_rad));
  if (check == EquilibriumCheck::kOnSuspicion && !suspicious) return e;
  // Newton may land on a farther root or stall on a branch with no root (its start decides);
  // keep its result (bit for bit) only when it is the physically connected root.
  if (converged && !rising && is_first_root(q, e.phi, e.roll_rate, ay_value)) return e;
  return bracketed_equilibrium(q, e.roll_rate, evaluate, ay_value);
}

}  // namespace

// phi_equ and the roll rate p solved together. p enters the balance (S p^2, G u p cos(phi),
// r dJ/dt ...) and is itself the rate of phi_equ along the path (paper eq. 3), obtained by
// implicit differentiation of F(phi) = a_y(phi) - kappa u^2 = 0 with r = kappa u:
//   dF/dkappa = u dF/dr - u^2,  dF/du = kappa dF/dr + dF/du|r - 2 kappa u,
//   p = -(dF/dkappa dkappa/ds u + dF/du ax + dF/dphi_r phi_r_dot) / dF/dphi.
// One evaluation per iteration gives F and all four derivatives; each iteration takes a
// Newton step in phi and updates p (a contraction: p reacts to phi at second order). The
// Newton step is safeguarded by the bracket that the sign of F builds while p is settled (a_y
// falls as the roll grows, so F > 0 means the root lies above). Warm-started from the previous
// horizon sample this takes one or two evaluations.
Equilibrium solve_equilibrium(const PointConstants& k, double speed, double curvature,
                              double dcurvature_ds, double phi_guess, double rate_guess,
                              EquilibriumJet jet, EquilibriumCheck check) {
  const double r_value = curvature * speed;
  if (jet == EquilibriumJet::kFast && k.chest_rate == 0.0) {
    // The chest direction is multiplied by phi_r_dot = 0, so it is not formed; r and u enter
    // only a few terms (ay_rate_partials); the phi derivative is written out by hand
    // (balance_still_chest). About a quarter of the four-direction jet's work.
    using J1 = Jet<1>;
    return solve_equilibrium_with(
        k, speed, curvature, dcurvature_ds, phi_guess, rate_guess, check,
        [&](double phi, double rate) {
          const Balance<J1> b = balance_still_chest(k, phi, rate, r_value, speed);
          const RatePartials d = ay_rate_partials(k, b, rate, r_value, speed);
          return EquilibriumEvaluation{b.ay.a, b.ay.d[0], d.d_r,  d.d_u,    0.0,
                                       b.ef.a, b.ef.d[0], b.er.a, b.er.d[0]};
        });
  }
  using J4 = Jet<4>;  // directions: phi, r, u (at fixed r), phi_r
  const J4 r = J4::variable(r_value, 1);
  const J4 u = J4::variable(speed, 2);
  J4 sr = J4::constant(k.sin_chest);
  J4 cr = J4::constant(k.cos_chest);
  sr.d[3] = k.cos_chest;
  cr.d[3] = -k.sin_chest;
  return solve_equilibrium_with(
      k, speed, curvature, dcurvature_ds, phi_guess, rate_guess, check,
      [&](double phi, double rate) {
        const Balance<J4> b =
            balance<J4>(k, J4::variable(phi, 0), J4::constant(rate), r, u, sr, cr);
        return EquilibriumEvaluation{b.ay.a, b.ay.d[0], b.ay.d[1], b.ay.d[2], b.ay.d[3],
                                     b.ef.a, b.ef.d[0], b.er.a,    b.er.d[0]};
      });
}

namespace {

// max(E_f, E_r) - 1 and its roll derivative at a fixed roll rate. Only phi carries a derivative
// (P = double in balance): the same numbers as a jet with constant r, u, p, at less work.
struct Excess {
  double value = 0.0;
  double derivative = 0.0;
};

Excess excess(const PointConstants& k, double phi, double rate, double r, double u) {
  using J1 = Jet<1>;
  const Balance<J1> b =
      balance<J1, double>(k, J1::variable(phi, 0), rate, r, u, k.sin_chest, k.cos_chest);
  const J1& m = b.ef.a >= b.er.a ? b.ef : b.er;
  return {m.a - 1.0, m.d[0]};
}

// Root of excess on [a, b] with excess(a) <= 0 < excess(b) (either orientation): Newton steps
// kept inside the shrinking bracket, bisection when a step leaves it (rtsafe).
double bracketed_root(const PointConstants& k, double a, double b, double rate, double r,
                      double u) {
  double inside = a, outside = b;  // excess <= 0 at inside, > 0 at outside
  double x = 0.5 * (a + b);
  for (int iteration = 0; iteration < 100; ++iteration) {
    const Excess e = excess(k, x, rate, r, u);
    if (e.value <= 0.0) {
      inside = x;
    } else {
      outside = x;
    }
    const double lo = std::min(inside, outside), hi = std::max(inside, outside);
    double next = e.derivative != 0.0 ? x - e.value / e.derivative : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - x) < kRollTolerance_rad || hi - lo < kRollTolerance_rad) return next;
    x = next;
  }
  return inside;
}

// The admissible interval's end on one side (direction +1: toward phi_max).
double interval_end(const PointConstants& k, double anchor, double direction, double rate, double r,
                    double u) {
  const double limit = direction * kRollLimit_rad;
  double inside = anchor;
  for (double step = 0.12;; step += 0.12) {
    double trial = anchor + direction * step;
    const bool at_limit = direction * (trial - limit) >= 0.0;
    if (at_limit) trial = limit;
    if (excess(k, trial, rate, r, u).value > 0.0)
      return bracketed_root(k, inside, trial, rate, r, u);
    if (at_limit) return limit;  // grip beyond the search domain: the domain bounds it
    inside = trial;
  }
}

// Golden-section minimum of max(E_f, E_r) on [a, b] (only when the lateral-force zero is not
// admissible: a yaw or bank demand can move the least-utilization roll away from it).
double least_utilization_roll(const PointConstants& k, double a, double b, double rate, double r,
                              double u) {
  const double invphi = 0.6180339887498949;
  double c = b - invphi * (b - a), d = a + invphi * (b - a);
  double fc = excess(k, c, rate, r, u).value, fd = excess(k, d, rate, r, u).value;
  for (int i = 0; i < 60 && b - a > 1e-10; ++i) {
    if (fc < fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - invphi * (b - a);
      fc = excess(k, c, rate, r, u).value;
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + invphi * (b - a);
      fd = excess(k, d, rate, r, u).value;
    }
  }
  return 0.5 * (a + b);
}

// Roll at which Fyf + Fyr = 0 (Newton with bisection fallback; the sum falls with the roll).
double lateral_force_zero(const PointConstants& k, double guess, double rate, double r, double u) {
  using J1 = Jet<1>;
  double lo = -kRollLimit_rad, hi = kRollLimit_rad, phi = std::clamp(guess, lo, hi);
  for (int iteration = 0; iteration < kMaxNewton; ++iteration) {
    const Balance<J1> b =
        balance<J1, double>(k, J1::variable(phi, 0), rate, r, u, k.sin_chest, k.cos_chest);
    const double f = b.fy_sum.a, df = b.fy_sum.d[0];
    if (f == 0.0) return phi;
    if (f > 0.0) {
      lo = phi;
    } else {
      hi = phi;
    }
    double next = df < 0.0 ? phi - f / df : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - phi) < kRollTolerance_rad || hi - lo < kRollTolerance_rad) return next;
    phi = next;
  }
  return phi;
}

}  // namespace

// Newton start: the point-mass roll on a banked road, less the chest lean's first-order share
// (docs/model.md section 3: phi + phi_r Mc lc / A = -a_y / g).
double initial_roll(const VehicleConstants& v, double lateral_acceleration, double bank,
                    double chest_lean) {
  const double a = v.mr * v.h + v.mc * (v.hc + v.lc);
  return std::atan2(-(lateral_acceleration + kG * std::sin(bank)), kG * std::cos(bank)) -
         chest_lean * v.mc_lc / a;
}

}  // namespace detail

RollEvaluation evaluate_roll(const RiskVehicle& vehicle, const OperatingPoint& point,
                             double roll_rad, double roll_rate_radps,
                             const AssessmentOptions& options) {
  RollEvaluation e;
  if (!vehicle.valid()) return e;
  const PointConstants k = detail::point_constants(
      vehicle, point.speed_mps, point.longitudinal_acceleration_mps2, point.curvature_1pm,
      point.dcurvature_ds_1pm2, point.chest_lean_rad, point.chest_lean_rate_radps, point.bank_rad,
      point.mu_x_max, point.mu_y_max, options);
  const double r = point.curvature_1pm * point.speed_mps;
  const Balance<double> b = detail::balance_at(k, roll_rad, roll_rate_radps, r, point.speed_mps);
  e.roll_rad = roll_rad;
  e.roll_rate_radps = roll_rate_radps;
  e.yaw_rate_radps = r;
  e.yaw_acceleration_radps2 = k.yaw_acc;
  e.lateral_acceleration_mps2 = b.ay;
  e.front_lateral_force_n = b.fyf;
  e.rear_lateral_force_n = b.fyr;
  e.front_normal_load_n = b.fzf;
  e.rear_normal_load_n = b.fzr;
  e.front_longitudinal_force_n = b.fxf;
  e.rear_longitudinal_force_n = b.fxr;
  e.front_ellipse = b.ef;
  e.rear_ellipse = b.er;
  return e;
}

RollAssessment assess_roll(const RiskVehicle& vehicle, const OperatingPoint& point,
                           const AssessmentOptions& options) {
  RollAssessment out;
  if (!vehicle.valid() || !detail::is_valid(point) || !detail::is_valid(options)) return out;
  const double u = point.speed_mps;
  const double kappa = point.curvature_1pm;
  const PointConstants k = detail::point_constants(
      vehicle, u, point.longitudinal_acceleration_mps2, kappa, point.dcurvature_ds_1pm2,
      point.chest_lean_rad, point.chest_lean_rate_radps, point.bank_rad, point.mu_x_max,
      point.mu_y_max, options);
  const double r = kappa * u;
  out.lateral_acceleration_mps2 = kappa * u * u;

  const detail::Equilibrium eq = detail::solve_equilibrium(
      k, u, kappa, point.dcurvature_ds_1pm2,
      detail::initial_roll(vehicle.constants(), out.lateral_acceleration_mps2, point.bank_rad,
                           point.chest_lean_rad),
      0.0, detail::EquilibriumJet::kAllDirections, detail::EquilibriumCheck::kFull);
  out.phi_equ_rad = eq.phi;
  out.equilibrium_found = eq.found;
  out.roll_rate_radps = eq.roll_rate;
  out.utilization_equ = {detail::utilization(eq.ef), detail::utilization(eq.er)};
  const Balance<double> now = detail::balance_at(k, point.measured_roll_rad, eq.roll_rate, r, u);
  out.utilization_measured = {detail::utilization(now.ef), detail::utilization(now.er)};

  // The interval grows from the roll of least utilization: first where the lateral forces
  // cancel, else (yaw or bank demand) the minimum of max(E_f, E_r) near it.
  double anchor = detail::lateral_force_zero(k, -point.bank_rad, eq.roll_rate, r, u);
  detail::Excess at_anchor = detail::excess(k, anchor, eq.roll_rate, r, u);
  if (at_anchor.value > 0.0) {
    anchor =
        detail::least_utilization_roll(k, std::max(anchor - 0.35, -kRollLimit_rad),
                                       std::min(anchor + 0.35, kRollLimit_rad), eq.roll_rate, r, u);
    at_anchor = detail::excess(k, anchor, eq.roll_rate, r, u);
  }
  const Balance<double> least = detail::balance_at(k, anchor, eq.roll_rate, r, u);
  out.longitudinal_demand_exceeds_ellipse = least.long_f > 1.0 || least.long_r > 1.0;
  if (at_anchor.value > 0.0 || out.longitudinal_demand_exceeds_ellipse) {
    out.status = RiskStatus::kNoAdmissibleLean;
    out.phi_min_rad = out.phi_max_rad = anchor;
    out.roll_margin_rad = -std::abs(point.measured_roll_rad - anchor);
    return out;
  }
  out.phi_min_rad = detail::interval_end(k, anchor, -1.0, eq.roll_rate, r, u);
  out.phi_max_rad = detail::interval_end(k, anchor, +1.0, eq.roll_rate, r, u);
  out.roll_margin_rad = std::min(point.measured_roll_rad - out.phi_min_rad,
                                 out.phi_max_rad - point.measured_roll_rad);
  // No roll balances the path's demand: no lean follows it, whatever the grip (the interval is
  // still the tyres', for display).
  out.status = eq.found ? RiskStatus::kOk : RiskStatus::kNoAdmissibleLean;
  return out;
}

}  // namespace leanguard::risk
