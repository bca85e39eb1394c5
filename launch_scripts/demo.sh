#!/usr/bin/env bash
# LeanGuard's main job on a fresh machine: installs and builds if needed, then runs the default
# scenario (config/scenarios/default.yaml, 60 s of riding) through all four processes plus the
# recorder on the loopback-only DDS profile (launch_scripts/run_scenario.sh, lockstep: as fast
# as the processes go, ~10-20 s), and prints the summary; trace.csv, plots and logs in DIR.
#   ./launch_scripts/demo.sh [--out DIR] [--mode lockstep|realtime] [--seconds N]
# --seconds N: how long to show the deployment's health before the ride (default 0; CI passes 2).
# Exit code: run_scenario.sh's (0 all processes exited 0 and the trace was written).
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds=0
mode=lockstep
out="$repo/out/demo"
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) [ $# -ge 2 ] || { echo "demo.sh: --seconds needs a value" >&2; exit 2; }; seconds="$2"; shift 2 ;;
    --out) [ $# -ge 2 ] || { echo "demo.sh: --out needs a value" >&2; exit 2; }; out="$2"; shift 2 ;;
    --mode) [ $# -ge 2 ] || { echo "demo.sh: --mode needs a value" >&2; exit 2; }; mode="$2"; shift 2 ;;
    -h|--help) sed -n '2,8p' "$0"; exit 0 ;;
    *) echo "demo.sh: unknown argument '$1' (try --help)" >&2; exit 2 ;;
  esac
done
case "$seconds" in ''|*[!0-9]*) echo "demo.sh: --seconds: '$seconds' is not a whole number" >&2; exit 2 ;; esac

build_dir="${LEANGUARD_BUILD_DIR:-$repo/build}"
bin="${LEANGUARD_BIN_DIR:-$build_dir/bin}"
for exe in plant road_map risk_estimator warning_arbiter recorder health_monitor trace_merge; do
  if [ ! -x "$bin/$exe" ]; then LEANGUARD_BUILD_DIR="$build_dir" "$repo/launch_scripts/build.sh"; break; fi
done
export LEANGUARD_DOMAIN="${LEANGUARD_DOMAIN:-0}"
export SKIP_DEFAULT_XML_FILE=1
echo "LeanGuard demo: default scenario, $mode, domain $LEANGUARD_DOMAIN, profile localhost (loopback and shared memory only)"

if [ "$seconds" -gt 0 ]; then
  # The health of whatever runs on the domain while the ride starts (health_monitor --follow).
  mkdir -p "$out"
  "$bin/health_monitor" --follow --log-level warn > "$out/health_follow.log" 2>&1 &
  monitor_pid=$!
  trap 'kill -TERM "$monitor_pid" 2> /dev/null || true' EXIT
fi
status=0
"$repo/launch_scripts/run_scenario.sh" "$repo/config/scenarios/default.yaml" --mode "$mode" \
  --out "$out" || status=$?
if [ "$seconds" -gt 0 ]; then
  kill -TERM "$monitor_pid" 2> /dev/null || true
  wait "$monitor_pid" 2> /dev/null || true
  trap - EXIT
  echo "--- health seen during the ride (first $seconds s of reports) ---"
  awk -v n="$seconds" 'NR <= 10 * n' "$out/health_follow.log"
fi
exit "$status"
