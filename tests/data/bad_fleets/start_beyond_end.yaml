# line 7
# key vehicles[0].initial.s_m
name: start_beyond_end
vehicles:
  - id: 1
    scenario: ../../../config/scenarios/too_fast_bend.yaml
    initial: {s_m: 100000.0, speed_kph: 50.0}
