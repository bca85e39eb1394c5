# Paper study road (fig. 9, road bank profiles): straight_circle_r60 with the bend banked
# favourably by 10 deg. docs/model.md section 1 sign rule: bank phi_d < 0 means the left side is low, which
# helps a left turn, hence bank_deg: -10. The bank is ramped linearly over the last 20 m of
# the approach and the first 20 m of the exit (a step would jolt the plant's roll).
name: straight_circle_r60_bank10
description: "straight_circle_r60, bend banked 10 deg into the turn"
start: {x_m: 0.0, y_m: 0.0, heading_deg: 0.0}
defaults: {width_m: 3.5, mu_x: 0.8, mu_y: 0.8, speed_limit_kph: 80}
segments:
  - {type: line, length_m: 80.0}
  - {type: line, length_m: 20.0, bank_start_deg: 0.0, bank_end_deg: -10.0}
  - {type: arc, radius_m: 60.0, direction: left, angle_deg: 180.0, bank_deg: -10.0}
  - {type: line, length_m: 20.0, bank_start_deg: -10.0, bank_end_deg: 0.0}
  - {type: line, length_m: 80.0}
