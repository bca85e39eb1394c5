#!/usr/bin/env bash
# plant node with an external rider, real processes: the plant (lockstep, vehicles 1 and 2) rides
# tests/data/plant_override/ride.yaml (paper vehicle, 20 m/s on a straight) while plant_driver,
# a separate process, answers every state and publishes RiderCommand as an external rider:
#   vehicle 2: override_longitudinal -2 m/s^2 for t in [2, 4] s, then override_chest 8 deg for
#              t in [6, 10] s, each sent once per sample with valid_for_s 0.25;
#   vehicle 9 (not simulated): steer, accel and chest overrides for the whole ride.
# Independent truth:
#   - vehicle 1 got no command: its states equal the batch runner's trace.csv byte for byte
#     (commands for other vehicle ids change nothing);
#   - vehicle 2 (plant_override_check): the same ride as vehicle 1 until its first command;
#     ax = the demanded acceleration while fresh (the force includes exactly the model's drag
#     and rolling resistance), the speed falls by accel x time; the virtual rider's own ax
#     within valid_for_s + 2 samples after the last command and its profile speed by the end;
#     the chest lean at docs/model.md section 3's steady balance with the rider's chest PD, the
#     vehicle leaning against it; upright again after; the plant's overridden-sample count.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

PLANT="$LG_BIN/plant"
DRIVER="$LG_BIN/plant_driver"
BATCH="$LG_BIN/batch_runner"
CHECK="$LG_BIN/plant_override_check"
lg_require_executables "$PLANT" "$DRIVER" "$BATCH" "$CHECK"
WORK="$LG_LOG_DIR/work"
mkdir -p "$WORK"
RIDE="$LG_REPO/tests/data/plant_override/ride.yaml"
# The columns VehicleState shares with trace.csv, in trace.csv's order.
SHARED_COLUMNS="1-4,7-15"
ACCEL=-2.0 ACCEL_FROM=2.0 ACCEL_UNTIL=4.0
CHEST=0.1396263402 CHEST_FROM=6.0 CHEST_UNTIL=10.0   # 8 deg
VALID=0.25

"$BATCH" "$RIDE" --open-loop --out "$WORK/batch" > "$LG_LOG_DIR/batch.log" 2>&1
lg_check "batch runner exit 0" test $? -eq 0
cut -d, -f"$SHARED_COLUMNS" "$WORK/batch/trace.csv" > "$WORK/batch.csv"
rows=$(($(wc -l < "$WORK/batch.csv") - 1))

lg_start plant "$PLANT" --mode lockstep --scenario "$RIDE" --vehicle-id 1 --vehicle-id 2
driver_rc=0
"$DRIVER" --mode lockstep --expect-states "$rows" --csv "$WORK/vehicle1.csv" \
  --record "1=$WORK/vehicle1_ay.csv" --record "2=$WORK/vehicle2_ay.csv" \
  --command "vehicle=2,from=$ACCEL_FROM,until=$ACCEL_UNTIL,accel=$ACCEL,valid=$VALID" \
  --command "vehicle=2,from=$CHEST_FROM,until=$CHEST_UNTIL,chest=$CHEST,valid=$VALID" \
  --command "vehicle=9,from=0,until=100,steer=0.3,accel=5,chest=0.5,valid=1" \
  > "$LG_LOG_DIR/driver.log" 2>&1 || driver_rc=$?
grep -v '\[info\]' "$LG_LOG_DIR/driver.log" | sed 's/^/    /'
plant_rc=0
lg_wait plant 60 || plant_rc=$?
grep -E 'vehicle [0-9]+:' "$LG_LOG_DIR/plant.log" | sed 's/^/    /'
lg_check "driver checks pass (exit $driver_rc)" test "$driver_rc" -eq 0
lg_check "plant ends by itself with exit 0 (got $plant_rc)" test "$plant_rc" -eq 0
lg_check "driver sent commands" grep -q "commands sent" "$LG_LOG_DIR/driver.log"

# Vehicle 1: nothing for it on the bus, so the batch ride byte for byte.
lg_check "vehicle 1 (commands only for 2 and 9) equals the batch trace byte for byte ($rows rows)" \
  cmp "$WORK/batch.csv" "$WORK/vehicle1.csv"
lg_check "plant overrode nothing on vehicle 1" \
  bash -c "grep 'vehicle 1:' '$LG_LOG_DIR/plant.log' | grep -vq 'samples overridden'"

# Vehicle 2: the override against the physics.
overridden=$(sed -n 's/.*vehicle 2:.* \([0-9]*\) samples overridden.*/\1/p' "$LG_LOG_DIR/plant.log")
check_rc=0
"$CHECK" --scenario "$RIDE" --commanded "$WORK/vehicle2_ay.csv" --reference "$WORK/vehicle1_ay.csv" \
  --accel "$ACCEL" --accel-from "$ACCEL_FROM" --accel-until "$ACCEL_UNTIL" \
  --chest "$CHEST" --chest-from "$CHEST_FROM" --chest-until "$CHEST_UNTIL" \
  --valid-for "$VALID" --overridden "${overridden:--1}" > "$LG_LOG_DIR/check.log" 2>&1 || check_rc=$?
sed 's/^/    /' "$LG_LOG_DIR/check.log"
lg_check "plant counted overridden samples on vehicle 2 (${overridden:-none})" test -n "$overridden"
lg_check "vehicle 2 follows the external rider, then the virtual one (exit $check_rc)" \
  test "$check_rc" -eq 0

lg_finish
