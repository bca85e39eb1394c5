# Paper study fig. 9 (docs/paper_studies.md): clothoid_r60_mu04 (40 m clothoids, R 60 m, mu 0.4)
# with the bend banked -10 deg, favourable (left side low); docs/model.md section 1 sign rule: bank < 0 helps a left turn.
# As in road design, the bank is run up along the entry clothoid (s 100-140 m) and back down
# along the exit clothoid, linearly.
name: clothoid_r60_mu04_bankm10
description: "clothoid_r60_mu04, bend banked -10 deg"
start: {x_m: 0.0, y_m: 0.0, heading_deg: 0.0}
defaults: {width_m: 3.5, mu_x: 0.4, mu_y: 0.4, speed_limit_kph: 80}
segments:
  - {type: line, length_m: 100.0}
  - {type: clothoid, length_m: 40.0, radius_end_m: 60.0, direction: left, bank_start_deg: 0.0, bank_end_deg: -10.0}
  - {type: arc, radius_m: 60.0, direction: left, angle_deg: 141.80282, bank_deg: -10.0}
  - {type: clothoid, length_m: 40.0, curvature_end_1pm: 0.0, bank_start_deg: -10.0, bank_end_deg: 0.0}
  - {type: line, length_m: 100.0}
