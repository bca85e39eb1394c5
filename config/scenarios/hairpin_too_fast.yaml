# The demo's ride: a hazard met too fast. The sport tourer rides up the mountain pass from
# bend 3 at 55 km/h and the rider carries 50 km/h into the 20 m hairpin (signed 30 km/h,
# banked 5 deg, mu 0.8). Steady, that bend holds about sqrt(g R (mu + tan b) / (1 - mu tan b))
# = 13.7 m/s = 49 km/h for a point mass, less with tyre width and wheel spin: at 50 km/h the tyres
# saturate in the hairpin. Without assistance (batch_runner --open-loop) the ride ends in a
# loss of control; with LeanGuard's warnings the virtual rider brakes to the recommended speed.
name: hairpin_too_fast
description: "sport tourer, mountain pass, 50 km/h into the 20 m hairpin"
vehicle: ../vehicles/sport_tourer.yaml
road: ../roads/mountain_pass.yaml
rider: ../riders/default.yaml
initial: {s_m: 600.0, speed_kph: 55.0}
speed_profile:
  along: distance
  points:
    - {s_m: 0.0, speed_kph: 55.0}
    - {s_m: 780.0, speed_kph: 55.0}
    - {s_m: 850.0, speed_kph: 50.0}
duration_s: 30.0
output_rate_hz: 200.0
# rtol 3e-5 as the default ride: roll within 0.017 deg of a tight reference (docs/model.md).
tolerances: {relative: 3.0e-5, absolute_scale: 1.0}
