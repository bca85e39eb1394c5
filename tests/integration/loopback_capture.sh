#!/usr/bin/env bash
# No packet of a LeanGuard deployment leaves 127.0.0.1. The four nodes, a health monitor and a
# data round trip on the default profile (UDP on 127.0.0.1 only) send their discovery and data
# over UDP: their packets are seen on lo (the positive control, so an empty capture means
# something) and never off loopback. A second round trip, on the localhost_shm profile (shared
# memory only) in the next domain, sends no IP packet at all: tcpdump on every interface sees
# none on that domain's DDS ports. A third, on the discovery_client profile in the domain after, finds its peers
# through a Discovery Server (fast-discovery-server, the program `fastdds discovery` runs, on the
# shipped discovery_server profile): its traffic to the server's port 11811 is seen on lo and
# never off it. Nothing anywhere goes to a multicast group.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

if ! command -v tcpdump > /dev/null || ! tcpdump -D > /dev/null 2>&1; then
  echo "tcpdump missing or not permitted here"
  [ "${CI:-}" = true ] && exit 1   # in CI it is installed and we are root: a skip would hide a gap
  exit 77
fi

# RTPS ports of domain d: 7400 + 250 d + offsets (< 250).
shm_domain=$((LEANGUARD_DOMAIN + 1))
ds_domain=$((LEANGUARD_DOMAIN + 2))
ds_port=11811
first_port=$((7400 + 250 * LEANGUARD_DOMAIN))
last_port=$((first_port + 249))
shm_first=$((7400 + 250 * shm_domain))
shm_last=$((shm_first + 249))
ds_last=$((7400 + 250 * ds_domain + 249))
off_loopback="(dst net 224.0.0.0/4 or (udp and (portrange $first_port-$ds_last or port $ds_port))) and not (src net 127.0.0.0/8 and dst net 127.0.0.0/8)"
lg_start capture_any tcpdump -i any -n -U -w "$LG_LOG_DIR/any.pcap" "$off_loopback"
lg_start capture_default tcpdump -i lo -n -U -w "$LG_LOG_DIR/default.pcap" "udp and portrange $first_port-$last_port"
# To the shm domain's ports: an ephemeral source port of another domain's participant (the
# discovery client's, talking to the server) may fall in that range.
lg_start capture_shm tcpdump -i any -n -U -w "$LG_LOG_DIR/shm.pcap" "dst portrange $shm_first-$shm_last"
lg_start capture_ds tcpdump -i lo -n -U -w "$LG_LOG_DIR/ds.pcap" "udp and port $ds_port"
for capture in capture_any capture_default capture_shm capture_ds; do
  for _ in $(seq 100); do grep -q "listening on" "$LG_LOG_DIR/$capture.log" && break; sleep 0.05; done
done

expect=""
for node in plant road_map risk_estimator warning_arbiter; do
  lg_start "$node" "$LG_BIN/$node" --log-level warn
  expect="$expect${expect:+,}$node@$LG_LAST_PID"
done
lg_start monitor "$LG_BIN/health_monitor" --expect "$expect" --timeout 20 --log-level warn
lg_check "nodes up" lg_wait monitor 30
# round_trip LABEL READERS [FLAGS...]: 2 x 500 VehicleStates from a sender to a receiver
# process; the sender starts once READERS readers matched.
round_trip() {
  local label="$1" readers="$2"
  shift 2
  lg_start "receiver$label" "$LG_BIN/state_receiver" "$@" --mode lockstep --vehicles 2 --count 500 --timeout 60 --log-level warn
  lg_start "sender$label" "$LG_BIN/state_sender" "$@" --mode lockstep --vehicles 2 --count 500 \
    --readers "$readers" --log-level warn
  lg_check "${label#_}${label:+ }round trip sent" lg_wait "sender$label" 60
  lg_check "${label#_}${label:+ }round trip received" lg_wait "receiver$label" 60
}
# In the nodes' domain, road_map's and risk_estimator's realtime readers (best effort, no
# deadline) match the lockstep writer too: the receiver is the third.
round_trip "" 3
round_trip _localhost_shm 1 --dds-profile localhost_shm --domain "$shm_domain"
lg_start discovery_server fast-discovery-server -x "discovery_server@$LG_REPO/config/dds/leanguard_profiles.xml"
round_trip _discovery_client 1 --dds-profile discovery_client --domain "$ds_domain"
# The server has no SIGTERM handler: it ends by the signal (143).
ds_rc=0
lg_stop discovery_server || ds_rc=$?
lg_check "discovery server stopped by SIGTERM (rc $ds_rc)" test "$ds_rc" -eq 0 -o "$ds_rc" -eq 143
sleep 1.5   # let a few periodic announcements go out too
for node in plant road_map risk_estimator warning_arbiter; do lg_check "$node stopped cleanly" lg_stop "$node"; done
sleep 0.3
lg_stop capture_any || true
lg_stop capture_default || true
lg_stop capture_shm || true
lg_stop capture_ds || true

packets() { tcpdump -r "$LG_LOG_DIR/$1.pcap" -n 2>/dev/null; }
# expect_none CAPTURE TEXT: the capture holds no packet; else its first ones are shown.
expect_none() {
  local count
  count=$(packets "$1" | wc -l)
  lg_check "$2 (saw $count)" test "$count" -eq 0
  [ "$count" -eq 0 ] || packets "$1" | head -20 >&2
}
expect_none any "no packet off loopback or to multicast"
expect_none shm "localhost_shm profile: no IP packet at all on its domain's ports"
lo_count=$(packets default | wc -l)
lg_check "control: default profile's traffic seen on lo (saw $lo_count packets)" test "$lo_count" -gt 0
ds_count=$(packets ds | wc -l)
lg_check "control: Discovery Server traffic seen on lo (saw $ds_count packets)" test "$ds_count" -gt 0
lg_finish
