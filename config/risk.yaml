# Warning levels (docs/model.md section 9; components/arbiter/arbiter_config.hpp, docs/arbiter.md).
# Read by warning_arbiter (the triggers) and by risk_estimator (the braking envelopes), so that one
# file defines each level. A level applies when ANY of its triggers holds:
#   utilization          now: max of the front/rear friction-ellipse utilization now and at phi_equ
#   exceedance_time_s    second opinion: with the current acceleration held, utilization 1 at
#                        phi_equ is reached within this time
#   envelope             ahead: the speed is above the level's braking envelope, the largest speed
#                        from which a rider who reacts after reaction_time_s and then brakes at
#                        deceleration_mps2 (upright; less when leaned, see ellipse_share) keeps the
#                        steady utilization at every point ahead at or below hazard_utilization
#                        (docs/risk.md, "Speed advice").
# The LOW level's hazard_utilization defines the hazards and the recommended speed.
low:
  utilization: 0.60
  exceedance_time_s: 5.0
  reaction_time_s: 4.0        # the early notice: MEDIUM's 2.5 s plus the late rider's 1.5 s,
                              # so that even he is braking before MEDIUM's envelope is reached
  deceleration_mps2: 2.5      # gentle, ~0.25 g
  hazard_utilization: 0.65    # the advice: the bend ridden at 65 % of the grip, so that the
                              # lean overshoot of a bend's entry (about a tenth more) stays
                              # below MEDIUM's now trigger (0.75)
medium:
  utilization: 0.75
  exceedance_time_s: 3.0
  reaction_time_s: 2.5        # the late rider's 1.5 s (config/riders/late.yaml) and 1 s to spare
  deceleration_mps2: 3.5      # comfortable braking, ~0.35 g
  hazard_utilization: 0.85
strong:
  utilization: 0.90
  exceedance_time_s: 1.5
  reaction_time_s: 2.5        # as MEDIUM's: the last call still leaves the late rider 1 s to
                              # spare before firm braking must begin
  deceleration_mps2: 5.0      # firm braking, ~0.5 g
  hazard_utilization: 0.90    # inside the grip by the lean overshoot of a bend's entry (about
                              # a tenth): a bend ridden at 0.9-1.0 of its grip slides on entry
# Braking while leaned: the envelopes' rider uses at most this share of the longitudinal grip the
# lateral demand leaves, a_c = min(deceleration_mps2, ellipse_share g mu_x sqrt(1 - l^2)).
ellipse_share: 0.7
# Hysteresis: a level is shown at least min_on_time_s; a lower level is taken only after the
# inputs asked for it (or less) for hold_s. Escalation is always immediate.
min_on_time_s: 1.5
hold_s: 1.0
# Current-utilization warnings at |phi_equ| below this are blamed on braking/acceleration.
longitudinal_lean_max_rad: 0.1
