# Paper study road (fig. 6 "clothoid entry"): the R = 60 m left bend of straight_circle_r60,
# entered and left through 40 m clothoids (curvature 0 -> 1/60 m^-1 linearly, each turning
# 19.1 deg), so the total turn is still 180 deg. At 30 km/h the entry takes 4.8 s: a curvature
# rate of 4.2e-4 m^-2, typical of a rural design speed of 50-60 km/h.
name: clothoid_entry_r60
description: "straight 100 m, clothoid 40 m, left arc R 60 m over 141.8 deg, clothoid 40 m, straight 100 m"
start: {x_m: 0.0, y_m: 0.0, heading_deg: 0.0}
defaults: {width_m: 3.5, mu_x: 0.8, mu_y: 0.8, speed_limit_kph: 80}
segments:
  - {type: line, length_m: 100.0}
  - {type: clothoid, length_m: 40.0, radius_end_m: 60.0, direction: left}
  # 180 deg - 2 x (40 m / (2 x 60 m)) rad = 141.8028 deg
  - {type: arc, radius_m: 60.0, direction: left, angle_deg: 141.80282}
  - {type: clothoid, length_m: 40.0, curvature_end_1pm: 0.0}
  - {type: line, length_m: 100.0}
