# line 8
# key vehicles[1].scenario
name: rates_differ
vehicles:
  - id: 1
    scenario: ../../../config/scenarios/too_fast_bend.yaml
  - id: 2
    scenario: rate_100hz.yaml
