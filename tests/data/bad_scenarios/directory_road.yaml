# line 5
# key road
name: bad
vehicle: ../../../config/vehicles/sport_tourer.yaml
road: ../../../config/roads
rider: ../../../config/riders/default.yaml
initial: {s_m: 0.0, speed_kph: 50.0}
speed_profile:
  along: time
  points: [{t_s: 0.0, speed_kph: 50.0}]
duration_s: 10.0
output_rate_hz: 200.0
