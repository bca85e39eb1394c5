#!/usr/bin/env bash
# The four nodes join the domain on the localhost profile, report RUNNING on the health topic
# (seen by a separate monitor process), and stop cleanly on SIGTERM or SIGINT: exit 0 within 1 s.
# A following health_monitor reports each of them ENDED, and a fifth node killed with SIGKILL
# LOST, within the lease that first runs out after the kill (the health writer's liveliness,
# 2 s, or its participant's, 3 s; config/dds/leanguard_profiles.xml) plus 1.5 s of slack for a
# loaded machine.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

lg_start follower "$LG_BIN/health_monitor" --follow --log-level warn
nodes=(plant road_map risk_estimator warning_arbiter)
expect=""
for node in "${nodes[@]}"; do
  lg_start "$node" "$LG_BIN/$node" --log-level warn
  expect="$expect${expect:+,}$node@$LG_LAST_PID"
done
lg_start killed "$LG_BIN/road_map" --log-level warn
killed_pid=$LG_LAST_PID
expect="$expect,road_map@$killed_pid"
lg_start monitor "$LG_BIN/health_monitor" --expect "$expect" --timeout 20 --log-level warn
rc=0; lg_wait monitor 30 || rc=$?
LG_CHECKS=$((LG_CHECKS + 1))
if [ "$rc" -eq 0 ]; then lg_pass "all four nodes RUNNING: $(tail -n 1 "$LG_LOG_DIR/monitor.log")"
else lg_fail "health monitor exit $rc: $(cat "$LG_LOG_DIR/monitor.log")"; fi

# The follower must know every node before the kill, or there is nothing to report LOST.
follower_knows() { grep -qE "^$1 +pid $2 +RUNNING" "$LG_LOG_DIR/follower.log"; }
deadline=$(( $(lg_now_ms) + 10000 ))
until follower_knows road_map "$killed_pid" || [ "$(lg_now_ms)" -gt "$deadline" ]; do sleep 0.05; done
kill -KILL "$killed_pid"
wait "$killed_pid" 2>/dev/null || true
unset "LG_PID[killed]"
killed_ms=$(lg_now_ms)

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

# The follower's verdicts: LOST for the killed node, ENDED for each that stopped.
gone_line() { grep -E "^$1 +pid $2 +(LOST|ENDED) " "$LG_LOG_DIR/follower.log" | head -n 1; }
deadline=$(( killed_ms + 4500 ))
until [ -n "$(gone_line road_map "$killed_pid")" ] || [ "$(lg_now_ms)" -gt "$deadline" ]; do sleep 0.05; done
waited=$(( $(lg_now_ms) - killed_ms ))
line="$(gone_line road_map "$killed_pid")"
lg_check "health_monitor: road_map@$killed_pid, killed with SIGKILL, reported LOST within 4.5 s (${waited} ms: '${line:-nothing}')" \
  bash -c "[[ '$line' == *' LOST '* ]]"
IFS=',' read -r -a expected_nodes <<< "$expect"
for item in "${expected_nodes[@]}"; do
  node="${item%@*}" pid="${item#*@}"
  [ "$pid" = "$killed_pid" ] && continue
  line="$(gone_line "$node" "$pid")"
  lg_check "health_monitor: $node@$pid, stopped by signal, reported ENDED ('${line:-nothing}')" \
    bash -c "[[ '$line' == *' ENDED '* ]]"
done
rc=0; lg_stop follower || rc=$?
lg_check "health_monitor --follow: exit 0 on SIGTERM (got $rc)" test "$rc" -eq 0
lg_finish
