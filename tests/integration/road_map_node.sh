#!/usr/bin/env bash
# road_map node, real processes in lockstep QoS: road_map_driver publishes VehicleStates at
# known s for several vehicles and checks every RoadPosition (same seq, s within 1 mm) and
# every RoadHorizon (grid, half-use trigger, bit-for-bit overlap, samples equal to the road
# library), drops and the off-map answer. Then bad configs: exit 2 with file:line:col: key,
# before any participant exists. Processes are started and stopped by PID only.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

ROAD_MAP="$LG_BIN/road_map"
DRIVER="$LG_BIN/road_map_driver"
lg_require_executables "$ROAD_MAP" "$DRIVER"
WORK="$LG_LOG_DIR/work"
mkdir -p "$WORK"

# drive NAME NODE_ARGS DRIVER_ARGS: one node, one driver run; both must exit 0.
drive() {
  local name="$1" node_args="$2" driver_args="$3"
  # shellcheck disable=SC2086
  lg_start "$name.node" "$ROAD_MAP" --mode lockstep $node_args
  local driver_rc=0
  # shellcheck disable=SC2086
  "$DRIVER" --mode lockstep $driver_args > "$LG_LOG_DIR/$name.driver.log" 2>&1 || driver_rc=$?
  sed 's/^/    /' "$LG_LOG_DIR/$name.driver.log" | grep -v '\[info\]'
  lg_check "$name: driver checks pass (exit $driver_rc)" test "$driver_rc" -eq 0
  lg_check "$name: driver saw 0 failures" grep -q "road_map_driver: 0 failures" \
    "$LG_LOG_DIR/$name.driver.log"
  local node_rc=0
  lg_stop "$name.node" || node_rc=$?
  lg_check "$name: road_map stops on SIGTERM with exit 0 (got $node_rc, ${LG_STOP_MS[$name.node]} ms)" \
    test "$node_rc" -eq 0
  if [ "$node_rc" -ne 0 ] || [ "$driver_rc" -ne 0 ]; then sed 's/^/    node: /' "$LG_LOG_DIR/$name.node.log"; fi
}

# 1. The shipped config (mountain pass, 1 m / 300 m), three vehicles.
drive shipped "--config $LG_REPO/config/nodes/road_map.yaml" \
  "--road $LG_REPO/config/roads/mountain_pass.yaml --vehicles 3 --samples 500"

# 2. A config of our own: road path relative to the config's folder (not the working
# directory), finer and shorter horizon.
mkdir -p "$WORK/deploy/roads"
cp "$LG_REPO/config/roads/clothoid_entry_r60.yaml" "$WORK/deploy/roads/"
printf 'road_file: roads/clothoid_entry_r60.yaml\nhorizon_ds_m: 0.25\nhorizon_length_m: 60\n' \
  > "$WORK/deploy/fine.yaml"
drive fine "--config $WORK/deploy/fine.yaml" \
  "--road $LG_REPO/config/roads/clothoid_entry_r60.yaml --vehicles 2 --samples 200 --ds 0.25 --length 60"

# 3. OpenDRIVE through --road, overriding the config's road_file (350 m road, 50 m horizon).
printf 'road_file: %s\nhorizon_length_m: 50\n' "$LG_REPO/config/roads/mountain_pass.yaml" \
  > "$WORK/short.yaml"
XODR="$LG_REPO/tests/data/opendrive/leanguard_superelevation.xodr"
drive opendrive "--config $WORK/short.yaml --road $XODR" \
  "--road $XODR --vehicles 2 --samples 150 --length 50"

# 4. Bad configs and roads: exit 2, one located message, nothing started.
# bad NAME EXPECTED_MESSAGE_REGEX ARGS...
bad() {
  local name="$1" pattern="$2"
  shift 2
  local rc=0
  "$ROAD_MAP" "$@" > "$LG_LOG_DIR/bad_$name.log" 2>&1 || rc=$?
  lg_check "bad $name: exit 2 (got $rc)" test "$rc" -eq 2
  lg_check "bad $name: message matches '$pattern'" grep -Eq "$pattern" "$LG_LOG_DIR/bad_$name.log"
  lg_check "bad $name: no participant was created" bash -c "! grep -q 'joined domain' '$LG_LOG_DIR/bad_$name.log'"
  sed 's/^/    /' "$LG_LOG_DIR/bad_$name.log"
}
printf 'road_file: %s\nhorizon_ds_m: 1.0\nhorizon_lenght_m: 300\n' \
  "$LG_REPO/config/roads/mountain_pass.yaml" > "$WORK/typo.yaml"
bad typo "$WORK/typo.yaml:3:1: horizon_lenght_m: unknown key" --config "$WORK/typo.yaml"
printf 'road_file: %s\nhorizon_ds_m: 0.5\nhorizon_length_m: 600\n' \
  "$LG_REPO/config/roads/mountain_pass.yaml" > "$WORK/too_long.yaml"
bad too_long "$WORK/too_long.yaml:3:[0-9]+: horizon_length_m: .*1201 samples.*1024" --config "$WORK/too_long.yaml"
printf 'road_file: no_such_road.yaml\n' > "$WORK/missing.yaml"
bad missing_road "$WORK/missing.yaml:1:[0-9]+: road_file: .*no such file" --config "$WORK/missing.yaml"
printf 'road_file: %s\nroad_ids: ["1"]\n' "$LG_REPO/config/roads/mountain_pass.yaml" > "$WORK/ids.yaml"
bad ids_on_yaml "$WORK/ids.yaml:2:[0-9]+: road_ids: applies to OpenDRIVE" --config "$WORK/ids.yaml"
BAD_ROAD="$LG_REPO/tests/data/bad_roads/yaml/negative_length.yaml"
bad bad_road "$BAD_ROAD:4:[0-9]+: segments\[1\]\.length_m" --road "$BAD_ROAD"
BAD_XODR="$LG_REPO/tests/data/bad_roads/opendrive/broken_xml.xodr"
bad broken_xodr "$BAD_XODR:[0-9]+" --road "$BAD_XODR"

lg_finish
