#!/usr/bin/env bash
# Determinism: for every scenario in config/scenarios/ (top level *.yaml, and the rides on
# OpenDRIVE networks in config/scenarios/networks), the lockstep run through the four processes (launch_scripts/run_scenario.sh, merged trace.csv)
# gives the batch runner's (launch_scripts/run_batch.sh) risk and warning columns byte for byte.
# Columns are compared by name (trace_merge --print-risk-warning-columns: wire::risk_column_names()
# then wire::warning_column_names()); a batch trace without them fails naming the missing ones.
# After each run no process it started is left running.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
source "$(dirname "${BASH_SOURCE[0]}")/scenario_common.sh"

columns=$("$TRACE_MERGE" --print-risk-warning-columns)
lg_check "compared columns: $columns" test -n "$columns"
for scenario in "$LG_REPO"/config/scenarios/*.yaml "$LG_REPO"/config/scenarios/networks/*.yaml; do
  name=$(basename "$scenario" .yaml)
  batch_rc=0
  "$LG_REPO/launch_scripts/run_batch.sh" "$scenario" --out "$WORK/batch_$name" \
    > "$LG_LOG_DIR/batch_$name.log" 2>&1 || batch_rc=$?
  lg_check "$name: batch runner exit 0 (got $batch_rc): $(tail -n 1 "$LG_LOG_DIR/batch_$name.log")" \
    test "$batch_rc" -eq 0
  run_scenario "$name" "$scenario" lockstep --no-plots
  missing_rc=0
  select_columns "$WORK/batch_$name/trace.csv" "$columns" > "$WORK/batch_$name.cols" \
    2> "$WORK/batch_$name.missing" || missing_rc=$?
  lg_check "$name: the batch trace has every compared column$( [ "$missing_rc" -eq 0 ] || echo " ($(cat "$WORK/batch_$name.missing"))")" \
    test "$missing_rc" -eq 0
  select_columns "$RUN_OUT/trace.csv" "$columns" > "$WORK/run_$name.cols"
  rows=$(($(wc -l < "$WORK/run_$name.cols") - 1))
  if [ "$missing_rc" -eq 0 ]; then
    lg_check "$name: risk and warning columns byte-identical to the batch run ($rows rows)" \
      cmp "$WORK/batch_$name.cols" "$WORK/run_$name.cols"
    if ! cmp -s "$WORK/batch_$name.cols" "$WORK/run_$name.cols"; then
      diff "$WORK/batch_$name.cols" "$WORK/run_$name.cols" | head -n 6 | sed 's/^/    /'
    fi
  fi
done
lg_finish
