#!/usr/bin/env bash
# Rides on OpenDRIVE networks (config/scenarios/networks: routes of config/routes over the maps
# of config/maps), each in the batch runner: exit 0; no loss of control; the rider holds the
# route's lane within 0.5 m through junctions and on roads driven against their s; and the
# ride gets past its route's first junction (past the first road where the map has none). Where
# that joint lies comes from road_tool, loading the route's roads up to it as a chain.
# (scenario_determinism runs the same scenarios through the four processes against the batch.)
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
WORK="$LG_LOG_DIR/work"
mkdir -p "$WORK"

# junction_of MAP ID: the road's junction attribute (-1 outside junctions).
junction_of() {
  grep -o "<road [^>]*>" "$1" | grep -E "[[:space:]]id=\"$2\"" | grep -o 'junction="[^"]*"' |
    cut -d'"' -f2
}

count=0
for scenario in "$LG_REPO"/config/scenarios/networks/*.yaml; do
  name=$(basename "$scenario" .yaml)
  declare -A info=()
  while IFS='=' read -r key value; do info[$key]="$value"; done \
    < <("$LG_BIN/scenario_info" "$scenario" --field road_file --field route_file)
  map="${info[road_file]}"
  route="${info[route_file]}"
  lane=$(sed -n 's/.*lane: *\(-\{0,1\}[0-9]*\).*/\1/p' "$route" | head -n 1)
  lane="${lane:--1}"
  route_name=$("$LG_BIN/road_tool" --summary "$map" --route "$route" 2> /dev/null |
    sed -n "1s/^road '\([^']*\)'.*/\1/p")
  lg_check "$name: road_tool loads the route ($route_name)" test -n "$route_name"
  # The roads up to and including the first in a junction (or the first road alone).
  IFS='+' read -r -a pieces <<< "$route_name"
  prefix=()
  for piece in "${pieces[@]}"; do
    id="${piece%(against s)}"
    prefix+=("$id")
    [ "$(junction_of "$map" "$id")" = "-1" ] || break
  done
  [ "${#prefix[@]}" -lt "${#pieces[@]}" ] || prefix=("${pieces[0]%(against s)}")
  joint_m=$("$LG_BIN/road_tool" --summary "$map" --road-id "${prefix[@]}" --lane "$lane" \
    2> /dev/null | sed -n "1s/^road '[^']*': \([0-9.]*\) m.*/\1/p")
  lg_check "$name: the joint after road(s) ${prefix[*]} is at ${joint_m:-?} m" test -n "$joint_m"

  rc=0
  "$LG_BIN/batch_runner" "$scenario" --out "$WORK/$name" > "$LG_LOG_DIR/$name.log" 2>&1 || rc=$?
  lg_check "$name: batch runner exit 0 (got $rc): $(tail -n 1 "$LG_LOG_DIR/$name.log")" test "$rc" -eq 0
  trace="$WORK/$name/trace.csv"
  read -r rows events worst final < <(awk -F, '
    NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    { rows++; if ($c["event"] != "" && $c["event"] != "none") events++
      d = $c["lateral_offset_m"]; if (d < 0) d = -d; if (d > worst) worst = d; final = $c["s_m"] }
    END { printf "%d %d %.3f %.1f\n", rows, events, worst, final }' "$trace")
  echo "    $name: route $route_name; $rows states, lane held within $worst m, ride ends at s=$final m"
  lg_check "$name: no loss of control ($events events)" test "$events" -eq 0
  lg_check "$name: within 0.5 m of the lane centre (worst $worst m)" \
    awk -v w="$worst" 'BEGIN { exit !(w <= 0.5) }'
  lg_check "$name: the ride gets past the joint at $joint_m m (ends at $final m)" \
    awk -v f="$final" -v j="$joint_m" 'BEGIN { exit !(f > j + 5) }'
  count=$((count + 1))
done
lg_check "six network rides ($count)" test "$count" -eq 6
lg_finish
