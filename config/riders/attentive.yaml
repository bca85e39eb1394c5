# The attentive rider (docs/rider.md "Reaction to warnings"): the default rider's loops with its
# own reaction to warnings. The loops, the same for every shipped vehicle: the roll gains
# are computed from the vehicle's A and B11 and scheduled as 1/u^2 (docs/rider.md), so one set
# of wanted dynamics serves the sport tourer, the scooter and the paper vehicle.
name: attentive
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
  # Leaned (docs/rider.md "Gain schedule"): the same front-tyre force rolls the leaned vehicle
  # k(phi) = B_c(phi) / (B_c(0) cos(phi)) times less (B_c the roll inertia about the contact
  # line: k = 2.7 at 37 deg), and the tyres near their cap give less force per steer. Gains
  # times k^exponent, the smallest exponents (0.25 steps) for which the loop linearized about
  # steady turns at 15-40 m/s and 0.3-0.85 of the grip (mu 1.0 and 0.8, flat and 8 deg adverse
  # bank) has every eigenvalue in the open left half-plane, the steer-roll modes above 5 rad/s
  # at real part < -0.5 up to 0.8 of the grip (< -0.3 at 0.85) and the roll-path modes
  # (0.5-5 rad/s) at < -0.3. Without it the steer-roll mode grows at 25-40 m/s (sport tourer,
  # 30 m/s, 0.8 of mu 0.8: +0.70 +- 12.5i). Upright k = 1: the speed schedule above holds.
  lean_schedule:
    roll_gain_exponent: 1.5
    roll_rate_gain_exponent: 2.0
path_control:
  preview_time_s: 0.5            # docs/model.md section 6: 0.5-1.2 s; the short end matches the roll lag
  preview_window_s: 1.0          # kappa_p: the mean curvature of the next second of road (docs/rider.md "Preview")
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
  drive_grip_share: 0.7          # drive within 70 % of the rear tyre's grip as the rider judges it
                                 # (docs/rider.md "Drive"): no wheel spin, little throttle leaned
chest_control:
  stiffness_nmprad: 3000.0       # holds 10 deg of chest lean to ~0.4 deg against gravity
  damping_nmsprad: 180.0         # zeta ~0.8 on the chest's 4.1 kg m^2
  max_torque_nm: 400.0
warning_reaction:
  # Reaction times: Green (2000), "How long does it take to stop? Methodological analysis of
  # driver perception-brake times", Transportation Human Factors 2(3) 195-216: about 0.70-0.75 s
  # when the signal is fully expected, 1.25 s for an unexpected but common one, 1.5 s for a
  # surprise. Decelerations: Ecker et al. (2001), "Braking deceleration of motorcycle riders",
  # International Motorcycle Safety Conference, Orlando: in straight emergency stops from
  # 60 km/h on a dry road, half the riders used 56 % or less of the possible deceleration (about
  # 5.5 m/s^2 of a motorcycle able to brake at ~1 g). A warned rider slowing for a hazard ahead
  # brakes firmly, not as in an emergency, so the chosen decelerations sit at and below that.
  # Attentive: expects warnings (Green's fully expected 0.7 s) and brakes at Ecker's median
  # emergency use of the grip, 5 m/s^2.
  enabled: true
  min_level: low
  reaction_time_s: 0.7
  deceleration_mps2: 5.0
  lateral_limit_mps2: 7.85       # 0.8 g: the rider's idea of full lean (a dry road; a rider
                                 # does not know the road's mu): no braking beyond engine braking
  closed_throttle_mps2: 1.0      # what is left leaned that far: engine braking, ~0.1 g
  capture_gain_1ps: 2.0          # eases off over the last a / 2 m/s above the cap (~0.5 s)
  min_speed_mps: 2.0
