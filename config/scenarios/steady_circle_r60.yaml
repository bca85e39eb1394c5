# Steady turn (tests/unit/scenario): sport tourer on a 60 m left circle at 50 km/h, rigid rider.
# The closed loop settles to the model's steady-turn roll (docs/model.md section 7).
name: steady_circle_r60
vehicle: ../vehicles/sport_tourer.yaml
road: roads/circle_r60.yaml
rider: ../riders/default.yaml
initial: {s_m: 0.0, speed_kph: 50.0}
speed_profile:
  along: time
  points: [{t_s: 0.0, speed_kph: 50.0}]
duration_s: 20.0
output_rate_hz: 200.0
tolerances: {relative: 1.0e-6, absolute_scale: 1.0}
