#!/usr/bin/env bash
# node_restart: kill -9 of each node in turn, then a new process of it, on the real processes in
# realtime. The plant rides the steady circle with road_map, risk_estimator and warning_arbiter;
# a display (warning_watch) prints what it receives for vehicle 1, with its CLOCK_REALTIME
# beside the script's `date +%s%N`. For road_map, risk_estimator and warning_arbiter in turn:
#   - SIGKILL: the display is told UNAVAILABLE (road_map or risk_estimator gone: no assessment,
#     the arbiter's risk deadline) or, the arbiter gone, its own warning deadline tells it that
#     nothing comes, within 3 of that deadline from the kill;
#   - a new process of the node 0.5 s later: an available warning again within 1 s of its
#     start;
#   - every other process is still running, and, at the end, each stops on SIGTERM with exit 0;
#   - road_map killed once more and not restarted: the arbiter's health (health_monitor
#     --follow) turns DEGRADED, naming it LOST, within 4.5 s.
#   - at the end, nothing of the domain is left in /dev/shm (Fast DDS's segments and ports).
# The deadlines are the shipped ones: the arbiter's risk_deadline_s (0.1 s,
# config/nodes/warning_arbiter.yaml) and the warning topic's QoS deadline (0.5 s,
# config/dds/leanguard_profiles.xml).
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
# Every process on the default profile (UDP on 127.0.0.1): on shared memory a killed process
# holds up the discovery of its successor (config/dds/leanguard_profiles.xml).
lg_require_executables "$LG_BIN/road_map" "$LG_BIN/risk_estimator" "$LG_BIN/warning_arbiter" \
  "$LG_BIN/plant" "$LG_BIN/health_monitor" "$LG_BIN/scenario_info" "$LG_BIN/warning_watch"

risk_deadline_ms=100
shm_before="$(lg_shm_files "$LEANGUARD_DOMAIN")"   # what earlier runs may have left
warning_deadline_ms=500
work="$LG_LOG_DIR/work"
mkdir -p "$work"
scenario="$work/steady_circle_long.yaml"
lg_long_circle "$scenario"
declare -A info=()
info_text="$("$LG_BIN/scenario_info" "$scenario" --field vehicle_file --field road_file)" || {
  lg_fail "scenario_info read $scenario"
  lg_finish
}
while IFS='=' read -r key value; do info[$key]="$value"; done <<< "$info_text"
common=(--mode realtime --log-level info)
watch_log="$LG_LOG_DIR/watch.log"
kUnavailable=4  # WARNING_UNAVAILABLE

declare -A args=(
  [road_map]="--road ${info[road_file]}"
  [risk_estimator]="--vehicle ${info[vehicle_file]}"
  [warning_arbiter]=""
)
start_node() {  # start_node NODE NAME
  # shellcheck disable=SC2086
  lg_start "$2" "$LG_BIN/$1" "${common[@]}" ${args[$1]}
}
lg_start_nodes "${info[road_file]}" "${info[vehicle_file]}" "${common[@]}"
lg_start watch "$LG_BIN/warning_watch" "${common[@]}" --vehicle 1
lg_start follower "$LG_BIN/health_monitor" --follow --log-level warn
lg_await_running "$LG_EXPECT"
# VehicleState readers: road_map, risk_estimator and the display.
lg_start plant "$LG_BIN/plant" "${common[@]}" --scenario "$scenario" --state-readers 3

lg_check "warnings reach the display" wait_for_line '^warning ' "$watch_log" 20
lg_pause 1.0

# first_after KIND FROM_NS: the CLOCK_REALTIME of the display's first line after FROM_NS that
# tells the rider nothing is known (KIND unavailable: an UNAVAILABLE warning or a missed
# deadline) or that the warnings are back (KIND available); empty if none.
first_after() {
  awk -v kind="$1" -v from="$2" -v unavailable="$kUnavailable" '
    $1 == "warning" && $9 > from {
      if (kind == "available" && $3 != unavailable) { print $9; exit }
      if (kind == "unavailable" && $3 == unavailable) { print $9; exit }
    }
    $1 == "silence" && $4 > from && kind == "unavailable" { print $4; exit }' "$watch_log"
}
ms_between() { echo $(( ($2 - $1) / 1000000 )); }

for node in road_map risk_estimator warning_arbiter; do
  deadline_ms=$risk_deadline_ms
  [ "$node" = warning_arbiter ] && deadline_ms=$warning_deadline_ms
  lg_check "$node: running before the kill" lg_running "$node"
  kill_ns=$(date +%s%N)
  kill -KILL "${LG_PID[$node]}"
  wait "${LG_PID[$node]}" 2> /dev/null
  unset "LG_PID[$node]"
  lg_pause 0.5
  restart_ns=$(date +%s%N)
  start_node "$node" "$node"
  lg_pause 2.0

  lost_ns=$(first_after unavailable "$kill_ns")
  back_ns=$(first_after available "$restart_ns")
  lost_ms=$([ -n "$lost_ns" ] && ms_between "$kill_ns" "$lost_ns" || echo none)
  back_ms=$([ -n "$back_ns" ] && ms_between "$restart_ns" "$back_ns" || echo none)
  echo "    $node: the display knew of it $lost_ms ms after the kill; available again $back_ms ms after the restart"
  lg_check "$node: the display is told nothing is known within 3 deadlines of the kill ($lost_ms ms <= $((3 * deadline_ms)))" \
    test -n "$lost_ns" -a "${lost_ms/none/99999}" -le $((3 * deadline_ms))
  lg_check "$node: warnings available again within 1 s of the restart ($back_ms ms)" \
    test -n "$back_ns" -a "${back_ms/none/99999}" -le 1000
  for other in road_map risk_estimator warning_arbiter plant watch follower; do
    [ "$other" = "$node" ] && continue
    lg_check "$node: $other still running" lg_running "$other"
  done
done

# The arbiter's supervision: road_map killed once more, not restarted this time. Its health
# writer's liveliness runs out (2 s, or the participant's lease, 3 s), and the arbiter's own
# health turns DEGRADED naming it, within 4.5 s of the kill (1.5 s of slack for a loaded
# machine); earlier, each restart came before the lease, so a new road_map was serving.
arbiter_pid="${LG_PID[warning_arbiter]}"
lost_pid="${LG_PID[road_map]}"
kill -KILL "$lost_pid"
wait "$lost_pid" 2> /dev/null
unset "LG_PID[road_map]"
lg_now_us
kill_us=$LG_NOW_US
named=0
wait_for_line "^warning_arbiter +pid $arbiter_pid +DEGRADED .*road_map \\(pid $lost_pid\\) LOST" \
  "$LG_LOG_DIR/follower.log" 5 && named=1
lg_now_us
named_ms=$(( (LG_NOW_US - kill_us) / 1000 ))
lg_check "warning_arbiter's health names road_map@$lost_pid LOST within 4.5 s of its kill ($named_ms ms)" \
  test "$named" = 1 -a "$named_ms" -le 4500

for name in follower watch warning_arbiter risk_estimator plant; do
  rc=0; lg_stop "$name" || rc=$?
  lg_check "$name: exit 0 on SIGTERM (got $rc)" test "$rc" -eq 0
done
left="$(comm -13 <(echo "$shm_before" | sort) <(lg_shm_files "$LEANGUARD_DOMAIN" | sort) | grep -c . || true)"
lg_check "no shared-memory file of the domain left ($left new)" test "$left" -eq 0
lg_finish
