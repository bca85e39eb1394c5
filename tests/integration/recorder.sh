#!/usr/bin/env bash
# The recorder, a separate process, writes every VehicleState of a known stream to
# vehicle_state.csv exactly once, with numbers that parse back to the very bits sent; every
# topic gets its CSV with a header even when nothing was published on it. leanguard_echo, its
# one-topic sibling on standard output, prints another known stream just as exactly, ends after
# --count samples, and refuses an unknown topic with exit 2 before it joins the domain.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

out="$LG_LOG_DIR/recording"
lg_start recorder "$LG_BIN/recorder" --out "$out" --mode lockstep --log-level warn
lg_start receiver "$LG_BIN/state_receiver" --mode lockstep --vehicles 3 --count 700 --seed 99 --timeout 60 --log-level warn
# Two readers: the receiver (which ends by itself) and the recorder.
lg_start sender "$LG_BIN/state_sender" --mode lockstep --vehicles 3 --count 700 --seed 99 --readers 2 --log-level warn
sender_rc=0; lg_wait sender 120 || sender_rc=$?
receiver_rc=0; lg_wait receiver 120 || receiver_rc=$?
lg_check "sender: $(tail -n 1 "$LG_LOG_DIR/sender.log")" test "$sender_rc" -eq 0
lg_check "receiver: $(tail -n 1 "$LG_LOG_DIR/receiver.log")" test "$receiver_rc" -eq 0
lg_check "recorder stops cleanly" lg_stop recorder
lg_check "$("$LG_BIN/recorded_states_check" "$out/vehicle_state.csv" 3 700 99 2>&1 | tail -n 1)" \
  "$LG_BIN/recorded_states_check" "$out/vehicle_state.csv" 3 700 99
# Control: the checker rejects the same file against another seed.
lg_check "checker rejects a different stream" bash -c "! '$LG_BIN/recorded_states_check' '$out/vehicle_state.csv' 3 700 98 > /dev/null 2>&1"
for topic in vehicle_state road_position road_horizon risk warning plant_truth rider_command health; do
  lg_check "$topic.csv has a header naming vehicle or component" \
    grep -qE "^(vehicle_id|contract_version,contract_hash,component_name)," "$out/$topic.csv"
done
# Health's stable prefix first: contract version 1 (idl/Common.idl), its hash, the component.
lg_check "health.csv recorded the sender's health" grep -qE "^1,[0-9]+,state_sender," "$out/health.csv"

echo_csv="$LG_LOG_DIR/echo.csv"
lg_start echo bash -c "exec '$LG_BIN/leanguard_echo' leanguard/v1/vehicle_state --count 1000 --mode lockstep --log-level warn > '$echo_csv'"
lg_start sender2 "$LG_BIN/state_sender" --mode lockstep --vehicles 2 --count 500 --seed 77 --log-level warn
sender_rc=0; lg_wait sender2 120 || sender_rc=$?
echo_rc=0; lg_wait echo 60 || echo_rc=$?
lg_check "sender for the echo: $(tail -n 1 "$LG_LOG_DIR/sender2.log")" test "$sender_rc" -eq 0
lg_check "echo ended by itself after --count samples (rc $echo_rc)" test "$echo_rc" -eq 0
lg_check "echo printed a header and 1000 rows ($(wc -l < "$echo_csv") lines)" test "$(wc -l < "$echo_csv")" -eq 1001
lg_check "$("$LG_BIN/recorded_states_check" "$echo_csv" 2 500 77 2>&1 | tail -n 1)" \
  "$LG_BIN/recorded_states_check" "$echo_csv" 2 500 77
unknown_rc=0
"$LG_BIN/leanguard_echo" vehicle_stat > /dev/null 2> "$LG_LOG_DIR/echo_unknown.log" || unknown_rc=$?
lg_check "an unknown topic exits 2 (rc $unknown_rc)" test "$unknown_rc" -eq 2
lg_check "and names it: $(head -n 1 "$LG_LOG_DIR/echo_unknown.log")" grep -q "vehicle_stat" "$LG_LOG_DIR/echo_unknown.log"
lg_finish
