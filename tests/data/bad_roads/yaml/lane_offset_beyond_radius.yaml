name: fold
defaults: {lane_offset_m: 20}
segments:
  - {type: line, length_m: 10}
  - {type: arc, radius_m: 15, direction: left, angle_deg: 90}
