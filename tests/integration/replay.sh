#!/usr/bin/env bash
# replay: a ride recorded by launch_scripts/run_scenario.sh (lockstep, too_fast_bend: warnings up
# to STRONG) is published again by `replay`, from the recorder's vehicle_state.csv and from the
# merged trace.csv, through fresh road_map, risk_estimator and warning_arbiter processes and a
# recorder, in lockstep. The truth is the live run: every RiskAssessment and every warning
# decision (heartbeats aside) equals the live run's field by field, stamps and writer incarnation
# aside; the same ride 10 % faster is assessed otherwise (the control). Realtime replay at
# --speed 2 keeps the recording's pace (its wall time is half the recorded span) and is
# assessed. Bad files exit 2 naming file:line: column before joining the domain. While the
# replay runs, discovery shows each participant's name: its program and vehicle set
# (dds::participant_name), and the plant's names its --vehicle-id set.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
source "$(dirname "${BASH_SOURCE[0]}")/scenario_common.sh"
lg_require_executables "$LG_BIN/replay" "$LG_BIN/participant_names" "$LG_BIN/scenario_info" \
  "$LG_BIN/keep_all_profiles"

scenario="$LG_REPO/config/scenarios/too_fast_bend.yaml"
run_scenario live "$scenario" lockstep --no-plots
live="$RUN_OUT"
declare -A info=()
while IFS='=' read -r key value; do info[$key]="$value"; done < <(
  "$LG_BIN/scenario_info" "$scenario" --field vehicle_file --field road_file --field duration_s)
states=$(($(wc -l < "$live/recorded/vehicle_state.csv") - 1))
lg_check "the live run recorded states ($states)" test "$states" -gt 1000

# The recorder keeps every sample (as run_scenario.sh's does).
"$LG_BIN/keep_all_profiles" --profiles "$LG_REPO/config/dds/leanguard_profiles.xml" \
  --out "$WORK/recorder_profiles.xml" --reader vehicle_state.realtime --reader road_position.realtime \
  --reader risk.realtime --reader plant_truth.realtime --reader warning.realtime \
  --max-samples 102400000 --max-samples-per-instance 100000 > /dev/null

# replay_through NAME MODE INPUT [REPLAY_ARGS...]: the three nodes and a recorder (into
# $WORK/NAME) in MODE, awaited RUNNING, then replay; sets REPLAY_RC. Stops them all after.
replay_through() {
  local name="$1" mode="$2" input="$3"
  shift 3
  lg_start_nodes "${info[road_file]}" "${info[vehicle_file]}" --mode "$mode" --log-level warn
  lg_start "recorder_$name" "$LG_BIN/recorder" --mode "$mode" --log-level warn \
    --dds-profiles "$WORK/recorder_profiles.xml" --out "$WORK/$name" --wait-for-pipeline
  lg_await_running "$LG_EXPECT,recorder@$LG_LAST_PID"
  lg_start "replay_$name" "$LG_BIN/replay" --input "$input" --mode "$mode" --state-readers 3 "$@"
  REPLAY_RC=0
  lg_wait "replay_$name" 300 || REPLAY_RC=$?
  lg_pause 0.5  # the last samples reach the recorder
  local node
  for node in road_map risk_estimator warning_arbiter "recorder_$name"; do
    lg_check "$name: $node stops cleanly" lg_stop "$node"
  done
}

# comparable FILE: the CSV without the columns a replay changes by design (the writer
# incarnation, the wall-clock stamps) and without heartbeat warnings (liveliness, not decisions).
comparable() {
  awk -F, '
    NR == 1 {
      for (i = 1; i <= NF; i++) {
        keep[i] = ($i !~ /^(source|publish)_(monotonic|realtime)_ns$/ && $i != "source_incarnation")
        if ($i == "heartbeat") hb = i
      }
    }
    NR > 1 && hb && $hb == "1" { next }
    { line = ""; for (i = 1; i <= NF; i++) if (keep[i]) line = line (line == "" ? "" : ",") $i
      print line }' "$1"
}

# same_answers NAME: risk.csv and warning.csv of replay NAME equal the live run's.
same_answers() {
  local name="$1" topic rows
  for topic in risk warning; do
    comparable "$live/recorded/$topic.csv" > "$WORK/live_$topic.cmp"
    comparable "$WORK/$name/$topic.csv" > "$WORK/${name}_$topic.cmp"
    rows=$(($(wc -l < "$WORK/${name}_$topic.cmp") - 1))
    lg_check "$name: $topic.csv equals the live run's field by field ($rows rows)" \
      cmp "$WORK/live_$topic.cmp" "$WORK/${name}_$topic.cmp"
    cmp -s "$WORK/live_$topic.cmp" "$WORK/${name}_$topic.cmp" ||
      diff "$WORK/live_$topic.cmp" "$WORK/${name}_$topic.cmp" | head -n 6 | sed 's/^/    /'
  done
  lg_check "$name: one assessment per state ($rows decisions; $(($(wc -l < "$WORK/$name/risk.csv") - 1)) assessments of $states states)" \
    test "$(($(wc -l < "$WORK/$name/risk.csv") - 1))" -eq "$states"
}

# Lockstep from the recorder's vehicle_state.csv, with the participants' names watched.
lg_start names "$LG_BIN/participant_names" --timeout 60 --log-level warn \
  --expect leanguard/replay/vehicles=1 --expect leanguard/road_map/vehicles=all \
  --expect leanguard/risk_estimator/vehicles=all --expect leanguard/warning_arbiter/vehicles=all \
  --expect leanguard/recorder/vehicles=all
replay_through states lockstep "$live/recorded/vehicle_state.csv"
lg_check "replay of vehicle_state.csv: exit 0 (got $REPLAY_RC): $(grep -o 'replayed.*' "$LG_LOG_DIR/replay_states.log")" \
  test "$REPLAY_RC" -eq 0
same_answers states
names_rc=0
lg_wait names 60 || names_rc=$?
lg_check "discovery showed each node's name and vehicle set: $(grep -c '^participant leanguard/' "$LG_LOG_DIR/names.log") names (rc $names_rc)" \
  test "$names_rc" -eq 0

# What is compared carries the ride's decisions: the live run warned up to STRONG.
lg_check "the compared live decisions include WARNING_STRONG" grep -q WARNING_STRONG "$WORK/live_warning.cmp"
# Control: the same ride 10 % faster is assessed otherwise (the comparison sees a difference).
awk -F, -v OFS=, -v OFMT=%.17g -v CONVFMT=%.17g '
  NR == 1 { for (i = 1; i <= NF; i++) if ($i == "speed_mps") c = i }
  NR > 1 { $c = $c * 1.1 } { print }' "$live/recorded/vehicle_state.csv" > "$WORK/faster.csv"
replay_through faster lockstep "$WORK/faster.csv"
lg_check "control: replay of the ride 10 % faster: exit 0 (got $REPLAY_RC)" test "$REPLAY_RC" -eq 0
comparable "$WORK/faster/risk.csv" > "$WORK/faster_risk.cmp"
lg_check "control: its risk.csv differs from the live run's" \
  bash -c "! cmp -s '$WORK/live_risk.cmp' '$WORK/faster_risk.cmp'"

# Lockstep from the merged trace.csv (vehicle 1, seq = row, ay derived).
replay_through trace lockstep "$live/trace.csv"
lg_check "replay of trace.csv: exit 0 (got $REPLAY_RC): $(grep -o 'replayed.*' "$LG_LOG_DIR/replay_trace.log")" \
  test "$REPLAY_RC" -eq 0
same_answers trace

# Realtime at twice the recorded pace: the wall time is half the recorded span (absolute
# deadlines: within 10 % and 0.3 s), and the nodes assess it (loss below 5 %).
replay_through realtime realtime "$live/recorded/vehicle_state.csv" --speed 2
lg_check "realtime replay: exit 0 (got $REPLAY_RC)" test "$REPLAY_RC" -eq 0
read -r span wall < <(sed -n 's/.*(\([0-9.]*\) s recorded) in \([0-9.]*\) s wall.*/\1 \2/p' \
  "$LG_LOG_DIR/replay_realtime.log")
lg_check "realtime replay took half the recorded span (${span:-?} s recorded, ${wall:-?} s wall)" \
  awk -v s="${span:-0}" -v w="${wall:-0}" 'BEGIN { d = w - s / 2; if (d < 0) d = -d
    exit !(s > 0 && d <= 0.1 * s / 2 + 0.3) }'
assessed=$(($(wc -l < "$WORK/realtime/risk.csv") - 1))
lg_check "realtime replay assessed ($assessed of $states states)" \
  test "$((assessed * 100))" -ge "$((states * 95))"

# The plant's participant names the vehicles it simulates.
lg_start names_plant "$LG_BIN/participant_names" --timeout 30 --log-level warn \
  --expect leanguard/plant/vehicles=2-3,5
lg_start plant "$LG_BIN/plant" --scenario "$scenario" --vehicle-id 5 --vehicle-id 2 \
  --vehicle-id 3 --start-timeout 0.5 --log-level warn
names_rc=0
lg_wait names_plant 40 || names_rc=$?
lg_check "the plant of vehicles 5, 2, 3 is leanguard/plant/vehicles=2-3,5 (rc $names_rc)" \
  test "$names_rc" -eq 0
lg_stop plant || true

# Bad files: exit 2 with the place, fast, nothing joined.
bad="$WORK/bad"
mkdir -p "$bad"
awk -F, -v OFS=, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "x_m") c = i }
  NR == 5 { $c = "12.5abc" } { print }' "$live/recorded/vehicle_state.csv" | head -n 8 \
  > "$bad/not_a_number.csv"
awk -F, -v OFS=, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "roll_rad") c = i }
  NR == 7 { $c = "nan" } { print }' "$live/trace.csv" | head -n 9 > "$bad/nan_roll.csv"
{ head -n 4 "$live/trace.csv"; sed -n 2p "$live/trace.csv"; } > "$bad/time_back.csv"
{ head -n 3 "$live/recorded/vehicle_state.csv"; head -n 3 "$live/recorded/vehicle_state.csv" | tail -n 1 | cut -d, -f1-5; } \
  > "$bad/short_row.csv"
printf 'a,b\n1,2\n' > "$bad/neither.csv"
head -n 1 "$live/trace.csv" > "$bad/header_only.csv"
{ head -n 3 "$live/recorded/vehicle_state.csv"; sed -n 3p "$live/recorded/vehicle_state.csv"; } \
  > "$bad/seq_repeat.csv"
awk -F, -v OFS=, 'NR > 1 && NR % 2 == 0 { $1 = 2 } { print }' "$live/recorded/vehicle_state.csv" |
  head -n 9 > "$bad/two_vehicles.csv"
# expect_bad FILE PLACE [REPLAY_ARGS...]
expect_bad() {
  local file="$1" place="$2" rc=0 started_ms
  shift 2
  started_ms=$(lg_now_ms)
  timeout 20 "$LG_BIN/replay" --input "$bad/$file" --mode lockstep "$@" > "$bad/$file.out" 2>&1 || rc=$?
  lg_check "$file: exit 2 within 5 s (rc $rc, $(( $(lg_now_ms) - started_ms )) ms): $(head -n 1 "$bad/$file.out")" \
    test "$rc" -eq 2 -a "$(( $(lg_now_ms) - started_ms ))" -lt 5000
  lg_check "$file: names $place" grep -qF "$bad/$file:$place" "$bad/$file.out"
}
expect_bad not_a_number.csv "5: x_m: '12.5abc' is not a number"
expect_bad nan_roll.csv "7: roll_rad: not a finite number"
expect_bad time_back.csv "5: t_s: "
expect_bad short_row.csv "4: 5 cells"
expect_bad neither.csv "1: neither"
expect_bad header_only.csv " no states"
expect_bad seq_repeat.csv "4: source_seq: seq 2 of vehicle 1 does not follow seq 2 (line 3)"
expect_bad two_vehicles.csv " --vehicle-id renames one vehicle, and this file records 2 vehicles" \
  --vehicle-id 7
ln -sf /dev/zero "$bad/device.csv"
expect_bad device.csv " not a regular file"
lg_finish
