#!/usr/bin/env bash
# Two real processes over the localhost profile: every VehicleState sent under reliable QoS
# (lockstep profile) arrives intact: every field bit for bit, the key, per-vehicle order.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

vehicles=5
count=4000
lg_start receiver "$LG_BIN/state_receiver" --mode lockstep --vehicles $vehicles --count $count --seed 2014 --timeout 90 --log-level warn
lg_start sender "$LG_BIN/state_sender" --mode lockstep --vehicles $vehicles --count $count --seed 2014 --log-level warn
sender_rc=0; lg_wait sender 120 || sender_rc=$?
receiver_rc=0; lg_wait receiver 120 || receiver_rc=$?
lg_check "sender: $(tail -n 1 "$LG_LOG_DIR/sender.log")" test "$sender_rc" -eq 0
lg_check "receiver: $(tail -n 1 "$LG_LOG_DIR/receiver.log")" test "$receiver_rc" -eq 0
[ "$receiver_rc" -eq 0 ] || cat "$LG_LOG_DIR/receiver.log" >&2

# The check itself can fail: a receiver expecting another seed must reject the stream.
lg_start receiver "$LG_BIN/state_receiver" --mode lockstep --vehicles 1 --count 50 --seed 1 --timeout 30 --log-level warn
lg_start sender "$LG_BIN/state_sender" --mode lockstep --vehicles 1 --count 50 --seed 2 --log-level warn
lg_wait sender 60 || true
rc=0; lg_wait receiver 60 || rc=$?
lg_check "a stream with other contents is rejected: $(tail -n 1 "$LG_LOG_DIR/receiver.log")" test "$rc" -ne 0
lg_finish
