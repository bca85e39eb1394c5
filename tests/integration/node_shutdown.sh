#!/usr/bin/env bash
# The four nodes join the domain on the localhost profile, report RUNNING on the health topic
# (seen by a separate monitor process), and stop cleanly on SIGTERM or SIGINT: exit 0 within 1 s.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

nodes=(plant road_map risk_estimator warning_arbiter)
expect=""
for node in "${nodes[@]}"; do
  lg_start "$node" "$LG_BIN/$node" --log-level warn
  expect="$expect${expect:+,}$node@$LG_LAST_PID"
done
lg_start monitor "$LG_BIN/health_monitor" --expect "$expect" --timeout 20 --log-level warn
rc=0; lg_wait monitor 30 || rc=$?
LG_CHECKS=$((LG_CHECKS + 1))
if [ "$rc" -eq 0 ]; then lg_pass "all four nodes RUNNING: $(tail -n 1 "$LG_LOG_DIR/monitor.log")"
else lg_fail "health monitor exit $rc: $(cat "$LG_LOG_DIR/monitor.log")"; fi

signal_for() { [ "$1" = road_map ] && echo INT || echo TERM; }
for node in "${nodes[@]}"; do
  LG_CHECKS=$((LG_CHECKS + 1))
  if ! lg_running "$node"; then lg_fail "$node died before the signal: $(lg_log "$node")"; continue; fi
  pid="${LG_PID[$node]}"
  start=$(lg_now_ms)
  kill -"$(signal_for "$node")" "$pid"
  while kill -0 "$pid" 2>/dev/null && [ $(( $(lg_now_ms) - start )) -lt 3000 ]; do sleep 0.005; done
  took=$(( $(lg_now_ms) - start ))
  rc=0; lg_stop "$node" || rc=$?
  if [ "$rc" -eq 0 ] && [ "$took" -le 1000 ]; then
    lg_pass "$node: SIG$(signal_for "$node") -> exit 0 in $took ms"
  else
    lg_fail "$node: SIG$(signal_for "$node") -> exit $rc in $took ms: $(lg_log "$node")"
  fi
done
lg_finish
