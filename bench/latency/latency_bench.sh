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
# load hits both sides alike; each pair starts with the raw transport floor (F: bare_chain's
# ping-pong, a VehicleState out and a RoadPosition back, the same profiles, no deadline QoS, no
# relay work; three hops = 1.5 round trips). Prints p50, p99 and max per run and pooled, the
# samples logged and lost, the ratios LeanGuard / bare (pooled and per pair) and LeanGuard /
# floor, the issue's targets met or not, the machine's load and CPU busy fraction during each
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
usage() { sed -n '2,25p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }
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

# The raw transport floor: bare_chain's ping-pong (a VehicleState out, a RoadPosition echoed
# back, one at a time at --rate, the chain's QoS profiles and transports, no deadline QoS, no
# LeanGuard code). Half a round trip is one hop; LeanGuard's critical path is three.
run_floor() {
  local run="$1" dir="$out/run$1_floor" j0 load rc=0
  mkdir -p "$dir"
  local args=(--dds-profiles "$profiles" --domain "$LEANGUARD_DOMAIN" --rate "$rate" --count "$count")
  load=$(load1)
  j0=$(cpu_jiffies)
  lg_start floor_pong "$bin/bare_chain" --stage pong "${args[@]}"
  lg_start floor_ping "$bin/bare_chain" --stage ping "${args[@]}" --out "$dir/round_trip_ns.txt"
  lg_wait floor_ping $(( seconds + 60 )) || rc=$?
  lg_stop floor_pong || rc=$?
  cp "$LG_LOG_DIR/floor_ping.log" "$LG_LOG_DIR/floor_pong.log" "$dir/"
  if [ "$rc" -ne 0 ] || [ ! -f "$dir/round_trip_ns.txt" ]; then
    echo "latency_bench: floor run $run failed (exit $rc); logs in $dir" >&2
    status=1
    touch "$dir/round_trip_ns.txt"
  fi
  row floor "$run" "$dir/round_trip_ns.txt" "$count" "$load" "$(busy_percent "$j0" "$(cpu_jiffies)")"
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
  if (( p % 2 )); then order="$order F B L"; else order="$order F L B"; fi
done
echo "  order:$order (F: the raw floor's ping-pong, round trips)"
run=0
declare -a pair_of=()  # run -> its pair
for side in $order; do
  run=$((run + 1))
  pair_of[$run]=$(( (run + 2) / 3 ))
  case "$side" in
    F) run_floor "$run" ;;
    B) run_bare "$run" ;;
    L) run_leanguard "$run" ;;
  esac
done

# Pooled over every run of a side.
cat "$out"/run*_bare/latency_ns.txt > "$out/bare_all_ns.txt"
cat "$out"/run*_leanguard/latency_ns.txt > "$out/leanguard_all_ns.txt"
cat "$out"/run*_floor/round_trip_ns.txt > "$out/floor_all_ns.txt"
read -r bn b50 b99 bmax < <(stats "$out/bare_all_ns.txt")
read -r ln l50 l99 lmax < <(stats "$out/leanguard_all_ns.txt")
read -r fn f50 f99 fmax < <(stats "$out/floor_all_ns.txt")
lost_of() { printf '%s\n' "${rows[@]}" | awk -v k="$1" '$2 == k { s += $6 } END { print s + 0 }'; }
echo
echo "latency_bench results ($seconds s at $rate Hz, $reps pair(s); end at $(uptime | sed 's/.*load average/load average/')):"
printf '  %s\n' "${rows[@]}"
printf '  all bare      n %6d lost %5d  p50 %8s us  p99 %8s us  max %9s us\n' "$bn" "$(lost_of bare)" "$b50" "$b99" "$bmax"
printf '  all leanguard n %6d lost %5d  p50 %8s us  p99 %8s us  max %9s us\n' "$ln" "$(lost_of leanguard)" "$l50" "$l99" "$lmax"
printf '  all floor     n %6d lost %5d  p50 %8s us  p99 %8s us  max %9s us  (round trips: 2 hops)\n' "$fn" "$(lost_of floor)" "$f50" "$f99" "$fmax"
[ "${#hop_lines[@]}" -gt 0 ] && printf '  leanguard %s\n' "${hop_lines[@]}"
[ "${#cpu_lines[@]}" -gt 0 ] && printf '  %s\n' "${cpu_lines[@]}"
# Per pair, LeanGuard against the bare chain run beside it; then pooled. The floor of three
# hops is 1.5 round trips (p50 and p99 of the round trips, scaled).
pair_ratios=""
for (( p = 1; p <= reps; p++ )); do
  bare_file="" lg_file=""
  for r in "${!pair_of[@]}"; do
    [ "${pair_of[$r]}" = "$p" ] || continue
    [ -f "$out/run${r}_bare/latency_ns.txt" ] && bare_file="$out/run${r}_bare/latency_ns.txt"
    [ -f "$out/run${r}_leanguard/latency_ns.txt" ] && lg_file="$out/run${r}_leanguard/latency_ns.txt"
  done
  read -r _ pb50 pb99 _ < <(stats "$bare_file")
  read -r _ pl50 pl99 _ < <(stats "$lg_file")
  pair_ratios="$pair_ratios $(awk -v b50="$pb50" -v b99="$pb99" -v l50="$pl50" -v l99="$pl99" 'BEGIN {
    if (b50 + 0 <= 0 || l50 + 0 <= 0) { printf "n/a,n/a"; exit }
    printf "%.2f,%.2f", l50 / b50, l99 / b99 }')"
done
awk -v b50="$b50" -v b99="$b99" -v bm="$bmax" -v l50="$l50" -v l99="$l99" -v lm="$lmax" \
    -v f50="$f50" -v f99="$f99" -v pairs="$pair_ratios" 'BEGIN {
  if (b50 + 0 <= 0 || l50 + 0 <= 0) { print "ratio leanguard/bare: not available (a side has no samples)"; exit }
  printf "ratio leanguard/bare: p50 %.2f  p99 %.2f  max %.2f\n", l50 / b50, l99 / b99, lm / bm
  n = split(pairs, pr, " "); each = 1; line = ""
  for (i = 1; i <= n; i++) {
    split(pr[i], r, ","); line = line sprintf(" pair %d: p50 %s p99 %s;", i, r[1], r[2])
    if (r[1] == "n/a" || r[1] + 0 > 1.25 || r[2] + 0 > 1.25) each = 0
  }
  printf "ratio leanguard/bare per pair:%s\n", line
  if (f50 + 0 > 0) {
    floor50 = 1.5 * f50; floor99 = 1.5 * f99
    printf "raw floor, three hops (1.5 round trips): p50 %.1f us  p99 %.1f us; leanguard/floor p50 %.2f  p99 %.2f; bare/floor p50 %.2f\n",
      floor50, floor99, l50 / floor50, l99 / floor99, b50 / floor50
    printf "target p50 <= 2.5x the floor: %.2fx: %s\n", l50 / floor50, (l50 / floor50 <= 2.5) ? "met" : "not met"
  }
  printf "target p99 <= 1 ms: %s us: %s\n", l99, (l99 <= 1000) ? "met" : "not met"
  printf "target <= 1.25x bare at p50 and p99, pooled and in each pair: pooled %.2f / %.2f, each pair %s: %s\n",
    l50 / b50, l99 / b99, each ? "within" : "not within",
    (l50 / b50 <= 1.25 && l99 / b99 <= 1.25 && each) ? "met" : "not met" }'
exit "$status"
