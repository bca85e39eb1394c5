# Map against truth: a map too optimistic everywhere. The map says mu 0.8 (straight_circle_r60);
# in truth the road gives 0.6 times that, 0.48 (a damp road under a dry map). 70 km/h on the
# 60 m bend asks 6.3 m/s^2 = 0.64 g: 80 % of the mapped grip, 134 % of the true grip. The
# preview sees a bend at its target utilization at most; the tyres saturate on the bend's entry.
name: optimistic_map
description: "70 km/h into R 60 mapped mu 0.8, true mu 0.48 everywhere"
vehicle: ../vehicles/sport_tourer.yaml
road: ../roads/straight_circle_r60.yaml
rider: ../riders/default.yaml
initial: {s_m: 0.0, speed_kph: 70.0}
speed_profile:
  along: distance
  points: [{s_m: 0.0, speed_kph: 70.0}]
true_adhesion:
  scale: 0.6
duration_s: 20.0
output_rate_hz: 200.0
