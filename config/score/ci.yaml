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
# Floors: what the product must keep meeting once the hazard-anchored advice and the reacting
# rider are in (docs/score.md "Targets and figures"). Each sits below the issue's target by a
# margin for a 90-ride suite, where one distinct road-vehicle-speed case is 3 rides (one per
# rider profile) and so 3-10 % of a figure; the sanity floors keep the suite from passing
# vacuously (a generator change that made every ride safe, or every ride fail to run).
floors:
  - {metric: failed_rides, max: 0, why: "every ride runs"}
  - {metric: dangerous_rides, min: 20, why: "the suite keeps testing dangerous rides (about 60 now)"}
  - {metric: safe_rides, min: 10, why: "and safe ones (about 24 now)"}
  # This deterministic suite meets every target (STRONG lead 1, saved 1 / 1, no false alarm,
  # no LOW on calm rides, at most 2 level changes per hazard, no brake-release cycle). The
  # floors keep that: a target met is a floor at the target, less one distinct case where the
  # figure is a fraction.
  - {metric: strong_lead_met_fraction, min: 0.9,
     why: "target 1.0 (STRONG >= 2.5 s before every late loss of control); one distinct case (3 of 60) short"}
  - {metric: saved_fraction_savable_average, min: 0.9, why: "target 0.95; met at 1"}
  - {metric: saved_fraction_savable_late, min: 0.8, why: "target 0.80; met at 1"}
  - {metric: safe_false_alarm_rate, max: 0.0, why: "target 0, met: no MEDIUM or STRONG on a safe ride"}
  - {metric: safe_low_rate_055, max: 0.05, why: "target 0.05; met at 0"}
  - {metric: max_changes_per_hazard, max: 2, why: "target 2, met: a warning on and off per hazard"}
  - {metric: rides_with_brake_release_cycles, max: 0, why: "target: no cycle; met"}
  - {metric: recommended_above_limit_rides, max: 0, why: "a speed above the limit is a bug, not a tolerance: no slack"}
