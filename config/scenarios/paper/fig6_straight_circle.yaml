# Paper study (docs/model.md section 11, docs/paper_studies.md), run by launch_scripts/paper_figures.sh.
# Paper vehicle (t = 0, i_w = 0), paper rider (speed-scheduled roll controller, chest held upright
# relative to the vehicle: Mrider = 0 in the steady turn, no warning reaction). Starts 40 m before
# a left bend entered at s = 100 m (figs. 4, 5, 7-9: through a 40 m clothoid to R 60 m) (left turn: roll < 0, docs/model.md section 1).
# fig. 6 (curvature profile): straight then circle of R 60 m, 30 km/h, mu 0.4.
name: paper_fig6_straight_circle
description: "fig. 6: straight-circle R 60 m, 30 km/h, mu 0.4"
vehicle: ../../vehicles/paper.yaml
road: roads/r60_mu04.yaml
rider: rider.yaml
initial: {s_m: 60.0, speed_kph: 30.0}
speed_profile:
  along: distance
  points: [{s_m: 0.0, speed_kph: 30.0}]
duration_s: 27.0
output_rate_hz: 100.0
tolerances: {relative: 3.0e-5, absolute_scale: 1.0}
