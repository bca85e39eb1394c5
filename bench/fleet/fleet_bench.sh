#!/usr/bin/env bash
# fleet_bench.sh [--vehicles N] [--rate HZ] [--shards K] [--seconds S] [--preview-m M]
#                [--mode realtime|lockstep] [--out DIR]
# A fleet on one host: one plant serving N vehicles (--vehicle-id 1..N, each riding the steady
# circle at HZ), road_map and risk_estimator each in K shards (--serve-vehicles: N split into K
# contiguous slices), one warning_arbiter logging every decision's latency. With K > 1 the same
# fleet is first run with one shard of each, in the same invocation: the baseline the scaling is
# measured against. Prints per run: the decisions missing (states published without a decision),
# decision latency p50/p99 (realtime: the state's publication to the decision's), the CPU each
# process spent per vehicle-sample, the plant's overruns, wall time against simulated time
# (lockstep), and at the end the throughput of K shards against one. Benchmarks never assert:
# read the figures. --preview-m sets risk_estimator's preview_length_m (fleet deployments run
# shorter previews at lower rates). Defaults: --vehicles 20 --rate 20 --shards 2 --seconds 20
# --mode realtime, --out build/bench/fleet. Domain: LEANGUARD_DOMAIN, else 200 + PID % 32.
# Exit 2 bad arguments, 1 a run failed, 0 otherwise.
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
usage() { sed -n '2,16p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }
die2() { echo "fleet_bench.sh: $*" >&2; exit 2; }

vehicles=20 rate=20 shards=2 seconds=20 mode=realtime out="" preview=""
while [ $# -gt 0 ]; do
  case "$1" in
    --vehicles) [ $# -ge 2 ] || die2 "--vehicles needs a value"; vehicles="$2"; shift 2 ;;
    --rate) [ $# -ge 2 ] || die2 "--rate needs a value"; rate="$2"; shift 2 ;;
    --shards) [ $# -ge 2 ] || die2 "--shards needs a value"; shards="$2"; shift 2 ;;
    --seconds) [ $# -ge 2 ] || die2 "--seconds needs a value"; seconds="$2"; shift 2 ;;
    --preview-m) [ $# -ge 2 ] || die2 "--preview-m needs a value"; preview="$2"; shift 2 ;;
    --mode) [ $# -ge 2 ] || die2 "--mode needs a value"; mode="$2"; shift 2 ;;
    --out) [ $# -ge 2 ] || die2 "--out needs a value"; out="$2"; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) die2 "unknown argument '$1' (try --help)" ;;
  esac
done
[[ "$vehicles" =~ ^[1-9][0-9]*$ ]] && [ "$vehicles" -le 1024 ] || die2 "--vehicles: '$vehicles' is not a whole number in 1..1024"
[[ "$rate" =~ ^[1-9][0-9]*$ ]] && [ "$rate" -le 1000 ] || die2 "--rate: '$rate' is not a whole number of Hz in 1..1000"
[[ "$shards" =~ ^[1-9][0-9]*$ ]] && [ "$shards" -le "$vehicles" ] || die2 "--shards: '$shards' is not a whole number in 1..$vehicles"
[[ "$seconds" =~ ^[1-9][0-9]*$ ]] || die2 "--seconds: '$seconds' is not a positive whole number"
[ -z "$preview" ] || [[ "$preview" =~ ^[1-9][0-9]*$ ]] || die2 "--preview-m: '$preview' is not a positive whole number of metres"
case "$mode" in realtime|lockstep) ;; *) die2 "--mode: '$mode' is neither realtime nor lockstep" ;; esac

build_dir="${LEANGUARD_BUILD_DIR:-$repo/build}"
bin="${LEANGUARD_BIN_DIR:-$build_dir/bin}"
for exe in plant road_map risk_estimator warning_arbiter health_monitor scenario_info; do
  [ -x "$bin/$exe" ] || die2 "$bin/$exe missing (build first: cmake --build $build_dir)"
done
out="${out:-$build_dir/bench/fleet}"
mkdir -p "$out"
out="$(cd "$out" && pwd)"
export LEANGUARD_DOMAIN="${LEANGUARD_DOMAIN:-$(( 200 + $$ % 32 ))}"
export SKIP_DEFAULT_XML_FILE=1
export LG_LOG_DIR="$out/bench_logs"
source "$repo/launch_scripts/lib/processes.sh"
source "$repo/bench/lib/measure.sh"
trap lg_stop_all EXIT
trap 'exit 143' TERM INT  # so that the EXIT trap stops what was started

# The steady circle (config/scenarios/steady_circle_r60.yaml) at --rate for --seconds, paths
# made absolute; every vehicle rides it.
scenario="$out/circle_${seconds}s_${rate}hz.yaml"
sed -e "s|^duration_s:.*|duration_s: $seconds.0|" -e "s|^output_rate_hz:.*|output_rate_hz: $rate.0|" \
    -e "s#^\(vehicle\|rider\):[[:space:]]*\.\./#\1: $repo/config/#" \
    -e "s#^road:[[:space:]]*roads/#road: $repo/config/scenarios/roads/#" \
    "$repo/config/scenarios/steady_circle_r60.yaml" > "$scenario"
declare -A info=()
while IFS='=' read -r key value; do info[$key]="$value"; done \
  < <("$bin/scenario_info" "$scenario" --field vehicle_file --field road_file)
per_vehicle=$(( seconds * rate + 1 ))
published=$(( vehicles * per_vehicle ))
risk_config="$out/risk_estimator.yaml"
cp "$repo/config/nodes/risk_estimator.yaml" "$risk_config"
sed -i "s#\(^[a-z_]*_file:[[:space:]]*\)\.\./#\1$repo/config/#" "$risk_config"
if [ -n "$preview" ]; then
  sed -i '/^preview_length_m:/d' "$risk_config"
  echo "preview_length_m: $preview.0" >> "$risk_config"
fi

# slice K I: the I-th of K contiguous slices of 1..vehicles ("first-last").
slice() {
  local k="$1" i="$2" first last
  first=$(( (i * vehicles) / k + 1 ))
  last=$(( ((i + 1) * vehicles) / k ))
  echo "$first-$last"
}

declare -a results=()
declare -A throughput=()
status=0
# run K: the fleet with K shards of road_map and risk_estimator.
run() {
  local k="$1" dir="$out/shards$1" i rc=0
  rm -rf "$dir"
  mkdir -p "$dir"
  local common=(--mode "$mode" --log-level warn)
  local expect="" names=()
  : > "$dir/pids.txt"
  for (( i = 0; i < k; i++ )); do
    lg_start "map$i" "$bin/road_map" "${common[@]}" --road "${info[road_file]}" --serve-vehicles "$(slice "$k" "$i")"
    expect="$expect${expect:+,}road_map@$LG_LAST_PID"; names+=("map$i")
    lg_start "risk$i" "$bin/risk_estimator" "${common[@]}" --config "$risk_config" \
      --vehicle "${info[vehicle_file]}" --serve-vehicles "$(slice "$k" "$i")"
    expect="$expect,risk_estimator@$LG_LAST_PID"; names+=("risk$i")
  done
  lg_start arbiter "$bin/warning_arbiter" "${common[@]}" --latency-log "$dir/latency.csv" \
    --latency-log-capacity $(( published + 1000 ))
  expect="$expect,warning_arbiter@$LG_LAST_PID"; names+=(arbiter)
  if ! "$bin/health_monitor" --expect "$expect" --timeout 60 --log-level warn > "$dir/health.log" 2>&1; then
    echo "fleet_bench: the nodes did not become RUNNING (shards $k); $dir/health.log" >&2
    status=1
  fi
  local ids=() v
  for (( v = 1; v <= vehicles; v++ )); do ids+=(--vehicle-id "$v"); done
  local j0 load wall0 wall1
  load=$(load1)
  j0=$(cpu_jiffies)
  wall0=$EPOCHREALTIME
  lg_start plant "$bin/plant" --mode "$mode" --log-level info --scenario "$scenario" "${ids[@]}" \
    --state-readers $(( 2 * k ))
  names+=(plant)
  for n in "${names[@]}"; do echo "${n%%[0-9]*} ${LG_PID[$n]}"; done | awk '{ c[$1]++; print $1 c[$1] - 1, $2 }' > "$dir/pids.txt"
  cpu_poll "$dir/pids.txt" "$dir/cpu_ms.txt" &
  local poller=$!
  lg_wait plant $(( seconds * 20 + 120 )) || rc=$?
  wall1=$EPOCHREALTIME
  sleep 0.5  # the last decisions
  for n in arbiter "${names[@]}"; do [ "$n" = plant ] || lg_stop "$n" || true; done
  kill "$poller" 2> /dev/null; wait "$poller" 2> /dev/null || true
  local busy
  busy=$(busy_percent "$j0" "$(cpu_jiffies)")
  cp "$LG_LOG_DIR/plant.log" "$dir/" 2> /dev/null || true
  [ "$rc" -eq 0 ] || { echo "fleet_bench: the plant failed (exit $rc, shards $k); $dir/plant.log" >&2; status=1; }
  [ -f "$dir/latency.csv" ] || : > "$dir/latency.csv"
  awk -F, 'NR > 1 && !seen[$1 "," $2]++ { print $3 }' "$dir/latency.csv" > "$dir/latency_ns.txt"
  local n p50 p99 max decided missing overruns wall
  read -r n p50 p99 max < <(stats "$dir/latency_ns.txt")
  decided=$n
  missing=$(awk -v p="$published" -v d="$decided" 'BEGIN { printf "%.3f", 100 * (p - d) / p }')
  overruns=$({ grep -o '[0-9]\+ overruns' "$dir/plant.log" || true; } | tail -n 1 | cut -d' ' -f1)
  wall=$(awk -v a="$wall0" -v b="$wall1" 'BEGIN { printf "%.1f", b - a }')
  local cpu
  cpu=$(sort "$dir/cpu_ms.txt" 2> /dev/null | awk -v n="$published" '{ s = s sprintf(" %s %.1f", $1, $2 * 1000 / n) } END { print s }')
  results+=("$(printf 'shards %d: %d vehicles x %d Hz, %d states, %d decided (missing %s %%), latency p50 %s us p99 %s us max %s us, wall %s s for %d s simulated, plant overruns %s, load %s busy %s %%; CPU per vehicle-sample, start-up included (us):%s' \
    "$k" "$vehicles" "$rate" "$published" "$decided" "$missing" "$p50" "$p99" "$max" "$wall" "$seconds" "${overruns:-?}" "$load" "$busy" "$cpu")")
  echo "  ${results[-1]}"
  throughput[$k]=$(awk -v d="$decided" -v w="$wall" 'BEGIN { printf "%.1f", (w > 0) ? d / w : 0 }')
}

echo "fleet_bench: $vehicles vehicles at $rate Hz, $mode, $seconds s, shards $shards${preview:+, preview $preview m}; $(nproc) cores; domain $LEANGUARD_DOMAIN; out $out"
[ "$shards" -gt 1 ] && run 1
run "$shards"
if [ "$shards" -gt 1 ]; then
  echo "scaling: decisions per wall second, 1 shard ${throughput[1]}, $shards shards ${throughput[$shards]}:" \
    "$(awk -v a="${throughput[1]}" -v b="${throughput[$shards]}" 'BEGIN { printf "%.2fx", (a > 0) ? b / a : 0 }')" \
    "(the fleet's own rate caps it at $(( vehicles * rate )) per second in realtime)"
fi
exit "$status"
