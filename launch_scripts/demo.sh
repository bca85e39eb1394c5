#!/usr/bin/env bash
# LeanGuard's main job on a fresh machine: installs and builds if needed, then shows the product
# doing its job on a hazard met too fast (config/scenarios/hairpin_too_fast.yaml: 50 km/h into a
# 20 m hairpin). The ride goes through all four processes plus the recorder on the loopback-only
# DDS profile (launch_scripts/run_scenario.sh, lockstep: as fast as the processes go), with the
# virtual rider reacting to the warnings; then the same ride without assistance (the in-process
# batch, warnings computed but never shown to the rider), which ends in a loss of control.
# Prints both summaries; trace.csv, plots and logs in DIR, the unassisted ride in DIR/unassisted.
#   ./launch_scripts/demo.sh [--out DIR] [--mode lockstep|realtime] [--seconds N] [--scenario FILE]
#                            [--fleet FILE] [--secure]
# --fleet FILE: a fleet instead (docs/scenarios.md, "Fleets"): every vehicle through the
# processes with assistance, then every vehicle unassisted in the batch, and a line per vehicle
# comparing the two (loss of control or not, and STRONG's lead on the unassisted one).
# --seconds N: how long to show the deployment's health before the ride (default 0; CI passes 2).
# --secure: the ride and the health display under DDS Security (run_scenario.sh --secure).
# Exit code: run_scenario.sh's (0 all processes exited 0 and the trace was written), else the
# batch runner's.
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds=0
secure=0
mode=lockstep
out="$repo/out/demo"
scenario="$repo/config/scenarios/hairpin_too_fast.yaml"
fleet=""
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) [ $# -ge 2 ] || { echo "demo.sh: --seconds needs a value" >&2; exit 2; }; seconds="$2"; shift 2 ;;
    --out) [ $# -ge 2 ] || { echo "demo.sh: --out needs a value" >&2; exit 2; }; out="$2"; shift 2 ;;
    --mode) [ $# -ge 2 ] || { echo "demo.sh: --mode needs a value" >&2; exit 2; }; mode="$2"; shift 2 ;;
    --scenario) [ $# -ge 2 ] || { echo "demo.sh: --scenario needs a value" >&2; exit 2; }; scenario="$2"; shift 2 ;;
    --secure) secure=1; shift ;;
    --fleet) [ $# -ge 2 ] || { echo "demo.sh: --fleet needs a value" >&2; exit 2; }; fleet="$2"; shift 2 ;;
    -h|--help) sed -n '2,17p' "$0"; exit 0 ;;
    *) echo "demo.sh: unknown argument '$1' (try --help)" >&2; exit 2 ;;
  esac
done
case "$seconds" in ''|*[!0-9]*) echo "demo.sh: --seconds: '$seconds' is not a whole number" >&2; exit 2 ;; esac

build_dir="${LEANGUARD_BUILD_DIR:-$repo/build}"
bin="${LEANGUARD_BIN_DIR:-$build_dir/bin}"
for exe in plant road_map risk_estimator warning_arbiter recorder health_monitor trace_merge batch_runner; do
  if [ ! -x "$bin/$exe" ]; then LEANGUARD_BUILD_DIR="$build_dir" "$repo/launch_scripts/build.sh"; break; fi
done
export LEANGUARD_DOMAIN="${LEANGUARD_DOMAIN:-0}"
export SKIP_DEFAULT_XML_FILE=1
[ -f "$scenario" ] || { echo "demo.sh: --scenario: no such file '$scenario'" >&2; exit 2; }
[ -z "$fleet" ] || [ -f "$fleet" ] || { echo "demo.sh: --fleet: no such file '$fleet'" >&2; exit 2; }
ride=("$scenario") title="$(basename "$scenario" .yaml)"
[ -z "$fleet" ] || { ride=(--fleet "$fleet"); title="fleet $(basename "$fleet" .yaml)"; }
secure_args=() security="" profile="profile localhost (UDP on 127.0.0.1 only)"
if [ "$secure" = 1 ]; then
  # Before the health display starts: it needs the credentials too.
  source "$repo/launch_scripts/lib/security.sh"
  lg_secure_credentials "$repo" "$build_dir" || exit 1
  secure_args=(--secure)
  security=", DDS Security (credentials in $LEANGUARD_SECURITY_DIR)"
  profile="profile $LEANGUARD_DDS_PROFILE (loopback only)"
fi
echo "LeanGuard demo: $title, $mode, domain $LEANGUARD_DOMAIN, $profile$security"

if [ "$seconds" -gt 0 ]; then
  # The health of whatever runs on the domain while the ride starts (health_monitor --follow).
  mkdir -p "$out"
  "$bin/health_monitor" --follow --log-level warn > "$out/health_follow.log" 2>&1 &
  monitor_pid=$!
  trap 'kill -TERM "$monitor_pid" 2> /dev/null || true' EXIT
fi
status=0
"$repo/launch_scripts/run_scenario.sh" "${ride[@]}" --mode "$mode" --out "$out" "${secure_args[@]}" || status=$?
if [ "$seconds" -gt 0 ]; then
  kill -TERM "$monitor_pid" 2> /dev/null || true
  wait "$monitor_pid" 2> /dev/null || true
  trap - EXIT
  echo "--- health seen during the ride (first $seconds s of reports) ---"
  awk -v n="$seconds" 'NR <= 10 * n' "$out/health_follow.log"
fi
[ "$status" -eq 0 ] || exit "$status"

if [ -n "$fleet" ]; then
  echo "--- the same fleet without assistance (batch, no rider sees a warning) ---"
  "$bin/batch_runner" --fleet "$fleet" --open-loop --out "$out/unassisted" > "$out/unassisted.log" || exit $?
  tail -n 1 "$out/unassisted.log"
  # Per vehicle: the assisted ride's account (run_scenario's vehicles.csv) against the unassisted
  # trace's first event and first STRONG (columns by name).
  printf '%-8s %-40s %s\n' vehicle "unassisted" "assisted"
  tail -n +2 "$out/vehicles/vehicles.csv" | while IFS=, read -r id _ _ _ _ _ loc loc_s _ _; do
    unassisted=$(awk -F, '
      NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
      strong == "" && $col["warning_level"] == "WARNING_STRONG" { strong = $col["t_s"] }
      $col["event"] != "" && $col["event"] != "NONE" { event = $col["event"]; t = $col["t_s"]; exit }
      END {
        if (event == "") { print "no loss of control"; exit }
        printf "%s at %.2f s%s", event, t, strong == "" ? ", no STRONG before" : sprintf(", STRONG %.2f s before", t - strong)
      }' "$out/unassisted/vehicles/$id/trace.csv")
    assisted="no loss of control"
    [ -z "$loc" ] || assisted="$loc at $loc_s s"
    printf '%-8s %-40s %s\n' "$id" "$unassisted" "$assisted"
  done
  exit 0
fi
echo "--- the same ride without assistance (batch, the rider never sees a warning) ---"
"$bin/batch_runner" "$scenario" --open-loop --out "$out/unassisted" || exit $?
# When each level would have been shown, and how long before the loss of control (columns by
# name from the trace's header).
awk -F, '
  NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
  {
    t = $col["t_s"]; level = $col["warning_level"]; sub(/^WARNING_/, "", level)
    if (!(level in first) && level != "NONE") {
      first[level] = t; advice[level] = $col["recommended_speed_mps"]; where[level] = $col["warning_hazard_distance_m"]
    }
    if (event == "" && $col["event"] != "" && $col["event"] != "NONE") { event = $col["event"]; event_t = t }
  }
  END {
    if (event == "") { print "unassisted: no loss of control"; exit }
    printf "unassisted: %s at t = %.2f s\n", event, event_t
    n = split("LOW MEDIUM STRONG", levels, " ")
    for (i = 1; i <= n; i++) {
      l = levels[i]
      if (l in first && first[l] <= event_t)
        printf "  %-6s would have come at t = %.2f s: %.2f s before it%s\n", l, first[l], event_t - first[l],
               advice[l] == "" ? " (no recommended speed)" : sprintf(" (recommended %.1f km/h, hazard %.0f m ahead)", advice[l] * 3.6, where[l])
      else
        printf "  %-6s not before it\n", l
    }
  }' "$out/unassisted/trace.csv"
