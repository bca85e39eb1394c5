#!/usr/bin/env bash
# warning_arbiter node, real processes: arbiter_driver publishes RiskAssessments for two
# vehicles. Lockstep: every assessment seq gets its decision, bit for bit the arbiter library's
# on the same inputs, every level shows, invalid samples are dropped and counted. Realtime:
# heartbeats faster than the 0.5 s warning deadline; a vehicle whose assessments stop turns
# UNAVAILABLE within 3 deadlines while the other stays available; stalled states too; both
# recover. Then bad configs: exit 2 with file:line:col: key, before any participant exists.
# Processes are started and stopped by PID only.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

ARBITER="$LG_BIN/warning_arbiter"
DRIVER="$LG_BIN/arbiter_driver"
lg_require_executables "$ARBITER" "$DRIVER"
WORK="$LG_LOG_DIR/work"
mkdir -p "$WORK"
THRESHOLDS="$LG_REPO/config/risk.yaml"

# drive NAME MODE NODE_ARGS DRIVER_ARGS: one node, one driver run; both must exit 0.
drive() {
  local name="$1" mode="$2" node_args="$3" driver_args="$4"
  # shellcheck disable=SC2086
  lg_start "$name.node" "$ARBITER" --mode "$mode" $node_args
  local driver_rc=0
  # shellcheck disable=SC2086
  "$DRIVER" --mode "$mode" --phase "$mode" $driver_args > "$LG_LOG_DIR/$name.driver.log" 2>&1 || driver_rc=$?
  sed 's/^/    /' "$LG_LOG_DIR/$name.driver.log" | grep -v '\[info\]'
  lg_check "$name: driver checks pass (exit $driver_rc)" test "$driver_rc" -eq 0
  lg_check "$name: driver saw 0 failures" grep -q "arbiter_driver: 0 failures" \
    "$LG_LOG_DIR/$name.driver.log"
  local node_rc=0
  lg_stop "$name.node" || node_rc=$?
  lg_check "$name: warning_arbiter stops on SIGTERM with exit 0 (got $node_rc, ${LG_STOP_MS[$name.node]} ms)" \
    test "$node_rc" -eq 0
  if [ "$node_rc" -ne 0 ] || [ "$driver_rc" -ne 0 ]; then sed 's/^/    node: /' "$LG_LOG_DIR/$name.node.log"; fi
}

# 1. Lockstep with the shipped config given explicitly, then with no --config at all (the
# shipped default applies).
drive lockstep lockstep "--config $LG_REPO/config/nodes/warning_arbiter.yaml" \
  "--thresholds $THRESHOLDS --vehicles 2 --steps 1500"
drive lockstep_default lockstep "" "--thresholds $THRESHOLDS --vehicles 2 --steps 1000"

# 2. Realtime supervision and heartbeats, shipped deadlines (risk 0.1 s, state 0.2 s).
drive realtime realtime "" "--thresholds $THRESHOLDS --risk-deadline 0.1 --state-deadline 0.2"

# 3. Bad configs: exit 2, one located message, nothing started.
# bad NAME EXPECTED_MESSAGE_REGEX ARGS...
bad() {
  local name="$1" pattern="$2"
  shift 2
  local rc=0
  "$ARBITER" "$@" > "$LG_LOG_DIR/bad_$name.log" 2>&1 || rc=$?
  lg_check "bad $name: exit 2 (got $rc)" test "$rc" -eq 2
  lg_check "bad $name: message matches '$pattern'" grep -Eq "$pattern" "$LG_LOG_DIR/bad_$name.log"
  lg_check "bad $name: no participant was created" bash -c "! grep -q 'joined domain' '$LG_LOG_DIR/bad_$name.log'"
  sed 's/^/    /' "$LG_LOG_DIR/bad_$name.log"
}
printf 'risk_thresholds_file: %s\nheartbeat_period_s: 0.1\nheartbeat_perod_s: 0.1\n' "$THRESHOLDS" > "$WORK/typo.yaml"
bad typo "$WORK/typo.yaml:3:1: heartbeat_perod_s: unknown key" --config "$WORK/typo.yaml"
printf 'heartbeat_period_s: 0.6\n' > "$WORK/slow_heartbeat.yaml"
bad slow_heartbeat "$WORK/slow_heartbeat.yaml:1:[0-9]+: heartbeat_period_s: " --config "$WORK/slow_heartbeat.yaml"
printf 'risk_thresholds_file: no_such_risk.yaml\n' > "$WORK/missing.yaml"
bad missing_thresholds "$WORK/missing.yaml:1:[0-9]+: risk_thresholds_file: .*no such file" --config "$WORK/missing.yaml"
sed 's/^  utilization: 0.90/  utilization: 0.70/' "$THRESHOLDS" > "$WORK/non_monotonic_risk.yaml"
printf 'risk_thresholds_file: non_monotonic_risk.yaml\n' > "$WORK/non_monotonic.yaml"
bad non_monotonic "$WORK/non_monotonic_risk.yaml:[0-9]+:[0-9]+: strong.utilization: must be above medium.utilization" \
  --config "$WORK/non_monotonic.yaml"
sed 's/^hold_s: 1.0/hold_s: -1.0/' "$THRESHOLDS" > "$WORK/negative_risk.yaml"
printf 'risk_thresholds_file: negative_risk.yaml\n' > "$WORK/negative.yaml"
bad negative_hold "$WORK/negative_risk.yaml:[0-9]+:[0-9]+: hold_s: " --config "$WORK/negative.yaml"
printf 'risk_deadline_s: -0.1\n' > "$WORK/deadline.yaml"
bad negative_deadline "$WORK/deadline.yaml:1:[0-9]+: risk_deadline_s: " --config "$WORK/deadline.yaml"

lg_finish
