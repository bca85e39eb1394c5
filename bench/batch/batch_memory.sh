#!/usr/bin/env bash
# batch_memory.sh [--seconds S] [--baseline-seconds B] [--rate HZ] [--keep DIR]: the batch
# runner's peak memory (max RSS, /usr/bin/time) on one ride of S simulated seconds against the
# same ride of B seconds, measured in the same run, both through the whole pipeline with
# trace.csv written. The ride: the sport tourer at 20 m/s round a 200 m circle (a quarter of
# the grip) at HZ. Memory that does not grow with the ride gives a ratio near 1; a per-row
# history would give about S / B. Prints both peaks, the ratio, and the growth per simulated
# hour. Defaults: one hour against one minute at 1 kHz (about 20-30 minutes of wall time on a
# 2-core machine: most of it the 2.6 GB trace, which is removed afterwards unless --keep).
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
bin="${LEANGUARD_BIN_DIR:-$repo/build/bin}"
seconds=3600 baseline=60 rate=1000 keep=""
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds="$2"; shift 2 ;;
    --baseline-seconds) baseline="$2"; shift 2 ;;
    --rate) rate="$2"; shift 2 ;;
    --keep) keep="$2"; shift 2 ;;
    -h|--help) sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "batch_memory.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
for value in "$seconds" "$baseline" "$rate"; do
  [[ "$value" =~ ^[0-9]+$ ]] && [ "$value" -gt 0 ] ||
    { echo "batch_memory.sh: --seconds, --baseline-seconds and --rate take positive integers (got $value)" >&2; exit 2; }
done
[ -x /usr/bin/time ] || { echo "batch_memory.sh: /usr/bin/time is missing (Debian package time)" >&2; exit 2; }
[ -x "$bin/batch_runner" ] || { echo "batch_memory.sh: $bin/batch_runner missing (build it first)" >&2; exit 2; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
# Long enough for the longer ride at 20 m/s, with room to spare.
length_m=$(( (seconds > baseline ? seconds : baseline) * 20 + 1000 ))
cat > "$work/road.yaml" <<ROAD
name: memory_circle
description: "R 200 m, ${length_m} m"
start: {x_m: 0.0, y_m: 0.0, heading_deg: 0.0}
defaults: {width_m: 3.5, mu_x: 1.0, mu_y: 1.0, speed_limit_mps: 30.0}
segments:
  - {type: line, length_m: 50.0}
  - {type: clothoid, length_m: 30.0, curvature_start_1pm: 0, curvature_end_1pm: 0.005}
  - {type: arc, curvature_1pm: 0.005, length_m: ${length_m}.0}
ROAD
# run_ride S: prints "max_rss_kB wall_s rows"
run_ride() {
  local s="$1" dir="$work/ride_$1"
  cat > "$work/ride_$s.yaml" <<SCEN
name: memory_${s}s
vehicle: $repo/config/vehicles/sport_tourer.yaml
road: road.yaml
rider: $repo/config/riders/default.yaml
initial: {s_m: 0.0, speed_mps: 20.0}
speed_profile:
  along: distance
  points: [{s_m: 0.0, speed_mps: 20.0}]
duration_s: $s.0
output_rate_hz: $rate
SCEN
  /usr/bin/time -f "%M %e" -o "$work/time_$s" "$bin/batch_runner" "$work/ride_$s.yaml" --out "$dir" \
    > "$work/log_$s" 2>&1 || { cat "$work/log_$s" >&2; exit 1; }
  local rows
  rows=$(( $(wc -l < "$dir/trace.csv") - 1 ))
  echo "$(cat "$work/time_$s") $rows"
  if [ -n "$keep" ]; then mkdir -p "$keep"; cp "$dir/trace.csv" "$keep/trace_${s}s.csv"; fi
  rm -rf "$dir"
}
read -r base_kb base_wall base_rows < <(run_ride "$baseline")
read -r long_kb long_wall long_rows < <(run_ride "$seconds")
awk -v bk="$base_kb" -v bw="$base_wall" -v br="$base_rows" -v bs="$baseline" \
    -v lk="$long_kb" -v lw="$long_wall" -v lr="$long_rows" -v ls="$seconds" -v hz="$rate" 'BEGIN {
  printf "batch memory at %d Hz (max RSS of batch_runner, trace.csv written)\n", hz
  printf "  baseline: %6d s simulated, %9d rows: %8.1f MB in %7.1f s wall\n", bs, br, bk / 1024, bw
  printf "  ride:     %6d s simulated, %9d rows: %8.1f MB in %7.1f s wall\n", ls, lr, lk / 1024, lw
  printf "  ratio ride / baseline: %.3f (rows %.0fx)\n", lk / bk, lr / br
  printf "  growth: %.2f MB per simulated hour\n", (lk - bk) / 1024 / (ls - bs) * 3600
}'
