#!/usr/bin/env bash
# launch_scripts/lint_layers.sh: passes on this repository, and on copies of it with one
# deliberate upward include each (risk -> sim, sim -> a node, a node -> another node, the
# product or sim/ -> harness/, an undeclared folder) fails with exit 1 naming that file and
# line; a bad flag exits 2.
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
lint="$repo/launch_scripts/lint_layers.sh"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

"$lint" || { echo "FAIL: lint_layers rejects the repository itself"; exit 1; }

# expect_violation FILE LINE_TEXT: a copy of the tree plus FILE holding one include at line 3.
expect_violation() {
  local file="$1" include="$2" tree="$work/tree$RANDOM"
  mkdir -p "$tree"
  cp -r "$repo/components" "$repo/sim" "$repo/harness" "$repo/bench" "$tree/"
  mkdir -p "$tree/$(dirname "$file")"
  printf '#pragma once\n// a deliberate upward include\n#include "%s"\n' "$include" > "$tree/$file"
  local out status=0
  out="$("$lint" --root "$tree" 2>&1)" || status=$?
  if [ "$status" -ne 1 ]; then
    echo "FAIL: $file including $include: exit $status, want 1"; echo "$out"; exit 1
  fi
  if ! grep -q "^$file:3: " <<<"$out"; then
    echo "FAIL: $file including $include: no '$file:3:' in the message"; echo "$out"; exit 1
  fi
  echo "ok: $(grep "^$file:3: " <<<"$out")"
}

expect_violation components/risk/upward.hpp sim/model/dip_model.hpp
expect_violation components/vehicle/upward.hpp sim/scenario/scenario.hpp
expect_violation components/wire/upward.cpp harness/batch/pipeline.hpp
expect_violation components/warning_arbiter/upward.cpp harness/plant/plant_core.hpp
expect_violation components/road_map/upward.cpp sim/scenario/scenario.hpp
expect_violation sim/scenario/upward.cpp harness/plant/plant_core.hpp
expect_violation sim/scenario/upward.cpp components/warning_arbiter/arbiter_wire.hpp
expect_violation components/risk_estimator/upward.cpp components/road_map/road_map_core.hpp
expect_violation bench/risk/upward.cpp sim/model/dip_model.hpp
expect_violation components/newfolder/upward.cpp components/road/road.hpp
expect_violation harness/newfolder/upward.cpp components/road/road.hpp

status=0
"$lint" --root >/dev/null 2>&1 || status=$?
[ "$status" -eq 2 ] || { echo "FAIL: --root without a directory: exit $status, want 2"; exit 1; }
status=0
"$lint" --no-such-flag >/dev/null 2>&1 || status=$?
[ "$status" -eq 2 ] || { echo "FAIL: unknown flag: exit $status, want 2"; exit 1; }
echo "PASS"
