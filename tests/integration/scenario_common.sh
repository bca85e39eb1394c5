# shellcheck shell=bash disable=SC2034  # (TRACE_MERGE, RUN_S: used by the scripts sourcing this)
# Shared by the scenario_*.sh tests (source it after common.sh): runs a scenario through
# launch_scripts/run_scenario.sh with this test's domain and binaries, and checks that no
# process it started is left running.
RUN_SCENARIO="$LG_REPO/launch_scripts/run_scenario.sh"
TRACE_MERGE="$LG_BIN/trace_merge"
export LEANGUARD_BIN_DIR="$LG_BIN"
WORK="$LG_LOG_DIR/work"
mkdir -p "$WORK"

# run_scenario NAME SCENARIO MODE [ARGS...]: output in $WORK/NAME, console in $LG_LOG_DIR/NAME.log;
# sets RUN_RC and RUN_OUT; checks the exit code and that every PID it started has gone.
# RUN_PREFIX: words run_scenario.sh's command line is prefixed with (e.g. ip netns exec NS).
# run_scenario_start starts it in the background (RUN_PID), run_scenario_finish NAME waits.
run_scenario_start() {
  local name="$1" scenario="$2" mode="$3"
  shift 3
  RUN_OUT="$WORK/$name"
  RUN_START_MS=$(lg_now_ms)
  # shellcheck disable=SC2086  # RUN_PREFIX is words
  LG_LOG_DIR="" ${RUN_PREFIX:-} "$RUN_SCENARIO" "$scenario" --mode "$mode" --out "$RUN_OUT" "$@" \
    > "$LG_LOG_DIR/$name.log" 2>&1 &
  RUN_PID=$!
}
run_scenario_finish() {
  local name="$1"
  RUN_RC=0
  wait "$RUN_PID" || RUN_RC=$?
  RUN_S=$(awk -v ms="$(( $(lg_now_ms) - RUN_START_MS ))" 'BEGIN { printf "%.1f", ms / 1000 }')
  sed 's/^/    /' "$LG_LOG_DIR/$name.log"
  lg_check "$name: run_scenario.sh exit 0 (got $RUN_RC, $RUN_S s)" test "$RUN_RC" -eq 0
  check_no_process_left "$name"
}
run_scenario() { run_scenario_start "$@"; run_scenario_finish "$1"; }

# Every PID in $RUN_OUT/pids.txt is gone (and five processes were started).
check_no_process_left() {
  local name="$1" left="" count=0 node pid
  while read -r node pid; do
    count=$((count + 1))
    if kill -0 "$pid" 2> /dev/null; then left="$left $node@$pid"; fi
  done < "$RUN_OUT/pids.txt"
  lg_check "$name: all $count started processes have exited${left:+ (left:$left)}" \
    test -z "$left" -a "$count" -eq 5
}

# summary_value PATTERN: the first match of a sed -n 's/PATTERN/\1/p' in the run's summary.
summary_value() { sed -n "s/$1/\\1/p" "$RUN_OUT/summary.txt" | head -n 1; }

# select_columns FILE NAMES: the named columns (comma separated) of a CSV, in that order;
# exit 3 naming the missing ones.
select_columns() {
  awk -F, -v want="$2" '
    NR == 1 {
      n = split(want, w, ","); missing = ""
      for (i = 1; i <= n; i++) { idx[i] = 0; for (j = 1; j <= NF; j++) if ($j == w[i]) idx[i] = j
        if (!idx[i]) missing = missing " " w[i] }
      if (missing != "") { print FILENAME ": missing columns:" missing > "/dev/stderr"; exit 3 }
    }
    { line = ""; for (i = 1; i <= n; i++) line = line (i > 1 ? "," : "") $(idx[i]); print line }' "$1"
}

# batch_columns SCENARIO: the batch runner on SCENARIO (exit 0 checked), its risk and warning
# columns (trace_merge --print-risk-warning-columns) in $WORK/batch.cols, the truth the DDS runs
# of the same scenario are compared with byte for byte; sets RISK_WARNING_COLUMNS.
batch_columns() {
  local rc=0
  RISK_WARNING_COLUMNS=$("$TRACE_MERGE" --print-risk-warning-columns)
  "$LG_REPO/launch_scripts/run_batch.sh" "$1" --out "$WORK/batch" > "$LG_LOG_DIR/batch.log" 2>&1 ||
    rc=$?
  lg_check "batch runner exit 0 (got $rc)" test "$rc" -eq 0
  select_columns "$WORK/batch/trace.csv" "$RISK_WARNING_COLUMNS" > "$WORK/batch.cols"
}
