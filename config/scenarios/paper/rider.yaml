# Rider of the paper studies (MODEL.md section 11, docs/paper_studies.md): the default rider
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
  # Multipliers on the model-based schedule (docs/rider.md "Gain schedule"), tuned on 2 deg
  # roll steps (settling <= 1.42 s at 5-60 m/s, 1.46 s at 3 m/s, every shipped vehicle) and
  # the closed-loop eigenvalues (rider_tests). Above ~25 m/s the kinematic 1/u^2 law
  # overstates the steer authority; the roll gain and the roll-rate gain rise together: rate
  # gain alone overdamps the roll loop (a slow pole), roll gain alone undamps the 3.4 Hz
  # steer-roll mode of the vehicle without wheel spin (paper.yaml: real part -0.74 at 60 m/s
  # with 10/14, -0.003 with 6/8). At 15-20 m/s the rate gain above 1 and the roll gain held
  # at 1 keep a curvature step's entry inside the grip (60 m circle at 60 km/h on mu 0.8: front
  # 0.95 at the peak, 0.995 with rate gain 1; too_fast_bend braked by its warning: front 0.976,
  # rear 0.96, a slide with roll gain 1.5 at 20 m/s). At 25 m/s 1.5 / 2.5, not 3 / 4: without
  # a reaction the same bend (1.06 g on mu 0.8) slides 0.7 s into it, not at its first metre,
  # which leaves the STRONG warning its 2 s lead (tests/integration/scenario_warnings.sh).
  schedule:
    speeds_mps: [10.0, 15.0, 20.0, 25.0, 30.0, 40.0, 50.0, 60.0]
    roll_gain_scale: [1.0, 1.0, 1.0, 1.0, 3.0, 6.0, 10.0, 10.0]
    roll_rate_gain_scale: [1.0, 1.5, 1.8, 1.8, 4.0, 8.0, 14.0, 14.0]
path_control:
  preview_time_s: 0.5            # MODEL.md: 0.5-1.2 s; the short end matches the roll lag
  min_preview_distance_m: 1.0
  natural_frequency_radps: 0.8   # offset loop five times slower than the roll loop
  damping_ratio: 0.9
  integral_rate_1ps: 0.2         # removes the steady offset on a circle (Routh: < 2 zeta w)
  max_integral_offset_m: 1.0
  max_roll_deg: 55.0
  tyre_width_correction: true    # MODEL.md section 7
  chest_lean_correction: true    # MODEL.md section 3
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
  reaction_time_s: 1.0           # MODEL.md default
  deceleration_mps2: 4.0
  min_speed_mps: 2.0
