# warning_arbiter node parameters (components/arbiter/arbiter_config.hpp, docs/arbiter.md).
health_period_s: 0.5
# Warning thresholds and hysteresis times, relative to this file's folder.
risk_thresholds_file: ../risk.yaml
# Every vehicle's warning is repeated (heartbeat: true) at least this often; must stay below
# the "warning" QoS profile's 0.5 s deadline.
heartbeat_period_s: 0.1
# Input supervision: a vehicle's warning turns UNAVAILABLE when its newest RiskAssessment is
# older than risk_deadline_s (reason risk_missing), or when assessments keep coming but their
# source_seq has not advanced for state_deadline_s (reason state_missing). Realtime mode: on
# CLOCK_MONOTONIC; lockstep mode: on simulation time.
risk_deadline_s: 0.1
state_deadline_s: 0.2
