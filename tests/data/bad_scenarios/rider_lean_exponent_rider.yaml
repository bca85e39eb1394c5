# A rider whose lean schedule has a negative exponent (docs/rider.md "Lean schedule").
name: bad
roll_control:
  natural_frequency_radps: 4.0
  damping_ratio: 0.8
  max_steer_deg: 30.0
  lean_schedule: {roll_gain_exponent: 1.5,
    roll_rate_gain_exponent: -2.0}
path_control:
  preview_time_s: 0.5
  natural_frequency_radps: 0.8
  damping_ratio: 0.9
speed_control:
  proportional_gain_1ps: 0.8
  integral_gain_1ps2: 0.1
  max_acceleration_mps2: 3.0
  max_deceleration_mps2: 7.0
chest_control:
  stiffness_nmprad: 3000.0
  damping_nmsprad: 180.0
  max_torque_nm: 400.0
