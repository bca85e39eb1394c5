# tests/integration/plant_override.sh: the paper vehicle (no crown radius, no wheel spin: the
# chest-lean balance has a closed form) at a constant 20 m/s on a straight, upright rider.
# An external rider overrides the longitudinal and chest channels for a while (see the script).
name: plant_override
vehicle: ../../../config/vehicles/paper.yaml
road: straight.yaml
rider: ../../../config/riders/default.yaml
initial: {s_m: 5.0, speed_mps: 20.0}
speed_profile:
  along: time
  points: [{t_s: 0.0, speed_mps: 20.0}]
duration_s: 16.0
output_rate_hz: 200.0
tolerances: {relative: 3.0e-5, absolute_scale: 1.0}
