# plant node parameters (harness/plant/plant_config.hpp, docs/plant.md).
health_period_s: 0.5
# The ride to simulate, relative to this file's folder (--scenario overrides it).
scenario_file: ../scenarios/default.yaml
# The simulated vehicle's id (--vehicle-id, repeatable, for several).
vehicle_id: 1
# Lockstep: the longest wait for the arbiter's RiderWarning of each published state; on
# timeout the plant names the state and exits 1.
lockstep_timeout_s: 5.0
# Before step 0: the longest wait for VehicleState readers (state_readers of them) and, in
# lockstep mode, for the RiderWarning writer.
start_timeout_s: 20.0
state_readers: 1
# Realtime mode: SCHED_FIFO priority of the process (0: normal scheduling) and mlockall;
# both reported, not fatal, when the system does not permit them.
rt_priority: 0
lock_memory: false
