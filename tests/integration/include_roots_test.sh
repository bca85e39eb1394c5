#!/usr/bin/env bash
# The build's include roots (cmake/LeanGuardTargets.cmake): a library's own compile command
# compiles an include of a library it links and rejects one of a library it does not link.
# Uses the build's compile_commands.json; skips (77) without it.
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build_dir="$(cd "${LEANGUARD_BIN_DIR:-$repo/build/bin}/.." && pwd)"
db="$build_dir/compile_commands.json"
[ -f "$db" ] || { echo "SKIP: no $db"; exit 77; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# compile SOURCE INCLUDE: SOURCE's own command (from the database) on a file holding INCLUDE.
compile() {
  local source="$repo/$1" include="$2" line dir cmd
  line="$(grep -n "\"file\": \"$source\"" "$db" | head -1 | cut -d: -f1)"
  [ -n "$line" ] || { echo "FAIL: $1 not in $db"; exit 1; }
  dir="$(sed -n "$((line - 2))p" "$db" | sed 's/.*"directory": "\(.*\)",/\1/')"
  cmd="$(sed -n "$((line - 1))p" "$db" | sed 's/.*"command": "\(.*\)",/\1/')"
  cmd="${cmd%% -o *}"
  cmd="$(printf '%s' "$cmd" | sed 's/\\\\/\x01/g; s/\\"/"/g; s/\x01/\\/g')"  # JSON unescape
  printf '#include "%s"\n' "$include" > "$work/probe.cpp"
  (cd "$dir" && eval "$cmd -fsyntax-only $work/probe.cpp") > "$work/out" 2>&1
}

# expect SOURCE INCLUDE compiles|fails
expect() {
  local status=0
  compile "$1" "$2" || status=$?
  if [ "$3" = compiles ] && [ "$status" -ne 0 ]; then
    echo "FAIL: $1's command does not compile an include of $2"; cat "$work/out"; exit 1
  fi
  if [ "$3" = fails ]; then
    if [ "$status" -eq 0 ]; then echo "FAIL: $1's command compiles an include of $2"; exit 1; fi
    grep -q "$2: No such file" "$work/out" || { echo "FAIL: $1 + $2: other error"; cat "$work/out"; exit 1; }
  fi
  echo "ok: $1 + $2 $3"
}

expect components/risk/risk.cpp components/vehicle/vehicle_physics.hpp compiles
expect components/risk/risk.cpp sim/model/dip_model.hpp fails
expect components/vehicle/vehicle_parameters.cpp components/risk/risk.hpp fails
expect sim/model/dip_model.cpp components/vehicle/vehicle_parameters.hpp compiles
expect sim/model/dip_model.cpp harness/plant/plant_core.hpp fails
expect sim/scenario/scenario_stepper.cpp harness/batch/batch_run.hpp fails
expect harness/batch/pipeline.cpp harness/plant/plant_core.hpp compiles
expect components/road_map/road_map_core.cpp harness/plant/plant_core.hpp fails
echo "PASS"
