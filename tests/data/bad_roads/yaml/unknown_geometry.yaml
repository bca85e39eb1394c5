name: geometry
segments:
  - {type: line, length_m: 10}
  - {type: spiral, length_m: 20, curvature_end_1pm: 0.01}
