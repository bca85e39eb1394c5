#!/usr/bin/env bash
# The whole test suite on a fresh machine: installs, builds, runs every test with ctest.
# Extra arguments go to ctest (for example: -L unit, -R dds).
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${LEANGUARD_BUILD_DIR:-$repo/build}"

"$repo/launch_scripts/build.sh"
cd "$build_dir"
ctest -j2 --output-on-failure --timeout 900 "$@"
