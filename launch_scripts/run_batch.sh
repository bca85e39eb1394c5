#!/usr/bin/env bash
# run_batch.sh SCENARIO --out DIR: runs one scenario in one process (no DDS) and writes
# DIR/trace.csv; run_batch.sh --fleet FLEET --out DIR: every vehicle of a fleet, one after the
# other in the same process, DIR/vehicles/ID/trace.csv. Builds first (launch_scripts/build.sh)
# when the batch_runner binary is missing.
# Exit codes are batch_runner's: 0 done, 2 bad input file (file:line:col: key), 1 other failure.
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin_dir="${LEANGUARD_BIN_DIR:-${LEANGUARD_BUILD_DIR:-$repo/build}/bin}"
if [ ! -x "$bin_dir/batch_runner" ]; then
  "$repo/launch_scripts/build.sh" >&2
fi
exec "$bin_dir/batch_runner" "$@"
