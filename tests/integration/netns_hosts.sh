# shellcheck shell=bash disable=SC2034  # (veh, map, ..., used by the scripts sourcing this)
# netns_hosts.sh: sourced by the tests that split the pipeline over hosts made of network
# namespaces (two_hosts.sh, impaired_network.sh), after common.sh. It makes three hosts joined by
# veth pairs with addresses of their own: the vehicle host (10.231.0.1), the map host (10.231.0.2,
# and 10.231.1.2 towards the third) and a Discovery Server host (10.231.1.3); the map host
# routes between its two links. It writes $profiles: the shipped profiles plus, per host, a lan
# participant (UDP whitelisted to the host's veth address, multicast discovery on the veth) and a
# Discovery Server client, named lan_<host> and client_<host>, and lan_tap_<host> for a second
# link at $veh_tap_addr and $map_tap_addr that a test may add. The namespaces go when the test
# exits (remove_namespaces). Needs root; exits 77 where namespaces cannot be made, except in CI.
# Sets: veh map ds (namespace names), veh_link map_link (the vehicle-map veth ends), the
# addresses, ds_port, profiles; in_ns NS COMMAND... runs a command in a namespace.
veh="lg2h_veh_$$" map="lg2h_map_$$" ds="lg2h_ds_$$" veh_link="lg2h_v$$" map_link="lg2h_m$$"
veh_addr=10.231.0.1 map_addr=10.231.0.2 map_ds_addr=10.231.1.2 ds_addr=10.231.1.3 ds_port=11811
# A second vehicle-map link, when a test adds one (impaired_network.sh: tap_wire's TAP pair).
veh_tap_addr=10.231.2.1 map_tap_addr=10.231.2.2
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
ip link add "$veh_link" netns "$veh" type veth peer name "$map_link" netns "$map"
ip link add lg2h_s$$ netns "$map" type veth peer name lg2h_d$$ netns "$ds"
for ns in "$veh" "$map" "$ds"; do in_ns "$ns" ip link set lo up; done
in_ns "$veh" ip addr add "$veh_addr/24" dev "$veh_link"
in_ns "$map" ip addr add "$map_addr/24" dev "$map_link"
in_ns "$map" ip addr add "$map_ds_addr/24" dev "lg2h_s$$"
in_ns "$ds" ip addr add "$ds_addr/24" dev "lg2h_d$$"
in_ns "$veh" ip link set "$veh_link" up
in_ns "$map" ip link set "$map_link" up
in_ns "$map" ip link set "lg2h_s$$" up
in_ns "$ds" ip link set "lg2h_d$$" up
in_ns "$veh" ip route add 10.231.1.0/24 via "$map_addr"
in_ns "$ds" ip route add 10.231.0.0/24 via "$map_ds_addr"
in_ns "$map" sysctl -qw net.ipv4.ip_forward=1
in_ns "$veh" ip route add 224.0.0.0/4 dev "$veh_link"
in_ns "$map" ip route add 224.0.0.0/4 dev "$map_link"

# The profiles: the shipped file plus, per host, a lan participant (UDP whitelisted to the
# host's veth address, multicast discovery) and a Discovery Server client (unicast to the
# server), each named after its host.
profiles="$LG_LOG_DIR/hosts_profiles.xml"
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
  transport udp_map_host "$map_addr"
  transport udp_map_host_ds "$map_ds_addr"
  transport udp_tap_vehicle_host "$veh_tap_addr"
  transport udp_tap_map_host "$map_tap_addr"
} > "$LG_LOG_DIR/transports.xml"
{
  participant lan_vehicle_host udp_vehicle_host "$veh_addr" lan
  participant lan_map_host udp_map_host "$map_addr" lan
  participant client_vehicle_host udp_vehicle_host "$veh_addr" client
  participant client_map_host udp_map_host_ds "$map_ds_addr" client
  participant lan_tap_vehicle_host udp_tap_vehicle_host "$veh_tap_addr" lan
  participant lan_tap_map_host udp_tap_map_host "$map_tap_addr" lan
} > "$LG_LOG_DIR/participants.xml"
awk -v transports="$LG_LOG_DIR/transports.xml" -v participants="$LG_LOG_DIR/participants.xml" '
  /<\/profiles>/ { while ((getline line < participants) > 0) print line }
  { print }
  /<transport_descriptors>/ { while ((getline line < transports) > 0) print line }' \
  "$LG_REPO/config/dds/leanguard_profiles.xml" > "$profiles"


# host_run_start NAME SCENARIO MODE PREFIX [run_scenario.sh flags]: scenario_common.sh's
# run_scenario_start inside the map host's namespace, the plant on the vehicle host (through
# LEANGUARD_PLANT_LAUNCHER), each host's processes on the profile PREFIX_<host>;
# host_run_finish NAME is run_scenario_finish; host_run does both.
host_run_start() {
  local name="$1" scenario="$2" mode="$3" prefix="$4"
  shift 4
  FASTRTPS_DEFAULT_PROFILES_FILE="$profiles" LEANGUARD_DDS_PROFILE="${prefix}_map_host" \
    LEANGUARD_PLANT_LAUNCHER="ip netns exec $veh env LEANGUARD_DDS_PROFILE=${prefix}_vehicle_host" \
    RUN_PREFIX="ip netns exec $map" run_scenario_start "$name" "$scenario" "$mode" "$@"
}
host_run_finish() { run_scenario_finish "$1"; }
host_run() { host_run_start "$@"; host_run_finish "$1"; }

# Nothing of the test's domain, nor of the server's port, on the machine's own interfaces:
# start_host_capture before the runs, host_capture_packets after them (the capture stopped).
start_host_capture() {
  local first_port=$((7400 + 250 * LEANGUARD_DOMAIN))
  lg_start capture_host tcpdump -i any -n -U -w "$LG_LOG_DIR/host.pcap" \
    "udp and (portrange $first_port-$((first_port + 249)) or port $ds_port)"
  for _ in $(seq 100); do grep -q "listening on" "$LG_LOG_DIR/capture_host.log" && break; sleep 0.05; done
}
host_capture_packets() { tcpdump -r "$LG_LOG_DIR/host.pcap" -n 2> /dev/null | wc -l; }
