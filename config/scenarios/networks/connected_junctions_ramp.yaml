# Two junctions back to back (config/maps/connected_junctions_simple.xodr): road 1's outer lane
# into the ramp lane of connecting road 12, through connecting road 22 and onto road 2, at the
# roads' 50 km/h limit. Route: config/routes/connected_junctions_ramp.yaml.
name: connected_junctions_ramp
description: "50 km/h through two junctions on the ramp lane"
vehicle: ../../vehicles/sport_tourer.yaml
road: ../../maps/connected_junctions_simple.xodr
route: ../../routes/connected_junctions_ramp.yaml
rider: ../../riders/default.yaml
initial: {s_m: 20.0, speed_kph: 50.0}
speed_profile:
  along: distance
  points: [{s_m: 0.0, speed_kph: 50.0}]
duration_s: 18.0
output_rate_hz: 200.0
