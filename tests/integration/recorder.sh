#!/usr/bin/env bash
# The recorder, a separate process, writes every VehicleState of a known stream to
# vehicle_state.csv exactly once, with numbers that parse back to the very bits sent; every
# topic gets its CSV with a header even when nothing was published on it.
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
    grep -qE "^(vehicle_id|component_name)," "$out/$topic.csv"
done
lg_check "health.csv recorded the sender's health" grep -q "^state_sender," "$out/health.csv"
lg_finish
