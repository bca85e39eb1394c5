# line 9
# key generate[0].speed_scale
name: speed_scale_stalls
generate:
  - count: 2
    first_id: 1
    scenario: ../../../config/scenarios/too_fast_bend.yaml
    initial: {s_m: 0.0, speed_mps: 5.0}
    speed_scale: {first: 1.0, last: 0.1}
