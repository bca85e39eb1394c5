# Three roads, the middle one filed the other way (config/maps/oppositeLaneRoad.xodr): it is
# driven against its s, on its lane 1. 90 km/h. Route: config/routes/opposite_lane_road.yaml.
name: opposite_lane_road
description: "90 km/h across a road filed the other way"
vehicle: ../../vehicles/sport_tourer.yaml
road: ../../maps/oppositeLaneRoad.xodr
route: ../../routes/opposite_lane_road.yaml
rider: ../../riders/default.yaml
initial: {s_m: 5.0, speed_kph: 90.0}
speed_profile:
  along: distance
  points: [{s_m: 0.0, speed_kph: 90.0}]
duration_s: 22.0
output_rate_hz: 200.0
