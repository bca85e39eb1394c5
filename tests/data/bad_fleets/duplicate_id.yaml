# line 9
# key vehicles[2].id
name: duplicate_id
vehicles:
  - id: 1
    scenario: ../../../config/scenarios/too_fast_bend.yaml
  - id: 2
    scenario: ../../../config/scenarios/too_fast_bend.yaml
  - id: 1
    scenario: ../../../config/scenarios/default.yaml
