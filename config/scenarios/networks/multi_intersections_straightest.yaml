# A town network (config/maps/multi_intersections.xodr), straight on at every junction from
# road 196, at 18 km/h: its tightest lane radius is 8.1 m (3.1 m/s^2, 18 deg of lean). 80 s
# covers the first 400 m and three junctions. Route:
# config/routes/multi_intersections_straightest.yaml.
name: multi_intersections_straightest
description: "18 km/h straight on through a town's junctions"
vehicle: ../../vehicles/scooter.yaml
road: ../../maps/multi_intersections.xodr
route: ../../routes/multi_intersections_straightest.yaml
rider: ../../riders/default.yaml
initial: {s_m: 5.0, speed_kph: 18.0}
speed_profile:
  along: distance
  points: [{s_m: 0.0, speed_kph: 18.0}]
duration_s: 80.0
output_rate_hz: 200.0
