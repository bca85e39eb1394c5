name: signed
segments:
  - {type: arc, curvature_1pm: 0.02, direction: left, length_m: 10}
