#!/usr/bin/env bash
# incarnation_recovery: the probes of docs/system.md, "Freshness", on the real processes in
# realtime. road_map, risk_estimator and warning_arbiter run with the plant on the steady
# circle, a display (warning_watch) prints what it receives for vehicle 1, and then:
#   1. a forged VehicleState with seq 1e9 and the plant's own incarnation (state_forger): it is
#      dropped and counted, and blinds nothing: no state_missing, and the warnings keep naming
#      the plant's advancing seqs;
#   2. the same from another incarnation: a writer too, and it blinds nothing either;
#   3. kill -9 of the plant, then a new plant (seq from 1 again, a new incarnation): the warnings
#      turn UNAVAILABLE within 3 of the arbiter's risk deadlines (0.1 s,
#      config/nodes/warning_arbiter.yaml: no state, no assessment) of the kill, and are
#      available again within 1 s of the new plant's first publication (the display's
#      reception times, one clock); the other processes ride through it and stop cleanly, and
#      nothing of the domain is left in /dev/shm.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
lg_require_executables "$LG_BIN/road_map" "$LG_BIN/risk_estimator" "$LG_BIN/warning_arbiter" \
  "$LG_BIN/plant" "$LG_BIN/health_monitor" "$LG_BIN/scenario_info" "$LG_BIN/warning_watch" \
  "$LG_BIN/state_forger"

scenario="$LG_REPO/config/scenarios/steady_circle_r60.yaml"
declare -A info=()
while IFS='=' read -r key value; do info[$key]="$value"; done \
  < <("$LG_BIN/scenario_info" "$scenario" --field vehicle_file --field road_file \
         --field output_rate_hz)
common=(--mode realtime --log-level info)
shm_before="$(lg_shm_files "$LEANGUARD_DOMAIN")"   # what earlier runs may have left
watch_log="$LG_LOG_DIR/watch.log"
kUnavailable=4  # WARNING_UNAVAILABLE
kStateMissing=2 # REASON_STATE_MISSING
risk_deadline_ms=100

lg_start_nodes "${info[road_file]}" "${info[vehicle_file]}" "${common[@]}"
expect="$LG_EXPECT"
lg_start watch "$LG_BIN/warning_watch" "${common[@]}" --vehicle 1
lg_await_running "$expect"
# VehicleState readers: road_map, risk_estimator and the display.
lg_start plant1 "$LG_BIN/plant" "${common[@]}" --scenario "$scenario" --state-readers 3

plant_incarnation() { sed -n 's/.*mode, incarnation \(0x[0-9a-f]*\).*/\1/p' "$LG_LOG_DIR/$1.log" | head -n 1; }

lg_check "the first plant's warnings reach the display" wait_for_line '^warning ' "$watch_log" 20
inc1=""
wait_for_line 'incarnation 0x' "$LG_LOG_DIR/plant1.log" 10 && inc1=$(plant_incarnation plant1)
lg_check "the first plant logs its incarnation ($inc1)" test -n "$inc1"
lg_pause 1.5

# forge NAME ARGS...: ten copies of one forged sample over 0.9 s (a reader that discovers the
# forger late still gets some); sets FORGED_NS (the forger's CLOCK_MONOTONIC at the first).
forge() {
  local name="$1"
  shift
  lg_start "$name" "$LG_BIN/state_forger" "${common[@]}" --vehicle 1 --readers 3 --count 10 \
    --interval 0.1 "$@"
  local rc=0
  lg_wait "$name" 30 || rc=$?
  lg_check "$name: wrote its sample (exit $rc)" test "$rc" -eq 0
  FORGED_NS=$(sed -n 's/.* at \([0-9]*\)$/\1/p' "$LG_LOG_DIR/$name.log")
  [ -n "$FORGED_NS" ] || FORGED_NS=0
}

# blinds_nothing NAME FROM_NS TO_NS: over (FROM, TO], the display never saw state_missing, saw
# the real incarnation's seqs advance, and its last warning is available.
blinds_nothing() {
  local name="$1" from="$2" to="$3" verdict
  verdict=$(awk -v from="$from" -v to="$to" -v inc="$inc1" -v unavailable="$kUnavailable" \
      -v state_missing="$kStateMissing" '
    $1 == "warning" && $2 <= from && $5 == inc { before = $6 }
    $1 == "warning" && $2 > from && $2 <= to {
      n++
      if ($3 == unavailable && $4 == state_missing) sm++
      if ($5 == inc && $6 > last_real) last_real = $6
      last_level = $3
    }
    END { printf "%d %d %d %d %d\n", n, sm, before, last_real, last_level }' "$watch_log")
  read -r n sm before last_real last_level <<< "$verdict"
  echo "    $name: $n warnings in $(( (to - from) / 1000000 )) ms after the forgery; state_missing $sm;" \
       "real seq $before -> $last_real; last level $last_level"
  lg_check "$name: warnings keep coming" test "$n" -gt 5
  lg_check "$name: no state_missing" test "$sm" -eq 0
  lg_check "$name: the plant's seqs keep advancing in the warnings" test "$last_real" -gt $(( before + 100 ))
  lg_check "$name: the last warning is available" test "$last_level" -ne "$kUnavailable"
}

# 1. The plant's own incarnation, seq 1e9.
forge forger_same --seq 1000000000
forged1=$FORGED_NS
lg_pause 1.5
lg_running plant1 && now1=$(awk '$1 == "warning" { t = $2 } END { print t }' "$watch_log")
blinds_nothing "same incarnation" "$forged1" "${now1:-0}"
lg_check "road_map dropped it as implausible" grep -q "implausible seq jump" "$LG_LOG_DIR/road_map.log"
lg_check "risk_estimator counted it" grep -q "implausible seq [1-9]" "$LG_LOG_DIR/risk_estimator.log"

# 2. Another incarnation, seq 1e9.
forge forger_other --seq 1000000000 --incarnation 12345
forged2=$FORGED_NS
lg_pause 1.5
now2=$(awk '$1 == "warning" { t = $2 } END { print t }' "$watch_log")
blinds_nothing "other incarnation" "$forged2" "${now2:-0}"

# 3. The plant dies and another one starts.
lg_check "the first plant is still running" lg_running plant1
kill_ns=$(date +%s%N)   # CLOCK_REALTIME, as the display's last column
kill -KILL "${LG_PID[plant1]}"
wait "${LG_PID[plant1]}" 2> /dev/null
unset "LG_PID[plant1]"
lg_pause 0.5
lg_start plant2 "$LG_BIN/plant" "${common[@]}" --scenario "$scenario" --state-readers 3
inc2=""
wait_for_line 'incarnation 0x' "$LG_LOG_DIR/plant2.log" 20 && inc2=$(plant_incarnation plant2)
lg_check "the second plant logs another incarnation ($inc2)" test -n "$inc2" -a "$inc2" != "$inc1"
lg_check "the new plant's warnings reach the display" \
  wait_for_line "^warning [0-9]+ [0-9]+ [0-9]+ $inc2 " "$watch_log" 20
lg_pause 2.0
lg_stop plant2 || true
# The new plant's first state was published (seq - 1) periods before any later one (absolute
# deadlines): the restart's instant, from the first warning of the new incarnation itself.
period_ns=$(awk -v hz="${info[output_rate_hz]}" 'BEGIN { printf "%d", 1e9 / hz }')
verdict=$(awk -v inc="$inc2" -v unavailable="$kUnavailable" -v period="$period_ns" '
  $1 == "state" && $3 == inc && !first_seen { first_seen = $4; seen_ns = $2 }
  $1 == "warning" && $5 == inc && !any { any = 1; gap = (last_before == unavailable) }
  $1 == "warning" && !any { last_before = $3 }
  $1 == "warning" && $5 == inc && $3 != unavailable && !t1 {
    t1 = $2; seq = $6; t0 = $8 - (seq - 1) * period
  }
  END { printf "%.0f %.0f %d %d %d %.0f\n", t0, t1, gap, seq, first_seen, seen_ns }' "$watch_log")
read -r t0 t1 gap_unavailable seq first_seen seen_ns <<< "$verdict"
recovery_us=$(( t1 > 0 ? (t1 - t0) / 1000 : -1 ))
recovery_ms=$(awk -v us="$recovery_us" 'BEGIN { printf "%.1f", us / 1000 }')
echo "    restart: the new plant's first available warning decided on its seq $seq," \
     "$recovery_ms ms after its first state's publication (the display's first state of it: seq $first_seen)"
lg_check "UNAVAILABLE while no plant runs (the last warning before the new plant's)" \
  test "$gap_unavailable" -eq 1
lost_ns=$(awk -v from="$kill_ns" -v unavailable="$kUnavailable" '
  $1 == "warning" && $9 > from && $3 == unavailable { print $9; exit }
  $1 == "silence" && $4 > from { print $4; exit }' "$watch_log")
lost_ms=$([ -n "$lost_ns" ] && echo $(( (lost_ns - kill_ns) / 1000000 )) || echo none)
lg_check "the display is told nothing is known within 3 deadlines of the kill ($lost_ms ms <= $((3 * risk_deadline_ms)))" \
  test -n "$lost_ns" -a "$lost_ms" != none -a "${lost_ms:-9999}" -le $((3 * risk_deadline_ms))
# From the publication on, the time includes DDS discovery of the new writer by the readers
# (best-effort samples before it are lost to every reader, the display's too: its first state
# of the new plant says how long that took). Both within 1 s: from the display's first state
# (the pipeline's part; a plant whose seqs read as stale took 10 s) and from the publication
# (discovery included).
after_seen_us=$(( t1 > 0 && seen_ns > 0 ? (t1 - seen_ns) / 1000 : 9999999 ))
lg_check "warnings available again within 1 s of the new plant's first state at a reader" \
  test "$t1" -gt 0 -a "$after_seen_us" -lt 1000000
lg_check "warnings available again within 1 s of the new plant's first publication ($recovery_ms ms)" \
  test "$t1" -gt 0 -a "$recovery_us" -ge 0 -a "$recovery_us" -lt 1000000

# The others rode through the plant's death: each still running, and stops cleanly.
for name in watch warning_arbiter risk_estimator road_map; do
  lg_check "$name: running after the plant's kill and restart" lg_running "$name"
  rc=0; lg_stop "$name" || rc=$?
  lg_check "$name: exit 0 on SIGTERM (got $rc)" test "$rc" -eq 0
done
left="$(comm -13 <(echo "$shm_before" | sort) <(lg_shm_files "$LEANGUARD_DOMAIN" | sort) | grep -c . || true)"
lg_check "no shared-memory file of the domain left ($left new)" test "$left" -eq 0
lg_finish
