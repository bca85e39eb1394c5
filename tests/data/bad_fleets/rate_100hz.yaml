name: rate_100hz
vehicle: ../../../config/scenarios/../vehicles/sport_tourer.yaml
road: ../../../config/scenarios/../roads/straight_circle_r60.yaml
rider: ../../../config/scenarios/../riders/default.yaml
initial: {s_m: 0.0, speed_kph: 60.0}
speed_profile:
  along: distance
  points: [{s_m: 0.0, speed_kph: 60.0}]
duration_s: 5.0
output_rate_hz: 100.0
