# Paper study road (fig. 9): straight_circle_r60 with an adverse (off-camber) bank of 3 deg:
# bank phi_d > 0 is right side low, which works against a left turn. Ramped over 20 m.
name: straight_circle_r60_adverse_bank3
description: "straight_circle_r60, bend banked 3 deg against the turn"
start: {x_m: 0.0, y_m: 0.0, heading_deg: 0.0}
defaults: {width_m: 3.5, mu_x: 0.8, mu_y: 0.8, speed_limit_kph: 80}
segments:
  - {type: line, length_m: 80.0}
  - {type: line, length_m: 20.0, bank_start_deg: 0.0, bank_end_deg: 3.0}
  - {type: arc, radius_m: 60.0, direction: left, angle_deg: 180.0, bank_deg: 3.0}
  - {type: line, length_m: 20.0, bank_start_deg: 3.0, bank_end_deg: 0.0}
  - {type: line, length_m: 80.0}
