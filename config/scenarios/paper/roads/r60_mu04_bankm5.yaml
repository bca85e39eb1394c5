# Paper study fig. 9 (docs/paper_studies.md): R 60 m left bend at mu 0.4 banked -5 deg,
# favourable (left side low); MODEL.md sign rule: bank < 0 helps a left turn. Bank ramped linearly over the last
# 20 m of the approach and the first 20 m of the exit, as config/roads/straight_circle_r60_bank*.yaml.
name: r60_mu04_bankm5
description: "straight_circle_r60 at mu 0.4, bend banked -5 deg"
start: {x_m: 0.0, y_m: 0.0, heading_deg: 0.0}
defaults: {width_m: 3.5, mu_x: 0.4, mu_y: 0.4, speed_limit_kph: 80}
segments:
  - {type: line, length_m: 80.0}
  - {type: line, length_m: 20.0, bank_start_deg: 0.0, bank_end_deg: -5.0}
  - {type: arc, radius_m: 60.0, direction: left, angle_deg: 180.0, bank_deg: -5.0}
  - {type: line, length_m: 20.0, bank_start_deg: -5.0, bank_end_deg: 0.0}
  - {type: line, length_m: 80.0}
