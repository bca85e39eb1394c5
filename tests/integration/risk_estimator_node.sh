#!/usr/bin/env bash
# risk_estimator node, real processes in lockstep QoS: risk_estimator_driver plays the plant and
# road_map for several vehicles (states at known operating points, positions and horizons from
# the road library) and checks that every state gets exactly one RiskAssessment (same seq and
# source stamp) whose numbers equal the risk library's answer computed in the driver, to the
# bit; that missing, stale and short horizons are marked; that invalid samples are counted in
# health and never assessed. Then bad configs and vehicle files: exit 2 with file:line:col: key,
# before any participant exists. Processes are started and stopped by PID only.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

NODE="$LG_BIN/risk_estimator"
DRIVER="$LG_BIN/risk_estimator_driver"
lg_require_executables "$NODE" "$DRIVER"
WORK="$LG_LOG_DIR/work"
mkdir -p "$WORK"
ROAD="$LG_REPO/config/roads/mountain_pass.yaml"
SPORT="$LG_REPO/config/vehicles/sport_tourer.yaml"
SCOOTER="$LG_REPO/config/vehicles/scooter.yaml"

# drive NAME NODE_ARGS DRIVER_ARGS: one node, one driver run; both must exit 0.
drive() {
  local name="$1" node_args="$2" driver_args="$3"
  # shellcheck disable=SC2086
  lg_start "$name.node" "$NODE" --mode lockstep $node_args
  local driver_rc=0
  # shellcheck disable=SC2086
  "$DRIVER" --mode lockstep --road "$ROAD" $driver_args > "$LG_LOG_DIR/$name.driver.log" 2>&1 || driver_rc=$?
  sed 's/^/    /' "$LG_LOG_DIR/$name.driver.log" | grep -v '\[info\]'
  lg_check "$name: driver checks pass (exit $driver_rc)" test "$driver_rc" -eq 0
  lg_check "$name: driver saw 0 failures" grep -q "risk_estimator_driver: 0 failures" \
    "$LG_LOG_DIR/$name.driver.log"
  local node_rc=0
  lg_stop "$name.node" || node_rc=$?
  lg_check "$name: risk_estimator stops on SIGTERM with exit 0 (got $node_rc, ${LG_STOP_MS[$name.node]} ms)" \
    test "$node_rc" -eq 0
  lg_check "$name: no NaN in the node's log" bash -c "! grep -qi 'nan' '$LG_LOG_DIR/$name.node.log'"
  if [ "$node_rc" -ne 0 ] || [ "$driver_rc" -ne 0 ]; then sed 's/^/    node: /' "$LG_LOG_DIR/$name.node.log"; fi
}

# 1. No --config: the shipped config (sport_tourer, 150 m preview), three vehicles.
drive shipped "" "--vehicle-file $SPORT --thresholds $LG_REPO/config/risk.yaml --vehicles 3 --samples 300"

# 2. A config of our own: vehicle paths relative to the config's folder, vehicle 2 a scooter,
# a shorter preview, the brake-distribution split is not used by the driver so stays paper.
mkdir -p "$WORK/deploy/vehicles"
cp "$SPORT" "$SCOOTER" "$WORK/deploy/vehicles/"
printf 'vehicle_file: vehicles/sport_tourer.yaml\nvehicle_overrides:\n  - vehicle_id: 2\n    vehicle_file: vehicles/scooter.yaml\npreview_length_m: 80\njoin_buffer_size: 4\n' \
  > "$WORK/deploy/own.yaml"
drive own "--config $WORK/deploy/own.yaml" \
  "--vehicle-file $SPORT --override-id 2 --override-file $SCOOTER --preview 80 --vehicles 2 --samples 200"

# 3. The real road_map in the loop: the driver sends states only; every assessment must equal
# the library's answer for road_map's position and the horizon it names (lockstep).
ROAD_MAP="$LG_BIN/road_map"
if [ -x "$ROAD_MAP" ]; then
  lg_start loop.road_map "$ROAD_MAP" --mode lockstep --road "$ROAD"
  drive loop "" "--vehicle-file $SPORT --thresholds $LG_REPO/config/risk.yaml --vehicles 2 --samples 300 --road-map-loop"
  rc=0; lg_stop loop.road_map || rc=$?
  lg_check "loop: road_map stops with exit 0 (got $rc)" test "$rc" -eq 0
else
  echo "skipping the road_map loop: $ROAD_MAP not built"
fi

# 4. Bad configs and vehicle files: exit 2, one located message, nothing started.
# bad NAME EXPECTED_MESSAGE_REGEX ARGS...
bad() {
  local name="$1" pattern="$2"
  shift 2
  local rc=0
  timeout 20 "$NODE" "$@" > "$LG_LOG_DIR/bad_$name.log" 2>&1 || rc=$?
  lg_check "bad $name: exit 2 (got $rc)" test "$rc" -eq 2
  lg_check "bad $name: message matches '$pattern'" grep -Eq "$pattern" "$LG_LOG_DIR/bad_$name.log"
  lg_check "bad $name: no participant was created" bash -c "! grep -q 'joined domain' '$LG_LOG_DIR/bad_$name.log'"
  sed 's/^/    /' "$LG_LOG_DIR/bad_$name.log"
}
printf 'vehicle_file: %s\npreview_length_m: 150\npreveiw_length_m: 100\n' "$SPORT" > "$WORK/typo.yaml"
bad typo "$WORK/typo.yaml:3:1: preveiw_length_m: unknown key" --config "$WORK/typo.yaml"
printf 'preview_length_m: -5\n' > "$WORK/negative.yaml"
bad negative_preview "$WORK/negative.yaml:1:[0-9]+: preview_length_m: " --config "$WORK/negative.yaml"
printf 'longitudinal_split: sideways\n' > "$WORK/split.yaml"
bad split "$WORK/split.yaml:1:[0-9]+: longitudinal_split: " --config "$WORK/split.yaml"
printf 'front_brake_share: 0.6\n' > "$WORK/share.yaml"
bad share_with_paper "$WORK/share.yaml:1:[0-9]+: front_brake_share: applies to" --config "$WORK/share.yaml"
printf 'join_buffer_size: 0\n' > "$WORK/buffer.yaml"
bad join_buffer "$WORK/buffer.yaml:1:[0-9]+: join_buffer_size: " --config "$WORK/buffer.yaml"
printf 'vehicle_file: no_such_vehicle.yaml\n' > "$WORK/missing.yaml"
bad missing_vehicle "$WORK/missing.yaml:1:[0-9]+: vehicle_file: .*no such file" --config "$WORK/missing.yaml"
printf 'vehicle_overrides:\n  - vehicle_id: 2\n    vehicle_fle: x.yaml\n' > "$WORK/override.yaml"
bad override_key "$WORK/override.yaml:[23]:[0-9]+: vehicle_overrides\[0\]\.vehicle_f" --config "$WORK/override.yaml"
# A broken vehicle file: reported inside that file, at its own line and key.
sed 's/^\(  mass_kg: \)225.5/\1-225.5/' "$SPORT" > "$WORK/broken_vehicle.yaml"
printf 'vehicle_file: broken_vehicle.yaml\n' > "$WORK/uses_broken.yaml"
bad broken_vehicle "$WORK/broken_vehicle.yaml:[0-9]+:[0-9]+: main_body\.mass_kg" --config "$WORK/uses_broken.yaml"

lg_finish
