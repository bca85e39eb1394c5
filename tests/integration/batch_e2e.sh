#!/usr/bin/env bash
# batch_runner end to end through launch_scripts/run_batch.sh: trace.csv has exactly the issue's
# columns (plant, then risk, then warning) and one row per output sample (duration * rate + 1);
# too fast into the bend, the warnings make the rider brake in time (closed loop, as in a
# lockstep run) while with --open-loop the ride ends with a loss-of-control event in the event
# column and STRONG before it; the node config flags take the scenario's road and vehicle; every
# bad scenario and node config exits 2 naming its file and line, so does a vehicle that is a
# directory, a device, a FIFO or an oversized file; risk_estimator has --vehicle.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
run="$LG_REPO/launch_scripts/run_batch.sh"
expected="t_s,x_m,y_m,yaw_rad,s_m,lateral_offset_m,speed_mps,lateral_speed_mps,yaw_rate_radps,ax_mps2,roll_rad,roll_rate_radps,chest_lean_rad,chest_lean_rate_radps,steer_rad,curvature_1pm,dcurvature_1pm2,bank_rad,mu_x_true,mu_y_true,util_front,util_rear,event"
full="$expected,desired_roll_rad,target_speed_mps,front_force_n,rear_force_n,rider_torque_nm,mu_x_map,mu_y_map,phi_equ_rad,phi_min_rad,phi_max_rad,util_equ_front,util_equ_rear,util_now_front,util_now_rear,margin_rad,risk_status,preview_exceed_distance_m,preview_exceed_time_s,preview_peak_util,safe_speed_mps,required_decel_mps2,hazard_start_s_m,hazard_end_s_m,hazard_binding_s_m,hazard_safe_speed_mps,envelope_low_mps,envelope_medium_mps,envelope_strong_mps,hazard_required_decel_mps2,warning_level,warning_cause,recommended_speed_mps,warning_hazard_start_s_m,warning_hazard_end_s_m,warning_hazard_distance_m,warning_hazard_end_distance_m"

lg_check "default scenario runs" "$run" "$LG_REPO/config/scenarios/default.yaml" --out "$out/default"
header="$(head -1 "$out/default/trace.csv")"
lg_check "exact leading columns" test "${header:0:${#expected}}" = "$expected"
lg_check "exact header (plant, risk, warning columns)" test "$header" = "$full"
lg_check "every row has every cell" bash -c "awk -F, 'NF != 59 { exit 1 }' '$out/default/trace.csv'"
lg_check "every row assessed (risk_status set)" bash -c "! tail -n +2 '$out/default/trace.csv' | cut -d, -f39 | grep -qv '^RISK_'"
lg_check "every row decided (warning_level set)" bash -c "! tail -n +2 '$out/default/trace.csv' | cut -d, -f53 | grep -qv '^WARNING_'"
rows=$(( $(wc -l < "$out/default/trace.csv") - 1 ))
lg_check "one row per sample (12001, got $rows)" test "$rows" -eq 12001
lg_check "no event on the default ride" test -z "$(tail -n +2 "$out/default/trace.csv" | cut -d, -f23 | sort -u | tr -d '\n')"

fast="$LG_REPO/config/scenarios/too_fast_bend.yaml"
lg_check "too-fast scenario runs open loop" "$run" "$fast" --out "$out/fast" --open-loop
last_event="$(tail -1 "$out/fast/trace.csv" | cut -d, -f23)"
lg_check "too-fast open loop ends in slide or lowside ($last_event)" bash -c "[ '$last_event' = slide ] || [ '$last_event' = lowside ]"
lg_check "too-fast open loop warns STRONG" grep -q ',WARNING_STRONG,' "$out/fast/trace.csv"
lg_check "too-fast closed loop runs" "$run" "$fast" --out "$out/fast_closed"
lg_check "too-fast closed loop: warned, the rider brakes, no event" \
  test -z "$(tail -n +2 "$out/fast_closed/trace.csv" | cut -d, -f23 | sort -u | tr -d '\n')"
# The rider reacts to the first warning, which names the bend; escalation is for a rider whose
# braking does not suffice (docs/arbiter.md section 3), so the closed loop need not reach STRONG.
lg_check "too-fast closed loop warns" grep -qE ',WARNING_(LOW|MEDIUM|STRONG),' "$out/fast_closed/trace.csv"

# Node config flags: a risk config naming another vehicle still assesses the scenario's
# vehicle (as risk_estimator --vehicle), a road_map config naming another road still maps the
# scenario's road (as road_map --road): the trace is the same bytes.
sed -e "s|^vehicle_file:.*|vehicle_file: $LG_REPO/config/vehicles/no_such_vehicle.yaml|" \
  -e "s|^risk_thresholds_file:.*|risk_thresholds_file: $LG_REPO/config/risk.yaml|" \
  "$LG_REPO/config/nodes/risk_estimator.yaml" > "$out/risk.yaml"
sed -e "s|^road_file:.*|road_file: $LG_REPO/config/roads/no_such_road.yaml|" \
  "$LG_REPO/config/nodes/road_map.yaml" > "$out/road_map.yaml"
lg_check "explicit node configs run" "$run" "$fast" --out "$out/fast_flags" \
  --risk-config "$out/risk.yaml" --road-map-config "$out/road_map.yaml" \
  --arbiter-config "$LG_REPO/config/nodes/warning_arbiter.yaml"
lg_check "scenario's road and vehicle win over the configs' (same trace)" \
  cmp "$out/fast_closed/trace.csv" "$out/fast_flags/trace.csv"
printf 'health_period_s: 0.5\nno_such_key: 1\n' > "$out/bad_arbiter.yaml"
err="$("$run" "$fast" --out "$out/bad" --arbiter-config "$out/bad_arbiter.yaml" 2>&1 >/dev/null)"; code=$?
lg_check "bad arbiter config exits 2 ($code)" test "$code" -eq 2
lg_check "bad arbiter config names file:line ($err)" bash -c "grep -q 'bad_arbiter.yaml:2:' <<< \"\$1\"" _ "$err"

# risk_estimator --vehicle (the scenario's vehicle in a distributed run).
risk="$LG_BIN/risk_estimator"
if [ -x "$risk" ]; then
  lg_check "risk_estimator --help lists --vehicle" bash -c "'$risk' --help | grep -q -- '--vehicle'"
  timeout 20 "$risk" --vehicle "$out/no_such_vehicle.yaml" > "$out/risk_flag.log" 2>&1; code=$?
  lg_check "risk_estimator --vehicle with a missing file exits 2 ($code)" test "$code" -eq 2
else
  echo "    (risk_estimator not built: --vehicle checks skipped)"
fi

for f in "$LG_REPO"/tests/data/bad_scenarios/*.yaml; do
  case "$f" in *_rider.yaml) continue ;; esac
  line="$(head -1 "$f" | sed 's/# line //')"
  err="$("$run" "$f" --out "$out/bad" 2>&1 >/dev/null)"; code=$?
  lg_check "$(basename "$f") exits 2" test "$code" -eq 2
  lg_check "$(basename "$f") names file:line ($err)" bash -c "grep -q '$(basename "${f%.yaml}")[_a-z]*\.yaml:$line:' <<< \"\$1\"" _ "$err"
done
# Every malformed vehicle file (tests/data/bad_vehicles) through the scenario that names it:
# exit 2 and a message naming the vehicle file with its line.
for f in "$LG_REPO"/tests/data/bad_vehicles/*.yaml; do
  name="$(basename "$f")"
  sc="$out/bad_vehicle_$name"
  sed -e "s|\.\./|$LG_REPO/config/|g" -e "s|^vehicle:.*|vehicle: $f|" \
    "$LG_REPO/config/scenarios/default.yaml" > "$sc"
  err="$("$run" "$sc" --out "$out/bad_vehicle" 2>&1 >/dev/null)"; code=$?
  lg_check "vehicle $name exits 2 ($code)" test "$code" -eq 2
  lg_check "vehicle $name names file:line ($err)" bash -c "grep -q '$name:[0-9][0-9]*:' <<< \"\$1\"" _ "$err"
done
# Files that are no configuration at all, named by a scenario as its vehicle (line 8 of
# default.yaml): refused at that line before being opened or read, never a hang (a FIFO with no
# writer) or unbounded memory; a scenario given directly as /dev/zero is refused naming it.
head -c $((5 * 1024 * 1024)) /dev/zero | tr '\0' '#' > "$out/huge.yaml"
mkfifo "$out/fifo.yaml"
for v in "$out/huge.yaml" "$out/fifo.yaml" /dev/zero "$LG_REPO/config/vehicles"; do
  name="$(basename "$v" .yaml)"
  sc="$out/not_a_config_$name.yaml"
  sed -e "s|\.\./|$LG_REPO/config/|g" -e "s|^vehicle:.*|vehicle: $v|" \
    "$LG_REPO/config/scenarios/default.yaml" > "$sc"
  err="$(timeout 60 "$run" "$sc" --out "$out/not_a_config" 2>&1 >/dev/null)"; code=$?
  lg_check "vehicle $name exits 2 ($code)" test "$code" -eq 2
  lg_check "vehicle $name refused at the scenario's line 8 ($err)" \
    bash -c "grep -q 'not_a_config_$name.yaml:8:[0-9]*: vehicle: .*$name' <<< \"\$1\"" _ "$err"
done
err="$(timeout 60 "$run" /dev/zero --out "$out/not_a_config" 2>&1 >/dev/null)"; code=$?
lg_check "scenario /dev/zero exits 2 ($code)" test "$code" -eq 2
lg_check "scenario /dev/zero named with the reason ($err)" \
  bash -c "grep -q '/dev/zero: not a regular file (a character device)' <<< \"\$1\"" _ "$err"
lg_finish
