# Straight road for tests/integration/plant_override.sh: 800 m, mu 0.8, no bank or grade, so
# that the external rider's demanded acceleration is the vehicle's (no grade or bank terms).
name: override_straight
description: "straight 800 m, mu 0.8"
start: {x_m: 0.0, y_m: 0.0, heading_deg: 0.0}
defaults: {width_m: 3.5, mu_x: 0.8, mu_y: 0.8, speed_limit_kph: 100}
segments:
  - {type: line, length_m: 800.0}
