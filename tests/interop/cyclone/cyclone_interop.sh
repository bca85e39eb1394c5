#!/usr/bin/env bash
# A second DDS vendor on LeanGuard's bus (docs/interop.md): Cyclone DDS programs built from idl/
# with idlc (cyclone_sub, cyclone_pub) join a lockstep pipeline whose Fast DDS processes run the
# default profile (UDP on 127.0.0.1); Cyclone runs config/dds/cyclonedds_loopback.xml.
#  1. config/scenarios/too_fast_bend.yaml through plant, road_map, risk_estimator,
#     warning_arbiter and the recorder, with cyclone_sub reading every topic beside the recorder
#     and cyclone_pub as an external rider (RiderCommand: -1.37 m/s^2 for t in [0.5, 1.5] s).
#     Checks: each per-run topic's CSV as Cyclone received it equals the recorder's byte for
#     byte (so the same samples, the same count, every value to the bit); every health sample
#     Cyclone received is one the recorder received; the recorder (Fast DDS) received Cyclone's
#     commands, and the plant obeyed them: ax is the commanded value while they are fresh (not
#     before, and the virtual rider's own after valid_for_s), counted as overridden.
#  2. cyclone_pub replays run 1's recorded VehicleStates, in the plant's place, into fresh
#     road_map, risk_estimator and warning_arbiter (and a recorder). Independent truth: run 1,
#     where Fast DDS published the same states. Checks: the states the recorder got from Cyclone
#     equal run 1's byte for byte; road positions, horizons, assessments and (heartbeats
#     skipped: wall-clock liveliness, docs/arbiter.md) warnings equal run 1's in every column but
#     the answers' own publication clock stamps (publish_monotonic_ns, publish_realtime_ns).
# When tcpdump can capture (always in CI): no packet of this test's domain leaves loopback and
# none goes to a multicast group, with UDP traffic seen on lo as the positive control.
source "$(dirname "${BASH_SOURCE[0]}")/../../integration/common.sh"

if [ ! -x "$LG_BIN/cyclone_sub" ] || [ ! -x "$LG_BIN/cyclone_pub" ]; then
  echo "cyclone_sub/cyclone_pub not built: Cyclone DDS was not found when the build was configured"
  lg_cleanup_logs
  [ "${CI:-}" = true ] && exit 1   # install_deps.sh installs it for CI: a skip would hide a gap
  exit 77
fi
lg_require_executables "$LG_BIN/plant" "$LG_BIN/road_map" "$LG_BIN/risk_estimator" \
  "$LG_BIN/warning_arbiter" "$LG_BIN/recorder" "$LG_BIN/health_monitor" "$LG_BIN/scenario_info" \
  "$LG_BIN/keep_all_profiles" "$LG_BIN/cyclone_sub" "$LG_BIN/cyclone_pub"
export CYCLONEDDS_URI="file://$LG_REPO/config/dds/cyclonedds_loopback.xml"
PROFILE=localhost   # the default: UDP on 127.0.0.1
SCENARIO="$LG_REPO/config/scenarios/too_fast_bend.yaml"
ACCEL=-1.37 FROM=0.5 UNTIL=1.5 VALID=0.25
WORK="$LG_LOG_DIR/work"
mkdir -p "$WORK"
FASTDDS=(--mode lockstep --dds-profile "$PROFILE")

declare -A info=()
while IFS='=' read -r key value; do info[$key]="$value"; done < <(
  "$LG_BIN/scenario_info" "$SCENARIO" --field road_file --field vehicle_file)
ROAD="${info[road_file]}" VEHICLE="${info[vehicle_file]}"

# The recorder keeps every sample of the keep-last topics too (as run_scenario.sh's does).
"$LG_BIN/keep_all_profiles" --profiles "$LG_REPO/config/dds/leanguard_profiles.xml" \
  --out "$WORK/recorder_profiles.xml" --reader warning.realtime --reader road_horizon --reader health \
  --max-samples 102400000 --max-samples-per-instance 100000 > "$LG_LOG_DIR/keep_all.log" 2>&1 ||
  { lg_fail "keep_all_profiles"; lg_finish; }

# ---- capture: nothing off loopback, nothing to multicast ------------------------------------
capture=0
first_port=$((7400 + 250 * LEANGUARD_DOMAIN)) last_port=$((7400 + 250 * LEANGUARD_DOMAIN + 249))
if command -v tcpdump > /dev/null && tcpdump -D > /dev/null 2>&1; then
  capture=1
  lg_start capture_off tcpdump -i any -n -U -w "$LG_LOG_DIR/off.pcap" \
    "(dst net 224.0.0.0/4 or (udp and portrange $first_port-$last_port)) and not (src net 127.0.0.0/8 and dst net 127.0.0.0/8)"
  lg_start capture_lo tcpdump -i lo -n -U -c 100 -s 96 -w "$LG_LOG_DIR/lo.pcap" "udp and portrange $first_port-$last_port"
  for c in capture_off capture_lo; do wait_for_line "listening on" "$LG_LOG_DIR/$c.log" 5 || true; done
elif [ "${CI:-}" = true ]; then
  lg_fail "tcpdump can capture (installed by install_deps.sh; CI runs as root)"
else
  echo "note: tcpdump missing or not permitted: the loopback check is skipped"
fi

rows() { echo $(( $(wc -l < "$1") - 1 )); }
# stop_all_of NAMES...: stops each (by PID, lib/processes.sh), failing the check on a bad exit.
stop_all_of() {
  local name
  for name in "$@"; do lg_check "$name stopped cleanly" lg_stop "$name"; done
}

# ---- run 1: the Fast DDS pipeline, Cyclone reading every topic and commanding the plant ----
R1="$WORK/run1"
lg_start_nodes "$ROAD" "$VEHICLE" "${FASTDDS[@]}"
lg_start recorder "$LG_BIN/recorder" "${FASTDDS[@]}" --dds-profiles "$WORK/recorder_profiles.xml" \
  --out "$R1/fastdds" --wait-for-pipeline
expect="$LG_EXPECT,recorder@$LG_LAST_PID"
lg_start cyclone_sub "$LG_BIN/cyclone_sub" --mode lockstep --out "$R1/cyclone" --wait-for-pipeline \
  --gate-plant
# The rider's commands go to the plant, the recorder and cyclone_sub; its VehicleState reader,
# which the plant waits for, exists once all three have matched the command writer.
lg_start cyclone_rider "$LG_BIN/cyclone_pub" command --mode lockstep --vehicle 1 --from "$FROM" \
  --until "$UNTIL" --accel "$ACCEL" --valid "$VALID" --command-readers 3
lg_await_running "$expect" --dds-profile "$PROFILE"
lg_check "cyclone_sub matched every pipeline writer" \
  wait_for_line "cyclone_sub: ready" "$LG_LOG_DIR/cyclone_sub.log" 15
# VehicleState readers: road_map, risk_estimator, the recorder, the two Cyclone programs and
# cyclone_sub's gate (created once its own readers know the plant's writers, --gate-plant).
lg_start plant "$LG_BIN/plant" "${FASTDDS[@]}" --scenario "$SCENARIO" --state-readers 6
lg_check "cyclone_pub (rider) ready: its commands have every reader" \
  wait_for_line "cyclone_pub: ready" "$LG_LOG_DIR/cyclone_rider.log" 30
lg_check "cyclone_sub knows the plant's writers before the first state" \
  wait_for_line "cyclone_sub: plant writers matched" "$LG_LOG_DIR/cyclone_sub.log" 30
plant_rc=0
lg_wait plant 120 || plant_rc=$?
lg_check "run 1: plant ends by itself with exit 0 (got $plant_rc)" test "$plant_rc" -eq 0
sleep 0.5   # the last samples reach every reader
# The nodes first, while both readers still listen: the arbiter sends heartbeats until it stops.
stop_all_of warning_arbiter risk_estimator road_map cyclone_rider cyclone_sub recorder
for log in plant road_map risk_estimator warning_arbiter recorder; do
  mv "$LG_LOG_DIR/$log.log" "$LG_LOG_DIR/run1_$log.log"
done

states=$(sed -n 's/.*vehicle 1: \([0-9]*\) states.*/\1/p' "$LG_LOG_DIR/run1_plant.log")
lg_check "run 1: the recorder has the plant's ${states:-?} states" \
  test "$(rows "$R1/fastdds/vehicle_state.csv")" = "${states:-none}"
for file in vehicle_state road_position road_horizon risk warning plant_truth rider_command; do
  n=$(rows "$R1/fastdds/$file.csv")
  lg_check "run 1: $file: Cyclone's CSV equals the recorder's byte for byte ($n rows)" \
    cmp "$R1/fastdds/$file.csv" "$R1/cyclone/$file.csv"
  lg_check "run 1: $file has rows" test "$n" -gt 0
done
# Health: each process publishes from its start, before either reader may have matched it, so
# the two see different first samples of an instance; from the recorder's first one on (per
# component_name and instance_id), every sample Cyclone received must be one of the recorder's.
health="$R1/fastdds/health.csv"
read -r health_compared health_extra < <(awk -F, -v seq="$(csv_column "$health" source_seq)" \
  -v name="$(csv_column "$health" component_name)" -v instance="$(csv_column "$health" instance_id)" '
  FNR == 1 { next }
  { key = $name "," $instance }
  NR == FNR { if (!(key in first) || $seq + 0 < first[key]) first[key] = $seq + 0; seen[$0] = 1; next }
  { if (!(key in first) || $seq + 0 < first[key]) next; compared++; if (!($0 in seen)) extra++ }
  END { print compared + 0, extra + 0 }' "$R1/fastdds/health.csv" "$R1/cyclone/health.csv")
lg_check "run 1: health: each of Cyclone's $health_compared samples from the recorder's first on is one of the recorder's ($health_extra not)" \
  test "$health_compared" -gt 10 -a "$health_extra" -eq 0
levels=$(tail -n +2 "$R1/fastdds/warning.csv" | cut -d, -f"$(csv_column "$R1/fastdds/warning.csv" level)" | sort -u | tr '\n' ' ')
lg_check "run 1: the warnings compared include real decisions (levels: $levels)" \
  bash -c "grep -qE 'WARNING_(LOW|MEDIUM|STRONG)' <<< '$levels'"

# The external rider: Fast DDS got Cyclone's commands as sent, and the plant obeyed them.
commands=$(rows "$R1/fastdds/rider_command.csv")
bad_commands=$(awk -F, -v a="$ACCEL" -v o="$(csv_column "$R1/fastdds/rider_command.csv" override_longitudinal)" \
  -v x="$(csv_column "$R1/fastdds/rider_command.csv" longitudinal_accel_mps2)" \
  'NR > 1 && ($o != 1 || $x != a) { n++ } END { print n + 0 }' "$R1/fastdds/rider_command.csv")
lg_check "run 1: the recorder got $commands commands, each -1.37 m/s^2 on the longitudinal channel ($bad_commands not)" \
  test "$commands" -gt 150 -a "$bad_commands" -eq 0
overridden=$(sed -n 's/.*vehicle 1:.* \([0-9]*\) samples overridden.*/\1/p' "$LG_LOG_DIR/run1_plant.log")
lg_check "run 1: the plant counted overridden samples (${overridden:-none})" test "${overridden:-0}" -gt 150
# ax while fresh, before the window, and after the last command's validity (+ 2 samples). A
# command acts from the sample after the plant takes it (docs/plant.md), and the plant does not
# wait for commands: the window is checked from 10 samples after it opens, so that a command
# late by a few samples under load does not fail the test.
read -r fresh fresh_off before before_on after after_off < <(awk -F, -v a="$ACCEL" -v from="$FROM" \
  -v until="$UNTIL" -v valid="$VALID" -v t="$(csv_column "$R1/fastdds/vehicle_state.csv" source_sim_time_s)" \
  -v ax="$(csv_column "$R1/fastdds/vehicle_state.csv" ax_mps2)" '
  NR == 1 { next }
  { d = $ax - a; if (d < 0) d = -d }
  $t >= from + 0.05 && $t <= until { fresh++; if (d > 0.01) fresh_off++ }
  $t < from { before++; if (d <= 0.01) before_on++ }
  $t > until + valid + 0.01 && $t <= until + valid + 0.5 { after++; if (d > 0.01) after_off++ }
  END { print fresh + 0, fresh_off + 0, before + 0, before_on + 0, after + 0, after_off + 0 }' \
  "$R1/fastdds/vehicle_state.csv")
lg_check "run 1: commanded: ax = $ACCEL m/s^2 (+-0.01) on all $fresh samples of the window ($fresh_off not)" \
  test "$fresh" -gt 150 -a "$fresh_off" -eq 0
lg_check "run 1: before the window ax is the virtual rider's ($before_on of $before samples at the command)" \
  test "$before" -gt 50 -a "$before_on" -eq 0
lg_check "run 1: after the last command's validity the virtual rider is back ($after_off of $after samples off the command)" \
  test "$after" -gt 50 -a "$after_off" -gt 0

# ---- run 2: Cyclone publishes run 1's states into fresh Fast DDS nodes ---------------------
R2="$WORK/run2"
lg_start_nodes "$ROAD" "$VEHICLE" "${FASTDDS[@]}"
lg_start recorder "$LG_BIN/recorder" "${FASTDDS[@]}" --dds-profiles "$WORK/recorder_profiles.xml" \
  --out "$R2/fastdds" --wait-for-pipeline
expect="$LG_EXPECT,recorder@$LG_LAST_PID"
lg_await_running "$expect" --dds-profile "$PROFILE"
replay_rc=0
# VehicleState readers: road_map, risk_estimator and the recorder.
lg_start replay "$LG_BIN/cyclone_pub" replay --mode lockstep --states "$R1/fastdds/vehicle_state.csv" \
  --state-readers 3
lg_wait replay 120 || replay_rc=$?
lg_check "run 2: Cyclone replayed every state and each was answered (exit $replay_rc: $(tail -n 1 "$LG_LOG_DIR/replay.log"))" \
  test "$replay_rc" -eq 0
sleep 0.5
stop_all_of warning_arbiter risk_estimator road_map recorder

lg_check "run 2: the states Fast DDS received from Cyclone equal run 1's byte for byte" \
  cmp "$R1/fastdds/vehicle_state.csv" "$R2/fastdds/vehicle_state.csv"
# comparable FILE: without the publication clock columns, without heartbeats.
comparable() {
  awk -F, -v OFS=, -v m="$(csv_column "$1" publish_monotonic_ns)" -v r="$(csv_column "$1" publish_realtime_ns)" \
    -v hb="$(csv_column "$1" heartbeat)" '
    hb != "" && NR > 1 && $hb == 1 { next }
    { line = ""; for (i = 1; i <= NF; i++) if (i != m && i != r) line = line (line == "" ? "" : ",") $i; print line }' "$1"
}
for file in road_position road_horizon risk warning; do
  comparable "$R1/fastdds/$file.csv" > "$WORK/run1_$file.csv"
  comparable "$R2/fastdds/$file.csv" > "$WORK/run2_$file.csv"
  lg_check "run 2: $file from Cyclone's states equals run 1's ($(rows "$WORK/run1_$file.csv") rows; clock stamps aside)" \
    cmp "$WORK/run1_$file.csv" "$WORK/run2_$file.csv"
done

# ---- the capture ----------------------------------------------------------------------------
if [ "$capture" = 1 ]; then
  sleep 0.3
  lg_stop capture_off || true
  lg_stop capture_lo || true
  off=$(tcpdump -r "$LG_LOG_DIR/off.pcap" -n 2> /dev/null | wc -l)
  lo=$(tcpdump -r "$LG_LOG_DIR/lo.pcap" -n 2> /dev/null | wc -l)
  lg_check "no packet off loopback or to multicast (saw $off)" test "$off" -eq 0
  [ "$off" -eq 0 ] || tcpdump -r "$LG_LOG_DIR/off.pcap" -n 2> /dev/null | head -20 >&2
  lg_check "control: UDP traffic of this domain seen on lo ($lo packets)" test "$lo" -gt 0
fi
lg_finish
