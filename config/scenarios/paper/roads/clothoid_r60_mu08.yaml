# Paper study figs. 4-6 (clothoid entry) (docs/paper_studies.md): config/roads/clothoid_entry_r60.yaml
# with mu 0.8: 40 m clothoids (s 100-140 m and 288.5-328.5 m) around a 141.8 deg arc of R 60 m.
name: clothoid_r60_mu08
description: "straight 100 m, clothoid 40 m, left arc R 60 m over 141.8 deg, clothoid 40 m, straight 100 m, mu 0.8"
start: {x_m: 0.0, y_m: 0.0, heading_deg: 0.0}
defaults: {width_m: 3.5, mu_x: 0.8, mu_y: 0.8, speed_limit_kph: 80}
segments:
  - {type: line, length_m: 100.0}
  - {type: clothoid, length_m: 40.0, radius_end_m: 60.0, direction: left}
  - {type: arc, radius_m: 60.0, direction: left, angle_deg: 141.80282}
  - {type: clothoid, length_m: 40.0, curvature_end_1pm: 0.0}
  - {type: line, length_m: 100.0}
