# The full effectiveness suite (docs/score.md): every road family of the score, each road
# variant crossed with the three vehicles, seven speed ratios and the three rider profiles.
# launch_scripts/score.sh runs it by default; its figures are in docs/score.md.
name: full
description: "bends 15-300 m, clothoid entries, tightening bends, S-bends, hairpins, banked and adverse-banked bends, mapped and unmapped wet patches"
seed: 20261217
vehicles:
  - {name: sport_tourer, file: ../vehicles/sport_tourer.yaml}
  - {name: scooter, file: ../vehicles/scooter.yaml}
  - {name: paper, file: ../vehicles/paper.yaml}
# The reaction profiles (docs/rider.md). fallback_file stands in while a profile file is not
# in the tree yet; the summary then says so.
riders:
  - {name: attentive, file: ../riders/attentive.yaml, fallback_file: ../riders/default.yaml}
  - {name: average, file: ../riders/average.yaml, fallback_file: ../riders/default.yaml}
  - {name: late, file: ../riders/late.yaml, fallback_file: ../riders/default.yaml}
# Speed / limiting speed (the steady speed at which the tightest point's utilization is 1 on
# the map's adhesion). Below 1 the rides are mostly safe, above 1 mostly dangerous.
speed_ratios: [0.6, 0.8, 0.9, 1.0, 1.1, 1.2, 1.4]
ride:
  approach_time_s: 8.0   # the hazard is 8 s ahead at the start: room for every warning level
  min_approach_m: 60.0
  exit_time_s: 4.0
  max_duration_s: 40.0
  output_rate_hz: 200.0  # the shipped scenarios' rate
  max_speed_kph: 200.0   # beyond the rider model's validated range (60 m/s) with a margin
  min_speed_kph: 15.0
savability:
  min_loss_time_s: 4.0      # the issue's bound for "a loss of control a warning can prevent"
  reaction_time_s: 1.0      # STRONG's reaction time (docs/arbiter.md)
  deceleration_mps2: 5.0    # and its firm deceleration
families:
  - {type: constant_bend, roads: 2, radius_m: [15, 300], angle_deg: [60, 150]}
  - {type: clothoid_entry, radius_m: [30, 200], angle_deg: [45, 120], clothoid_length_m: [25, 60]}
  - {type: decreasing_radius, radius_m: [25, 120], angle_deg: [45, 90], entry_radius_ratio: [1.8, 3.0],
     clothoid_length_m: [25, 50]}
  - {type: s_bend, radius_m: [30, 150], angle_deg: [30, 60], clothoid_length_m: [25, 45]}
  - {type: hairpin, radius_m: [12, 25], angle_deg: [130, 160], clothoid_length_m: [15, 30]}
  - {type: banked_bend, radius_m: [30, 150], angle_deg: [60, 120], bank_deg: [4, 10],
     clothoid_length_m: [25, 50]}
  - {type: adverse_banked_bend, radius_m: [30, 150], angle_deg: [60, 120], bank_deg: [3, 8],
     clothoid_length_m: [25, 50]}
  - {type: mapped_wet_patch, radius_m: [40, 150], angle_deg: [90, 150], patch_mu: [0.3, 0.5],
     patch_length_m: [15, 40], clothoid_length_m: [25, 50]}
  - {type: unmapped_wet_patch, radius_m: [40, 150], angle_deg: [90, 150], patch_mu: [0.3, 0.5],
     patch_length_m: [15, 40], clothoid_length_m: [25, 50]}
  # Listed so that the summary says why they are not generated.
  - {type: crest}
  - {type: grade}
