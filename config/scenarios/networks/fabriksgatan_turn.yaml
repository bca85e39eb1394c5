# An urban crossroads (config/maps/fabriksgatan.xodr): 40 km/h along road 2, down to 15 km/h for
# the right turn through junction 4 (connecting road 16, the lane's radius 5.8 m: 3.0 m/s^2,
# 17 deg of lean), then 40 km/h on road 3, driven against its s. Route:
# config/routes/fabriksgatan_turn.yaml.
name: fabriksgatan_turn
description: "right turn through an urban junction, 15 km/h in the turn"
vehicle: ../../vehicles/sport_tourer.yaml
road: ../../maps/fabriksgatan.xodr
route: ../../routes/fabriksgatan_turn.yaml
rider: ../../riders/default.yaml
initial: {s_m: 150.0, speed_kph: 40.0}
speed_profile:
  along: distance
  points:
    - {s_m: 0.0, speed_kph: 40.0}
    - {s_m: 230.0, speed_kph: 40.0}
    - {s_m: 285.0, speed_kph: 15.0}
    - {s_m: 325.0, speed_kph: 15.0}
    - {s_m: 360.0, speed_kph: 40.0}
duration_s: 34.0
output_rate_hz: 200.0
