# line 7
# key initial.s_m
name: bad
vehicle: ../../../config/vehicles/sport_tourer.yaml
road: ../../../config/roads/straight_circle_r60.yaml
rider: ../../../config/riders/default.yaml
initial: {s_m: 0.0, speed_kph: 50.0, s_m: 40.0}
speed_profile:
  along: time
  points: [{t_s: 0.0, speed_kph: 50.0}]
duration_s: 10.0
output_rate_hz: 200.0
