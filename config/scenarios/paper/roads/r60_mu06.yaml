# Paper studies (docs/paper_studies.md): config/roads/straight_circle_r60.yaml with mu_x = mu_y
# = 0.6 everywhere. The batch runner uses the road's mu both as the plant's true adhesion and as
# the map's (the risk columns), so map and truth agree.
name: r60_mu06
description: "straight 100 m, left arc R 60 m over 180 deg, straight 100 m, mu 0.6"
start: {x_m: 0.0, y_m: 0.0, heading_deg: 0.0}
defaults: {width_m: 3.5, mu_x: 0.6, mu_y: 0.6, speed_limit_kph: 80}
segments:
  - {type: line, length_m: 100.0}
  - {type: arc, radius_m: 60.0, direction: left, angle_deg: 180.0}
  - {type: line, length_m: 100.0}
