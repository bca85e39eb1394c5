name: both
segments:
  - type: arc
    radius_m: 50
    direction: left
    curvature_1pm: 0.02
    length_m: 10
