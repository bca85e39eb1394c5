#!/usr/bin/env bash
# lint_layers.sh [--root DIR]: fails (exit 1), naming file:line, on a project include that runs
# against the layers below. Checks every .cpp/.hpp/.h under components/, sim/, harness/ and
# bench/ of DIR (default: this repository); tests/ may include anything. Fast: one grep, one awk.
#
# Why these layers: the product (components/: road, risk, arbiter, vehicle, wire, common and the
# node folders built on them) never includes sim/ or harness/, so that it runs unchanged against
# a real vehicle; the simulated world (sim/) never includes a node folder or harness/, so that a
# node can be replaced without touching the physics; harness/ (the plant, the simulated world's
# DDS node; batch, the simulated world and every node core in one process; score, rides through
# batch) sits above both and may include anything. No node folder includes another one.
# The build enforces the same graph through per-target include roots
# (cmake/LeanGuardTargets.cmake); this table states it in one place and names the offending line.
#
# Table: a folder, then the folders its files may include (its own folder always; `*`: any
# folder). A folder of components/, sim/, harness/ or bench/ missing from the table is an error
# too, so a new folder gets declared. leanguard_idl is the generated wire types.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [ "${1:-}" = "--root" ]; then
  [ -n "${2:-}" ] || { echo "lint_layers: --root needs a directory" >&2; exit 2; }
  root="$2"
elif [ -n "${1:-}" ]; then
  echo "lint_layers: unknown argument '$1' (usage: lint_layers.sh [--root DIR])" >&2
  exit 2
fi
[ -d "$root" ] || { echo "lint_layers: no directory $root" >&2; exit 2; }

read -r -d '' table <<'EOF' || true
components/common/config
components/common/health
components/common/tracking   components/common/config
components/common/dds        components/common/config components/common/health leanguard_idl
components/fields
components/vehicle           components/common/config
components/wire              components/fields leanguard_idl
components/road              components/fields components/common/config
components/risk              components/vehicle components/road
components/arbiter           components/fields components/vehicle components/common/config
components/road_map          components/fields components/wire components/road components/common/config components/common/health components/common/dds leanguard_idl components/common/tracking
components/risk_estimator    components/fields components/wire components/risk components/arbiter components/road components/vehicle components/common/config components/common/health components/common/dds leanguard_idl components/common/tracking
components/warning_arbiter   components/wire components/arbiter components/common/config components/common/health components/common/dds leanguard_idl components/common/tracking
components/recorder          components/wire components/common/config components/common/health components/common/dds leanguard_idl
components/tools             components/fields components/wire components/common/config components/common/health components/common/dds components/common/tracking leanguard_idl
sim/model                    components/vehicle
sim/integrator               sim/model components/vehicle
sim/rider                    sim/model components/road components/vehicle components/common/config
sim/scenario                 sim/model sim/integrator sim/rider components/road components/vehicle components/wire components/common/config
harness/plant                *
harness/batch                *
harness/score                *
bench/risk                   components/risk components/vehicle components/common/config
bench/batch                  harness/batch sim/scenario sim/integrator components/wire components/common/config
bench/latency                components/common/config components/common/health components/common/dds leanguard_idl
EOF

cd "$root"
files=()
for top in components sim harness bench; do
  [ -d "$top" ] || continue
  while IFS= read -r f; do files+=("$f"); done < <(find "$top" -type f \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' \) | sort)
done
[ ${#files[@]} -gt 0 ] || { echo "lint_layers: no sources under $root" >&2; exit 1; }

# grep prints file:line:text for every quoted include; awk maps file and target to their
# folders and looks the edge up in the table.
{ grep -Hn '^[[:space:]]*#[[:space:]]*include[[:space:]]*"' "${files[@]}" || true; } | awk -v table="$table" '
  function folder_of(path,    n, p) {
    n = split(path, p, "/")
    if (p[1] == "leanguard_idl") return "leanguard_idl"
    if (p[1] == "components" && p[2] == "common" && n >= 4) return p[1] "/" p[2] "/" p[3]
    if ((p[1] == "components" || p[1] == "sim" || p[1] == "harness" || p[1] == "bench" ||
         p[1] == "tests") && n >= 3)
      return p[1] "/" p[2]
    return ""
  }
  BEGIN {
    nrows = split(table, rows, "\n")
    for (i = 1; i <= nrows; ++i) {
      nf = split(rows[i], w, /[[:space:]]+/)
      if (nf == 0 || w[1] == "") continue
      known[w[1]] = 1
      for (j = 2; j <= nf; ++j) if (w[j] != "") allowed[w[1], w[j]] = 1
    }
    bad = 0
  }
  {
    file = $0; sub(/:.*/, "", file)
    rest = substr($0, length(file) + 2)
    line = rest; sub(/:.*/, "", line)
    target = rest; sub(/^[^"]*"/, "", target); sub(/".*/, "", target)
    from = folder_of(file)
    if (from == "") next
    if (!(from in known)) {
      if (!(from in reported)) {
        printf "%s:%s: folder %s has no row in launch_scripts/lint_layers.sh\n", file, line, from
        reported[from] = 1
      }
      bad = 1
      next
    }
    to = folder_of(target)
    if (to == "" || to == from) next
    if (!((from, to) in allowed) && !((from, "*") in allowed)) {
      printf "%s:%s: %s must not include %s (\"%s\")\n", file, line, from, to, target
      bad = 1
    }
  }
  END { exit bad }
' && status=0 || status=$?
if [ "$status" -ne 0 ]; then
  echo "lint_layers: includes against the layers (table in launch_scripts/lint_layers.sh)" >&2
  exit 1
fi
