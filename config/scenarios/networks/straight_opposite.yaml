# Two roads joined end to end (config/maps/straight_2x100m_opposite.xodr), the second driven
# against its s. 60 km/h. Route: config/routes/straight_opposite.yaml.
name: straight_opposite
description: "60 km/h onto a road driven against its s"
vehicle: ../../vehicles/sport_tourer.yaml
road: ../../maps/straight_2x100m_opposite.xodr
route: ../../routes/straight_opposite.yaml
rider: ../../riders/default.yaml
initial: {s_m: 5.0, speed_kph: 60.0}
speed_profile:
  along: distance
  points: [{s_m: 0.0, speed_kph: 60.0}]
duration_s: 10.0
output_rate_hz: 200.0
