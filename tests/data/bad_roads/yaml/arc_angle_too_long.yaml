name: huge arc
segments:
  - {type: line, length_m: 10}
  - {type: arc, radius_m: 1.0e120, direction: left, angle_deg: 90}
  - {type: line, length_m: 10}
