#!/usr/bin/env bash
# Installs the dependencies, then configures and builds LeanGuard into $LEANGUARD_BUILD_DIR
# (default: build/ at the top of the repo). Warnings in project code are errors.
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${LEANGUARD_BUILD_DIR:-$repo/build}"

"$repo/launch_scripts/install_deps.sh"
mkdir -p "$build_dir"
cmake -S "$repo" -B "$build_dir" -DCMAKE_BUILD_TYPE="${LEANGUARD_BUILD_TYPE:-RelWithDebInfo}" \
  -DLEANGUARD_WERROR=ON > "$build_dir/configure.log" 2>&1 || { cat "$build_dir/configure.log"; exit 1; }
cmake --build "$build_dir" -j"$(nproc)"
