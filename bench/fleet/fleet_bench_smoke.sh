#!/usr/bin/env bash
# Smoke test of bench/fleet/fleet_bench.sh (never of the figures: benchmarks do not assert
# times). A four-vehicle fleet in lockstep, one shard then two: both runs complete, every state
# of every vehicle is decided once (lockstep loses nothing), each row reports its processes'
# CPU, the scaling line is printed, and every process it started is gone.
source "$(dirname "${BASH_SOURCE[0]}")/../../tests/integration/common.sh"

out="$LG_LOG_DIR/bench"
rc=0
bash "$LG_REPO/bench/fleet/fleet_bench.sh" --vehicles 4 --rate 20 --shards 2 --seconds 3 \
  --mode lockstep --out "$out" > "$LG_LOG_DIR/bench.log" 2>&1 || rc=$?
sed 's/^/    /' "$LG_LOG_DIR/bench.log"
lg_check "fleet_bench.sh exit 0 (got $rc)" test "$rc" -eq 0
published=$(( 4 * (3 * 20 + 1) ))
for k in 1 2; do
  line=$(grep -E "^  shards $k: " "$LG_LOG_DIR/bench.log" | head -n 1)
  lg_check "shards $k: a result row" test -n "$line"
  lg_check "shards $k: all $published states decided" \
    grep -q "$published states, $published decided (missing 0.000 %)" <<< "$line"
  decided=$(awk -F, 'NR > 1 && !seen[$1 "," $2]++' "$out/shards$k/latency.csv" | wc -l)
  lg_check "shards $k: the arbiter's log holds $published distinct decisions ($decided)" \
    test "$decided" -eq "$published"
  lg_check "shards $k: CPU of the plant, $k road_map and $k risk_estimator" \
    bash -c "grep -q 'plant0' <<< '$line' && grep -q 'risk$((k - 1))' <<< '$line' && grep -q 'map$((k - 1))' <<< '$line'"
done
lg_check "the scaling line" grep -q '^scaling: ' "$LG_LOG_DIR/bench.log"
left=""
for f in "$out"/shards*/pids.txt; do
  while read -r name pid; do kill -0 "$pid" 2> /dev/null && left="$left $name($pid)"; done < "$f"
done
lg_check "no process left running (${left:-none})" test -z "$left"
lg_finish
