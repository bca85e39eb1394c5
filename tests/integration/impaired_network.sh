#!/usr/bin/env bash
# impaired_network: the two-host split of two_hosts.sh (netns_hosts.sh: the plant on the vehicle
# host, road_map, risk_estimator, warning_arbiter and the recorder on the map host, the lan
# profile limited to each host's veth) over a link made worse on purpose. nftables drops the
# packets arriving at either end of the link: at random (loss) or all of them (a partition). tc netem adds delay where the kernel has it; where it has not, the delay runs
# are reported as not measured, with tc's words.
#   1. lockstep, 5 % loss: the risk and warning columns byte-identical to the batch runner's.
#      Every lockstep topic is reliable: a lost datagram is resent, nothing is lost.
#   2. realtime, 1 % and 5 % loss: the states lost and those without a decision are reported;
#      from the first state assessed on, those without an assessment are bounded by what
#      independent losses at road_map and risk_estimator give (5 sigmas); the arbiter never
#      declares UNAVAILABLE (its risk deadline is 20 periods: random loss never starves it).
#   3. realtime, a 2 s partition 3 s into the ride: the arbiter, on the map host, enters
#      UNAVAILABLE within 0.5 s of the cut (no assessment for its 0.1 s deadline), leaves it within
#      1 s of the link's return, and declares it at no other time; the times are reported.
#   4. realtime, 5 ms and 20 ms (+-5 ms) delay each way: the decision latency reported, its
#      median at least the one-way delay less the jitter (the positive control that the delay
#      applied), and no UNAVAILABLE (the 0.1 s deadlines outlast 20 ms).
# Throughout, a capture on the machine's own interfaces sees no packet of the domain: nothing
# leaves the namespaces. Every namespace and process the test made is removed at the end.
# Needs root (ip netns) and nft; skips (77) without them, except in CI.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
source "$(dirname "${BASH_SOURCE[0]}")/scenario_common.sh"
lg_require_executables "$LG_BIN/plant" "$LG_BIN/road_map" "$LG_BIN/risk_estimator" \
  "$LG_BIN/warning_arbiter" "$LG_BIN/recorder" "$LG_BIN/health_monitor" "$LG_BIN/trace_merge"
if ! command -v nft > /dev/null; then
  echo "nft (nftables) not installed: the link cannot be impaired here"
  lg_cleanup_logs
  [ "${CI:-}" = true ] && exit 1   # install_deps.sh installs it for CI
  exit 77
fi

source "$(dirname "${BASH_SOURCE[0]}")/netns_hosts.sh"
start_host_capture

# impair loss PERCENT | partition | clear: each end of the vehicle-map link drops what arrives
# on it (at random, or all). On arrival, not on departure: a packet dropped on its way out fails
# the sender's sendto with EPERM, which no real link does.
impair() {
  local rule ns link
  for ns in "$veh" "$map"; do in_ns "$ns" nft delete table inet lg_impair 2> /dev/null || true; done
  case "$1" in
    clear) return 0 ;;
    loss) rule="numgen random mod 1000 < $(awk -v p="$2" 'BEGIN { printf "%d", p * 10 }') drop" ;;
    partition) rule="drop" ;;
  esac
  for ns in "$veh" "$map"; do
    link=$veh_link
    [ "$ns" = "$map" ] && link=$map_link
    in_ns "$ns" nft -f - << RULES
table inet lg_impair {
  chain arrival { type filter hook input priority 0; iifname "$link" $rule; }
}
RULES
  done
}
# delay_link MS JITTER_MS: a delayed link from the vehicle host to the map host, each way, for
# the profile prefix it sets in DELAY_PREFIX: netem on the veth where the kernel has it (prefix lan), else
# tap_wire's TAP pair moved into the two namespaces (prefix lan_tap, multicast routed over it);
# returns 1, with why in $LG_LOG_DIR/delay.err, when neither can be had.
delay_link() {
  local ms="$1" jitter="$2" netem=(delay "${1}ms")
  [ "$jitter" != 0 ] && netem+=("${jitter}ms")
  if in_ns "$veh" tc qdisc replace dev "$veh_link" root netem "${netem[@]}" 2> "$LG_LOG_DIR/delay.err" &&
    in_ns "$map" tc qdisc replace dev "$map_link" root netem "${netem[@]}" 2>> "$LG_LOG_DIR/delay.err"; then
    DELAY_PREFIX=lan
    return 0
  fi
  if [ ! -x "$LG_BIN/tap_wire" ]; then
    echo "no netem ($(head -n 1 "$LG_LOG_DIR/delay.err")) and tap_wire not built" > "$LG_LOG_DIR/delay.err"
    return 1
  fi
  lg_start tap_wire "$LG_BIN/tap_wire" --tap "lg2h_tv$$" --tap "lg2h_tm$$" --delay-ms "$ms" \
    --jitter-ms "$jitter" > /dev/null
  wait_for_line "tap_wire: ready" "$LG_LOG_DIR/tap_wire.log" 5 || {
    echo "tap_wire did not start: $(tail -n 1 "$LG_LOG_DIR/tap_wire.log")" > "$LG_LOG_DIR/delay.err"
    return 1
  }
  ip link set "lg2h_tv$$" netns "$veh"
  ip link set "lg2h_tm$$" netns "$map"
  in_ns "$veh" ip addr add "$veh_tap_addr/24" dev "lg2h_tv$$"
  in_ns "$map" ip addr add "$map_tap_addr/24" dev "lg2h_tm$$"
  in_ns "$veh" ip link set "lg2h_tv$$" up
  in_ns "$map" ip link set "lg2h_tm$$" up
  in_ns "$veh" ip route replace 224.0.0.0/4 dev "lg2h_tv$$"
  in_ns "$map" ip route replace 224.0.0.0/4 dev "lg2h_tm$$"
  DELAY_PREFIX=lan_tap
}
undelay_link() {
  in_ns "$veh" tc qdisc del dev "$veh_link" root 2> /dev/null || true
  in_ns "$map" tc qdisc del dev "$map_link" root 2> /dev/null || true
  if lg_running tap_wire; then
    lg_stop tap_wire || true
    in_ns "$veh" ip route replace 224.0.0.0/4 dev "$veh_link"
    in_ns "$map" ip route replace 224.0.0.0/4 dev "$map_link"
  fi
}
now_ns() { date +%s%N; }
# states_lost: the states the plant published that the recorder (on the other host) never got.
states_lost() {
  local published
  published=$(sed -n 's/.*vehicle 1: \([0-9]*\) states.*/\1/p' "$RUN_OUT/logs/plant.log")
  echo "$(( ${published:-0} - $(wc -l < "$RUN_OUT/recorded/vehicle_state.csv") + 1 )) of ${published:-?} states lost on the link"
}
# unavailable_rows FROM_NS TO_NS: UNAVAILABLE decisions for vehicle 1 published in [FROM, TO).
unavailable_rows() {
  warning_rows "$1" "$2" == | wc -l
}
# first_ns FROM_NS ==|!=: when vehicle 1's first warning at or after FROM was (==) or was not
# (!=) UNAVAILABLE; empty when none.
first_ns() { warning_rows "$1" 9223372036854775807 "$2" | head -n 1; }
# first_decision_ns: when the arbiter first published a decision other than UNAVAILABLE.
first_decision_ns() { first_ns 0 "!="; }
# warning_rows FROM_NS TO_NS ==|!=: the publication times of vehicle 1's recorded warnings in
# [FROM, TO) that are (==) or are not (!=) UNAVAILABLE, in order.
warning_rows() {
  local warnings="$RUN_OUT/recorded/warning.csv"
  awk -F, -v from="$1" -v to="$2" -v op="$3" -v level="$(csv_column "$warnings" level)" \
    -v at="$(csv_column "$warnings" publish_realtime_ns)" '
    NR > 1 && $1 == 1 && $at + 0 >= from + 0 && $at + 0 < to + 0 &&
      (($level == "WARNING_UNAVAILABLE") == (op == "==")) { print $at }' "$warnings"
}
# last_state_ns: the publication of the ride's last state (the arbiter rightly declares
# UNAVAILABLE once the states stop, before it is stopped itself).
last_state_ns() {
  local states="$RUN_OUT/recorded/vehicle_state.csv"
  tail -n 1 "$states" | cut -d, -f"$(csv_column "$states" publish_realtime_ns)"
}

# ---- 1. lockstep through 5 % loss equals the batch ---------------------------------------------
bend="$LG_REPO/config/scenarios/too_fast_bend.yaml"
batch_columns "$bend"
impair loss 5
started=$(now_ns)
host_run lockstep_loss5 "$bend" lockstep lan --no-plots
impair clear
echo "    lockstep through 5 % loss: $(( ($(now_ns) - started) / 1000000 )) ms"
select_columns "$RUN_OUT/trace.csv" "$RISK_WARNING_COLUMNS" > "$WORK/lockstep_loss5.cols"
lg_check "lockstep, 5 % loss: risk and warning columns byte-identical to the batch ($(($(wc -l < "$WORK/lockstep_loss5.cols") - 1)) rows)" \
  cmp "$WORK/batch.cols" "$WORK/lockstep_loss5.cols"

# ---- 2. realtime through random loss --------------------------------------------------------
ride="$bend"
for loss in 1 5; do
  impair loss "$loss"
  host_run "realtime_loss$loss" "$ride" realtime lan --no-plots
  impair clear
  echo "    realtime, $loss % loss: $(states_lost); of those received, $(grep -m1 '^missing:' "$RUN_OUT/summary.txt")"
  # From the first state assessed on (matching at the start, slowed by the loss, is not what
  # is measured here): the recorded states no assessment answers. An assessment needs the state
  # at both road_map and risk_estimator, each losing it with probability p independently of the
  # recorder: 1 - (1 - p)^2 expected, bounded at 5 binomial sigmas.
  read -r unanswered assessed_from < <(awk -F, -v seq_s="$(csv_column "$RUN_OUT/recorded/vehicle_state.csv" source_seq)" \
    -v seq_r="$(csv_column "$RUN_OUT/recorded/risk.csv" source_seq)" '
    FNR == 1 { next }
    NR == FNR { if ($1 == 1) { answered[$seq_r] = 1; if (first == "" || $seq_r + 0 < first) first = $seq_r + 0 }; next }
    $1 == 1 && first != "" && $seq_s + 0 >= first { n++; if (!($seq_s in answered)) missing++ }
    END { print missing + 0, n + 0 }' "$RUN_OUT/recorded/risk.csv" "$RUN_OUT/recorded/vehicle_state.csv")
  read -r pct bound < <(awk -v m="$unanswered" -v n="$assessed_from" -v p="$loss" 'BEGIN {
    p /= 100; e = 1 - (1 - p) ^ 2; if (n < 1) n = 1
    share = 100 * m / n; bound = 100 * (e + 5 * sqrt(e * (1 - e) / n))
    printf "%.2f %.2f\n", share, bound }')
  lg_check "realtime, $loss % loss: at most $bound % of the $assessed_from states from the first assessed on without an assessment ($pct %)" \
    awk -v p="${pct:-100}" -v bound="${bound:-0}" -v n="$assessed_from" 'BEGIN { exit !(n > 1000 && p + 0 <= bound + 0) }'
  first=$(first_decision_ns)
  n=$(unavailable_rows "${first:-0}" "$(last_state_ns)")
  lg_check "realtime, $loss % loss: no UNAVAILABLE from the first decision to the last state (got $n)" \
    test "$n" -eq 0
done

# ---- 3. realtime through a 2 s partition ----------------------------------------------------
host_run_start realtime_partition "$ride" realtime lan --no-plots
states_csv="$RUN_OUT/recorded/vehicle_state.csv"
for _ in $(seq 600); do   # the ride has begun: the recorder has states (it flushes every 100 ms)
  [ -f "$states_csv" ] && [ "$(wc -l < "$states_csv")" -gt 10 ] && break
  sleep 0.05
done
sleep 3
cut_ns=$(now_ns)
impair partition
sleep 2
impair clear
back_ns=$(now_ns)
host_run_finish realtime_partition
entered=$(first_ns "$cut_ns" ==)
left=$(first_ns "$back_ns" "!=")
enter_text=never leave_text=never
[ -n "$entered" ] && enter_ms=$(( (entered - cut_ns) / 1000000 )) && enter_text="$enter_ms ms after the cut"
[ -n "$left" ] && leave_ms=$(( (left - back_ns) / 1000000 )) && leave_text="$leave_ms ms after the link came back"
echo "    realtime, 2 s partition: UNAVAILABLE $enter_text, left $leave_text; $(states_lost); of those received, $(grep -m1 '^missing:' "$RUN_OUT/summary.txt")"
lg_check "partition: UNAVAILABLE within 500 ms of the cut ($enter_text)" \
  test -n "$entered" -a "${enter_ms:-1000000}" -le 500
lg_check "partition: UNAVAILABLE left within 1000 ms of the link's return ($leave_text)" \
  test -n "$left" -a "${leave_ms:-1000000}" -le 1000
first=$(first_decision_ns)
before=$(unavailable_rows "${first:-0}" "$cut_ns")
after=$(unavailable_rows "${left:-0}" "$(last_state_ns)")
lg_check "partition: no UNAVAILABLE between the first decision and the cut (got $before)" test "$before" -eq 0
lg_check "partition: no UNAVAILABLE from its end to the last state (got $after)" test "$after" -eq 0

# ---- 4. realtime through delay ----------------------------------------------------------------
for spec in "5 0" "20 5"; do
  read -r ms jitter <<< "$spec"
  name="realtime_delay_${ms}ms_jitter_${jitter}ms"
  if ! delay_link "$ms" "$jitter"; then
    undelay_link
    echo "    delay $ms ms (jitter $jitter ms): not measured: $(cat "$LG_LOG_DIR/delay.err")"
    [ "${CI:-}" = true ] && lg_fail "delay $ms ms: a delayed link (install_deps.sh installs what tap_wire needs)"
    continue
  fi
  prefix=$DELAY_PREFIX
  host_run "$name" "$ride" realtime "$prefix" --no-plots --arbiter-latency-log "$WORK/$name.csv"
  undelay_link
  read -r p50_us p99_us < <(awk -F, 'NR > 1 && !seen[$1 "," $2]++ { print $3 }' "$WORK/$name.csv" |
    sort -n | awk '{ v[NR] = $1 } END { if (NR > 0) { p99 = int(NR * 0.99) + 1; if (p99 > NR) p99 = NR
      printf "%.0f %.0f", v[int(NR * 0.5) + 1] / 1e3, v[p99] / 1e3 } }')
  echo "    realtime, $ms ms (jitter $jitter ms) each way over $prefix: decision latency p50 ${p50_us:-?} us, p99 ${p99_us:-?} us; $(states_lost); of those received, $(grep -m1 '^missing:' "$RUN_OUT/summary.txt")"
  lg_check "delay $ms ms: the plant joined on the delayed link's profile" \
    grep -q "profile '${prefix}_vehicle_host'" "$RUN_OUT/logs/plant.log"
  lg_check "delay $ms ms: the median decision latency is at least the one-way delay less the jitter (${p50_us:-?} us >= $(( (ms - jitter) * 1000 )) us)" \
    test "${p50_us:-0}" -ge $(( (ms - jitter) * 1000 ))
  n=$(unavailable_rows "$(first_decision_ns)" "$(last_state_ns)")
  lg_check "delay $ms ms: no UNAVAILABLE from the first decision to the last state (got $n)" test "$n" -eq 0
done

sleep 0.3
lg_stop capture_host || true
host_count=$(host_capture_packets)
lg_check "nothing on the machine's own interfaces (saw $host_count packets)" test "$host_count" -eq 0
lg_stop_all || true
remove_namespaces
left_ns=$(ip netns list | grep -c "lg2h_.*_$$" || true)
lg_check "every namespace the test made is gone ($left_ns left)" test "$left_ns" -eq 0
lg_finish
