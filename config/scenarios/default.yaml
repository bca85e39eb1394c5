# Default ride: sport tourer on the mountain pass, 60 s from the start, speeds the bends allow
# with margin (lateral acceleration <= ~4.7 m/s^2 = 0.48 g on mu 0.8): 70 km/h over bend 1
# (R 120) and bend 2 (R 80, banked), 55 km/h through bend 3 (R 60), 30 km/h for the 20 m
# hairpin (3.5 m/s^2), 50 km/h after it. Speeds change along s with the rider's accel/brake
# limits doing the rest.
name: default
description: "sport tourer, mountain pass, 60 s within grip"
vehicle: ../vehicles/sport_tourer.yaml
road: ../roads/mountain_pass.yaml
rider: ../riders/default.yaml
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
duration_s: 60.0
output_rate_hz: 200.0
# rtol 3e-5: the roll trajectory stays within 0.017 deg of a tight (1e-9) reference, a third of
# the 0.05 deg accuracy budget, at ~700x real time (bench/batch, docs/model.md appendix B, integration).
tolerances: {relative: 3.0e-5, absolute_scale: 1.0}
