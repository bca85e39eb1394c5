#!/usr/bin/env bash
# LeanGuard's main job on a fresh machine: installs and builds if needed, then runs the default
# deployment through all four processes on the loopback-only DDS profile.
#   ./launch_scripts/demo.sh [--seconds N] [--out DIR]
# Today the processes join the domain, report their health and stop cleanly; as the plant, map,
# risk and arbiter issues land, this becomes the default scenario with its warnings and plots.
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds=3
out="$repo/out/demo"
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    -h|--help) sed -n '2,6p' "$0"; exit 0 ;;
    *) echo "demo.sh: unknown argument '$1' (try --help)" >&2; exit 2 ;;
  esac
done
case "$seconds" in ''|*[!0-9]*) echo "demo.sh: --seconds: '$seconds' is not a whole number" >&2; exit 2 ;; esac

bin="${LEANGUARD_BUILD_DIR:-$repo/build}/bin"
if [ ! -x "$bin/plant" ] || [ ! -x "$bin/health_monitor" ]; then "$repo/launch_scripts/build.sh"; fi
mkdir -p "$out"
export LG_LOG_DIR="$out/logs"
export LEANGUARD_DOMAIN="${LEANGUARD_DOMAIN:-0}"
export SKIP_DEFAULT_XML_FILE=1
source "$repo/launch_scripts/lib/processes.sh"

echo "LeanGuard demo: domain $LEANGUARD_DOMAIN, profile localhost (loopback and shared memory only), logs in $LG_LOG_DIR"
nodes=(road_map risk_estimator warning_arbiter plant)
expect=""
for node in "${nodes[@]}"; do
  lg_start "$node" "$bin/$node" --log-level warn
  expect="$expect${expect:+,}$node@$LG_LAST_PID"
done
"$bin/health_monitor" --expect "$expect" --timeout 20 --log-level warn
echo "--- health for $seconds s ---"
lg_start monitor "$bin/health_monitor" --follow --log-level warn
sleep "$seconds"
lg_stop monitor || true
cat "$LG_LOG_DIR/monitor.log"
status=0
for node in "${nodes[@]}"; do
  rc=0; lg_stop "$node" || rc=$?
  echo "$node: exit $rc after SIGTERM (${LG_STOP_MS[$node]} ms)"
  [ "$rc" -eq 0 ] || status=1
done
exit $status
