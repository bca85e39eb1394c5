# Too fast into a bend: sport tourer at 90 km/h on straight_circle_r60 (mu 0.8). The 60 m bend
# needs u^2 / R = 10.4 m/s^2 = 1.06 g of lateral adhesion against 0.8 available: the tyres
# saturate and the run ends with a loss-of-control event (slide or lowside), the reference case
# for the warning tests. Without warnings the rider does not brake.
name: too_fast_bend
description: "90 km/h into a 60 m bend on mu 0.8"
vehicle: ../vehicles/sport_tourer.yaml
road: ../roads/straight_circle_r60.yaml
rider: ../riders/default.yaml
initial: {s_m: 0.0, speed_kph: 90.0}
speed_profile:
  along: distance
  points: [{s_m: 0.0, speed_kph: 90.0}]
duration_s: 12.0
output_rate_hz: 200.0
