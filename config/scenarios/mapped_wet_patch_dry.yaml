# Map against truth: a mapped wet patch that is dry. The map (straight_circle_r60_wet_patch)
# says mu 0.3 from s = 150 m to 180 m inside the 60 m bend; in truth the road is dry there
# (0.8, as around it). At 50 km/h (0.33 g) the map's patch asks more than its grip, so the
# assistance warns of a hazard that the plant rides through without an event: a false alarm
# caused by the map, not by the warning logic.
name: mapped_wet_patch_dry
description: "50 km/h through R 60; mapped wet patch mu 0.3 at s 150-180 m is dry (0.8) in truth"
vehicle: ../vehicles/sport_tourer.yaml
road: ../roads/straight_circle_r60_wet_patch.yaml
rider: ../riders/default.yaml
initial: {s_m: 0.0, speed_kph: 50.0}
speed_profile:
  along: distance
  points: [{s_m: 0.0, speed_kph: 50.0}]
true_adhesion:
  patches:
    - {s_start_m: 150.0, s_end_m: 180.0, mu_x: 0.8, mu_y: 0.8}
duration_s: 25.0
output_rate_hz: 200.0
