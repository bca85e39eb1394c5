name: bank
segments:
  - {type: line, length_m: 10}
  - {type: arc, radius_m: 60, direction: left, angle_deg: 30,
     bank_deg: -61}
