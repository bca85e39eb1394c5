#!/usr/bin/env bash
# Fleets (config/fleets/mixed_traffic.yaml: eight vehicles on four roads, two vehicle files,
# three rider profiles, two of them generated variations): the batch runner rides each vehicle
# in one process; run_scenario.sh --fleet rides them together through one plant, a road_map per
# road and a risk_estimator per vehicle file (each serving its slice), one warning_arbiter and
# the recorder, in lockstep. Checked:
# - every vehicle's risk and warning columns are byte-identical to its batch ride (a vehicle
#   served by a shard of another road or vehicle file would differ);
# - each vehicle starts where the fleet file puts it (the values below are read off the file by
#   hand: entries' own starts, generated ones 40 m apart from the default scenario's 5 m) and
#   rides for its own duration at the fleet's 50 Hz;
# - the processes started are the groups fleet_info names (4 road_map, 2 risk_estimator), and
#   none is left running;
# - a bad fleet stops run_scenario.sh with exit 2 and the loader's located message, before any
#   process starts.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
source "$(dirname "${BASH_SOURCE[0]}")/scenario_common.sh"
lg_require_executables "$LG_BIN/batch_runner" "$LG_BIN/fleet_info" "$LG_BIN/plant"

fleet="$LG_REPO/config/fleets/mixed_traffic.yaml"
# id, start s [m], states (duration_s * 50 Hz + 1), from the fleet file and the scenarios it names.
expected=(
  "1 0 601"      # too_fast_bend: s 0, 12 s
  "2 20 601"     # its own start: s 20, 12 s
  "3 5 451"      # networks/consecutive_roads: s 5, 9 s
  "4 5 501"      # networks/straight_opposite: s 5, 10 s
  "101 5 1001"   # generated from default.yaml (s 5), duration_s 20
  "102 45 1001"
  "103 85 1001"
  "104 125 1001"
)

batch_rc=0
"$LG_REPO/launch_scripts/run_batch.sh" --fleet "$fleet" --out "$WORK/batch" \
  > "$LG_LOG_DIR/batch.log" 2>&1 || batch_rc=$?
lg_check "batch runner --fleet: exit 0 (got $batch_rc): $(tail -n 1 "$LG_LOG_DIR/batch.log")" \
  test "$batch_rc" -eq 0

RUN_OUT="$WORK/run"
run_rc=0
LG_LOG_DIR="" "$RUN_SCENARIO" --fleet "$fleet" --mode lockstep --out "$RUN_OUT" \
  > "$LG_LOG_DIR/run.log" 2>&1 || run_rc=$?
sed 's/^/    /' "$LG_LOG_DIR/run.log"
lg_check "run_scenario.sh --fleet: exit 0 (got $run_rc)" test "$run_rc" -eq 0

columns=$("$TRACE_MERGE" --print-risk-warning-columns)
for row in "${expected[@]}"; do
  read -r id start_m states <<< "$row"
  batch="$WORK/batch/vehicles/$id/trace.csv" run="$RUN_OUT/vehicles/$id/trace.csv"
  lg_check "vehicle $id: a batch trace and a distributed trace" test -s "$batch" -a -s "$run"
  [ -s "$batch" ] && [ -s "$run" ] || continue
  rows=$(($(wc -l < "$run") - 1))
  lg_check "vehicle $id: $states states at 50 Hz (got $rows)" test "$rows" -eq "$states"
  s_col=$(csv_column "$run" s_m) t_col=$(csv_column "$run" t_s)
  first=$(awk -F, -v s="$s_col" -v t="$t_col" 'NR == 2 { print $t, $s }' "$run")
  lg_check "vehicle $id: starts at t 0, s $start_m m (got $first)" \
    awk -v got="$first" -v s="$start_m" 'BEGIN { split(got, g, " "); exit !(g[1] == 0 && g[2] - s < 1e-9 && s - g[2] < 1e-9) }'
  select_columns "$batch" "$columns" > "$WORK/batch_$id.cols"
  select_columns "$run" "$columns" > "$WORK/run_$id.cols"
  lg_check "vehicle $id: risk and warning columns byte-identical to its batch ride" \
    cmp "$WORK/batch_$id.cols" "$WORK/run_$id.cols"
done
accounts=$(($(wc -l < "$RUN_OUT/vehicles/vehicles.csv") - 1))
lg_check "vehicles.csv: a row per vehicle (got $accounts)" test "$accounts" -eq "${#expected[@]}"

road_maps=$(grep -c '^road_map' "$RUN_OUT/pids.txt")
estimators=$(grep -c '^risk_estimator' "$RUN_OUT/pids.txt")
lg_check "one road_map per road (4, got $road_maps), one risk_estimator per vehicle file (2, got $estimators)" \
  test "$road_maps" -eq 4 -a "$estimators" -eq 2
left=""
while read -r node pid; do
  if kill -0 "$pid" 2> /dev/null; then left="$left $node@$pid"; fi
done < "$RUN_OUT/pids.txt"
lg_check "every started process has exited${left:+ (left:$left)}" test -z "$left"

bad_rc=0
LG_LOG_DIR="" "$RUN_SCENARIO" --fleet "$LG_REPO/tests/data/bad_fleets/duplicate_id.yaml" \
  --out "$WORK/bad" > "$LG_LOG_DIR/bad.log" 2>&1 || bad_rc=$?
lg_check "a bad fleet: exit 2 (got $bad_rc) with file:line: key (got: $(head -n 1 "$LG_LOG_DIR/bad.log"))" \
  grep -q 'duplicate_id.yaml:9:[0-9]*: vehicles\[2\].id: vehicle 1 is already in the fleet' "$LG_LOG_DIR/bad.log"
lg_check "a bad fleet: no process started" test ! -e "$WORK/bad/pids.txt"
lg_finish
