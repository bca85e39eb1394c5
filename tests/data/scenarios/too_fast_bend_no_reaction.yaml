# config/scenarios/too_fast_bend.yaml with a rider who ignores the warnings (warning_reaction
# disabled), so that the ride reaches its loss of grip with the warnings in the loop: the
# reference for tests/integration/scenario_warnings.sh (STRONG at least 2 s before the event).
name: too_fast_bend_no_reaction
description: "90 km/h into a 60 m bend on mu 0.8, the rider ignores warnings"
vehicle: ../../../config/vehicles/sport_tourer.yaml
road: ../../../config/roads/straight_circle_r60.yaml
rider: rider_no_reaction.yaml
initial: {s_m: 0.0, speed_kph: 90.0}
speed_profile:
  along: distance
  points: [{s_m: 0.0, speed_kph: 90.0}]
duration_s: 12.0
output_rate_hz: 200.0
