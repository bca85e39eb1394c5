#!/usr/bin/env bash
# run_scenario.sh SCENARIO [--mode lockstep|realtime] [--out DIR] [--no-plots] [--no-recorder]
#                 [--arbiter-latency-log FILE] [--secure]
# run_scenario.sh --fleet FLEET [the same options]
# Runs one scenario through the four processes plus a recorder (docs/operations.md): the
# scenario is read with scenario_info (the plant's loader); road_map (--road: the scenario's
# road), risk_estimator (--vehicle: the scenario's vehicle), warning_arbiter and the recorder
# (DIR/recorded, on a KEEP_ALL copy of the reader profiles: keep_all_profiles) are started and
# awaited RUNNING (health_monitor), then the plant; when the plant has finished the others are
# stopped by PID with SIGTERM (PIDs in DIR/pids.txt). A process that ends while the plant rides
# is reported at once, with its exit code or signal, and ends the run (the trace and summary of
# what was recorded are still written); shared memory that killed processes leave is removed
# (lg_clean_shm, launch_scripts/lib/processes.sh). Writes DIR/trace.csv (trace_merge: the
# batch runner's columns), DIR/summary.txt (printed too) and PNG plots (gnuplot, columns by
# name), logs in DIR/logs.
# Domain: LEANGUARD_DOMAIN (default 0). Binaries: LEANGUARD_BIN_DIR or LEANGUARD_BUILD_DIR/bin
# (default build/bin; launch_scripts/build.sh is run when one is missing).
# --fleet FLEET: many vehicles, each riding its own scenario (docs/scenarios.md, "Fleets"), read
# with fleet_info: one road_map per road (with its route) and one risk_estimator per vehicle
# file, each serving the fleet's vehicles on it (--serve-vehicles), one warning_arbiter, the
# plant with --fleet. Also writes DIR/vehicles/ID/trace.csv per vehicle and DIR/vehicles/
# vehicles.csv, prints a line per vehicle; no plots.
# --arbiter-latency-log FILE: passed to warning_arbiter as --latency-log (every decision's
# latency from the VehicleState's publication, CSV, written when the arbiter stops; docs/latency.md).
# --no-recorder: the four processes only (another stack records, or a latency measurement):
# no DIR/recorded, trace, summary or plots.
# --secure: every process joins with DDS Security (docs/security.md), with the credentials in
# LEANGUARD_SECURITY_DIR or else BUILD_DIR/security (made by launch_scripts/make_certs.sh when
# missing), on the localhost_udp profile unless LEANGUARD_DDS_PROFILE names another.
# LEANGUARD_SECURITY_DIR set without --secure secures the run too.
# LEANGUARD_PLANT_LAUNCHER: words the plant's command line is prefixed with, a launcher that
# execs it (so its PID is the plant's), e.g. "ip netns exec vehicle env LEANGUARD_DDS_PROFILE=P":
# the plant on another host's network (tests/integration/two_hosts.sh).
# Exit: 0 all processes exited 0 and the trace was written; 2 bad arguments or scenario file;
# 1 otherwise.
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
usage() { sed -n '2,35p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }
die2() { echo "run_scenario.sh: $*" >&2; exit 2; }

scenario="" fleet="" mode=lockstep out="" plots=1 recorder=1 latency_log="" secure=0
while [ $# -gt 0 ]; do
  case "$1" in
    --fleet) [ $# -ge 2 ] || die2 "--fleet needs a value"; fleet="$2"; shift 2 ;;
    --mode) [ $# -ge 2 ] || die2 "--mode needs a value"; mode="$2"; shift 2 ;;
    --out) [ $# -ge 2 ] || die2 "--out needs a value"; out="$2"; shift 2 ;;
    --no-plots) plots=0; shift ;;
    --no-recorder) recorder=0; plots=0; shift ;;
    --secure) secure=1; shift ;;
    --arbiter-latency-log) [ $# -ge 2 ] || die2 "--arbiter-latency-log needs a value"; latency_log="$2"; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    -*) die2 "unknown option '$1' (try --help)" ;;
    *) [ -z "$scenario" ] || die2 "one scenario only (got '$scenario' and '$1')"; scenario="$1"; shift ;;
  esac
done
[ -z "$scenario" ] || [ -z "$fleet" ] || die2 "a scenario or --fleet, not both"
[ -n "$scenario$fleet" ] || { usage >&2; exit 2; }
case "$mode" in lockstep|realtime) ;; *) die2 "--mode: '$mode' is neither lockstep nor realtime" ;; esac
if [ -n "$fleet" ]; then
  [ -f "$fleet" ] || die2 "$fleet: no such fleet file"
  fleet="$(cd "$(dirname "$fleet")" && pwd)/$(basename "$fleet")"
  plots=0
else
  [ -f "$scenario" ] || die2 "$scenario: no such scenario file"
  scenario="$(cd "$(dirname "$scenario")" && pwd)/$(basename "$scenario")"
fi
arbiter_args=()
if [ -n "$latency_log" ]; then
  [ -d "$(dirname "$latency_log")" ] || die2 "--arbiter-latency-log: no such directory $(dirname "$latency_log")"
  latency_log="$(cd "$(dirname "$latency_log")" && pwd)/$(basename "$latency_log")"
  arbiter_args=(--latency-log "$latency_log")
fi

build_dir="${LEANGUARD_BUILD_DIR:-$repo/build}"
bin="${LEANGUARD_BIN_DIR:-$build_dir/bin}"
for exe in plant road_map risk_estimator warning_arbiter recorder health_monitor trace_merge \
           scenario_info fleet_info keep_all_profiles; do
  if [ ! -x "$bin/$exe" ]; then
    echo "run_scenario.sh: $bin/$exe missing; building" >&2
    LEANGUARD_BUILD_DIR="$build_dir" "$repo/launch_scripts/build.sh" >&2
    break
  fi
done

# The scenario or fleet as the plant will read it (its own loader; paths resolved against the
# file's folder): a bad file stops here with the loader's file:line:col message, before any
# process. A road group is "SLICE<TAB>ROAD<TAB>ROUTE", a vehicle group "SLICE<TAB>VEHICLE": one
# scenario is one group of each, serving every vehicle.
declare -A info=()
road_groups=() vehicle_groups=() fleet_vehicles=()
if [ -n "$fleet" ]; then
  info_text="$("$bin/fleet_info" "$fleet")" || exit $?
  while IFS='=' read -r key value; do
    case "$key" in
      road_group) road_groups+=("$value") ;;
      vehicle_group) vehicle_groups+=("$value") ;;
      vehicle) fleet_vehicles+=("$value") ;;
      *) info[$key]="$value" ;;
    esac
  done <<< "$info_text"
  plant_ride=(--fleet "$fleet")
else
  info_text="$("$bin/scenario_info" "$scenario" --field name --field vehicle_file --field road_file \
    --field route_file --field duration_s)" || exit $?
  while IFS='=' read -r key value; do info[$key]="$value"; done <<< "$info_text"
  road_groups=("$(printf '\t%s\t%s' "${info[road_file]}" "${info[route_file]}")")
  vehicle_groups=("$(printf '\t%s' "${info[vehicle_file]}")")
  plant_ride=(--scenario "$scenario")
fi
name="${info[name]}"
duration="${info[duration_s]}"
out="${out:-$repo/out/$name}"
mkdir -p "$out"
out="$(cd "$out" && pwd)"

export LEANGUARD_DOMAIN="${LEANGUARD_DOMAIN:-0}"
export SKIP_DEFAULT_XML_FILE=1
rm -rf "$out/recorded" "$out/logs"
export LG_LOG_DIR="$out/logs"
source "$repo/launch_scripts/lib/processes.sh"
if [ "$secure" = 1 ]; then
  source "$repo/launch_scripts/lib/security.sh"
  lg_secure_credentials "$repo" "$build_dir" || exit 1
fi
security="off"
[ -z "${LEANGUARD_SECURITY_DIR:-}" ] ||
  security="DDS Security, credentials in $LEANGUARD_SECURITY_DIR, profile ${LEANGUARD_DDS_PROFILE:-localhost}"

# The recorder keeps every sample it receives: the shipped reader profiles of the per-sample
# realtime topics and of the warning keep the last sample per vehicle (what a consumer needs),
# which can overwrite a sample before the recorder has taken it. Its copy of the profiles makes
# those readers KEEP_ALL; QoS on the wire (reliability, durability, deadline) and every other
# process's profiles are unchanged.
if [ "$recorder" = 1 ]; then
  # The file every other process reads (node_command_line.cpp: FASTRTPS_DEFAULT_PROFILES_FILE,
  # else the shipped one); LEANGUARD_DDS_PROFILES names it for the recorder alone.
  profiles="${LEANGUARD_DDS_PROFILES:-${FASTRTPS_DEFAULT_PROFILES_FILE:-$repo/config/dds/leanguard_profiles.xml}}"
  "$bin/keep_all_profiles" --profiles "$profiles" --out "$out/recorder_profiles.xml" \
    --reader vehicle_state.realtime --reader road_position.realtime --reader risk.realtime \
    --reader plant_truth.realtime --reader warning.realtime \
    --max-samples 102400000 --max-samples-per-instance 100000 || exit $?
fi

what="$scenario"
[ -z "$fleet" ] || what="fleet $fleet: ${info[count]} vehicles, ${#road_groups[@]} road_map, ${#vehicle_groups[@]} risk_estimator"
echo "run_scenario: $name ($what), $mode, domain $LEANGUARD_DOMAIN, security $security, output $out"
started_ms=$(lg_now_ms)
common=(--mode "$mode" --log-level "${LEANGUARD_LOG_LEVEL:-info}")
nodes=() expect=""
# One process per group; with several, each serves its slice (a shard, docs/system.md). The
# first of each keeps the plain name (road_map, risk_estimator), the others get _2, _3, ...
group_process() {  # PROGRAM INDEX -> node name
  if [ "$2" -eq 0 ]; then echo "$1"; else echo "$1_$(( $2 + 1 ))"; fi
}
for i in "${!road_groups[@]}"; do
  # Split by hand: read would merge the empty fields (a tab is IFS white space).
  group="${road_groups[$i]}" tab=$'\t'
  slice="${group%%"$tab"*}" group="${group#*"$tab"}"
  road="${group%%"$tab"*}" route="${group#*"$tab"}"
  args=(--road "$road")
  [ -z "$route" ] || args+=(--route "$route")
  [ -z "$slice" ] || [ "${#road_groups[@]}" -eq 1 ] || args+=(--serve-vehicles "$slice")
  node="$(group_process road_map "$i")"
  lg_start "$node" "$bin/road_map" "${common[@]}" "${args[@]}"
  nodes+=("$node") expect="$expect${expect:+,}road_map@$LG_LAST_PID"
done
for i in "${!vehicle_groups[@]}"; do
  group="${vehicle_groups[$i]}" tab=$'\t'
  slice="${group%%"$tab"*}" vehicle="${group#*"$tab"}"
  args=(--vehicle "$vehicle")
  [ -z "$slice" ] || [ "${#vehicle_groups[@]}" -eq 1 ] || args+=(--serve-vehicles "$slice")
  node="$(group_process risk_estimator "$i")"
  lg_start "$node" "$bin/risk_estimator" "${common[@]}" "${args[@]}"
  nodes+=("$node") expect="$expect,risk_estimator@$LG_LAST_PID"
done
lg_start warning_arbiter "$bin/warning_arbiter" "${common[@]}" "${arbiter_args[@]}"
nodes+=(warning_arbiter) expect="$expect,warning_arbiter@$LG_LAST_PID"
if [ "$recorder" = 1 ]; then
  nodes+=(recorder)
  lg_start recorder "$bin/recorder" "${common[@]}" --dds-profiles "$out/recorder_profiles.xml" \
    --out "$out/recorded" --wait-for-pipeline
  expect="$expect,recorder@$LG_LAST_PID"
fi
# Every PID this run started, so callers (tests) can check that none is left running.
for node in "${nodes[@]}"; do echo "$node ${LG_PID[$node]}"; done > "$out/pids.txt"

status=0
if ! "$bin/health_monitor" --expect "$expect" --timeout 30 --log-level warn > "$LG_LOG_DIR/health_monitor.log" 2>&1; then
  echo "run_scenario: the nodes did not all become RUNNING within 30 s:" >&2
  sed 's/^/    /' "$LG_LOG_DIR/health_monitor.log" >&2
  for node in "${nodes[@]}"; do
    lg_running "$node" || { echo "  $node exited early:" >&2; tail -n 5 "$LG_LOG_DIR/$node.log" | sed 's/^/    /' >&2; }
  done
  lg_stop_all || true
  exit 1
fi

# The plant last: it waits for the VehicleState consumers (road_map, risk_estimator, recorder).
read -ra plant_launcher <<< "${LEANGUARD_PLANT_LAUNCHER:-}"
lg_start plant "${plant_launcher[@]}" "$bin/plant" "${common[@]}" "${plant_ride[@]}" \
  --state-readers $(( ${#road_groups[@]} + ${#vehicle_groups[@]} + recorder ))
echo "plant $LG_LAST_PID" >> "$out/pids.txt"
plant_timeout=600
if [ "$mode" = realtime ] && [ -n "$duration" ]; then
  plant_timeout=$(awk -v d="$duration" 'BEGIN { printf "%d", d + 60 }')
fi
# While the plant rides, every other process is watched: one that ends is reported at once
# (lg_watch), the plant is stopped, and the run still ends with the summary of what was recorded.
plant_rc=0
lg_watch plant "$plant_timeout" || plant_rc=$?
if [ "$plant_rc" -eq 3 ]; then
  status=1
  echo "run_scenario: $LG_ENDED ended before the plant finished; stopping the run" >&2
  tail -n 5 "$LG_LOG_DIR/$LG_ENDED.log" | sed 's/^/    /' >&2
  plant_rc=0
  lg_stop plant || plant_rc=$?
  echo "plant: $(lg_exit_text "$plant_rc") after SIGTERM (${LG_STOP_MS[plant]} ms), the run cut short"
else
  echo "plant: $(lg_exit_text "$plant_rc") ($(grep -Eo '[0-9]+ steps in [^,]*|[0-9.]+ steps/s' "$LG_LOG_DIR/plant.log" | tr '\n' ' ' || true))"
fi
[ "$plant_rc" -eq 0 ] || { status=1; { grep -iE 'error|warn' "$LG_LOG_DIR/plant.log" || true; } | tail -n 5 | sed 's/^/    /' >&2; }

# Let the last samples reach the recorder, then stop the others, the recorder last.
lg_pause 0.5
for node in "${nodes[@]}"; do
  rc=0
  lg_stop "$node" || rc=$?
  if [ -n "${LG_ENDED_RC[$node]:-}" ]; then
    echo "$node: $(lg_exit_text "$rc") during the run"
  else
    echo "$node: $(lg_exit_text "$rc") after SIGTERM (${LG_STOP_MS[$node]} ms)"
  fi
  if [ "$rc" -ne 0 ]; then
    status=1
    tail -n 5 "$LG_LOG_DIR/$node.log" | sed 's/^/    /' >&2
  fi
done
run_ms=$(( $(lg_now_ms) - started_ms ))
# A process killed (or crashed) leaves its Fast DDS shared-memory files behind.
lg_clean_shm "$LEANGUARD_DOMAIN"
[ "$LG_SHM_REMOVED" -eq 0 ] || echo "shared memory: removed $LG_SHM_REMOVED file(s) that ended processes left in /dev/shm"

merge_rc=0
if [ "$recorder" = 1 ]; then
  per_vehicle=()
  [ -z "$fleet" ] || { rm -rf "$out/vehicles"; per_vehicle=(--vehicles-dir "$out/vehicles"); }
  "$bin/trace_merge" --recorded "$out/recorded" --out "$out/trace.csv" --mode "$mode" \
    --summary "$out/summary.txt" --plot-data "$out/plot.dat" "${per_vehicle[@]}" || merge_rc=$?
  [ "$merge_rc" -eq 0 ] || { echo "run_scenario: trace_merge failed (exit $merge_rc)" >&2; status=1; }
  if [ -n "$fleet" ] && [ "$merge_rc" -eq 0 ]; then
    # A line per vehicle: its ride (fleet_info) and what happened (trace_merge's vehicles.csv).
    echo "--- fleet $name: a line per vehicle (DIR/vehicles/ID/trace.csv) ---"
    printf '%s\n' "${fleet_vehicles[@]}" | awk -F'\t' -v accounts="$out/vehicles/vehicles.csv" '
      BEGIN {
        levels[0] = "NONE"; levels[1] = "LOW"; levels[2] = "MEDIUM"; levels[3] = "STRONG"
        FS = ","
        while ((getline line < accounts) > 0) {
          n = split(line, f, ",")
          if (f[1] == "vehicle_id") { for (i = 1; i <= n; i++) col[f[i]] = i; continue }
          row[f[1]] = line
        }
        FS = "\t"
        printf "%-8s %-22s %-14s %-10s %7s %-7s %-16s\n", "vehicle", "scenario", "vehicle", "rider", "states", "max", "loss of control"
      }
      {
        n = split(row[$1], f, ",")
        loc = "none"
        if (n > 0 && f[col["loss_of_control"]] != "") {
          loc = f[col["loss_of_control"]] " at " f[col["loss_of_control_s"]] " s"
          if (f[col["strong_lead_s"]] != "") loc = loc ", STRONG " f[col["strong_lead_s"]] " s before"
        }
        printf "%-8s %-22s %-14s %-10s %7s %-7s %s\n", $1, $2, $3, $4, (n ? f[col["states"]] : 0), (n ? levels[f[col["max_level"]]] : "-"), loc
      }'
  fi
fi
echo "run time: $(awk -v ms="$run_ms" 'BEGIN { printf "%.1f", ms / 1000 }') s wall clock"

# Plot columns by name, from plot.dat's header line ("# vehicle t_s x_m ..."): c[NAME] is the
# column's number for gnuplot's `using`; a name the header lacks skips the plots with a message
# (a renamed column, rather than a plot of the wrong one).
plot_columns() {
  local index column_name missing=""
  declare -gA c=()
  while read -r index column_name; do c[$column_name]=$index; done < <(
    head -n 1 "$1" | awk '{ sub(/^#[[:space:]]*/, ""); for (i = 1; i <= NF; i++) print i, $i }')
  for column_name in t_s x_m y_m roll_deg phi_min_deg phi_max_deg util_front util_rear \
                     util_now_max util_equ_max speed_kph recommended_kph level; do
    [ -n "${c[$column_name]:-}" ] || missing="$missing $column_name"
  done
  [ -z "$missing" ] || { echo "run_scenario: $1 has no column(s)$missing; plots skipped" >&2; return 1; }
}

if [ "$plots" = 1 ] && [ "$merge_rc" -eq 0 ] && plot_columns "$out/plot.dat"; then
  if command -v gnuplot > /dev/null; then
    terminal="pngcairo size 1000,500"
    gnuplot -e 'set terminal pngcairo' > /dev/null 2>&1 || terminal="png size 1000,500"
    if gnuplot > "$LG_LOG_DIR/gnuplot.log" 2>&1 <<EOF
set terminal $terminal
set datafile missing "NaN"
set grid
set key outside right
set xlabel "t [s]"
d = "$out/plot.dat"
set output "$out/roll.png"
set title "$name: roll and its admissible interval"
set ylabel "roll [deg]"
plot d using ${c[t_s]}:${c[phi_min_deg]}:${c[phi_max_deg]} with filledcurves fillcolor rgb "#c8e6c9" title "admissible", \
     d using ${c[t_s]}:${c[roll_deg]} with lines linewidth 2 linecolor rgb "#1565c0" title "roll"
set output "$out/utilization.png"
set title "$name: friction utilization"
set ylabel "utilization [-]"
set yrange [0:*]
plot d using ${c[t_s]}:${c[util_front]} with lines title "front (truth)", d using ${c[t_s]}:${c[util_rear]} with lines title "rear (truth)", \
     d using ${c[t_s]}:${c[util_now_max]} with lines dashtype 2 title "now (estimated)", \
     d using ${c[t_s]}:${c[util_equ_max]} with lines dashtype 3 title "path (estimated)", 1 with lines linecolor rgb "red" title "limit"
set output "$out/speed.png"
set title "$name: speed and recommended speed"
set ylabel "speed [km/h]"
plot d using ${c[t_s]}:${c[speed_kph]} with lines linewidth 2 title "speed", \
     d using ${c[t_s]}:(\$${c[recommended_kph]} < 250 ? \$${c[recommended_kph]} : NaN) with lines title "recommended"
set output "$out/warning_level.png"
set title "$name: warning level (-1 unavailable, 0 none, 1 low, 2 medium, 3 strong)"
set ylabel "level"
set yrange [-1.5:3.5]
set ytics ("UNAVAIL" -1, "NONE" 0, "LOW" 1, "MEDIUM" 2, "STRONG" 3)
plot d using ${c[t_s]}:${c[level]} with steps linewidth 2 title "warning"
set output "$out/path.png"
set title "$name: path (colour: warning level)"
set xlabel "x [m]"; set ylabel "y [m]"
set autoscale y; set ytics auto; set size ratio -1
set cbrange [-1:3]
plot d using ${c[x_m]}:${c[y_m]}:${c[level]} with lines linewidth 2 linecolor palette title "path"
EOF
    then
      echo "plots: $out/{roll,utilization,speed,warning_level,path}.png"
    else
      echo "run_scenario: gnuplot failed (plots skipped): $(tail -n 3 "$LG_LOG_DIR/gnuplot.log")" >&2
    fi
  else
    echo "run_scenario: gnuplot not installed; plots skipped" >&2
  fi
fi
result="$out/trace.csv"
[ "$recorder" = 1 ] || result="$out (no recorder: no trace)"
[ "$status" -eq 0 ] && echo "run_scenario: $name done ($mode): $result" || echo "run_scenario: $name FAILED ($mode); logs in $LG_LOG_DIR" >&2
exit "$status"
