# Shared by the integration test scripts (source it): where the binaries are, the test's own
# domain, process bookkeeping, and small assertions that count failures.
set -uo pipefail
LG_REPO="${LEANGUARD_SOURCE_DIR:-$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)}"
LG_BIN="${LEANGUARD_BIN_DIR:-$LG_REPO/build/bin}"
export LEANGUARD_DOMAIN="${LEANGUARD_DOMAIN:-$(( 100 + $$ % 100 ))}"
export SKIP_DEFAULT_XML_FILE=1
source "$LG_REPO/launch_scripts/lib/processes.sh"

LG_FAILURES=0
LG_CHECKS=0
lg_fail() { echo "FAIL: $*" >&2; LG_FAILURES=$((LG_FAILURES + 1)); }
lg_pass() { echo "ok: $*"; }
# lg_check DESCRIPTION COMMAND...: runs the command, counts a failure when it fails.
lg_check() {
  local what="$1"; shift
  LG_CHECKS=$((LG_CHECKS + 1))
  if "$@"; then lg_pass "$what"; else lg_fail "$what"; fi
}
# lg_require_executables PATH...: exits 1 before any check when the build lacks one of them
# (a broken set-up, not a failed check).
lg_require_executables() {
  local exe
  for exe in "$@"; do
    [ -x "$exe" ] || { echo "missing $exe (build its CMake target first)" >&2; exit 1; }
  done
}
# csv_column FILE NAME: the 1-based position of column NAME in FILE's header (empty when none).
csv_column() { head -n 1 "$1" | tr ',' '\n' | grep -nx "$2" | cut -d: -f1; }
# wait_for_line PATTERN FILE SECONDS: until a line of FILE matches (grep -E); false after SECONDS.
wait_for_line() {
  local i
  for (( i = 0; i < $3 * 20; i++ )); do
    grep -Eq "$1" "$2" 2> /dev/null && return 0
    lg_pause 0.05
  done
  return 1
}
# lg_long_circle FILE: the shipped steady circle (config/scenarios/steady_circle_r60.yaml) lasting
# 60 s, written to FILE with its paths made absolute (they resolve against the file's folder):
# long enough for the fault tests to kill and restart nodes while the plant rides.
lg_long_circle() {
  sed -e "s|\.\./|$LG_REPO/config/|g" -e "s|^road: roads/|road: $LG_REPO/config/scenarios/roads/|" \
    -e "s|^duration_s:.*|duration_s: 60.0|" "$LG_REPO/config/scenarios/steady_circle_r60.yaml" \
    > "$1"
}
# lg_start_nodes ROAD VEHICLE ARGS...: starts road_map (--road ROAD), risk_estimator (--vehicle
# VEHICLE) and warning_arbiter, each with ARGS; sets LG_EXPECT to their name@pid list for
# health_monitor --expect.
lg_start_nodes() {
  local road="$1" vehicle="$2"
  shift 2
  lg_start road_map "$LG_BIN/road_map" "$@" --road "$road"
  LG_EXPECT="road_map@$LG_LAST_PID"
  lg_start risk_estimator "$LG_BIN/risk_estimator" "$@" --vehicle "$vehicle"
  LG_EXPECT="$LG_EXPECT,risk_estimator@$LG_LAST_PID"
  lg_start warning_arbiter "$LG_BIN/warning_arbiter" "$@"
  LG_EXPECT="$LG_EXPECT,warning_arbiter@$LG_LAST_PID"
}
# lg_await_running EXPECT [ARGS...]: health_monitor --expect EXPECT (name@pid,...) within 30 s,
# or the test fails and ends here. ARGS go to health_monitor (a --dds-profile the nodes share).
lg_await_running() {
  local expect="$1"
  shift
  local rc=0
  "$LG_BIN/health_monitor" --expect "$expect" --timeout 30 --log-level warn "$@" \
    > "$LG_LOG_DIR/health_monitor.log" 2>&1 || rc=$?
  if [ "$rc" -ne 0 ]; then
    lg_fail "the nodes became RUNNING within 30 s (health_monitor: $(lg_exit_text "$rc"))"
    lg_finish
  fi
}
# Prints the closing line ctest-independent tools read, and exits non-zero on any failure.
lg_finish() {
  lg_stop_all || true
  echo "$((LG_CHECKS - LG_FAILURES)) passed, $LG_FAILURES failed"
  if [ "$LG_FAILURES" -eq 0 ]; then
    lg_cleanup_logs
    exit 0
  fi
  echo "logs kept in $LG_LOG_DIR" >&2
  exit 1
}
