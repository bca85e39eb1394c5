#!/usr/bin/env bash
# two_hosts: the pipeline split over two hosts, each a network namespace this test creates, joined
# by a veth pair with addresses of their own (10.231.0.1 the vehicle, 10.231.0.2 the map host).
# The plant runs on the vehicle host; road_map, risk_estimator, warning_arbiter, the recorder and
# the health monitor on the map host (launch_scripts/run_scenario.sh inside the map host's
# namespace, the plant through LEANGUARD_PLANT_LAUNCHER). Twice, in lockstep:
#   1. lan: a copy of the shipped `lan` profile limited to the host's veth (UDP whitelisted to its
#      address, SPDP multicast on the veth, no shared memory);
#   2. a Fast DDS Discovery Server (fast-discovery-server) on a third host (10.231.1.3, a second
#      veth pair to the map host, which routes between the two), every participant its client.
# Each run: run_scenario.sh exit 0, its risk and warning columns byte-identical to the batch
# runner's (as scenario_determinism), the traffic seen on the veth (the positive control), and
# no Fast DDS shared-memory file of the domain (so the samples crossed the veth). Then the lan
# setup in realtime, with the missing decisions and the decision latency reported. Throughout, a
# capture on the machine's own interfaces sees no packet on the domain's ports or the server's:
# nothing leaves the namespaces. Every namespace and process the test made is removed at the end.
# Needs root (ip netns); skips (77) where namespaces cannot be made, except in CI.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
source "$(dirname "${BASH_SOURCE[0]}")/scenario_common.sh"
lg_require_executables "$LG_BIN/plant" "$LG_BIN/road_map" "$LG_BIN/risk_estimator" \
  "$LG_BIN/warning_arbiter" "$LG_BIN/recorder" "$LG_BIN/health_monitor" "$LG_BIN/trace_merge"

source "$(dirname "${BASH_SOURCE[0]}")/netns_hosts.sh"

start_host_capture
first_port=$((7400 + 250 * LEANGUARD_DOMAIN))
last_port=$((first_port + 249))
lg_start capture_veth ip netns exec "$map" tcpdump -i "$map_link" -n -U -w "$LG_LOG_DIR/veth.pcap" \
  "udp and portrange $first_port-$last_port"
lg_start capture_ds ip netns exec "$ds" tcpdump -i "lg2h_d$$" -n -U -w "$LG_LOG_DIR/ds.pcap" "udp and port $ds_port"
for capture in capture_veth capture_ds; do
  for _ in $(seq 100); do grep -q "listening on" "$LG_LOG_DIR/$capture.log" && break; sleep 0.05; done
done

scenario="$LG_REPO/config/scenarios/too_fast_bend.yaml"
batch_columns "$scenario"

# two_host_run NAME PROFILE_PREFIX: the scenario with the nodes on the map host, the plant on the
# vehicle host, both on PROFILE_PREFIX_<host>; compared with the batch.
two_host_run() {
  local name="$1" prefix="$2" shm_before left
  shm_before="$(lg_shm_files "$LEANGUARD_DOMAIN")"
  host_run "$name" "$scenario" lockstep "$prefix" --no-plots
  select_columns "$RUN_OUT/trace.csv" "$RISK_WARNING_COLUMNS" > "$WORK/$name.cols"
  lg_check "$name: risk and warning columns byte-identical to the batch run ($(($(wc -l < "$WORK/$name.cols") - 1)) rows)" \
    cmp "$WORK/batch.cols" "$WORK/$name.cols"
  lg_check "$name: the plant joined on the vehicle host's profile" \
    grep -q "profile '${prefix}_vehicle_host'" "$RUN_OUT/logs/plant.log"
  lg_check "$name: road_map joined on the map host's profile" \
    grep -q "profile '${prefix}_map_host'" "$RUN_OUT/logs/road_map.log"
  left="$(comm -13 <(echo "$shm_before" | sort) <(lg_shm_files "$LEANGUARD_DOMAIN" | sort) | grep -c . || true)"
  lg_check "$name: no shared-memory file of the domain (got $left): every sample crossed a link" \
    test "$left" -eq 0
}

two_host_run lan lan

# Realtime over the same link, reported: the share of states that got no decision, and the
# decision latency from the plant's publication on the other host (one machine, one clock).
host_run lan_realtime "$scenario" realtime lan --no-plots \
  --arbiter-latency-log "$WORK/lan_realtime_latency.csv"
missing_line=$(grep -m1 '^missing:' "$RUN_OUT/summary.txt" || true)
latency=$(awk -F, 'NR > 1 && !seen[$1 "," $2]++ { print $3 }' "$WORK/lan_realtime_latency.csv" |
  sort -n | awk '{ v[NR] = $1 } END {
    if (NR == 0) { print "none"; exit }
    p99 = int(NR * 0.99) + 1; if (p99 > NR) p99 = NR
    printf "%d decisions, p50 %.0f us, p99 %.0f us, max %.0f us", NR, v[int(NR * 0.5) + 1] / 1e3,
      v[p99] / 1e3, v[NR] / 1e3 }')
echo "    lan, realtime: $missing_line; latency: $latency"
warning_missing_pct=$(sed -n 's/.*warning [0-9]* (\([0-9.]*\) %).*/\1/p' <<< "$missing_line")
lg_check "lan realtime: at most 5 % of the states without a decision (${warning_missing_pct:-?} %)" \
  awk -v p="${warning_missing_pct:-100}" 'BEGIN { exit !(p <= 5) }'
lg_start discovery_server ip netns exec "$ds" fast-discovery-server -i 0 -l "$ds_addr" -p "$ds_port"
two_host_run discovery_server client
ds_rc=0
lg_stop discovery_server || ds_rc=$?
lg_check "discovery server stopped by SIGTERM (rc $ds_rc)" test "$ds_rc" -eq 0 -o "$ds_rc" -eq 143

sleep 0.3
for capture in capture_host capture_veth capture_ds; do lg_stop "$capture" || true; done
packets() { tcpdump -r "$LG_LOG_DIR/$1.pcap" -n 2> /dev/null | wc -l; }
host_count=$(host_capture_packets) veth_count=$(packets veth) ds_count=$(packets ds)
lg_check "nothing on the machine's own interfaces (saw $host_count packets)" test "$host_count" -eq 0
[ "$host_count" -eq 0 ] || tcpdump -r "$LG_LOG_DIR/host.pcap" -n 2> /dev/null | head -10 >&2
lg_check "control: the runs' traffic seen on the veth (saw $veth_count packets)" test "$veth_count" -gt 0
lg_check "control: Discovery Server traffic seen on its link (saw $ds_count packets)" test "$ds_count" -gt 0
lg_stop_all || true
remove_namespaces
left_ns=$(ip netns list | grep -c "lg2h_.*_$$" || true)
lg_check "every namespace the test made is gone ($left_ns left)" test "$left_ns" -eq 0
lg_finish
