#!/usr/bin/env bash
# run_scenario_faults: launch_scripts/run_scenario.sh when one of its processes dies mid-run. A
# realtime ride of the steady circle (60 s, far longer than the test waits) is started; once the
# plant has published for 2 s, one process is killed with SIGKILL, from pids.txt (the PIDs the
# script started), never by name. Once for road_map and once for the plant:
#   - the death is reported at once (within 1 s), naming the process and the signal ("killed by
#     SIGKILL");
#   - the script ends within 5 s of the kill (it does not ride on for the other 55 s), exit 1;
#   - the summary and the trace of what was recorded before the kill are still written;
#   - every process it started has ended, and each of the others says "exit 0";
#   - nothing of the domain's Fast DDS shared memory is left in /dev/shm. The runs are on
#     localhost_shm (shared memory only), so that there is some: its files are seen in use
#     before the kill, and a killed process leaves its segment and ports behind (on the
#     default profile, UDP on 127.0.0.1, there is none to leave).
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
export LEANGUARD_DDS_PROFILE=localhost_shm   # every LeanGuard program reads it
lg_require_executables "$LG_BIN/road_map" "$LG_BIN/risk_estimator" "$LG_BIN/warning_arbiter" \
  "$LG_BIN/plant" "$LG_BIN/recorder" "$LG_BIN/trace_merge" "$LG_BIN/health_monitor"

work="$LG_LOG_DIR/work"
mkdir -p "$work"
scenario="$work/steady_circle_long.yaml"
lg_long_circle "$scenario"

for victim in road_map plant; do
  out="$work/$victim"
  log="$work/$victim.log"
  LEANGUARD_BIN_DIR="$LG_BIN" "$LG_REPO/launch_scripts/run_scenario.sh" "$scenario" \
    --mode realtime --out "$out" --no-plots > "$log" 2>&1 &
  script_pid=$!
  # The plant's line in pids.txt comes once the others are RUNNING; then 2 s of riding.
  if ! wait_for_line '^plant [0-9]+$' "$out/pids.txt" 30; then
    lg_fail "$victim: the run never started its plant"
    kill -TERM "$script_pid" 2> /dev/null
    wait "$script_pid"
    continue
  fi
  lg_pause 2.0
  victim_pid=$(awk -v name="$victim" '$1 == name { print $2 }' "$out/pids.txt")
  in_use="$(lg_shm_files "$LEANGUARD_DOMAIN" | wc -l)"
  lg_check "$victim: the run's shared memory is in use before the kill ($in_use files)" \
    test "$in_use" -gt 0
  lg_now_us
  kill_us=$LG_NOW_US
  kill -KILL "$victim_pid"
  if [ "$victim" != plant ]; then
    reported=0
    wait_for_line "^$victim \\(pid $victim_pid\\) ended during the run" "$log" 1 && reported=1
    lg_now_us
    lg_check "$victim: its death is reported within 1 s ($(( (LG_NOW_US - kill_us) / 1000 )) ms)" \
      test "$reported" = 1
  fi
  # Bounded wait for the script: 20 s, then it is stopped and the check below fails.
  for (( i = 0; i < 400; i++ )); do
    kill -0 "$script_pid" 2> /dev/null || break
    lg_pause 0.05
  done
  lg_now_us
  ended_ms=$(( (LG_NOW_US - kill_us) / 1000 ))
  kill -0 "$script_pid" 2> /dev/null && kill -TERM "$script_pid"
  rc=0
  wait "$script_pid" || rc=$?
  echo "    $victim killed: run_scenario.sh ended $ended_ms ms later with exit $rc"
  sed 's/^/    | /' "$log"

  lg_check "$victim: run_scenario.sh ends within 5 s of the kill ($ended_ms ms)" \
    test "$ended_ms" -le 5000
  lg_check "$victim: run_scenario.sh exits 1 (got $rc)" test "$rc" -eq 1
  if [ "$victim" = plant ]; then
    lg_check "plant: its death is reported with the signal" \
      grep -q "^plant: killed by SIGKILL (exit 137)" "$log"
  else
    lg_check "$victim: its death is reported at once, with the signal" \
      grep -q "^$victim (pid $victim_pid) ended during the run: killed by SIGKILL (exit 137)" "$log"
    lg_check "$victim: the plant was stopped, not waited for" \
      grep -Eq "^plant: exit 0 after SIGTERM .* the run cut short" "$log"
  fi
  for other in road_map risk_estimator warning_arbiter recorder; do
    [ "$other" = "$victim" ] && continue
    lg_check "$victim: $other stopped with exit 0" grep -q "^$other: exit 0 after SIGTERM" "$log"
  done
  lg_check "$victim: the summary of what was recorded is written" \
    grep -q "^states: [1-9]" "$out/summary.txt"
  lg_check "$victim: the trace is written" test -s "$out/trace.csv"
  left=""
  while read -r name pid; do
    kill -0 "$pid" 2> /dev/null && left="$left $name($pid)"
  done < "$out/pids.txt"
  lg_check "$victim: no process of the run is left (${left:-none})" test -z "$left"
  leftover="$(lg_shm_files "$LEANGUARD_DOMAIN")"
  lg_check "$victim: no Fast DDS shared-memory file of domain $LEANGUARD_DOMAIN is left (${leftover:-none})" \
    test -z "$leftover"
done
lg_finish
