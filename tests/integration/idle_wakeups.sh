#!/usr/bin/env bash
# idle_wakeups: no node polls. Each node's main thread runs its event loop, and realtime data is
# handled in Fast DDS's receive threads, so the main thread wakes only when the node's own work
# is due (a heartbeat, a supervision deadline, an idle expiry, a flush of recorded rows). Its
# wake-ups are counted from the kernel's own account of the thread (voluntary context switches
# in /proc/PID/task/PID/status), over windows the test times:
#   - idle (road_map, risk_estimator, warning_arbiter, recorder running, no vehicle): at most 2
#     wake-ups in 3 s for road_map, risk_estimator and warning_arbiter (a poll at the 100 ms or
#     25 ms the loops used would be 30 to 120). The recorder is never idle, recording every
#     process's 2 Hz health: at most one flush per 100 ms, plus 2;
#   - during a ride: road_map and risk_estimator at most 2 in 2 s (their next due instant is a
#     vehicle's idle expiry, 5 s away while states come); warning_arbiter at most one per
#     heartbeat period and one per risk deadline (config/nodes/warning_arbiter.yaml), with a
#     quarter more and 5 for a node lock it found taken (the 25 ms tick it had would be 80 and
#     more), the recorder one per 100 ms flush plus 5; and the warnings still reach the
#     display, their heartbeats at most a heartbeat period and 50 ms apart.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
lg_require_executables "$LG_BIN/road_map" "$LG_BIN/risk_estimator" "$LG_BIN/warning_arbiter" \
  "$LG_BIN/plant" "$LG_BIN/health_monitor" "$LG_BIN/scenario_info" "$LG_BIN/warning_watch" \
  "$LG_BIN/recorder"

scenario="$LG_LOG_DIR/steady_circle_long.yaml"
lg_long_circle "$scenario"
declare -A info=()
while IFS='=' read -r key value; do info[$key]="$value"; done \
  < <("$LG_BIN/scenario_info" "$scenario" --field vehicle_file --field road_file)
common=(--mode realtime --log-level info)
heartbeat_ms=100      # config/nodes/warning_arbiter.yaml heartbeat_period_s
risk_deadline_ms=100  # and risk_deadline_s

# The main thread's voluntary context switches: each is a sleep that ended, a wake-up.
wakeups() {
  awk '/^voluntary_ctxt_switches/ { print $2 }' "/proc/$1/task/$1/status" 2>/dev/null || echo 0
}
nodes=(road_map risk_estimator warning_arbiter recorder)
declare -A before=()
count_from() { for name in "${nodes[@]}"; do before[$name]=$(wakeups "${LG_PID[$name]}"); done; }
wakes_of() { echo $(( $(wakeups "${LG_PID[$1]}") - ${before[$1]} )); }

lg_start_nodes "${info[road_file]}" "${info[vehicle_file]}" "${common[@]}"
lg_start recorder "$LG_BIN/recorder" "${common[@]}" --out "$LG_LOG_DIR/recording"
LG_EXPECT="$LG_EXPECT,recorder@$LG_LAST_PID"
lg_await_running "$LG_EXPECT"
lg_pause 1.0

count_from
lg_pause 3.0
for name in road_map risk_estimator warning_arbiter; do
  n=$(wakes_of "$name")
  lg_check "idle: $name woke $n times in 3 s (at most 2)" test "$n" -le 2
done
n=$(wakes_of recorder)
lg_check "idle: recorder woke $n times in 3 s (at most 32)" test "$n" -le 32

lg_start watch "$LG_BIN/warning_watch" "${common[@]}" --vehicle 1
lg_start plant "$LG_BIN/plant" "${common[@]}" --scenario "$scenario" --state-readers 4
lg_check "warnings reach the display" wait_for_line '^warning ' "$LG_LOG_DIR/watch.log" 20
lg_pause 1.0
count_from
start_ns=$(date +%s%N)
lg_pause 2.0
ride_ms=$(( ($(date +%s%N) - start_ns) / 1000000 ))
declare -A ride=()
for name in "${nodes[@]}"; do ride[$name]=$(wakes_of "$name"); done
for name in road_map risk_estimator; do
  lg_check "riding: $name woke ${ride[$name]} times in $ride_ms ms (at most 2)" \
    test "${ride[$name]}" -le 2
done
arbiter_bound=$(( (ride_ms / heartbeat_ms + ride_ms / risk_deadline_ms) * 5 / 4 + 5 ))
lg_check "riding: warning_arbiter woke ${ride[warning_arbiter]} times in $ride_ms ms (at most $arbiter_bound)" \
  test "${ride[warning_arbiter]}" -le "$arbiter_bound"
recorder_bound=$(( ride_ms / 100 + 5 ))
lg_check "riding: recorder woke ${ride[recorder]} times in $ride_ms ms (at most $recorder_bound)" \
  test "${ride[recorder]}" -le "$recorder_bound"

# Heartbeats still come on time: the display's largest gap between warnings while riding (the
# arbiter publishes on change and repeats within a heartbeat period).
gap_ms=$(awk -v from="$start_ns" '$1 == "warning" && $9 >= from {
    if (last) { gap = $9 - last; if (gap > max) max = gap }
    last = $9 }
  END { printf "%d", max / 1e6 }' "$LG_LOG_DIR/watch.log")
lg_check "riding: warnings at most $heartbeat_ms ms + 50 ms apart on the display ($gap_ms ms)" \
  test "$gap_ms" -gt 0 -a "$gap_ms" -le $(( heartbeat_ms + 50 ))

for name in plant watch recorder warning_arbiter risk_estimator road_map; do
  rc=0; lg_stop "$name" || rc=$?
  lg_check "$name: exit 0 on SIGTERM (got $rc)" test "$rc" -eq 0
done
lg_finish
