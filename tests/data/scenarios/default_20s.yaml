# The default ride (config/scenarios/default.yaml), its first 20 s: the realtime end-to-end test
# (tests/integration/scenario_e2e.sh) runs it in 20 s of wall clock instead of 60.
name: default_20s
description: "sport tourer, mountain pass, first 20 s of the default ride"
vehicle: ../../../config/vehicles/sport_tourer.yaml
road: ../../../config/roads/mountain_pass.yaml
rider: ../../../config/riders/default.yaml
initial: {s_m: 5.0, speed_kph: 60.0}
speed_profile:
  along: distance
  points:
    - {s_m: 0.0, speed_kph: 60.0}
    - {s_m: 150.0, speed_kph: 70.0}
    - {s_m: 600.0, speed_kph: 70.0}
    - {s_m: 650.0, speed_kph: 55.0}
    - {s_m: 780.0, speed_kph: 55.0}
    - {s_m: 850.0, speed_kph: 30.0}
    - {s_m: 960.0, speed_kph: 30.0}
    - {s_m: 1010.0, speed_kph: 50.0}
duration_s: 20.0
output_rate_hz: 200.0
tolerances: {relative: 3.0e-5, absolute_scale: 1.0}
