# Warning zones (MODEL.md section 9; components/arbiter/arbiter_config.hpp, docs/arbiter.md).
# A level applies when ANY of its conditions holds:
#   utilization          max of the front/rear friction-ellipse utilization now and at phi_equ
#   exceedance_time_s    the preview predicts utilization 1 at phi_equ within this time
#   required_decel_mps2  constant deceleration needed to reach the safe speed at the binding point
# Stronger levels need more utilization, a nearer exceedance and harder braking.
low:
  utilization: 0.60
  exceedance_time_s: 5.0
  required_decel_mps2: 2.0    # moderate braking, ~0.2 g
medium:
  utilization: 0.75
  exceedance_time_s: 3.0
  required_decel_mps2: 3.5    # firm braking, ~0.35 g
strong:
  utilization: 0.90
  exceedance_time_s: 1.5
  required_decel_mps2: 5.0    # hard braking in a lean is near the ellipse, ~0.5 g
# Hysteresis: a level is shown at least min_on_time_s; a lower level is taken only after the
# inputs asked for it (or less) for hold_s. Escalation is always immediate.
min_on_time_s: 1.5
hold_s: 1.0
# Current-utilization warnings at |phi_equ| below this are blamed on braking/acceleration.
longitudinal_lean_max_rad: 0.1
