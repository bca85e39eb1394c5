#!/usr/bin/env bash
# plant node, real processes. Independent truth for the trajectory: the single-process batch
# runner (no DDS) on the same scenario.
#  1. lockstep: plant + plant_driver (answers every state with a warning of its seq, records
#     the states with %.17g): the recorded states equal trace.csv byte for byte on the shared
#     columns, for the default ride (12001 states) and a ride that ends at its first
#     loss-of-control event; invalid bus samples dropped and counted in health.
#  2. realtime: 200 Hz for 3 s: the states arrive at 200/s, none lost once the driver's reader
#     has matched (a KEEP_ALL copy of its reader profile, so that the driver's own scheduling on
#     a loaded machine cannot overwrite a sample), that within one announcement period (0.5 s,
#     the profile's leaseAnnouncement) of the plant's start; jitter reported in health.
#  3. lockstep timeout (a warning writer that never answers): exit 1 naming the seq; no
#     warning writer at all: exit 1 naming it.
#  4. bad flags, config and scenarios: exit 2, located message, nothing started.
#  5. SIGTERM mid-run (realtime) and while waiting for peers (lockstep): exit 0 within 1 s.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

PLANT="$LG_BIN/plant"
DRIVER="$LG_BIN/plant_driver"
BATCH="$LG_BIN/batch_runner"
lg_require_executables "$PLANT" "$DRIVER" "$BATCH"
WORK="$LG_LOG_DIR/work"
mkdir -p "$WORK"
SCENARIOS="$LG_REPO/config/scenarios"
# The columns VehicleState shares with trace.csv, in trace.csv's order.
SHARED_COLUMNS="1-4,7-15"

# A short copy of the default ride (paths made absolute, since they resolve against the file).
sed -e "s|\.\./|$LG_REPO/config/|g" -e "s|^duration_s:.*|duration_s: 3.0|" \
  "$SCENARIOS/default.yaml" > "$WORK/short.yaml"
sed -e "s|\.\./|$LG_REPO/config/|g" -e "s|^duration_s:.*|duration_s: 30.0|" \
  "$SCENARIOS/default.yaml" > "$WORK/long.yaml"

# 1. Lockstep against the batch runner.
lockstep_vs_batch() {
  local name="$1" scenario="$2" driver_args="$3"
  # --open-loop: the driver stands in for the arbiter and always answers NONE, so the batch
  # reference must not feed its own warnings back to the rider either.
  "$BATCH" "$scenario" --open-loop --out "$WORK/batch_$name" > "$LG_LOG_DIR/batch_$name.log" 2>&1
  lg_check "$name: batch runner exit 0" test $? -eq 0
  cut -d, -f"$SHARED_COLUMNS" "$WORK/batch_$name/trace.csv" > "$WORK/batch_$name.csv"
  local rows
  rows=$(($(wc -l < "$WORK/batch_$name.csv") - 1))
  lg_start "plant_$name" "$PLANT" --mode lockstep --scenario "$scenario"
  local driver_rc=0
  # shellcheck disable=SC2086
  "$DRIVER" --mode lockstep --csv "$WORK/lockstep_$name.csv" --expect-states "$rows" $driver_args \
    > "$LG_LOG_DIR/driver_$name.log" 2>&1 || driver_rc=$?
  grep -v '\[info\]' "$LG_LOG_DIR/driver_$name.log" | sed 's/^/    /'
  local plant_rc=0
  lg_wait "plant_$name" 60 || plant_rc=$?
  grep 'steps/s' "$LG_LOG_DIR/plant_$name.log" | sed 's/^/    /'
  lg_check "$name: driver checks pass (exit $driver_rc)" test "$driver_rc" -eq 0
  lg_check "$name: plant ends by itself with exit 0 (got $plant_rc)" test "$plant_rc" -eq 0
  lg_check "$name: lockstep states equal the batch trace byte for byte ($rows rows)" \
    cmp "$WORK/batch_$name.csv" "$WORK/lockstep_$name.csv"
  # The first loss-of-control event, as the batch runner describes it (or none).
  local batch_event plant_event
  batch_event=$(sed -n 's/.*first event: //p' "$LG_LOG_DIR/batch_$name.log")
  plant_event=$(sed -n 's/.*first event: //p' "$LG_LOG_DIR/plant_$name.log")
  lg_check "$name: same first event as the batch run ('${batch_event:-none}')" \
    test "$batch_event" = "$plant_event"
  if [ -n "$batch_event" ]; then
    lg_check "$name: PlantTruth carries a first event" \
      bash -c "! grep -q 'first event 0 at' '$LG_LOG_DIR/driver_$name.log'"
  fi
}
lockstep_vs_batch default "$SCENARIOS/default.yaml" "--bad-samples --expect-dropped 2"
lockstep_vs_batch too_fast "$SCENARIOS/too_fast_bend.yaml" ""
lg_check "too_fast: the ride ends at a loss-of-control event" \
  grep -q "first event: " "$LG_LOG_DIR/batch_too_fast.log"

# 2. Realtime at 200 Hz for 3 s.
"$LG_BIN/keep_all_profiles" --profiles "$LG_REPO/config/dds/leanguard_profiles.xml" \
  --out "$WORK/driver_profiles.xml" --reader vehicle_state.realtime --reader plant_truth.realtime \
  --max-samples 10240000 --max-samples-per-instance 10000 > "$LG_LOG_DIR/keep_all.log" 2>&1
lg_check "realtime: KEEP_ALL driver profiles written" test $? -eq 0
lg_start plant_rt "$PLANT" --scenario "$WORK/short.yaml" --rt-priority 10 --mlockall
rt_rc=0
"$DRIVER" --expect-jitter --timeout 30 --dds-profiles "$WORK/driver_profiles.xml" \
  > "$LG_LOG_DIR/driver_rt.log" 2>&1 || rt_rc=$?
grep -v '\[info\]' "$LG_LOG_DIR/driver_rt.log" | sed 's/^/    /'
plant_rc=0
lg_wait plant_rt 30 || plant_rc=$?
grep -E 'jitter|realtime:|steps/s' "$LG_LOG_DIR/plant_rt.log" | sed 's/^/    /'
lg_check "realtime: driver checks pass (exit $rt_rc)" test "$rt_rc" -eq 0
lg_check "realtime: plant exit 0 (got $plant_rc)" test "$plant_rc" -eq 0
read -r first_seq last_seq missing < <(sed -n \
  's/.*vehicle 1: [0-9]* states (seq \([0-9]*\) to \([0-9]*\), \([0-9]*\) missing between.*/\1 \2 \3/p' \
  "$LG_LOG_DIR/driver_rt.log") || true
lg_check "realtime: all 601 states sent (last seq ${last_seq:-none})" test "${last_seq:-0}" -eq 601
lg_check "realtime: the driver's reader matched within 0.5 s (first seq ${first_seq:-none} <= 101)" \
  test "${first_seq:-0}" -ge 1 -a "${first_seq:-999}" -le 101
lg_check "realtime: no state lost once matched (got ${missing:-none} missing)" test "${missing:-1}" -eq 0
rate=$(sed -n 's/.*; \([0-9]*\) states\/s over.*/\1/p' "$LG_LOG_DIR/driver_rt.log")
lg_check "realtime: paced at 200 Hz (got ${rate:-0} states/s)" \
  test "${rate:-0}" -ge 195 -a "${rate:-0}" -le 205
lg_check "realtime: SCHED_FIFO / mlockall reported" grep -qE "realtime: .*(SCHED_FIFO|mlockall|memory)" \
  "$LG_LOG_DIR/plant_rt.log"

# 3. Lockstep timeouts.
lg_start plant_to "$PLANT" --mode lockstep --scenario "$WORK/short.yaml" --lockstep-timeout 1
lg_start driver_to "$DRIVER" --mode lockstep --no-answer --timeout 30
to_rc=0
lg_wait plant_to 30 || to_rc=$?
lg_stop driver_to || true
lg_check "timeout: plant exit 1 (got $to_rc)" test "$to_rc" -eq 1
lg_check "timeout: message names vehicle and seq" \
  grep -q "no RiderWarning for vehicle 1 seq 1 within 1 s" "$LG_LOG_DIR/plant_to.log"
grep -E 'error' "$LG_LOG_DIR/plant_to.log" | sed 's/^/    /'
nw_rc=0
"$PLANT" --mode lockstep --scenario "$WORK/short.yaml" --state-readers 0 --start-timeout 0.5 \
  > "$LG_LOG_DIR/plant_nowriter.log" 2>&1 || nw_rc=$?
lg_check "no warning writer: exit 1 (got $nw_rc)" test "$nw_rc" -eq 1
lg_check "no warning writer: message" grep -q "no RiderWarning writer matched within" \
  "$LG_LOG_DIR/plant_nowriter.log"

# 4. Bad flags, config and scenarios: exit 2, one located message, nothing started.
bad() {
  local name="$1" pattern="$2"
  shift 2
  local rc=0
  "$PLANT" "$@" > "$LG_LOG_DIR/bad_$name.log" 2>&1 || rc=$?
  lg_check "bad $name: exit 2 (got $rc)" test "$rc" -eq 2
  lg_check "bad $name: message matches '$pattern'" grep -Eq -e "$pattern" "$LG_LOG_DIR/bad_$name.log"
  lg_check "bad $name: no participant was created" bash -c "! grep -q 'joined domain' '$LG_LOG_DIR/bad_$name.log'"
  sed 's/^/    /' "$LG_LOG_DIR/bad_$name.log" | head -3
}
bad rt_priority "--rt-priority: Value 200 not in range" --rt-priority 200
bad no_scenario "--scenario: File does not exist" --scenario "$WORK/none.yaml"
bad mode "--mode" --mode sometimes
bad timeout "--lockstep-timeout" --lockstep-timeout -1
bad duplicate_vehicle "--vehicle-id: vehicle 3 given twice" --vehicle-id 3 --vehicle-id 3
BAD="$LG_REPO/tests/data/bad_scenarios"
bad nan_speed "$BAD/nan_speed.yaml:[0-9]+:[0-9]+: initial.speed_kph: must be finite" --scenario "$BAD/nan_speed.yaml"
bad missing_duration "$BAD/missing_duration.yaml:.*duration_s" --scenario "$BAD/missing_duration.yaml"
bad rider_gain "rider" --scenario "$BAD/rider_missing_gain.yaml"
printf 'scenario_file: %s\nlockstep_timeout: 5\n' "$SCENARIOS/default.yaml" > "$WORK/typo.yaml"
bad config_typo "$WORK/typo.yaml:2:1: lockstep_timeout: unknown key" --config "$WORK/typo.yaml"
printf 'scenario_file: no_such.yaml\n' > "$WORK/missing.yaml"
bad config_missing "$WORK/missing.yaml:1:[0-9]+: scenario_file: .*no such file" --config "$WORK/missing.yaml"
printf 'scenario_file: %s\nrt_priority: 120\n' "$SCENARIOS/default.yaml" > "$WORK/prio.yaml"
bad config_priority "$WORK/prio.yaml:2:[0-9]+: rt_priority" --config "$WORK/prio.yaml"

# 5. SIGTERM: mid-run in realtime, and while lockstep waits for its peers.
lg_start plant_term "$PLANT" --scenario "$WORK/long.yaml" --state-readers 0
sleep 2
lg_check "sigterm: plant running its scenario" grep -q "realtime mode" "$LG_LOG_DIR/plant_term.log"
term_rc=0
lg_stop plant_term || term_rc=$?
lg_check "sigterm realtime: exit 0 (got $term_rc) within 1 s (${LG_STOP_MS[plant_term]} ms)" \
  test "$term_rc" -eq 0 -a "${LG_STOP_MS[plant_term]}" -le 1000
lg_start plant_term2 "$PLANT" --mode lockstep --scenario "$WORK/long.yaml" --start-timeout 60
sleep 1.5
term_rc=0
lg_stop plant_term2 || term_rc=$?
lg_check "sigterm lockstep waiting: exit 0 (got $term_rc) within 1 s (${LG_STOP_MS[plant_term2]} ms)" \
  test "$term_rc" -eq 0 -a "${LG_STOP_MS[plant_term2]}" -le 1000

lg_finish
