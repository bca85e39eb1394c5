# Map against truth: an unmapped wet patch. The map (straight_circle_r60, mu 0.8 everywhere)
# knows nothing of it; in truth the road is wet (mu 0.3) from s = 150 m to 180 m, inside the
# 60 m bend. 50 km/h asks u^2 / R = 3.2 m/s^2 = 0.33 g: 41 % of the mapped grip, more than the
# patch gives. The risk estimator previews the map and sees no hazard; only the utilization at
# the measured state (the "now" triggers) can tell, and only once the tyres are on the patch.
name: unmapped_wet_patch
description: "50 km/h through R 60 on mu 0.8 mapped; unmapped wet patch mu 0.3 at s 150-180 m"
vehicle: ../vehicles/sport_tourer.yaml
road: ../roads/straight_circle_r60.yaml
rider: ../riders/default.yaml
initial: {s_m: 0.0, speed_kph: 50.0}
speed_profile:
  along: distance
  points: [{s_m: 0.0, speed_kph: 50.0}]
true_adhesion:
  patches:
    - {s_start_m: 150.0, s_end_m: 180.0, mu_x: 0.3, mu_y: 0.3}
duration_s: 25.0
output_rate_hz: 200.0
