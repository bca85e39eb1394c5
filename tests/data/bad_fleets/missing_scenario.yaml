# line 6
# key vehicles[0].scenario
name: missing_scenario
vehicles:
  - id: 1
    scenario: ../../../config/scenarios/no_such_scenario.yaml
