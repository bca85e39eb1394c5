#!/usr/bin/env bash
# Smoke test of bench/latency/latency_bench.sh (never of the figures: benchmarks do not assert
# times). One short pair (the raw floor's ping-pong, bare Fast DDS, then LeanGuard through
# run_scenario.sh) must complete,
# account for every published state (logged + lost = published, with each logged decision a
# distinct state of the run), report both sides and print the ratio line; every process it
# started must be gone.
source "$(dirname "${BASH_SOURCE[0]}")/../../tests/integration/common.sh"

seconds=3 rate=200
published=$((seconds * rate + 1))
out="$LG_LOG_DIR/bench"
rc=0
bash "$LG_REPO/bench/latency/latency_bench.sh" --seconds "$seconds" --reps 1 --rate "$rate" \
  --out "$out" > "$LG_LOG_DIR/bench.log" 2>&1 || rc=$?
sed 's/^/    /' "$LG_LOG_DIR/bench.log"
lg_check "latency_bench.sh exit 0 (got $rc)" test "$rc" -eq 0

# side KIND DIR [FILE]: the bench's row for KIND agrees with the file it was computed from
# (DIR/latency_ns.txt unless FILE is named).
side() {
  local kind="$1" dir="$2" file="${3:-latency_ns.txt}" line n lost logged
  line=$(grep -E "^  [0-9]+ +$kind " "$LG_LOG_DIR/bench.log" | head -n 1)
  n=$(awk '{ for (i = 1; i < NF; i++) if ($i == "n") print $(i + 1) }' <<< "$line")
  lost=$(awk '{ for (i = 1; i < NF; i++) if ($i == "lost") print $(i + 1) }' <<< "$line")
  logged=$(wc -l < "$dir/$file")
  lg_check "$kind: a result row (${line:-none})" test -n "$line"
  lg_check "$kind: n ${n:-?} equals the $logged latencies logged" test "${n:-x}" = "$logged"
  lg_check "$kind: logged ${n:-?} + lost ${lost:-?} = the $published states published" \
    test "$(( ${n:-0} + ${lost:-0} ))" -eq "$published"
  # A best-effort, keep-last-1 chain may lose a few; a broken one loses nearly all.
  lg_check "$kind: more than half of the states logged (${n:-0} of $published)" \
    test "${n:-0}" -gt $((published / 2))
  lg_check "$kind: every latency is a positive whole number of ns" \
    awk '!/^[0-9]+$/ || $1 <= 0 { bad++ } END { exit bad > 0 || NR == 0 }' "$dir/$file"
}
side floor "$out/run1_floor" round_trip_ns.txt
side bare "$out/run2_bare"
side leanguard "$out/run3_leanguard"

csv="$out/run3_leanguard/arbiter_latency.csv"
lg_check "arbiter latency log has its header" grep -qx 'vehicle_id,source_seq,latency_ns,risk_to_decision_ns' <(head -n 1 "$csv")
# The plant numbers its states 1..published.
lg_check "arbiter latency log: one row per (vehicle, seq), seqs within the run's 1..$published" \
  awk -F, -v max="$published" 'NR > 1 { if (seen[$1 "," $2]++ || $2 < 1 || $2 > max) bad++ }
    END { exit bad > 0 }' "$csv"
# The last hop (RiskAssessment published -> decision) is a positive part of the whole.
lg_check "arbiter latency log: 0 < risk_to_decision_ns < latency_ns in every row" \
  awk -F, 'NR > 1 && !($4 > 0 && $4 < $3) { bad++ } END { exit bad > 0 || NR < 2 }' "$csv"
lg_check "the ratio line" grep -qE '^ratio leanguard/bare: p50 [0-9.]+  p99 [0-9.]+  max [0-9.]+$' "$LG_LOG_DIR/bench.log"
lg_check "the per-pair ratio line" grep -qE '^ratio leanguard/bare per pair: pair 1: p50 [0-9.]+ p99 [0-9.]+;$' "$LG_LOG_DIR/bench.log"
lg_check "the floor line" grep -qE '^raw floor, three hops \(1.5 round trips\): p50 [0-9.]+ us  p99 [0-9.]+ us; leanguard/floor p50 [0-9.]+' "$LG_LOG_DIR/bench.log"
for target in "p50 <= 2.5x the floor" "p99 <= 1 ms" "<= 1.25x bare at p50 and p99"; do
  lg_check "the target line: $target" grep -qE "^target $target.*: (met|not met)\$" "$LG_LOG_DIR/bench.log"
done

left=""
while read -r node pid; do
  kill -0 "$pid" 2> /dev/null && left="$left $node@$pid"
done < "$out/run3_leanguard/pids.txt"
lg_check "no LeanGuard process left running${left:+ (left:$left)}" test -z "$left"
lg_finish
