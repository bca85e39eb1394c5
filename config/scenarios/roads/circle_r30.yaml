# Steady-turn test road: 40 m straight, then a left circle of R 30 m (330 deg, 173 m), high
# grip (mu 1.2) so that steady turns up to 0.9 g stay in the tyres' linear range.
name: circle_r30
description: "straight 40 m, left arc R 30 m over 330 deg, mu 1.2"
start: {x_m: 0.0, y_m: 0.0, heading_deg: 0.0}
defaults: {width_m: 3.5, mu_x: 1.2, mu_y: 1.2, speed_limit_kph: 120}
segments:
  - {type: line, length_m: 40.0}
  - {type: arc, radius_m: 30.0, direction: left, angle_deg: 330.0}
