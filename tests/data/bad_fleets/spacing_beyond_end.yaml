# line 10
# key generate[0].spacing_m
name: spacing_beyond_end
output_rate_hz: 20
generate:
  - count: 50
    first_id: 1
    scenario: ../../../config/scenarios/too_fast_bend.yaml
    duration_s: 5.0
    spacing_m: 100.0
