#!/usr/bin/env bash
# security: the secure deployment (DDS Security, docs/security.md) on the real processes.
#  1. Credentials: launch_scripts/make_certs.sh makes them, and a second run changes no file. A
#     node given a folder without its credentials, or one that does not exist, refuses to start
#     (exit 2) naming what is missing, before it joins the domain.
#  2. Lockstep, too_fast_bend, through run_scenario.sh --secure: exit 0, every process joined
#     with its own identity, no state misses its position, assessment or warning, and the risk
#     and warning columns are byte-identical to the batch runner's (which the plain run gives
#     too: scenario_determinism).
#  3. Realtime, the steady circle, under security: a display with credentials (warning_watch)
#     receives the plant's states and the warnings; meanwhile
#       - a forger without credentials (state_forger --blind, another incarnation, 20 copies over
#         2 s) matches only the two plain readers (its own and the display's below), none of the
#         three secured ones, and the certified display never sees its incarnation;
#       - a display without credentials (plain participant) takes nothing from the pipeline: no
#         warning, no state of the plant's, only the forger's states (which show that it does
#         discover and read what is not protected);
#       - a forger with credentials whose permissions do not grant vehicle_state is refused at
#         start-up (exit 2, naming the topic and its permissions file).
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
source "$(dirname "${BASH_SOURCE[0]}")/scenario_common.sh"
lg_require_executables "$LG_BIN/road_map" "$LG_BIN/risk_estimator" "$LG_BIN/warning_arbiter" \
  "$LG_BIN/plant" "$LG_BIN/recorder" "$LG_BIN/health_monitor" "$LG_BIN/scenario_info" \
  "$LG_BIN/warning_watch" "$LG_BIN/state_forger" "$LG_BIN/batch_runner"
command -v openssl > /dev/null || { echo "openssl is not installed: skipped"; exit 77; }

# Every credential file with its checksum (the CA databases and openssl's log aside).
credential_sums() { (cd "$1" && find . -type f -not -path './private/*' | sort | xargs md5sum); }

# 1. Credentials.
certs="$LG_LOG_DIR/certs"
rc=0
"$LG_REPO/launch_scripts/make_certs.sh" --out "$certs" > "$LG_LOG_DIR/make_certs.log" 2>&1 || rc=$?
lg_check "make_certs.sh: exit 0 (got $rc): $(tail -n 1 "$LG_LOG_DIR/make_certs.log")" test "$rc" -eq 0
credential_sums "$certs" > "$LG_LOG_DIR/certs_first.md5"
rc=0
"$LG_REPO/launch_scripts/make_certs.sh" --out "$certs" > "$LG_LOG_DIR/make_certs_again.log" 2>&1 || rc=$?
credential_sums "$certs" > "$LG_LOG_DIR/certs_again.md5"
lg_check "make_certs.sh again: exit 0 and no file changed ($(wc -l < "$LG_LOG_DIR/certs_first.md5") files)" \
  bash -c "[ $rc -eq 0 ] && cmp -s '$LG_LOG_DIR/certs_first.md5' '$LG_LOG_DIR/certs_again.md5'"
subject=$(sed -n 's|.*<subject_name>\(.*\)</subject_name>.*|\1|p' "$certs/plant/permissions.xml")
lg_check "the plant's grant names its certificate's subject (RFC 2253): $subject" \
  test "$subject" = "$(openssl x509 -in "$certs/plant/cert.pem" -noout -subject -nameopt RFC2253 | sed 's/^subject=//')"

empty="$LG_LOG_DIR/empty_credentials"
mkdir -p "$empty"
rc=0
"$LG_BIN/road_map" --secure "$empty" > "$LG_LOG_DIR/no_credentials.log" 2>&1 || rc=$?
lg_check "a folder without credentials: exit 2 (got $rc), naming $empty/identity_ca.pem, before joining" \
  bash -c "[ $rc -eq 2 ] && grep -q '$empty/identity_ca.pem: DDS Security credentials' '$LG_LOG_DIR/no_credentials.log' &&
           ! grep -q 'joined domain' '$LG_LOG_DIR/no_credentials.log'"
rc=0
"$LG_BIN/road_map" --secure "$LG_LOG_DIR/nonexistent" > "$LG_LOG_DIR/no_folder.log" 2>&1 || rc=$?
lg_check "a folder that does not exist: exit 2 (got $rc), naming it" \
  bash -c "[ $rc -eq 2 ] && grep -q 'nonexistent' '$LG_LOG_DIR/no_folder.log'"

# 2. Lockstep under security against the batch runner. The secure deployment as the launch
# scripts set it up (launch_scripts/lib/security.sh: these credentials, its profile), for this
# script's own processes too.
export LEANGUARD_SECURITY_DIR="$certs"
unset LEANGUARD_DDS_PROFILE
source "$LG_REPO/launch_scripts/lib/security.sh"
lg_secure_credentials "$LG_REPO" "$LG_LOG_DIR"
scenario="$LG_REPO/config/scenarios/too_fast_bend.yaml"
batch_columns "$scenario"
run_scenario secure_lockstep "$scenario" lockstep --no-plots --secure
lg_check "secure_lockstep: the run says it is secured" \
  grep -q "security DDS Security, credentials in $certs" "$LG_LOG_DIR/secure_lockstep.log"
for node in road_map risk_estimator warning_arbiter recorder plant; do
  lg_check "secure_lockstep: $node joined as '$node'" \
    grep -q "DDS Security as '$node' ($certs)" "$RUN_OUT/logs/$node.log"
done
lg_check "secure_lockstep: no state misses its position, assessment or warning ($(grep '^missing' "$RUN_OUT/summary.txt" 2> /dev/null))" \
  grep -qx 'missing: position 0 (0.000 %), assessment 0 (0.000 %), warning 0 (0.000 %)' "$RUN_OUT/summary.txt"
select_columns "$RUN_OUT/trace.csv" "$RISK_WARNING_COLUMNS" > "$WORK/secure.cols"
rows=$(($(wc -l < "$WORK/secure.cols") - 1))
lg_check "secure_lockstep: risk and warning columns byte-identical to the batch run ($rows rows)" \
  bash -c "[ $rows -gt 2000 ] && cmp '$WORK/batch.cols' '$WORK/secure.cols'"

# 3. Realtime: who gets in.
scenario="$LG_REPO/config/scenarios/steady_circle_r60.yaml"
declare -A info=()
while IFS='=' read -r key value; do info[$key]="$value"; done \
  < <("$LG_BIN/scenario_info" "$scenario" --field vehicle_file --field road_file)
common=(--mode realtime --log-level info)
plain=(env -u LEANGUARD_SECURITY_DIR)
lg_start_nodes "${info[road_file]}" "${info[vehicle_file]}" "${common[@]}"
expect="$LG_EXPECT"
lg_start watch "$LG_BIN/warning_watch" "${common[@]}" --vehicle 1
lg_start intruder_watch "${plain[@]}" "$LG_BIN/warning_watch" "${common[@]}" --vehicle 1
if ! "$LG_BIN/health_monitor" --expect "$expect" --timeout 30 --log-level warn \
    > "$LG_LOG_DIR/health_monitor.log" 2>&1; then
  lg_fail "the secured nodes became RUNNING within 30 s (health_monitor under security)"
  lg_finish
fi
lg_pass "the secured nodes became RUNNING (seen by health_monitor under security)"
# VehicleState readers: road_map, risk_estimator and the certified display.
lg_start plant "$LG_BIN/plant" "${common[@]}" --scenario "$scenario" --state-readers 3
lg_check "the certified display receives warnings" wait_for_line '^warning ' "$LG_LOG_DIR/watch.log" 20
kForgedIncarnation=0x3039  # 12345, as warning_watch prints it
lg_start forger "${plain[@]}" "$LG_BIN/state_forger" "${common[@]}" --blind --vehicle 1 \
  --seq 1000000000 --incarnation 12345 --count 20 --interval 0.1
lg_start granted_forger "$LG_BIN/state_forger" "${common[@]}" --vehicle 1 --readers 3
rc=0
lg_wait granted_forger 30 || rc=$?
lg_check "a certified forger without a vehicle_state grant is refused: exit 2 (got $rc)" test "$rc" -eq 2
lg_check "its refusal names the topic and its permissions file" \
  grep -q "cannot create a writer for leanguard/v1/vehicle_state .*granted to 'state_forger' by $certs/state_forger/permissions.p7s" \
  "$LG_LOG_DIR/granted_forger.log"
rc=0
lg_wait forger 30 || rc=$?
lg_check "the forger without credentials wrote its 20 samples (exit $rc)" test "$rc" -eq 0
lg_check "... to the plain readers only (its own and the plain display's): $(grep -o 'to [0-9]* matched readers' "$LG_LOG_DIR/forger.log")" \
  grep -q 'wrote 20 x vehicle 1 .* to 2 matched readers' "$LG_LOG_DIR/forger.log"
# A reader that matched the forger late would still get its last copies: give them time.
lg_pause 0.5
lg_check "the plant ran on to the end of the probes" lg_running plant
for name in intruder_watch watch; do
  rc=0
  lg_stop "$name" || rc=$?
  lg_check "$name: exit 0 after SIGTERM (got $rc)" test "$rc" -eq 0
done
lg_stop_all || true
read -r _ states warnings state_writers warning_writers < <(grep '^end ' "$LG_LOG_DIR/watch.log")
lg_check "the certified display took ${states:-0} states and ${warnings:-0} warnings from ${state_writers:-0} + ${warning_writers:-0} writers" \
  bash -c "[ ${states:-0} -gt 100 ] && [ ${warnings:-0} -gt 10 ] && [ ${state_writers:-0} -eq 1 ] && [ ${warning_writers:-0} -eq 1 ]"
read -r _ states warnings state_writers warning_writers < <(grep '^end ' "$LG_LOG_DIR/intruder_watch.log")
lg_check "the display without credentials took 0 warnings and matched no warning writer (${warnings:-?}, ${warning_writers:-?})" \
  bash -c "[ '${warnings:-}' = 0 ] && [ '${warning_writers:-}' = 0 ]"
plain_incarnations=$(awk '$1 == "state" { print $3 }' "$LG_LOG_DIR/intruder_watch.log" | sort -u | tr '\n' ' ')
lg_check "the display without credentials took ${states:-0} states, the forger's only (incarnations: ${plain_incarnations:-none})" \
  bash -c "[ ${states:-0} -ge 1 ] && [ '$plain_incarnations' = '$kForgedIncarnation ' ]"
incarnations=$(awk '$1 == "state" { print $3 }' "$LG_LOG_DIR/watch.log" | sort -u | tr '\n' ' ')
lg_check "the certified display saw the plant's incarnation only (${incarnations}), never the forger's" \
  bash -c "[ -n '$incarnations' ] && ! grep -q '^state [0-9]* $kForgedIncarnation ' '$LG_LOG_DIR/watch.log' &&
           [ $(wc -w <<< "$incarnations") -eq 1 ]"
lg_check "road_map dropped nothing as implausible" \
  bash -c "! grep -q 'implausible' '$LG_LOG_DIR/road_map.log'"
lg_finish
