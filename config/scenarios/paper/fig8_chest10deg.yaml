# Paper study (docs/model.md section 11, docs/paper_studies.md), run by launch_scripts/paper_figures.sh.
# Paper vehicle (t = 0, i_w = 0), paper rider (speed-scheduled roll controller, chest held upright
# relative to the vehicle: Mrider = 0 in the steady turn, no warning reaction). Starts 40 m before
# a left bend entered at s = 100 m (figs. 4, 5, 7-9: through a 40 m clothoid to R 60 m) (left turn: roll < 0, docs/model.md section 1).
# fig. 8 (rider's chest): chest leaned 10 deg into the (left) turn, lean_deg = -10 (docs/model.md
# sign rule), ramped in between s = 65 and 90 m, before the bend; 35 km/h, mu 0.3.
name: paper_fig8_chest10deg
description: "fig. 8: chest 10 deg into the turn, 35 km/h, clothoid into R 60 m, mu 0.3"
vehicle: ../../vehicles/paper.yaml
road: roads/clothoid_r60_mu03.yaml
rider: rider.yaml
initial: {s_m: 60.0, speed_kph: 35.0}
speed_profile:
  along: distance
  points: [{s_m: 0.0, speed_kph: 35.0}]
chest_lean_profile:
  along: distance
  points:
    - {s_m: 0.0, lean_deg: 0.0}
    - {s_m: 65.0, lean_deg: 0.0}
    - {s_m: 90.0, lean_deg: -10.0}
duration_s: 23.0
output_rate_hz: 100.0
tolerances: {relative: 3.0e-5, absolute_scale: 1.0}
