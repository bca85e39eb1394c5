# Four roads linked end to start (config/maps/consecutive_roads.xodr), 70 km/h across the three
# joints. Route: config/routes/consecutive_roads.yaml.
name: consecutive_roads
description: "70 km/h along four linked roads"
vehicle: ../../vehicles/sport_tourer.yaml
road: ../../maps/consecutive_roads.xodr
route: ../../routes/consecutive_roads.yaml
rider: ../../riders/default.yaml
initial: {s_m: 5.0, speed_kph: 70.0}
speed_profile:
  along: distance
  points: [{s_m: 0.0, speed_kph: 70.0}]
duration_s: 9.0
output_rate_hz: 200.0
