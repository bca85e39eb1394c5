#!/usr/bin/env bash
# Sharding by vehicle (docs/system.md, "Sharding by vehicle"), real processes:
#  1. lockstep, four vehicles riding too_fast_bend (plant --vehicle-id 1 2 3 4), one road_map,
#     two risk_estimators (--serve-vehicles 1-2 and 3-4), one warning_arbiter, the recorder:
#     the plant finishes (every state of every vehicle was answered); each state has exactly
#     one assessment (no vehicle served twice, none left out); each shard's participant is
#     named after its slice; and every vehicle's assessments are the same, value for value,
#     whichever shard made them.
#  2. realtime, three vehicles and one risk_estimator serving 1-2 only: the arbiter
#     (report_unserved_vehicles) tells vehicle 3 UNAVAILABLE, risk_missing, within its risk
#     deadline plus a tick, and keeps deciding for vehicle 1.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
lg_require_executables "$LG_BIN/road_map" "$LG_BIN/risk_estimator" "$LG_BIN/warning_arbiter" \
  "$LG_BIN/plant" "$LG_BIN/recorder" "$LG_BIN/health_monitor" "$LG_BIN/scenario_info" \
  "$LG_BIN/warning_watch" "$LG_BIN/participant_names"

scenario="$LG_REPO/config/scenarios/too_fast_bend.yaml"
declare -A info=()
while IFS='=' read -r key value; do info[$key]="$value"; done \
  < <("$LG_BIN/scenario_info" "$scenario" --field vehicle_file --field road_file)

# 1. Lockstep, two shards.
common=(--mode lockstep --log-level info)
rec="$LG_LOG_DIR/recorded"
lg_start road_map "$LG_BIN/road_map" "${common[@]}" --road "${info[road_file]}"
expect="road_map@$LG_LAST_PID"
lg_start risk_a "$LG_BIN/risk_estimator" "${common[@]}" --vehicle "${info[vehicle_file]}" \
  --serve-vehicles 1-2
expect="$expect,risk_estimator@$LG_LAST_PID"
lg_start risk_b "$LG_BIN/risk_estimator" "${common[@]}" --vehicle "${info[vehicle_file]}" \
  --serve-vehicles 3-4
expect="$expect,risk_estimator@$LG_LAST_PID"
lg_start warning_arbiter "$LG_BIN/warning_arbiter" "${common[@]}"
expect="$expect,warning_arbiter@$LG_LAST_PID"
lg_start recorder "$LG_BIN/recorder" "${common[@]}" --out "$rec" --wait-for-pipeline
expect="$expect,recorder@$LG_LAST_PID"
lg_await_running "$expect"
names_rc=0
"$LG_BIN/participant_names" --timeout 20 --log-level warn \
  --expect leanguard/risk_estimator/vehicles=1-2 --expect leanguard/risk_estimator/vehicles=3-4 \
  > "$LG_LOG_DIR/names.log" 2>&1 || names_rc=$?
lg_check "discovery shows each shard named after its slice (rc $names_rc)" test "$names_rc" -eq 0
# VehicleState readers: road_map, both shards (each reads the topic, filtered), the recorder.
lg_start plant "$LG_BIN/plant" "${common[@]}" --scenario "$scenario" --vehicle-id 1 \
  --vehicle-id 2 --vehicle-id 3 --vehicle-id 4 --state-readers 4
rc=0
lg_watch plant 240 || rc=$?
lg_check "lockstep: the plant answered for all four vehicles to the end (exit $rc)" test "$rc" -eq 0
lg_pause 1
for n in recorder warning_arbiter risk_b risk_a road_map; do lg_stop "$n" || true; done

read -r states_total assessed duplicated < <(awk -F, '
  FNR == 1 { file++; next }
  file == 1 { states[$1 "," $2] = 1; n_states++ }
  file == 2 { key = $1 "," $2; seen[key]++; if (seen[key] == 2) dup++; n_risk++ }
  END { ok = 0; for (k in states) if (seen[k] == 1) ok++; printf "%d %d %d\n", n_states, ok, dup + 0 }
' "$rec/vehicle_state.csv" "$rec/risk.csv")
echo "    lockstep: $states_total states recorded, $assessed assessed exactly once, $duplicated assessed twice"
lg_check "lockstep: states of four vehicles recorded ($states_total)" test "$states_total" -gt 400
lg_check "lockstep: every state assessed exactly once ($assessed of $states_total)" \
  test "$assessed" -eq "$states_total"
lg_check "lockstep: no state assessed twice ($duplicated)" test "$duplicated" -eq 0
# Every vehicle rides the same scenario: its assessments (all but the publish stamps, columns 7-9)
# are the same whichever shard served it.
for v in 2 3 4; do
  one=$(awk -F, 'NR > 1 && $1 == 1 { OFS = ","; $1 = $3 = $5 = $6 = $7 = $8 = $9 = ""; print }' "$rec/risk.csv" | sort)
  other=$(awk -F, -v v="$v" 'NR > 1 && $1 == v { OFS = ","; $1 = $3 = $5 = $6 = $7 = $8 = $9 = ""; print }' "$rec/risk.csv" | sort)
  lg_check "lockstep: vehicle $v's assessments equal vehicle 1's" test "$one" = "$other"
done

# 2. Realtime, vehicle 3 served by nobody.
common=(--mode realtime --log-level info)
config="$LG_LOG_DIR/arbiter_unserved.yaml"
{ cat "$LG_REPO/config/nodes/warning_arbiter.yaml"; echo "report_unserved_vehicles: true"; } |
  sed "s|^risk_thresholds_file: *\.\./|risk_thresholds_file: $LG_REPO/config/|" > "$config"
lg_start rt_road_map "$LG_BIN/road_map" "${common[@]}" --road "${info[road_file]}"
expect="road_map@$LG_LAST_PID"
lg_start rt_risk "$LG_BIN/risk_estimator" "${common[@]}" --vehicle "${info[vehicle_file]}" \
  --serve-vehicles 1-2
expect="$expect,risk_estimator@$LG_LAST_PID"
lg_start rt_arbiter "$LG_BIN/warning_arbiter" "${common[@]}" --config "$config"
expect="$expect,warning_arbiter@$LG_LAST_PID"
lg_start watch1 "$LG_BIN/warning_watch" "${common[@]}" --vehicle 1
lg_start watch3 "$LG_BIN/warning_watch" "${common[@]}" --vehicle 3
lg_await_running "$expect"
steady="$LG_LOG_DIR/steady.yaml"
lg_long_circle "$steady"
# VehicleState readers: road_map, the shard, the arbiter and the two displays.
lg_start rt_plant "$LG_BIN/plant" "${common[@]}" --scenario "$steady" --vehicle-id 1 \
  --vehicle-id 2 --vehicle-id 3 --state-readers 5
lg_check "vehicle 1 is warned as usual" wait_for_line '^warning [0-9]+ [0-3] 0 ' "$LG_LOG_DIR/watch1.log" 20
lg_check "vehicle 3, served by no risk_estimator, is told UNAVAILABLE (risk_missing)" \
  wait_for_line '^warning [0-9]+ 4 1 ' "$LG_LOG_DIR/watch3.log" 20
# From the first state's publication (the arbiter took it no earlier; the display may have taken
# it later than the arbiter did).
first_state=$(awk '$1 == "state" { print $5; exit }' "$LG_LOG_DIR/watch3.log")
first_unavailable=$(awk '$1 == "warning" && $3 == 4 && $4 == 1 { print $2; exit }' "$LG_LOG_DIR/watch3.log")
delay_ms=$(( (${first_unavailable:-0} - ${first_state:-0}) / 1000000 ))
echo "    realtime: vehicle 3's first state published at ${first_state:-?} ns, its UNAVAILABLE $delay_ms ms later"
lg_check "vehicle 3's UNAVAILABLE comes within 0.1 s risk deadline + 0.5 s of its first state ($delay_ms ms)" \
  test -n "$first_state" -a "$delay_ms" -ge 100 -a "$delay_ms" -le 600
lg_check "vehicle 3 never hears anything but UNAVAILABLE" \
  awk '$1 == "warning" && $3 != 4 { bad++ } END { exit bad > 0 }' "$LG_LOG_DIR/watch3.log"
for n in rt_plant watch3 watch1 rt_arbiter rt_risk rt_road_map; do lg_stop "$n" || true; done
lg_finish
