# line 15
# key true_adhesion.patches[0].mu
name: bad
vehicle: ../../../config/vehicles/sport_tourer.yaml
road: ../../../config/roads/straight_circle_r60.yaml
rider: ../../../config/riders/default.yaml
initial: {s_m: 0.0, speed_kph: 50.0}
speed_profile:
  along: time
  points: [{t_s: 0.0, speed_kph: 50.0}]
duration_s: 10.0
output_rate_hz: 200.0
true_adhesion:
  patches:
    - {s_start_m: 150.0, s_end_m: 180.0, mu_x: 0.3, mu_y: 0.3, mu: 0.3}
