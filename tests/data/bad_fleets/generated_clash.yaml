# line 9
# key generate[0].first_id
name: generated_clash
vehicles:
  - id: 12
    scenario: ../../../config/scenarios/too_fast_bend.yaml
generate:
  - count: 5
    first_id: 10
    scenario: ../../../config/scenarios/default.yaml
