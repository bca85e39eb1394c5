name: direction
segments:
  - {type: line, length_m: 10}
  - {type: arc, radius_m: 50, angle_deg: 90}
