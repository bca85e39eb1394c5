# The reduced suite CI runs (tests/integration/score_ci.sh, label integration): one road of the
# families where the assistance matters most, two vehicles, three speed ratios, the three rider
# profiles. Its floors are conservative versions of the issue's targets (docs/score.md): each
# says how far below the target it sits and why.
name: ci
description: "reduced suite: bends, clothoid entry, hairpin, wet patches"
seed: 4242
vehicles:
  - {name: sport_tourer, file: ../vehicles/sport_tourer.yaml}
  - {name: scooter, file: ../vehicles/scooter.yaml}
riders:
  - {name: attentive, file: ../riders/attentive.yaml, fallback_file: ../riders/default.yaml}
  - {name: average, file: ../riders/average.yaml, fallback_file: ../riders/default.yaml}
  - {name: late, file: ../riders/late.yaml, fallback_file: ../riders/default.yaml}
speed_ratios: [0.7, 1.0, 1.3]
ride:
  approach_time_s: 8.0
  exit_time_s: 3.0
  max_duration_s: 30.0
savability:
  min_loss_time_s: 4.0
  reaction_time_s: 1.0
  deceleration_mps2: 5.0
families:
  - {type: constant_bend, radius_m: [40, 120], angle_deg: [60, 90]}
  - {type: clothoid_entry, radius_m: [40, 120], angle_deg: [60, 90], clothoid_length_m: [30, 50]}
  - {type: decreasing_radius, radius_m: [30, 80], angle_deg: [45, 75], entry_radius_ratio: [2, 2.5], clothoid_length_m: [25, 40]}
  - {type: hairpin, radius_m: [15, 22], angle_deg: [140, 160], clothoid_length_m: [15, 25]}
  - {type: mapped_wet_patch, radius_m: [50, 120], angle_deg: [90, 120], patch_mu: [0.35, 0.45], patch_length_m: [20, 30]}
