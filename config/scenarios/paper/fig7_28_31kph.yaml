# Paper study (docs/model.md section 11, docs/paper_studies.md), run by launch_scripts/paper_figures.sh.
# Paper vehicle (t = 0, i_w = 0), paper rider (speed-scheduled roll controller, chest held upright
# relative to the vehicle: Mrider = 0 in the steady turn, no warning reaction). Starts 40 m before
# a left bend entered at s = 100 m (figs. 4, 5, 7-9: through a 40 m clothoid to R 60 m) (left turn: roll < 0, docs/model.md section 1).
# fig. 7 (speed change in the curve): 28 km/h held into the bend, then a small speed change
# to 31 km/h between s = 190 and 220 m (inside the bend), held to the end; mu 0.3.
name: paper_fig7_28_31kph
description: "fig. 7: 28 -> 31 km/h in the bend (clothoid into R 60 m), mu 0.3"
vehicle: ../../vehicles/paper.yaml
road: roads/clothoid_r60_mu03.yaml
rider: rider.yaml
initial: {s_m: 60.0, speed_kph: 28.0}
speed_profile:
  along: distance
  points:
    - {s_m: 0.0, speed_kph: 28.0}
    - {s_m: 190.0, speed_kph: 28.0}
    - {s_m: 220.0, speed_kph: 31.0}
duration_s: 28.0
output_rate_hz: 100.0
tolerances: {relative: 3.0e-5, absolute_scale: 1.0}
