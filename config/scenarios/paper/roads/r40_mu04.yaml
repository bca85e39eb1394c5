# Paper study fig. 6 "tighter circle" (docs/paper_studies.md): config/roads/tight_circle_r40.yaml
# with mu 0.4: the left arc of R 40 m runs from s = 100 m to 225.7 m.
name: r40_mu04
description: "straight 100 m, left arc R 40 m over 180 deg, straight 100 m, mu 0.4"
start: {x_m: 0.0, y_m: 0.0, heading_deg: 0.0}
defaults: {width_m: 3.5, mu_x: 0.4, mu_y: 0.4, speed_limit_kph: 80}
segments:
  - {type: line, length_m: 100.0}
  - {type: arc, radius_m: 40.0, direction: left, angle_deg: 180.0}
  - {type: line, length_m: 100.0}
