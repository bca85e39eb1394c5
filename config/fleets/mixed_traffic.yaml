# Eight vehicles on four roads at once: two rides that meet a bend too fast, two on OpenDRIVE
# networks, and four generated on the mountain pass, alternating scooter and sport tourer and
# the three rider profiles, 40 m apart, from 90 % to 110 % of the scenario's speeds.
# Run it: launch_scripts/run_scenario.sh --fleet config/fleets/mixed_traffic.yaml
#         launch_scripts/run_batch.sh --fleet config/fleets/mixed_traffic.yaml --out out/fleet
name: mixed_traffic
description: a small mixed fleet, every vehicle with its own ride
output_rate_hz: 50.0
vehicles:
  - id: 1
    scenario: ../scenarios/too_fast_bend.yaml
    rider: ../riders/average.yaml
  - id: 2
    scenario: ../scenarios/too_fast_bend.yaml
    vehicle: ../vehicles/scooter.yaml
    rider: ../riders/late.yaml
    initial: {s_m: 20.0, speed_kph: 70.0}
  - id: 3
    scenario: ../scenarios/networks/consecutive_roads.yaml
  - id: 4
    scenario: ../scenarios/networks/straight_opposite.yaml
    rider: ../riders/attentive.yaml
generate:
  - count: 4
    first_id: 101
    scenario: ../scenarios/default.yaml
    duration_s: 20.0
    vehicle_files: [../vehicles/scooter.yaml, ../vehicles/sport_tourer.yaml]
    rider_files: [../riders/attentive.yaml, ../riders/average.yaml, ../riders/late.yaml]
    spacing_m: 40.0
    speed_scale: {first: 0.9, last: 1.1}
