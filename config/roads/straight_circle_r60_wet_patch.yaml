# straight_circle_r60 with a wet patch inside the bend: mapped adhesion drops from 0.8 to 0.3
# between s = 150 m and s = 180 m (the arc runs from s = 100 m to s = 288.5 m). The preview
# (docs/model.md section 8) must see the patch coming and the warning must precede it.
name: straight_circle_r60_wet_patch
description: "straight_circle_r60, mu 0.3 from s = 150 m to 180 m"
start: {x_m: 0.0, y_m: 0.0, heading_deg: 0.0}
defaults: {width_m: 3.5, mu_x: 0.8, mu_y: 0.8, speed_limit_kph: 80}
segments:
  - {type: line, length_m: 100.0}
  - {type: arc, radius_m: 60.0, direction: left, angle_deg: 180.0}
  - {type: line, length_m: 100.0}
adhesion_patches:
  - {s_start_m: 150.0, s_end_m: 180.0, mu_x: 0.3, mu_y: 0.3}
