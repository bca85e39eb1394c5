#!/usr/bin/env bash
# launch_scripts/score.sh end to end: the CI suite (config/score/ci.yaml) meets its floors (exit
# 0), writes one rides.csv row per ride, the summary with the issue's targets, both plots and a
# replayable road and scenario per ride: a ride replayed open loop with run_batch.sh loses
# control at the time rides.csv gives (the plant's own event, a second process). A floor that
# cannot be met exits 1 naming the floor; a bad suite, floors file or flag exits 2 naming
# file:line.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
score="$LG_REPO/launch_scripts/score.sh"
lg_require_executables "$LG_BIN/score" "$LG_BIN/batch_runner"

# Bad input first (cheap).
sed -e "s|\.\./|$LG_REPO/config/|g" "$LG_REPO/config/score/ci.yaml" > "$out/bad_suite.yaml"
printf 'no_such_key: 1\n' >> "$out/bad_suite.yaml"
bad_line="$(wc -l < "$out/bad_suite.yaml")"
err="$("$score" --suite "$out/bad_suite.yaml" --out "$out/bad" 2>&1 >/dev/null)"; code=$?
lg_check "bad suite exits 2 ($code)" test "$code" -eq 2
lg_check "bad suite names file:line and key ($err)" \
  bash -c "grep -q 'bad_suite.yaml:$bad_line:.*no_such_key' <<< \"\$1\"" _ "$err"
printf 'floors:\n  - {metric: saved_fraction_averag, min: 0.5}\n' > "$out/typo_floors.yaml"
err="$("$score" --suite "$LG_REPO/config/score/ci.yaml" --assert-floors "$out/typo_floors.yaml" --out "$out/bad" 2>&1 >/dev/null)"; code=$?
lg_check "unknown floor metric exits 2 ($code)" test "$code" -eq 2
lg_check "unknown floor metric names file:line ($err)" bash -c "grep -q 'typo_floors.yaml:2:' <<< \"\$1\"" _ "$err"
"$score" --jobs 0 --out "$out/bad" > /dev/null 2>&1; code=$?
lg_check "--jobs 0 exits 2 ($code)" test "$code" -eq 2

# A floor no product can meet fails the run (a handful of rides: the mechanism, not the figures).
printf 'floors:\n  - {metric: dangerous_rides, min: 1000000}\n' > "$out/impossible.yaml"
err="$("$score" --suite "$LG_REPO/config/score/ci.yaml" --only 'hairpin_0_scooter' --no-plots \
  --assert-floors "$out/impossible.yaml" --out "$out/few" 2>&1 >/dev/null)"; code=$?
lg_check "an unmet floor exits 1 ($code)" test "$code" -eq 1
lg_check "an unmet floor is named ($err)" bash -c "grep -q 'floor failed: dangerous_rides' <<< \"\$1\"" _ "$err"

# The CI suite against its own floors.
"$score" --suite "$LG_REPO/config/score/ci.yaml" --out "$out/ci" > "$out/ci.log" 2> "$out/ci.err"; code=$?
lg_check "ci suite meets its floors ($code; $(grep 'floor failed' "$out/ci.err" | tr '\n' ' '))" test "$code" -eq 0
rides="$(ls "$out/ci/rides" | wc -l)"
rows=$(( $(wc -l < "$out/ci/rides.csv") - 1 ))
lg_check "one rides.csv row per ride ($rows rows, $rides rides)" test "$rows" -eq "$rides"
lg_check "ci suite has 40-120 rides ($rides)" test "$rides" -ge 40 -a "$rides" -le 120
lg_check "summary on stdout is summary.md" cmp "$out/ci.log" "$out/ci/summary.md"
lg_check "summary has the targets" grep -q '^## Targets' "$out/ci/summary.md"
for png in lead_time_histogram saved_vs_speed_ratio; do
  lg_check "$png.png written" bash -c "head -c 8 '$out/ci/plots/$png.png' | grep -q PNG"
done

# The same rides on one thread give the same rows (each ride is independent of the others).
"$score" --suite "$LG_REPO/config/score/ci.yaml" --only '^hairpin' --jobs 1 --no-plots \
  --out "$out/one" > /dev/null 2>&1
lg_check "one thread, same rides.csv rows" \
  cmp <(grep '^hairpin' "$out/ci/rides.csv") <(tail -n +2 "$out/one/rides.csv")

# Replay the first dangerous ride open loop as a user would, and compare its loss time.
line="$(awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
  $col["class"] == "dangerous" { print $col["id"] "," $col["open_loss_time_s"]; exit }' "$out/ci/rides.csv")"
id="${line%%,*}"
loss="${line#*,}"
lg_check "ci suite has a dangerous ride ($id)" test -n "$id"
if [ -n "$id" ]; then
  "$LG_REPO/launch_scripts/run_batch.sh" "$out/ci/rides/$id/scenario.yaml" --out "$out/replay" \
    --open-loop > "$out/replay.log" 2>&1
  replay_loss="$(sed -n 's/.*first event: [a-z_]* at t = \([0-9.]*\) s.*/\1/p' "$out/replay.log")"
  lg_check "replayed ride loses control at the same time ($replay_loss vs $loss)" \
    awk -v a="$replay_loss" -v b="$loss" 'BEGIN { exit !(a != "" && (a - b) < 1e-4 && (b - a) < 1e-4) }'
fi
lg_finish
