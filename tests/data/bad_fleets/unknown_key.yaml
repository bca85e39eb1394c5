# line 7
# key vehicles[0].speed_kph
name: unknown_key
vehicles:
  - id: 1
    scenario: ../../../config/scenarios/too_fast_bend.yaml
    speed_kph: 80
