# Paper study road (fig. 6 "tighter circle"): as straight_circle_r60 with R = 40 m, 1.5 times
# the lateral demand: 1.74 / 3.09 / 4.82 m/s^2 at 30 / 40 / 50 km/h, so 50 km/h exceeds the
# mu = 0.4 limit (3.92 m/s^2) and 40 km/h is close to it.
name: tight_circle_r40
description: "straight 100 m, left arc R 40 m over 180 deg, straight 100 m"
start: {x_m: 0.0, y_m: 0.0, heading_deg: 0.0}
defaults: {width_m: 3.5, mu_x: 0.8, mu_y: 0.8, speed_limit_kph: 80}
segments:
  - {type: line, length_m: 100.0}
  - {type: arc, radius_m: 40.0, direction: left, angle_deg: 180.0}
  - {type: line, length_m: 100.0}
