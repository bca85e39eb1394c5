# Two hundred vehicles on the mountain pass at 20 Hz (a fleet simulation's rate), 5 m apart,
# alternating the three vehicles and the three rider profiles, from 80 % to 110 % of the
# default scenario's speeds. The size bench/fleet measures; the product runs it on one plant.
# Run it: launch_scripts/run_scenario.sh --fleet config/fleets/mountain_pass_200.yaml --mode realtime
name: mountain_pass_200
description: 200 generated vehicles on one road
output_rate_hz: 20.0
generate:
  - count: 200
    first_id: 1
    scenario: ../scenarios/default.yaml
    duration_s: 30.0
    vehicle_files: [../vehicles/sport_tourer.yaml, ../vehicles/scooter.yaml, ../vehicles/paper.yaml]
    rider_files: [../riders/average.yaml, ../riders/attentive.yaml, ../riders/late.yaml, ../riders/average.yaml]
    spacing_m: 5.0
    speed_scale: {first: 0.8, last: 1.1}
