#!/usr/bin/env bash
# ros2_naming: the pipeline with ROS 2 naming (LEANGUARD_NAMING=ros2, docs/system.md "ROS 2
# naming") read by ros_name_subscriber, a plain Fast DDS program that spells the ROS names out
# by hand as rmw_fastrtps forms them (rt/ topics, leanguard_msgs::msg::dds_:: types) and
# subscribes with rclcpp's default QoS (reliable, volatile, keep last 10). In realtime,
# config/scenarios/too_fast_bend.yaml through road_map, risk_estimator and warning_arbiter
# (health_monitor waiting for them under the same naming). Checks: the subscriber gets the
# plant's states on rt/leanguard/v1/vehicle_state (a reliable reader: so the realtime writer is
# reliable under this naming), well formed, and the arbiter's warnings on rt/leanguard/v1/warning
# with real decisions among them; under LeanGuard's own names it gets nothing (the control: the
# naming did change the wire); the run's nodes say they joined with ros2 naming. Then the same
# with `naming: ros2` in a node config instead of the environment, for road_map.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
lg_require_executables "$LG_BIN/plant" "$LG_BIN/road_map" "$LG_BIN/risk_estimator" \
  "$LG_BIN/warning_arbiter" "$LG_BIN/health_monitor" "$LG_BIN/scenario_info" \
  "$LG_BIN/ros_name_subscriber"

scenario="$LG_REPO/config/scenarios/too_fast_bend.yaml"
declare -A info=()
while IFS='=' read -r key value; do info[$key]="$value"; done < <(
  "$LG_BIN/scenario_info" "$scenario" --field road_file --field vehicle_file --field duration_s)
profiles="$LG_REPO/config/dds/leanguard_profiles.xml"

export LEANGUARD_NAMING=ros2
lg_start_nodes "${info[road_file]}" "${info[vehicle_file]}" --mode realtime
lg_await_running "$LG_EXPECT"
for node in road_map risk_estimator warning_arbiter; do
  lg_check "$node joined with ros2 naming" grep -q "ros2 naming" "$LG_LOG_DIR/$node.log"
done
lg_start ros_sub "$LG_BIN/ros_name_subscriber" --seconds "$(awk -v d="${info[duration_s]}" 'BEGIN { print d + 6 }')" \
  --profiles "$profiles"
lg_check "ros_name_subscriber ready" wait_for_line "ros_name_subscriber: ready" "$LG_LOG_DIR/ros_sub.log" 15
# VehicleState readers: road_map, risk_estimator and the ROS subscriber's two (one per naming;
# only the ROS one can match).
lg_start plant "$LG_BIN/plant" --mode realtime --scenario "$scenario" --state-readers 3
plant_rc=0
lg_wait plant 60 || plant_rc=$?
lg_check "plant ends by itself with exit 0 (got $plant_rc)" test "$plant_rc" -eq 0
lg_check "plant joined with ros2 naming" grep -q "ros2 naming" "$LG_LOG_DIR/plant.log"
sub_rc=0
lg_wait ros_sub 30 || sub_rc=$?
lg_check "ros_name_subscriber exit 0 (got $sub_rc)" test "$sub_rc" -eq 0
states=$(sed -n 's/.*vehicle 1: \([0-9]*\) states.*/\1/p' "$LG_LOG_DIR/plant.log")
# count TOPIC FIELD: from the subscriber's line for TOPIC, the samples (1), bad (2) or levels (3).
count() {
  local line
  line=$(grep "^$1: " "$LG_LOG_DIR/ros_sub.log" | head -n 1)
  case "$2" in
    samples) sed -n 's/.*: \([0-9]*\) samples.*/\1/p' <<< "$line" ;;
    bad) sed -n 's/.* \([0-9]*\) bad.*/\1/p' <<< "$line" ;;
    levels) sed -n 's/.*levels: *//p' <<< "$line" ;;
  esac
}
got=$(count rt/leanguard/v1/vehicle_state samples)
lg_check "ROS names: rt/leanguard/v1/vehicle_state got at least 95 % of the plant's ${states:-?} states (got ${got:-none})" \
  awk -v got="${got:-0}" -v sent="${states:-0}" 'BEGIN { exit !(sent > 0 && got >= 0.95 * sent && got <= sent) }'
lg_check "ROS names: every state well formed (vehicle 1, finite speed; bad $(count rt/leanguard/v1/vehicle_state bad))" \
  test "$(count rt/leanguard/v1/vehicle_state bad)" = 0
warnings=$(count rt/leanguard/v1/warning samples) levels=$(count rt/leanguard/v1/warning levels)
# Levels as RiderWarning.idl numbers them: 1 LOW, 2 MEDIUM, 3 STRONG.
lg_check "ROS names: rt/leanguard/v1/warning got warnings (${warnings:-none}) with LOW and above among them (levels ${levels:-none})" \
  bash -c "[ '${warnings:-0}' -gt 10 ] && grep -qwE '1|2|3' <<< '${levels:-}'"
for topic in leanguard/v1/vehicle_state leanguard/v1/warning; do
  lg_check "control: LeanGuard's own name $topic got nothing under ros2 naming ($(count "$topic" samples))" \
    test "$(count "$topic" samples)" = 0
done
for node in warning_arbiter risk_estimator road_map; do lg_check "$node stopped cleanly" lg_stop "$node"; done

# The node config's key instead of the environment.
unset LEANGUARD_NAMING
config="$LG_LOG_DIR/road_map_ros2.yaml"
{ cat "$LG_REPO/config/nodes/road_map.yaml"; echo "naming: ros2"; } > "$config"
lg_start road_map_config "$LG_BIN/road_map" --config "$config" --road "${info[road_file]}"
lg_check "naming: ros2 in the node config: road_map joined with ros2 naming" \
  wait_for_line "ros2 naming" "$LG_LOG_DIR/road_map_config.log" 15
lg_check "road_map (config naming) stopped cleanly" lg_stop road_map_config
bad="$LG_LOG_DIR/road_map_bad_naming.yaml"
{ cat "$LG_REPO/config/nodes/road_map.yaml"; echo "naming: ros3"; } > "$bad"
bad_rc=0
"$LG_BIN/road_map" --config "$bad" --road "${info[road_file]}" > "$LG_LOG_DIR/bad_naming.log" 2>&1 || bad_rc=$?
lg_check "naming: ros3 exits 2 naming the file and key (got $bad_rc: $(head -n 1 "$LG_LOG_DIR/bad_naming.log"))" \
  bash -c "[ $bad_rc -eq 2 ] && grep -q 'road_map_bad_naming.yaml:[0-9]*.*naming' '$LG_LOG_DIR/bad_naming.log'"
lg_finish
