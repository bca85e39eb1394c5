# Paper study road (docs/model.md section 11, fig. 4, 5, 7, 8; fig. 6 "straight-circle"):
# a straight run-up, then a constant-radius left bend entered without transition, then a
# straight exit. R = 60 m gives a steady lateral acceleration of 1.16 / 2.06 / 3.22 m/s^2 at
# 30 / 40 / 50 km/h (roll about 6.7 / 11.9 / 18.1 deg for a point mass): inside the mu = 0.4
# limit (21.8 deg) up to about 50 km/h, so the studies sweep across the margin.
# The half circle (180 deg, 188.5 m, about 19 s at 35 km/h) is long enough to reach steady
# state and ends 120 m away from the entry straight, so the road never passes near itself.
name: straight_circle_r60
description: "straight 100 m, left arc R 60 m over 180 deg, straight 100 m"
start: {x_m: 0.0, y_m: 0.0, heading_deg: 0.0}
defaults: {width_m: 3.5, mu_x: 0.8, mu_y: 0.8, speed_limit_kph: 80}
segments:
  - {type: line, length_m: 100.0}
  - {type: arc, radius_m: 60.0, direction: left, angle_deg: 180.0}
  - {type: line, length_m: 100.0}
