# Default virtual rider (docs/model.md section 6), the same for every shipped vehicle: the roll gains
# are computed from the vehicle's A and B11 and scheduled as 1/u^2 (docs/rider.md), so one set
# of wanted dynamics serves the sport tourer, the scooter and the paper vehicle.
name: default
roll_control:
  natural_frequency_radps: 4.0   # roll loop ~0.6 Hz: a calm road rider, settles in ~1 s
  damping_ratio: 0.8
  min_schedule_speed_mps: 2.0    # below this the 1/u^2 gains are held
  max_steer_deg: 30.0
  # Multipliers on the model-based schedule (docs/rider.md). Above ~25 m/s the open-loop weave
  # (v, r, phi_dot at 2 Hz) goes unstable; more roll-rate gain damps it. Tuned with the
  # closed-loop eigenvalues of all three shipped vehicles (rider_tests): every eigenvalue has
  # real part <= -0.155 (the speed PI's own pole) from 3 to 60 m/s.
  schedule:
    speeds_mps: [15.0, 25.0, 40.0, 60.0]
    roll_gain_scale: [1.0, 1.0, 1.5, 2.0]
    roll_rate_gain_scale: [1.0, 3.0, 5.0, 8.0]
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
  integral_gain_1ps2: 0.1
  max_acceleration_mps2: 3.0
  max_deceleration_mps2: 7.0
  front_brake_share: 0.7         # road riding: most braking on the front
chest_control:
  stiffness_nmprad: 3000.0       # holds 10 deg of chest lean to ~0.4 deg against gravity
  damping_nmsprad: 180.0         # zeta ~0.8 on the chest's 4.1 kg m^2
  max_torque_nm: 400.0
warning_reaction:
  enabled: true
  min_level: low
  reaction_time_s: 1.0           # the average rider (docs/model.md section 6)
  deceleration_mps2: 4.0
  min_speed_mps: 2.0
