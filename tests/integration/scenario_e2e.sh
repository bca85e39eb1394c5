#!/usr/bin/env bash
# End to end through launch_scripts/run_scenario.sh (real processes: road_map, risk_estimator,
# warning_arbiter, recorder, plant):
#  1. lockstep, the default scenario (60 s, 12001 states): exit 0; every state has its
#     RoadPosition, RiskAssessment and warning decision with its own seq (none missing);
#     trace.csv has one row per state with the batch runner's leading columns; summary and
#     PNG plots written.
#  2. realtime, the first 20 s of the default ride (tests/data/scenarios/default_20s.yaml, 4001
#     states at 200 Hz): exit 0; the missing fraction of positions, assessments and warning
#     decisions is reported and below 1 %.
# After each run no process it started is left running.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
source "$(dirname "${BASH_SOURCE[0]}")/scenario_common.sh"

# missing_below NAME PCT: each missing fraction in the summary is < PCT percent.
missing_below() {
  local name="$1" limit="$2" what value
  for what in position assessment warning; do
    value=$(summary_value "^missing:.* $what [0-9]* (\([0-9.]*\) %).*")
    lg_check "$name: missing ${what}s ${value:-?} % < $limit %" \
      awk -v v="${value:-100}" -v l="$limit" 'BEGIN { exit !(v < l) }'
  done
}

# 1. Lockstep, the default scenario.
run_scenario lockstep "$LG_REPO/config/scenarios/default.yaml" lockstep
states=$(summary_value '^states: \([0-9]*\).*')
lg_check "lockstep: 12001 states recorded (got ${states:-0})" test "${states:-0}" -eq 12001
lg_check "lockstep: no state misses its position, assessment or warning ($(grep '^missing' "$RUN_OUT/summary.txt"))" \
  grep -qx 'missing: position 0 (0.000 %), assessment 0 (0.000 %), warning 0 (0.000 %)' "$RUN_OUT/summary.txt"
lg_check "lockstep: every state answered by a decision of its own seq" \
  grep -q "^warning decisions: 12001 answering their own seq" "$RUN_OUT/summary.txt"
rows=$(($(wc -l < "$RUN_OUT/trace.csv") - 1))
lg_check "lockstep: trace.csv has 12001 rows (got $rows)" test "$rows" -eq 12001
lg_check "lockstep: trace.csv starts with the batch runner's columns" \
  grep -q '^t_s,x_m,y_m,yaw_rad,s_m,lateral_offset_m,speed_mps' "$RUN_OUT/trace.csv"
empty_cells=$(select_columns "$RUN_OUT/trace.csv" risk_status,warning_level,warning_cause,s_m \
  | awk -F, 'NR > 1 && ($1 == "" || $2 == "" || $3 == "" || $4 == "")' | wc -l)
lg_check "lockstep: every row has its s_m, risk_status and warning cells ($empty_cells without)" \
  test "$empty_cells" -eq 0
lg_check "lockstep: seq 1..12001 in order with sim time k/200" \
  awk -F, 'NR > 1 { k = NR - 2; if ($1 + 0 != k / 200.0 && ($1 - k / 200.0) ^ 2 > 1e-18) bad++ } END { exit bad > 0 }' "$RUN_OUT/trace.csv"
for plot in roll utilization speed warning_level path; do
  lg_check "lockstep: $plot.png written" test -s "$RUN_OUT/$plot.png"
done
lg_check "lockstep: summary lists warning changes and loss-of-control events" \
  grep -q '^loss of control: ' "$RUN_OUT/summary.txt"

# 2. Realtime, 20 s.
run_scenario realtime "$LG_REPO/tests/data/scenarios/default_20s.yaml" realtime --no-plots
states=$(summary_value '^states: \([0-9]*\).*')
echo "    realtime: $(grep '^missing' "$RUN_OUT/summary.txt")"
lg_check "realtime: at least 3961 of 4001 states recorded (got ${states:-0})" test "${states:-0}" -ge 3961
missing_below realtime 1
lg_check "realtime: took about 20 s of wall clock ($RUN_S s)" \
  awk -v s="$RUN_S" 'BEGIN { exit !(s >= 20 && s < 60) }'

lg_finish
