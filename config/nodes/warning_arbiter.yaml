# warning_arbiter node parameters (components/arbiter/arbiter_config.hpp, docs/arbiter.md).
health_period_s: 0.5
# Warning thresholds and hysteresis times, relative to this file's folder.
risk_thresholds_file: ../risk.yaml
# Every vehicle's warning is repeated (heartbeat: true) at least this often; must stay below
# the "warning" QoS profile's 0.5 s deadline.
heartbeat_period_s: 0.1
# Input supervision: a vehicle's warning turns UNAVAILABLE when its newest RiskAssessment is
# older than risk_deadline_s (reason risk_missing), or when assessments keep coming but none of
# them was fresh (a newer seq of its writer incarnation, docs/system.md "Freshness") for
# state_deadline_s (reason state_missing). Realtime mode: on
# CLOCK_MONOTONIC; lockstep mode: on simulation time.
risk_deadline_s: 0.1
state_deadline_s: 0.2
# Process supervision (docs/arbiter.md): the health topic's components upstream of the warnings.
# One of them LOST (its health writer's liveliness gone without a STOPPING word: killed, hung,
# cut off) with no other process of its name serving makes this node DEGRADED, naming it, until
# one of that name is heard again. The plant stands for the vehicle's VehicleState source.
supervised_components: [plant, road_map, risk_estimator]
# The vehicle table (docs/system.md, "Vehicle tables"), here at its defaults: at most
# max_vehicles followed, [1, 1024] (the QoS profiles' max_instances); a newcomer to a full table
# takes the least recently used vehicle's place (that one is told UNAVAILABLE). A vehicle
# nothing came for within vehicle_idle_expiry_s (0, 3600] is forgotten: no more heartbeats for
# it (UNAVAILABLE since risk_deadline_s by then).
# max_vehicles: 1024
# vehicle_idle_expiry_s: 5.0
