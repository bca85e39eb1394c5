#!/usr/bin/env bash
# latency_bench.sh [--seconds S] [--reps N] [--rate HZ] [--out DIR] [--no-hops] [--with-recorder]
#                  [--bare-topology pipeline|chain] [--secure]
# End-to-end latency: the plant's publication of a VehicleState to the
# warning_arbiter's decision for it, LeanGuard's four processes run the way users run them
# (launch_scripts/run_scenario.sh --mode realtime --arbiter-latency-log --no-recorder, the
# default scenario cut to S seconds at HZ), beside the same three hops made by bare Fast DDS
# processes (bare_chain: source -> map -> risk -> arbiter, the same wire types, QoS profiles
# and transports, no LeanGuard code; --bare-topology pipeline, the default, also delivers each
# state to the risk stage as LeanGuard's data flow does, chain only the three hops), in one
# invocation, alternating B L L B B L L B ... (N pairs) so that a drift in the shared machine's
# load hits both sides alike. Prints p50, p99 and max per run and pooled, the samples logged
# and lost, the ratios LeanGuard / bare, the machine's load and CPU busy fraction during each
# run, and LeanGuard's per-hop split (--no-hops skips it): state -> risk -> decision from the
# arbiter's log, or with --with-recorder (the recorder runs beside the four, as run_scenario.sh
# runs it by default; the bare side has no such observer) state -> position -> risk -> decision
# from the recorder's publish stamps. --secure: the LeanGuard side runs under DDS Security
# (run_scenario.sh --secure; the bare side stays plain), for the cost of security against a run
# without it (docs/security.md). Benchmarks never assert times. Defaults: --seconds 60
# --reps 2 --rate 200, --out build/bench/latency. Domain: LEANGUARD_DOMAIN, else 200 + PID % 32
# (the tests use 20-199). Binaries: LEANGUARD_BIN_DIR or LEANGUARD_BUILD_DIR/bin (default
# build/bin). Exit 2 bad arguments, 1 a run failed, 0 otherwise.
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
usage() { sed -n '2,22p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }
die2() { echo "latency_bench.sh: $*" >&2; exit 2; }

seconds=60 reps=2 rate=200 out="" hops=1 recorder=0 topology=pipeline secure=()
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) [ $# -ge 2 ] || die2 "--seconds needs a value"; seconds="$2"; shift 2 ;;
    --reps) [ $# -ge 2 ] || die2 "--reps needs a value"; reps="$2"; shift 2 ;;
    --rate) [ $# -ge 2 ] || die2 "--rate needs a value"; rate="$2"; shift 2 ;;
    --out) [ $# -ge 2 ] || die2 "--out needs a value"; out="$2"; shift 2 ;;
    --no-hops) hops=0; shift ;;
    --with-recorder) recorder=1; shift ;;
    --secure) secure=(--secure); shift ;;
    --bare-topology) [ $# -ge 2 ] || die2 "--bare-topology needs a value"; topology="$2"; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) die2 "unknown argument '$1' (try --help)" ;;
  esac
done
[[ "$seconds" =~ ^[1-9][0-9]*$ ]] || die2 "--seconds: '$seconds' is not a positive whole number"
[[ "$reps" =~ ^[1-9][0-9]*$ ]] || die2 "--reps: '$reps' is not a positive whole number"
[[ "$rate" =~ ^[1-9][0-9]*$ ]] && [ "$rate" -le 2000 ] || die2 "--rate: '$rate' is not a whole number of Hz in 1..2000"
case "$topology" in pipeline|chain) ;; *) die2 "--bare-topology: '$topology' is neither pipeline nor chain" ;; esac

build_dir="${LEANGUARD_BUILD_DIR:-$repo/build}"
bin="${LEANGUARD_BIN_DIR:-$build_dir/bin}"
for exe in bare_chain plant road_map risk_estimator warning_arbiter recorder health_monitor trace_merge; do
  [ -x "$bin/$exe" ] || die2 "$bin/$exe missing (build first: cmake --build $build_dir)"
done
out="${out:-$build_dir/bench/latency}"
mkdir -p "$out"
out="$(cd "$out" && pwd)"
export LEANGUARD_BIN_DIR="$bin"
export LEANGUARD_DOMAIN="${LEANGUARD_DOMAIN:-$(( 200 + $$ % 32 ))}"
export SKIP_DEFAULT_XML_FILE=1
profiles="${LEANGUARD_DDS_PROFILES:-$repo/config/dds/leanguard_profiles.xml}"   # both sides; participant profile $LEANGUARD_DDS_PROFILE, else localhost
export LG_LOG_DIR="$out/bench_logs"
source "$repo/launch_scripts/lib/processes.sh"

# The default ride cut to --seconds at --rate; its relative paths made absolute.
scenario="$out/default_${seconds}s_${rate}hz.yaml"
sed -e "s|^duration_s:.*|duration_s: $seconds.0|" -e "s|^output_rate_hz:.*|output_rate_hz: $rate.0|" \
    -e "s#^\(vehicle\|road\|rider\):[[:space:]]*\.\./#\1: $repo/config/#" \
    "$repo/config/scenarios/default.yaml" > "$scenario"
# The plant publishes the state at t = 0 and one per period up to the duration.
count=$(( seconds * rate + 1 ))

source "$repo/bench/lib/measure.sh"

status=0
declare -a rows=()
# row KIND RUN LATENCY_FILE PUBLISHED LOAD BUSY: one result line, kept for the end.
row() {
  local kind="$1" run="$2" file="$3" published="$4" load="$5" busy="$6" n p50 p99 max
  read -r n p50 p99 max < <(stats "$file")
  rows+=("$(printf '%-2s %-9s n %6d lost %5d  p50 %8s us  p99 %8s us  max %9s us  load %s busy %s %%' \
    "$run" "$kind" "$n" $(( published - n )) "$p50" "$p99" "$max" "$load" "$busy")")
  echo "  ${rows[-1]}"
}

run_bare() {
  local run="$1" dir="$out/run$1_bare" j0 load
  mkdir -p "$dir"
  local args=(--dds-profiles "$profiles" --domain "$LEANGUARD_DOMAIN" --rate "$rate" --count "$count"
    --topology "$topology")
  load=$(load1)
  j0=$(cpu_jiffies)
  : > "$dir/pids.txt"
  cpu_poll "$dir/pids.txt" "$dir/cpu_ms.txt" &
  local poller=$!
  # The chain's end first, its source last (it waits for its reader, then 1 s for the rest).
  lg_start bare_arbiter "$bin/bare_chain" --stage arbiter "${args[@]}" --out "$dir/latency_ns.txt"
  lg_start bare_risk "$bin/bare_chain" --stage risk "${args[@]}"
  lg_start bare_map "$bin/bare_chain" --stage map "${args[@]}"
  lg_start bare_source "$bin/bare_chain" --stage source "${args[@]}"
  local stage
  for stage in bare_arbiter bare_risk bare_map bare_source; do echo "${stage#bare_} ${LG_PID[$stage]}"; done > "$dir/pids.txt"
  local rc=0
  lg_wait bare_source $(( seconds + 60 )) || rc=$?
  sleep 0.5   # the last samples through the chain
  for stage in bare_arbiter bare_risk bare_map; do lg_stop "$stage" || rc=$?; done
  kill "$poller" 2>/dev/null; wait "$poller" 2>/dev/null || true
  for stage in source map risk arbiter; do cp "$LG_LOG_DIR/bare_$stage.log" "$dir/"; done
  if [ "$rc" -ne 0 ] || [ ! -f "$dir/latency_ns.txt" ]; then
    echo "latency_bench: bare run $run failed (exit $rc); logs in $dir" >&2
    status=1
    touch "$dir/latency_ns.txt"
  fi
  row bare "$run" "$dir/latency_ns.txt" "$count" "$load" "$(busy_percent "$j0" "$(cpu_jiffies)")"
  cpu_line "$dir/cpu_ms.txt" "$count" "$run" bare
}

run_leanguard() {
  local run="$1" dir="$out/run$1_leanguard" j0 load rc=0
  rm -rf "$dir"
  mkdir -p "$dir"
  load=$(load1)
  j0=$(cpu_jiffies)
  cpu_poll "$dir/pids.txt" "$dir/cpu_ms.txt" &
  local poller=$!
  local observer=(--no-recorder)
  [ "$recorder" = 1 ] && observer=()
  "$repo/launch_scripts/run_scenario.sh" "$scenario" --mode realtime --out "$dir" --no-plots \
    "${observer[@]}" "${secure[@]}" --arbiter-latency-log "$dir/arbiter_latency.csv" \
    > "$dir/console.log" 2>&1 || rc=$?
  kill "$poller" 2>/dev/null; wait "$poller" 2>/dev/null || true
  local busy
  busy=$(busy_percent "$j0" "$(cpu_jiffies)")
  # The plant's own count of what it published (vehicle 1).
  local published
  published=$(sed -n 's/.*vehicle 1: \([0-9]*\) states.*/\1/p' "$dir/logs/plant.log" | head -n 1)
  if [ "$rc" -ne 0 ] || [ ! -f "$dir/arbiter_latency.csv" ] || [ -z "$published" ]; then
    echo "latency_bench: LeanGuard run $run failed (exit $rc); see $dir/console.log" >&2
    status=1
    : > "$dir/latency_ns.txt"
    published="${published:-$count}"
  else
    # One decision per (vehicle, seq) is expected; a repeated one would count once.
    awk -F, 'NR > 1 && !seen[$1 "," $2]++ { print $3 }' "$dir/arbiter_latency.csv" > "$dir/latency_ns.txt"
  fi
  row leanguard "$run" "$dir/latency_ns.txt" "$published" "$load" "$busy"
  cpu_line "$dir/cpu_ms.txt" "$published" "$run" leanguard
  [ "$hops" = 1 ] && [ -s "$dir/latency_ns.txt" ] && hop_split "$dir"
  return 0
}

# column FILE NAME: the 1-based index of a CSV header's column.
column() { head -n 1 "$1" | tr ',' '\n' | grep -nx "$2" | cut -d: -f1; }

# hop_split DIR: LeanGuard's latency split at publish stamps (CLOCK_MONOTONIC, one host). With the
# recorder: state -> RoadPosition published (road_map), -> RiskAssessment published
# (risk_estimator), -> decision (warning_arbiter), over the seqs present in all three; without:
# state -> RiskAssessment published -> decision, from the arbiter's own log.
hop_split() {
  local dir="$1" rec="$1/recorded" names
  if [ -s "$rec/road_position.csv" ] && [ -s "$rec/risk.csv" ]; then
    names="map risk arbiter"
    local pv ps pp rv rs rp src
    pv=$(column "$rec/road_position.csv" vehicle_id); ps=$(column "$rec/road_position.csv" source_seq)
    pp=$(column "$rec/road_position.csv" publish_monotonic_ns)
    src=$(column "$rec/road_position.csv" source_monotonic_ns)
    rv=$(column "$rec/risk.csv" vehicle_id); rs=$(column "$rec/risk.csv" source_seq)
    rp=$(column "$rec/risk.csv" publish_monotonic_ns)
    awk -F, -v pv="$pv" -v ps="$ps" -v pp="$pp" -v src="$src" -v rv="$rv" -v rs="$rs" -v rp="$rp" \
        -v d="$dir" '
      FILENAME ~ /road_position.csv$/ { if (FNR > 1) { k = $pv "," $ps; pos[k] = $pp; st[k] = $src }; next }
      FILENAME ~ /risk.csv$/ { if (FNR > 1) risk[$rv "," $rs] = $rp; next }
      FNR > 1 { k = $1 "," $2; if (!(k in pos) || !(k in risk)) next
        t0 = st[k]; dec = t0 + $3
        print pos[k] - t0 > (d "/hop_map_ns.txt"); print risk[k] - pos[k] > (d "/hop_risk_ns.txt")
        print dec - risk[k] > (d "/hop_arbiter_ns.txt") }' \
      "$rec/road_position.csv" "$rec/risk.csv" "$dir/arbiter_latency.csv"
  else
    names="state_risk arbiter"
    awk -F, -v d="$dir" 'NR > 1 && !seen[$1 "," $2]++ {
        print $3 - $4 > (d "/hop_state_risk_ns.txt"); print $4 > (d "/hop_arbiter_ns.txt") }' \
      "$dir/arbiter_latency.csv"
  fi
  local name label n p50 p99 max line="     hops (p50/p99 us):"
  for name in $names; do
    case "$name" in
      map) label="state->position" ;; risk) label="position->risk" ;;
      state_risk) label="state->risk" ;; arbiter) label="risk->decision" ;;
    esac
    [ -f "$dir/hop_${name}_ns.txt" ] || return 0
    read -r n p50 p99 max < <(stats "$dir/hop_${name}_ns.txt")
    line="$line $label $p50/$p99"
  done
  echo "$line (n $n)"
  hop_lines+=("run $(basename "$dir" | sed 's/^run\([0-9]*\)_.*/\1/'): $line")
}

declare -a hop_lines=()
echo "latency_bench: $seconds s at $rate Hz ($count states per run), $reps pair(s), domain $LEANGUARD_DOMAIN, output $out"
echo "  bare topology: $topology; LeanGuard side: the four processes$([ "$recorder" = 1 ] && echo " and the recorder (the bare side has no observer)")$([ "${#secure[@]}" -gt 0 ] && echo ", under DDS Security")"
echo "  machine: $(nproc) cores, $(uptime | sed 's/.*load average/load average/')"
order=""
for (( p = 1; p <= reps; p++ )); do
  if (( p % 2 )); then order="$order B L"; else order="$order L B"; fi
done
echo "  order:$order"
run=0
for side in $order; do
  run=$((run + 1))
  if [ "$side" = B ]; then run_bare "$run"; else run_leanguard "$run"; fi
done

# Pooled over every run of a side.
cat "$out"/run*_bare/latency_ns.txt > "$out/bare_all_ns.txt"
cat "$out"/run*_leanguard/latency_ns.txt > "$out/leanguard_all_ns.txt"
read -r bn b50 b99 bmax < <(stats "$out/bare_all_ns.txt")
read -r ln l50 l99 lmax < <(stats "$out/leanguard_all_ns.txt")
lost_of() { printf '%s\n' "${rows[@]}" | awk -v k="$1" '$2 == k { s += $6 } END { print s + 0 }'; }
echo
echo "latency_bench results ($seconds s at $rate Hz, $reps pair(s); end at $(uptime | sed 's/.*load average/load average/')):"
printf '  %s\n' "${rows[@]}"
printf '  all bare      n %6d lost %5d  p50 %8s us  p99 %8s us  max %9s us\n' "$bn" "$(lost_of bare)" "$b50" "$b99" "$bmax"
printf '  all leanguard n %6d lost %5d  p50 %8s us  p99 %8s us  max %9s us\n' "$ln" "$(lost_of leanguard)" "$l50" "$l99" "$lmax"
[ "${#hop_lines[@]}" -gt 0 ] && printf '  leanguard %s\n' "${hop_lines[@]}"
[ "${#cpu_lines[@]}" -gt 0 ] && printf '  %s\n' "${cpu_lines[@]}"
awk -v b50="$b50" -v b99="$b99" -v bm="$bmax" -v l50="$l50" -v l99="$l99" -v lm="$lmax" 'BEGIN {
  if (b50 + 0 <= 0 || l50 + 0 <= 0) { print "ratio leanguard/bare: not available (a side has no samples)"; exit }
  printf "ratio leanguard/bare: p50 %.2f  p99 %.2f  max %.2f\n", l50 / b50, l99 / b99, lm / bm
  printf "target (p99 < 500 us and <= 1.25x bare): leanguard p99 %s us, %.2fx bare: %s\n", l99, l99 / b99,
    (l99 < 500 && l99 / b99 <= 1.25) ? "met" : "not met" }'
exit "$status"
