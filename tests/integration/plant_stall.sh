#!/usr/bin/env bash
# plant_stall: the realtime plant stalled (SIGSTOP, 0.5 s, then SIGCONT, as a descheduled or
# paused process) while road_map, risk_estimator, warning_arbiter and a display (warning_watch)
# run on the steady circle. Once it runs again the plant does not publish the periods it
# missed in a burst, which the consumers could only drop (risk_estimator's join buffer keeps 8
# states a vehicle): it steps the physics through them and publishes the present one.
#   - the plant says how many samples it left unpublished, about the stall's length times the
#     output rate (the test's own clock between SIGSTOP and SIGCONT);
#   - the display's first warning after the stall already names a state of the present: its seq
#     is past the last one before the stall by about that many samples (a sample the plant had
#     computed when SIGSTOP came may still go out on SIGCONT, and its warning first);
#   - no warning names one of the missed periods;
#   - the warnings never turn UNAVAILABLE for longer than the stall plus 3 risk deadlines;
#   - risk_estimator drops nothing for a full join buffer (its "overflow" count stays 0).
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
lg_require_executables "$LG_BIN/road_map" "$LG_BIN/risk_estimator" "$LG_BIN/warning_arbiter" \
  "$LG_BIN/plant" "$LG_BIN/health_monitor" "$LG_BIN/scenario_info" "$LG_BIN/warning_watch"

scenario="$LG_LOG_DIR/steady_circle_long.yaml"
lg_long_circle "$scenario"
declare -A info=()
while IFS='=' read -r key value; do info[$key]="$value"; done \
  < <("$LG_BIN/scenario_info" "$scenario" --field vehicle_file --field road_file \
         --field output_rate_hz)
rate_hz="${info[output_rate_hz]}"
common=(--mode realtime --log-level info)
watch_log="$LG_LOG_DIR/watch.log"
kUnavailable=4  # WARNING_UNAVAILABLE
risk_deadline_ms=100   # config/nodes/warning_arbiter.yaml

lg_start_nodes "${info[road_file]}" "${info[vehicle_file]}" "${common[@]}"
lg_start watch "$LG_BIN/warning_watch" "${common[@]}" --vehicle 1
lg_await_running "$LG_EXPECT"
lg_start plant "$LG_BIN/plant" "${common[@]}" --scenario "$scenario" --state-readers 3
lg_check "warnings reach the display" wait_for_line '^warning ' "$watch_log" 20
lg_pause 2.0

stop_ns=$(date +%s%N)   # CLOCK_REALTIME, as the display's last column
kill -STOP "${LG_PID[plant]}"
lg_pause 0.5
cont_ns=$(date +%s%N)
kill -CONT "${LG_PID[plant]}"
lg_pause 1.5
stall_ms=$(( (cont_ns - stop_ns) / 1000000 ))
expected=$(awk -v ms="$stall_ms" -v hz="$rate_hz" 'BEGIN { printf "%d", ms * hz / 1000 }')

# The last warning before the stall may be up to a heartbeat old (0.1 s: the arbiter publishes
# on change, config/nodes/warning_arbiter.yaml). SIGSTOP may also land between a sample's
# computation and its write, and that sample, already a period late, goes out on SIGCONT: the
# warnings naming states up to `slack` past the last one seen before the stall are the ones
# that were in flight, not a catch-up burst.
heartbeat_samples=$(awk -v hz="$rate_hz" 'BEGIN { printf "%d", 0.1 * hz }')
slack=$(( heartbeat_samples + 5 ))
burst_below=$(( expected * 8 / 10 ))

# The display: the newest seq before the stall, the first warning after it naming a state past
# the in-flight ones, warnings naming the missed periods (a burst), and UNAVAILABLE.
verdict=$(awk -v stop="$stop_ns" -v cont="$cont_ns" -v unavailable="$kUnavailable" \
              -v slack="$slack" -v burst_below="$burst_below" '
  $1 == "warning" && $9 <= stop && $6 > before { before = $6 }
  $1 == "warning" && $9 > cont && $3 != unavailable && $6 - before <= slack { in_flight++ }
  $1 == "warning" && $9 > cont && $6 - before > slack && $6 - before < burst_below { burst++ }
  $1 == "warning" && $9 > cont && $3 != unavailable && $6 - before > slack && !after {
    after = $6; after_ns = $9 }
  $1 == "warning" && $9 > stop && $3 == unavailable && !gone { gone = $9 }
  $1 == "warning" && gone && !back && $9 > gone && $3 != unavailable { back = $9 }
  END { printf "%d %d %.0f %.0f %.0f %d %d\n", before, after, after_ns, gone, back, in_flight,
        burst }' "$watch_log")
read -r seq_before seq_after after_ns gone_ns back_ns in_flight burst <<< "$verdict"
jump=$(( seq_after - seq_before ))
first_ms=$(( after_ns > 0 ? (after_ns - cont_ns) / 1000000 : -1 ))
echo "    stall ${stall_ms} ms (${expected} periods at ${rate_hz} Hz); display: seq ${seq_before} before," \
     "${seq_after} first after (+${jump}), ${first_ms} ms after SIGCONT;" \
     "${in_flight} warnings on states in flight at SIGSTOP"
lg_check "the first warning after the stall names a state of the present (seq +$jump, expected about $expected)" \
  test "$seq_after" -gt 0 -a "$jump" -ge "$burst_below" \
    -a "$jump" -le $(( expected * 11 / 10 + slack ))
lg_check "no warning names a missed period ($burst between seq +$slack and +$burst_below)" \
  test "$burst" -eq 0
lg_check "it comes within 3 risk deadlines of SIGCONT ($first_ms ms)" \
  test "$first_ms" -ge 0 -a "$first_ms" -le $(( 3 * risk_deadline_ms ))
if [ "${gone_ns:-0}" != 0 ]; then
  unavailable_ms=$(( back_ns > 0 ? (back_ns - gone_ns) / 1000000 : 999999 ))
  lg_check "UNAVAILABLE for at most the stall plus 3 risk deadlines ($unavailable_ms ms)" \
    test "$unavailable_ms" -le $(( stall_ms + 3 * risk_deadline_ms ))
fi

lg_check "plant: still running after the stall" lg_running plant
rc=0; lg_stop plant || rc=$?
lg_check "plant: exit 0 on SIGTERM (got $rc)" test "$rc" -eq 0
skipped=$(sed -n 's/.* \([0-9][0-9]*\) samples not published.*/\1/p' "$LG_LOG_DIR/plant.log" |
  awk '{ n += $1 } END { print n + 0 }')
lg_check "plant: $skipped samples left unpublished, about the stall's $expected periods" \
  test "$skipped" -ge $(( expected * 8 / 10 )) -a "$skipped" -le $(( expected * 12 / 10 + 10 ))
for name in watch warning_arbiter risk_estimator road_map; do
  rc=0; lg_stop "$name" || rc=$?
  lg_check "$name: exit 0 on SIGTERM (got $rc)" test "$rc" -eq 0
done
overflow=$(grep -o 'overflow [0-9]*' "$LG_LOG_DIR/risk_estimator.log" | awk '{ if ($2 > n) n = $2 } END { print n + 0 }')
lg_check "risk_estimator dropped no state for a full join buffer (overflow $overflow)" \
  test "$overflow" -eq 0
lg_finish
