# Rider of the paper studies (docs/model.md section 11, docs/paper_studies.md): the default rider
# (config/riders/default.yaml, same speed-scheduled roll controller and gains) with two changes:
# - no reaction to warnings, so every study rides its speed profile as written;
# - the chest is held upright relative to the vehicle (phi_r_cmd = 0, or the scenario's
#   chest_lean_profile in fig. 8). The paper's Mrider = 0 is the steady-turn value of that PD:
#   with phi_r = 0 the chest leans with the vehicle along the resultant of gravity and the
#   centrifugal force, so its joint carries no torque in the steady turn (measured |Mrider| in
#   the steady part: see docs/paper_studies.md). A literally free chest (stiffness 0) is an
#   unstable inverted pendulum on the body (+5.6 1/s, docs/rider.md) and cannot be ridden.
name: paper
roll_control:
  natural_frequency_radps: 4.0   # roll loop ~0.6 Hz: a calm road rider, settles in ~1 s
  damping_ratio: 0.8
  min_schedule_speed_mps: 2.0    # below this the 1/u^2 gains are held
  max_steer_deg: 30.0
  # Multipliers on the model-based schedule (docs/rider.md "Gain schedule"), from physical
  # criteria only: closed-loop eigenvalues in the open left half-plane at 3-60 m/s (steer-roll
  # modes with real part < -0.5), 2 deg roll steps settled within 1.5 s, and bend entries that
  # respect the grip (a curvature step asking half the grip stays out of the slide band at
  # 10-25 m/s). At each speed the smallest multipliers found that meet the first two: more
  # authority only makes a bend entry's countersteer transient harder on the tyres. Above
  # ~25 m/s the kinematic 1/u^2 law overstates the steer authority; the roll gain and the
  # roll-rate gain rise together there: rate gain alone overdamps the roll loop (a slow pole),
  # roll gain alone undamps the 3.4 Hz steer-roll mode of the vehicle without wheel spin
  # (paper.yaml: real part -0.74 at 60 m/s with 10/14, -0.003 with 6/8). At 15-25 m/s roll
  # scale 1 with the rate scale at 1.5-1.8 settles in time (1.415 s at 20 m/s, the slowest).
  schedule:
    speeds_mps: [10.0, 15.0, 20.0, 25.0, 30.0, 40.0, 50.0, 60.0]
    roll_gain_scale: [1.0, 1.0, 1.0, 1.0, 3.0, 6.0, 10.0, 10.0]
    roll_rate_gain_scale: [1.0, 1.5, 1.8, 1.8, 4.0, 8.0, 14.0, 14.0]
  lean_schedule:                 # docs/rider.md "Lean schedule", as config/riders/default.yaml
    roll_gain_exponent: 1.5
    roll_rate_gain_exponent: 2.0
path_control:
  preview_time_s: 0.5            # docs/model.md section 6: 0.5-1.2 s; the short end matches the roll lag
  min_preview_distance_m: 1.0
  natural_frequency_radps: 0.8   # offset loop five times slower than the roll loop
  damping_ratio: 0.9
  integral_rate_1ps: 0.2         # removes the steady offset on a circle (Routh: < 2 zeta w)
  max_integral_offset_m: 1.0
  max_roll_deg: 55.0
  tyre_width_correction: true    # docs/model.md section 7
  chest_lean_correction: true    # docs/model.md section 3
speed_control:
  proportional_gain_1ps: 0.8
  integral_gain_1ps2: 0.1
  max_acceleration_mps2: 3.0
  max_deceleration_mps2: 7.0
  front_brake_share: 0.7         # road riding: most braking on the front
chest_control:
  stiffness_nmprad: 3000.0       # holds 10 deg of chest lean to ~0.4 deg against gravity
  damping_nmsprad: 180.0         # zeta ~0.8 on the chest's 4.1 kg m^2
  max_torque_nm: 400.0
warning_reaction:
  enabled: false                 # paper studies: the rider ignores warnings
  min_level: low
  reaction_time_s: 1.0           # the average rider (docs/model.md section 6)
  deceleration_mps2: 4.0
  min_speed_mps: 2.0
