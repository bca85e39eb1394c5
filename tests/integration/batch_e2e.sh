#!/usr/bin/env bash
# batch_runner end to end through launch_scripts/run_batch.sh: trace.csv has exactly the issue's
# leading columns and one row per output sample (duration * rate + 1); the too-fast scenario
# ends with a loss-of-control event in the event column; every bad scenario exits 2 naming
# its file and line.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
run="$LG_REPO/launch_scripts/run_batch.sh"
expected="t_s,x_m,y_m,yaw_rad,s_m,lateral_offset_m,speed_mps,lateral_speed_mps,yaw_rate_radps,ax_mps2,roll_rad,roll_rate_radps,chest_lean_rad,chest_lean_rate_radps,steer_rad,curvature_1pm,dcurvature_1pm2,bank_rad,mu_x_true,mu_y_true,util_front,util_rear,event"

lg_check "default scenario runs" "$run" "$LG_REPO/config/scenarios/default.yaml" --out "$out/default"
header="$(head -1 "$out/default/trace.csv")"
lg_check "exact leading columns" test "${header:0:${#expected}}" = "$expected"
rows=$(( $(wc -l < "$out/default/trace.csv") - 1 ))
lg_check "one row per sample (12001, got $rows)" test "$rows" -eq 12001
lg_check "no event on the default ride" test -z "$(tail -n +2 "$out/default/trace.csv" | cut -d, -f23 | sort -u | tr -d '\n')"

lg_check "too-fast scenario runs" "$run" "$LG_REPO/config/scenarios/too_fast_bend.yaml" --out "$out/fast"
last_event="$(tail -1 "$out/fast/trace.csv" | cut -d, -f23)"
lg_check "too-fast ends in slide or lowside ($last_event)" bash -c "[ '$last_event' = slide ] || [ '$last_event' = lowside ]"

for f in "$LG_REPO"/tests/data/bad_scenarios/*.yaml; do
  case "$f" in *_rider.yaml) continue ;; esac
  line="$(head -1 "$f" | sed 's/# line //')"
  err="$("$run" "$f" --out "$out/bad" 2>&1 >/dev/null)"; code=$?
  lg_check "$(basename "$f") exits 2" test "$code" -eq 2
  lg_check "$(basename "$f") names file:line ($err)" bash -c "grep -q '$(basename "${f%.yaml}")[_a-z]*\.yaml:$line:' <<< \"\$1\"" _ "$err"
done
lg_finish
