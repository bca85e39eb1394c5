#!/usr/bin/env bash
# contract_mismatch: the versioned wire contract (docs/system.md, "The wire contract") against
# a node built from an altered IDL (tests/integration/contract.cmake: VehicleState with one
# more field, z_m, before yaw_rad, so that a reader of the real type taking its bytes would
# read its yaw as the speed).
#   1. The contract header: a comment or re-indentation of the IDL keeps every hash; the
#      alteration changes VehicleState's type name and the contract hash, and no other type's.
#   2. Real processes in lockstep: road_map, a reader of VehicleState (leanguard_echo) and of
#      RoadPosition, health_monitor --follow; then contract_sender (real IDL, vehicle 2) and
#      contract_sender_altered (vehicle 3), the same stream of speed 7.25 m/s, yaw 0.5 rad.
#      Vehicle 2's states reach the readers with those values and road_map answers them; the
#      altered node matches no reader, none of its samples is read by anyone (no vehicle 3
#      anywhere, no speed but 7.25), road_map logs its refusal once, naming its pid and both
#      contracts, and is DEGRADED with the cause until the altered node is gone.
#   3. Then contract_sender_v2 (vehicle 4), built with CONTRACT_VERSION 2 and a ComponentHealth
#      one field longer: its data topics are leanguard/v2/..., so it matches no reader either;
#      road_map refuses it by name and version, and it refuses road_map, whose health (version
#      1's, shorter than its own) it reads as far as the stable prefix.
# Arguments: the contract headers of the real IDL, the altered one and the v2 one, and
# cmake/LeanGuardContract.cmake.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
real_header="$1" altered_header="$2" v2_header="$3" contract_script="$4"
lg_require_executables "$LG_BIN/road_map" "$LG_BIN/leanguard_echo" "$LG_BIN/health_monitor" \
  "$LG_BIN/contract_sender" "$LG_BIN/contract_sender_altered" "$LG_BIN/contract_sender_v2"
WORK="$LG_LOG_DIR/work"
mkdir -p "$WORK"

# define NAME HEADER: the value of #define NAME in HEADER.
define() { sed -n "s/^#define $1 \(.*\)$/\1/p" "$2"; }
hash_hex() { define LEANGUARD_CONTRACT_HASH "$1" | sed 's/^0x\([0-9a-f]*\)ull$/\1/'; }

# 1. The contract header of copies of the IDL.
types="Common;VehicleState;RoadPosition;RoadHorizon;RiskAssessment;RiderWarning;ComponentHealth;PlantTruth;RiderCommand"
contract_of() {  # contract_of IDL_DIR OUT
  cmake -DIDL_DIR="$1" "-DTYPES=$types" -DHEALTH_TYPE=ComponentHealth -DOUTPUT="$2" \
    -P "$contract_script" > "$WORK/contract_script.log" 2>&1
}
mkdir -p "$WORK/idl_same" "$WORK/idl_token"
cp "$LG_REPO"/idl/*.idl "$WORK/idl_same/"
cp "$LG_REPO"/idl/*.idl "$WORK/idl_token/"
# The same tokens: a comment added, one removed, a line re-indented, a blank line.
sed -i -e 's|^\(@final struct VehicleState {\)|// a new comment\n\n\1   /* and a block one */|' \
  -e 's|  double x_m; *//.*|      double x_m;|' "$WORK/idl_same/VehicleState.idl"
# One token changed: RoadPosition's s_m renamed.
sed -i 's|double s_m;|double s_along_m;|' "$WORK/idl_token/RoadPosition.idl"
contract_of "$LG_REPO/idl" "$WORK/real.h"
contract_of "$WORK/idl_same" "$WORK/same.h"
contract_of "$WORK/idl_token" "$WORK/token.h"
lg_check "the contract script reproduces the build's header from idl/" \
  diff <(grep -v '^/\*' "$real_header") <(grep -v '^/\*' "$WORK/real.h")
lg_check "comments and layout keep every hash" \
  diff <(grep -v '^/\*' "$WORK/real.h") <(grep -v '^/\*' "$WORK/same.h")
lg_check "a renamed RoadPosition field changes RoadPosition's type name" \
  test "$(define LEANGUARD_TYPE_NAME_RoadPosition "$WORK/token.h")" != \
       "$(define LEANGUARD_TYPE_NAME_RoadPosition "$real_header")"
lg_check "... and not VehicleState's" \
  test "$(define LEANGUARD_TYPE_NAME_VehicleState "$WORK/token.h")" = \
       "$(define LEANGUARD_TYPE_NAME_VehicleState "$real_header")"
real_hash=$(hash_hex "$real_header")
altered_hash=$(hash_hex "$altered_header")
echo "    contract hash: real $real_hash, altered $altered_hash"
lg_check "the altered IDL has another contract hash" \
  test -n "$real_hash" -a -n "$altered_hash" -a "$real_hash" != "$altered_hash"
lg_check "... and the same version" test "$(define LEANGUARD_CONTRACT_VERSION "$real_header")" = \
  "$(define LEANGUARD_CONTRACT_VERSION "$altered_header")"
lg_check "the altered VehicleState has another type name" \
  test "$(define LEANGUARD_TYPE_NAME_VehicleState "$altered_header")" != \
       "$(define LEANGUARD_TYPE_NAME_VehicleState "$real_header")"
lg_check "the unaltered RoadPosition keeps its type name" \
  test "$(define LEANGUARD_TYPE_NAME_RoadPosition "$altered_header")" = \
       "$(define LEANGUARD_TYPE_NAME_RoadPosition "$real_header")"
v2_hash=$(hash_hex "$v2_header")
lg_check "the v2 IDL: version 2, data topics leanguard/v2/, another hash ($v2_hash)" test \
  "$(define LEANGUARD_CONTRACT_VERSION "$v2_header") $(define LEANGUARD_TOPIC_PREFIX_VehicleState "$v2_header")" = \
  '2u "leanguard/v2/"' -a -n "$v2_hash" -a "$v2_hash" != "$real_hash"
lg_check "... health keeps its topic and type name" test \
  "$(define LEANGUARD_TYPE_NAME_ComponentHealth "$v2_header")$(define LEANGUARD_TOPIC_PREFIX_ComponentHealth "$v2_header")" = \
  '"leanguard::msg::ComponentHealth""leanguard/"'
lg_check "health keeps its names in both" test \
  "$(define LEANGUARD_TYPE_NAME_ComponentHealth "$altered_header")$(define LEANGUARD_TOPIC_PREFIX_ComponentHealth "$altered_header")" = \
  '"leanguard::msg::ComponentHealth""leanguard/"'

# 2. The real processes and the two senders.
common=(--mode lockstep --log-level info)
states_csv="$WORK/states.csv"
positions_csv="$WORK/positions.csv"
lg_start road_map "$LG_BIN/road_map" "${common[@]}" --road "$LG_REPO/config/roads/mountain_pass.yaml"
road_map_pid=$LG_LAST_PID
lg_start echo_states bash -c "exec '$LG_BIN/leanguard_echo' vehicle_state ${common[*]} > '$states_csv'"
lg_start echo_positions bash -c "exec '$LG_BIN/leanguard_echo' road_position ${common[*]} > '$positions_csv'"
lg_start monitor "$LG_BIN/health_monitor" --follow "${common[@]}"
lg_await_running "road_map@$road_map_pid"
# VehicleState readers: road_map and echo_states. 40 samples, 0.1 s apart: 4 s on the bus.
sender_args=(--count 40 --interval 0.1 --readers 2 --wait 5 --speed 7.25 --yaw 0.5)
lg_start sender "$LG_BIN/contract_sender" "${common[@]}" --vehicle 2 "${sender_args[@]}"
lg_start altered "$LG_BIN/contract_sender_altered" "${common[@]}" --vehicle 3 "${sender_args[@]}"
altered_pid=$LG_LAST_PID
# While the altered node is on the bus: road_map DEGRADED, naming it.
lg_check "road_map reports DEGRADED with the contract mismatch while the altered node runs" \
  wait_for_line "^road_map +pid $road_map_pid +DEGRADED .*contract mismatch: contract_sender \(instance $altered_pid\) v1 hash $altered_hash" \
  "$LG_LOG_DIR/monitor.log" 20
rc=0; lg_wait sender 60 || rc=$?
lg_check "contract_sender ends with exit 0 ($rc)" test "$rc" -eq 0
rc=0; lg_wait altered 60 || rc=$?
lg_check "contract_sender_altered ends with exit 0 ($rc)" test "$rc" -eq 0
sed -n 's/^contract_sender: /    real: /p' "$LG_LOG_DIR/sender.log"
sed -n 's/^contract_sender: /    altered: /p' "$LG_LOG_DIR/altered.log"
lg_check "the real sender matched both readers" \
  grep -q "wrote 40 samples of vehicle 2, all acknowledged, matched 2 readers" "$LG_LOG_DIR/sender.log"
lg_check "the altered sender matched no reader" \
  grep -q "wrote 40 samples of vehicle 3, .*matched 0 readers" "$LG_LOG_DIR/altered.log"
# Once it is gone, road_map is RUNNING again.
lg_check "road_map RUNNING again once the altered node is gone" \
  wait_for_line "^contract_sender +instance $altered_pid +REFUSED +gone" "$LG_LOG_DIR/monitor.log" 10
lg_pause 1.5
last_state=$(awk -v pid="$road_map_pid" '$1 == "road_map" && $3 == pid { s = $4 } END { print s }' \
  "$LG_LOG_DIR/monitor.log")
lg_check "... its last health RUNNING (got $last_state)" test "$last_state" = RUNNING

# 3. A node of contract version 2.
lg_start v2 "$LG_BIN/contract_sender_v2" "${common[@]}" --vehicle 4 --count 20 --interval 0.1 \
  --readers 2 --wait 3 --speed 7.25 --yaw 0.5
v2_pid=$LG_LAST_PID
lg_check "road_map reports DEGRADED with the version 2 node" \
  wait_for_line "^road_map +pid $road_map_pid +DEGRADED .*contract mismatch: contract_sender \(instance $v2_pid\) v2 hash $v2_hash" \
  "$LG_LOG_DIR/monitor.log" 20
rc=0; lg_wait v2 60 || rc=$?
lg_check "contract_sender_v2 ends with exit 0 ($rc)" test "$rc" -eq 0
sed -n 's/^contract_sender: /    v2: /p' "$LG_LOG_DIR/v2.log"
lg_check "the v2 sender matched no reader" \
  grep -q "wrote 20 samples of vehicle 4, .*matched 0 readers" "$LG_LOG_DIR/v2.log"
lg_check "road_map RUNNING again once the v2 node is gone" \
  wait_for_line "^contract_sender +instance $v2_pid +REFUSED +gone" "$LG_LOG_DIR/monitor.log" 10
lg_pause 1.5
last_state=$(awk -v pid="$road_map_pid" '$1 == "road_map" && $3 == pid { s = $4 } END { print s }' \
  "$LG_LOG_DIR/monitor.log")
lg_check "... its last health RUNNING (got $last_state)" test "$last_state" = RUNNING
lg_check "road_map logged the v2 node's refusal, naming its version" grep -qF \
  "contract_sender (instance $v2_pid) speaks contract v2 hash $v2_hash, this process (road_map) v1 hash $real_hash: refused" \
  "$LG_LOG_DIR/road_map.log"
lg_check "the v2 node refused road_map, from version 1's shorter health" grep -qF \
  "road_map (instance $road_map_pid) speaks contract v1 hash $real_hash, this process (contract_sender) v2 hash $v2_hash: refused" \
  "$LG_LOG_DIR/v2.log"
lg_pause 0.5
lg_stop echo_states || true
lg_stop echo_positions || true
lg_stop monitor || true

# What the readers took: column by name from the CSV header.
vid=$(csv_column "$states_csv" vehicle_id)
speed=$(csv_column "$states_csv" speed_mps)
yaw=$(csv_column "$states_csv" yaw_rad)
read -r n2 n3 n4 bad <<< "$(awk -F, -v v="$vid" -v s="$speed" -v y="$yaw" 'NR > 1 {
    if ($v == 2) n2++
    if ($v == 3) n3++
    if ($v == 4) n4++
    if ($s != 7.25 || $y != 0.5) bad++
  } END { print n2 + 0, n3 + 0, n4 + 0, bad + 0 }' "$states_csv")"
echo "    VehicleState read: vehicle 2 $n2, vehicle 3 $n3, vehicle 4 $n4, with another speed or yaw $bad"
lg_check "the reader took the real sender's 40 states" test "$n2" -eq 40
lg_check "... none of the altered node's" test "$n3" -eq 0
lg_check "... none of the v2 node's" test "$n4" -eq 0
lg_check "... every one with speed 7.25 and yaw 0.5 (nothing shifted)" test "$bad" -eq 0
pvid=$(csv_column "$positions_csv" vehicle_id)
read -r p2 p3 p4 <<< "$(awk -F, -v v="$pvid" 'NR > 1 { if ($v == 2) a++; if ($v == 3) b++; if ($v == 4) c++ }
  END { print a + 0, b + 0, c + 0 }' "$positions_csv")"
echo "    RoadPosition from road_map: vehicle 2 $p2, vehicle 3 $p3, vehicle 4 $p4"
lg_check "road_map answered the real sender's states" test "$p2" -eq 40
lg_check "road_map answered none of the altered or v2 node's" test "$p3" -eq 0 -a "$p4" -eq 0

refusal="contract_sender (instance $altered_pid) speaks contract v1 hash $altered_hash, this process (road_map) v1 hash $real_hash: refused"
refusals=$(grep -cF "$refusal" "$LG_LOG_DIR/road_map.log")
lg_check "road_map logged the refusal once, naming the pid and both contracts ($refusals)" \
  test "$refusals" -eq 1
lg_check "road_map refused no other peer" \
  test "$(grep -c 'speaks contract' "$LG_LOG_DIR/road_map.log")" -eq 2
lg_check "the altered node refused road_map in turn" grep -qF \
  "road_map (instance $road_map_pid) speaks contract v1 hash $real_hash, this process (contract_sender) v1 hash $altered_hash: refused" \
  "$LG_LOG_DIR/altered.log"
lg_check "the real sender refused only the altered node" \
  test "$(grep -c 'speaks contract' "$LG_LOG_DIR/sender.log")" -eq 1
lg_check "health_monitor printed the refusal" grep -qF \
  "REFUSED: contract_sender (instance $altered_pid) speaks contract v1 hash $altered_hash" \
  "$LG_LOG_DIR/monitor.log"
rc=0; lg_stop road_map || rc=$?
lg_check "road_map stops with exit 0 ($rc)" test "$rc" -eq 0
lg_finish
