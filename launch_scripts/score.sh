#!/usr/bin/env bash
# score.sh [--suite FILE] [--jobs N] [--out DIR] [--keep-traces] [--assert-floors FILE]
#          [--only REGEX] [--no-plots] [--seed N]: the effectiveness score (docs/score.md).
#   --seed N draws the suite's roads with seed N instead of the suite file's (a held-out set).
#   - generates the suite's rides (default config/score/full.yaml) and writes each one's road and
#     scenario under DIR/rides/<id>/ (replay one: launch_scripts/run_batch.sh
#     DIR/rides/<id>/scenario.yaml --out ... [--open-loop]);
#   - runs every ride open loop (no warning reaches the rider) and closed loop through the
#     in-process pipeline on N threads (default: the number of cores);
#   - DIR/summary.md (also printed), DIR/rides.csv, DIR/plots/lead_time_histogram.png and
#     DIR/plots/saved_vs_speed_ratio.png (gnuplot).
# Default DIR: out/score. Builds the score binary first when it is missing (build.sh;
# LEANGUARD_BUILD_DIR or LEANGUARD_BIN_DIR choose the build, as for run_batch.sh).
# Exit codes: 0 done (the issue's targets are reported, not enforced), 1 a floor (the suite's
# floors: or --assert-floors FILE) failed or a ride could not run, 2 bad suite, floors or flag.
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin_dir="${LEANGUARD_BIN_DIR:-${LEANGUARD_BUILD_DIR:-$repo/build}/bin}"
if [ ! -x "$bin_dir/score" ]; then
  "$repo/launch_scripts/build.sh" >&2
fi
has_out=0
for arg in "$@"; do
  case "$arg" in --out|--out=*) has_out=1 ;; esac
done
if [ "$has_out" -eq 0 ]; then
  exec "$bin_dir/score" --out "$repo/out/score" "$@"
fi
exec "$bin_dir/score" "$@"
