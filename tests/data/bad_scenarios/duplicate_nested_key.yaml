# line 14
# key speed_profile.points[1].t_s
name: bad
vehicle: ../../../config/vehicles/sport_tourer.yaml
road: ../../../config/roads/straight_circle_r60.yaml
rider: ../../../config/riders/default.yaml
initial: {s_m: 0.0, speed_kph: 50.0}
speed_profile:
  along: time
  points:
    - {t_s: 0.0, speed_kph: 50.0}
    - t_s: 5.0
      speed_kph: 60.0
      t_s: 8.0
duration_s: 10.0
output_rate_hz: 200.0
