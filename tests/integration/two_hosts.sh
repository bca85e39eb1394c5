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

veh="lg2h_veh_$$" map="lg2h_map_$$" ds="lg2h_ds_$$"
veh_addr=10.231.0.1 map_addr=10.231.0.2 map_ds_addr=10.231.1.2 ds_addr=10.231.1.3 ds_port=11811
remove_namespaces() {
  local ns
  for ns in "$veh" "$map" "$ds"; do ip netns del "$ns" 2> /dev/null || true; done
}
if ! ip netns add "$veh" 2> "$LG_LOG_DIR/netns.err"; then
  echo "network namespaces cannot be made here: $(cat "$LG_LOG_DIR/netns.err")"
  [ "${CI:-}" = true ] && exit 1   # CI runs as root: a skip there would hide a gap
  exit 77
fi
trap 'lg_stop_all > /dev/null 2>&1 || true; remove_namespaces' EXIT   # processes.sh's trap, then ours
ip netns add "$map"
ip netns add "$ds"
in_ns() { local ns="$1"; shift; ip netns exec "$ns" "$@"; }
# Hosts and links: vehicle <-> map (veth pair), map <-> discovery server (a second pair); the map
# host forwards between its two links; multicast goes out on each host's veth.
ip link add lg2h_v$$ netns "$veh" type veth peer name lg2h_m$$ netns "$map"
ip link add lg2h_s$$ netns "$map" type veth peer name lg2h_d$$ netns "$ds"
for ns in "$veh" "$map" "$ds"; do in_ns "$ns" ip link set lo up; done
in_ns "$veh" ip addr add "$veh_addr/24" dev "lg2h_v$$"
in_ns "$map" ip addr add "$map_addr/24" dev "lg2h_m$$"
in_ns "$map" ip addr add "$map_ds_addr/24" dev "lg2h_s$$"
in_ns "$ds" ip addr add "$ds_addr/24" dev "lg2h_d$$"
in_ns "$veh" ip link set "lg2h_v$$" up
in_ns "$map" ip link set "lg2h_m$$" up
in_ns "$map" ip link set "lg2h_s$$" up
in_ns "$ds" ip link set "lg2h_d$$" up
in_ns "$veh" ip route add 10.231.1.0/24 via "$map_addr"
in_ns "$ds" ip route add 10.231.0.0/24 via "$map_ds_addr"
in_ns "$map" sysctl -qw net.ipv4.ip_forward=1
in_ns "$veh" ip route add 224.0.0.0/4 dev "lg2h_v$$"
in_ns "$map" ip route add 224.0.0.0/4 dev "lg2h_m$$"

# The profiles: the shipped file plus, per host, a lan participant (UDP whitelisted to the
# host's veth address, multicast discovery) and a Discovery Server client (unicast to the
# server), each named after its host.
profiles="$LG_LOG_DIR/two_hosts_profiles.xml"
transport() {  # transport ID ADDRESS...
  local id="$1" address
  shift
  printf '      <transport_descriptor>\n        <transport_id>%s</transport_id>\n        <type>UDPv4</type>\n        <interfaceWhiteList>\n' "$id"
  for address in "$@"; do printf '          <address>%s</address>\n' "$address"; done
  printf '        </interfaceWhiteList>\n      </transport_descriptor>\n'
}
discovery_times='<leaseDuration><sec>3</sec></leaseDuration><leaseAnnouncement><sec>0</sec><nanosec>500000000</nanosec></leaseAnnouncement>'
participant() {  # participant NAME TRANSPORT ADDRESS lan|client
  local discovery metatraffic="<metatrafficUnicastLocatorList><locator><udpv4><address>$3</address></udpv4></locator></metatrafficUnicastLocatorList>"
  if [ "$4" = lan ]; then
    discovery="<discovery_config>$discovery_times</discovery_config>$metatraffic<metatrafficMulticastLocatorList><locator><udpv4><address>239.255.0.1</address></udpv4></locator></metatrafficMulticastLocatorList>"
  else
    discovery="<discovery_config><discoveryProtocol>CLIENT</discoveryProtocol><discoveryServersList><RemoteServer prefix=\"44.53.00.5f.45.50.52.4f.53.49.4d.41\"><metatrafficUnicastLocatorList><locator><udpv4><address>$ds_addr</address><port>$ds_port</port></udpv4></locator></metatrafficUnicastLocatorList></RemoteServer></discoveryServersList>$discovery_times</discovery_config>$metatraffic"
  fi
  printf '    <participant profile_name="%s"><rtps><name>leanguard</name><userTransports><transport_id>%s</transport_id></userTransports><useBuiltinTransports>false</useBuiltinTransports><builtin>%s</builtin></rtps></participant>\n' \
    "$1" "$2" "$discovery"
}
{
  transport udp_vehicle_host "$veh_addr"
  transport udp_map_host "$map_addr" "$map_ds_addr"
} > "$LG_LOG_DIR/transports.xml"
{
  participant lan_vehicle_host udp_vehicle_host "$veh_addr" lan
  participant lan_map_host udp_map_host "$map_addr" lan
  participant client_vehicle_host udp_vehicle_host "$veh_addr" client
  participant client_map_host udp_map_host "$map_addr" client
} > "$LG_LOG_DIR/participants.xml"
awk -v transports="$LG_LOG_DIR/transports.xml" -v participants="$LG_LOG_DIR/participants.xml" '
  /<\/profiles>/ { while ((getline line < participants) > 0) print line }
  { print }
  /<transport_descriptors>/ { while ((getline line < transports) > 0) print line }' \
  "$LG_REPO/config/dds/leanguard_profiles.xml" > "$profiles"

# Nothing of the test's domain, nor of the server's port, on the machine's own interfaces.
first_port=$((7400 + 250 * LEANGUARD_DOMAIN))
last_port=$((first_port + 249))
lg_start capture_host tcpdump -i any -n -U -w "$LG_LOG_DIR/host.pcap" \
  "udp and (portrange $first_port-$last_port or port $ds_port)"
lg_start capture_veth ip netns exec "$map" tcpdump -i "lg2h_m$$" -n -U -w "$LG_LOG_DIR/veth.pcap" \
  "udp and portrange $first_port-$last_port"
lg_start capture_ds ip netns exec "$ds" tcpdump -i "lg2h_d$$" -n -U -w "$LG_LOG_DIR/ds.pcap" "udp and port $ds_port"
for capture in capture_host capture_veth capture_ds; do
  for _ in $(seq 100); do grep -q "listening on" "$LG_LOG_DIR/$capture.log" && break; sleep 0.05; done
done

scenario="$LG_REPO/config/scenarios/too_fast_bend.yaml"
columns=$("$TRACE_MERGE" --print-risk-warning-columns)
batch_rc=0
"$LG_REPO/launch_scripts/run_batch.sh" "$scenario" --out "$WORK/batch" > "$LG_LOG_DIR/batch.log" 2>&1 ||
  batch_rc=$?
lg_check "batch runner exit 0 (got $batch_rc)" test "$batch_rc" -eq 0
select_columns "$WORK/batch/trace.csv" "$columns" > "$WORK/batch.cols"

# two_host_run NAME PROFILE_PREFIX: the scenario with the nodes on the map host, the plant on the
# vehicle host, both on PROFILE_PREFIX_<host>; compared with the batch.
two_host_run() {
  local name="$1" prefix="$2" shm_before left
  shm_before="$(lg_shm_files "$LEANGUARD_DOMAIN")"
  FASTRTPS_DEFAULT_PROFILES_FILE="$profiles" LEANGUARD_DDS_PROFILE="${prefix}_map_host" \
    LEANGUARD_PLANT_LAUNCHER="ip netns exec $veh env LEANGUARD_DDS_PROFILE=${prefix}_vehicle_host" \
    run_scenario "$name" "$scenario" lockstep --no-plots
  select_columns "$RUN_OUT/trace.csv" "$columns" > "$WORK/$name.cols"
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
run_scenario() {  # as scenario_common.sh's, run inside the map host's namespace
  local name="$1" scenario="$2" mode="$3"
  shift 3
  RUN_OUT="$WORK/$name"
  RUN_RC=0
  LG_LOG_DIR="" in_ns "$map" "$RUN_SCENARIO" "$scenario" --mode "$mode" --out "$RUN_OUT" "$@" \
    > "$LG_LOG_DIR/$name.log" 2>&1 || RUN_RC=$?
  sed 's/^/    /' "$LG_LOG_DIR/$name.log"
  lg_check "$name: run_scenario.sh exit 0 (got $RUN_RC)" test "$RUN_RC" -eq 0
  check_no_process_left "$name"
}

two_host_run lan lan

# Realtime over the same link, reported: the share of states that got no decision, and the
# decision latency from the plant's publication on the other host (one machine, one clock).
FASTRTPS_DEFAULT_PROFILES_FILE="$profiles" LEANGUARD_DDS_PROFILE=lan_map_host \
  LEANGUARD_PLANT_LAUNCHER="ip netns exec $veh env LEANGUARD_DDS_PROFILE=lan_vehicle_host" \
  run_scenario lan_realtime "$scenario" realtime --no-plots \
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
host_count=$(packets host) veth_count=$(packets veth) ds_count=$(packets ds)
lg_check "nothing on the machine's own interfaces (saw $host_count packets)" test "$host_count" -eq 0
[ "$host_count" -eq 0 ] || tcpdump -r "$LG_LOG_DIR/host.pcap" -n 2> /dev/null | head -10 >&2
lg_check "control: the runs' traffic seen on the veth (saw $veth_count packets)" test "$veth_count" -gt 0
lg_check "control: Discovery Server traffic seen on its link (saw $ds_count packets)" test "$ds_count" -gt 0
lg_stop_all || true
remove_namespaces
left_ns=$(ip netns list | grep -c "lg2h_.*_$$" || true)
lg_check "every namespace the test made is gone ($left_ns left)" test "$left_ns" -eq 0
lg_finish
