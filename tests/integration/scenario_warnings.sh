#!/usr/bin/env bash
# Warnings against ground truth (real processes through launch_scripts/run_scenario.sh, lockstep):
#  1. too fast into a bend, a rider who ignores warnings (tests/data/scenarios/
#     too_fast_bend_no_reaction.yaml: config/scenarios/too_fast_bend.yaml with warning_reaction
#     disabled, so the ride reaches its loss of grip with the warnings in the loop): the plant
#     reports a loss-of-control event, and a STRONG warning came at least 2 s before it.
#  2. config/scenarios/too_fast_bend.yaml as shipped (the rider reacts to warnings): a warning
#     names the bend before the vehicle reaches it (the bend starts at s = 100 m, 4 s at 90 km/h)
#     with a recommended speed below the speed, and the levels rise to a peak and then fall, once
#     (one hazard: no second rise, no brake-release cycle); whether the reaction avoids the loss
#     of control is reported.
#  3. the default ride (well within grip): nothing above LOW, no loss of control.
# After each run no process it started is left running.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
source "$(dirname "${BASH_SOURCE[0]}")/scenario_common.sh"

# 1. The ride that reaches a loss of grip.
run_scenario no_reaction "$LG_REPO/tests/data/scenarios/too_fast_bend_no_reaction.yaml" lockstep --no-plots
grep -E '^(warning|loss of control|first STRONG)' "$RUN_OUT/summary.txt" | sed 's/^/    /'
loc_t=$(summary_value '^loss of control: vehicle 1 [A-Z_]* at t = \([0-9.]*\) s.*')
strong_t=$(summary_value '^first STRONG warning at t = \([0-9.]*\) s')
lg_check "no_reaction: the plant reports a loss-of-control event (t = ${loc_t:-none} s)" test -n "$loc_t"
lead=$(awk -v l="${loc_t:-0}" -v s="${strong_t:-1e9}" 'BEGIN { printf "%.3f", l - s }')
lg_check "no_reaction: STRONG warning (t = ${strong_t:-none} s) at least 2 s before it (lead $lead s)" \
  awk -v x="$lead" 'BEGIN { exit !(x >= 2.0) }'

# 2. As shipped: the rider reacts.
run_scenario too_fast_bend "$LG_REPO/config/scenarios/too_fast_bend.yaml" lockstep --no-plots
grep -E '^(warning|loss of control|first|level changes)' "$RUN_OUT/summary.txt" | sed 's/^/    /'
advice=$(grep -m 1 -E '^warning: .*WARNING_(LOW|MEDIUM|STRONG).*recommended' "$RUN_OUT/summary.txt")
advice_t=$(sed -n 's/^warning: vehicle 1 t = \([0-9.]*\) s.*/\1/p' <<< "$advice")
rec=$(sed -n 's/.*recommended \([0-9.]*\) km\/h at \([0-9.]*\) km\/h.*/\1 \2/p' <<< "$advice")
lg_check "too_fast_bend: a warning names the bend before it (t = ${advice_t:-none} s < 4 s)" \
  awk -v t="${advice_t:-1e9}" 'BEGIN { exit !(t < 4.0) }'
lg_check "too_fast_bend: its recommended speed is below the speed (${rec:-none} km/h)" \
  awk -v r="${rec:-0 0}" 'BEGIN { split(r, x, " "); exit !(x[1] > 0 && x[1] < x[2]) }'
# One hazard, so the levels rise to their peak and then fall, never rising again (a second rise
# is a brake-release-accelerate cycle). The ride starts 4 s before the bend, inside MEDIUM's and
# STRONG's envelopes (docs/arbiter.md), so the warning may climb to STRONG before the reaction.
levels=$(sed -n 's/^warning: vehicle 1 t = [0-9.]* s  WARNING_\([A-Z]*\) .*/\1/p' "$RUN_OUT/summary.txt" | tr '\n' ' ')
lg_check "too_fast_bend: the levels rise, then fall, once (${levels:-none})" \
  awk -v seq="$levels" 'BEGIN {
    split("NONE LOW MEDIUM STRONG", names, " "); for (i in names) rank[names[i]] = i
    n = split(seq, l, " "); if (n == 0) exit 1
    falling = 0
    for (i = 2; i <= n; i++) {
      if (rank[l[i]] < rank[l[i-1]]) falling = 1
      else if (falling) exit 1
    }
  }'
echo "    too_fast_bend (rider reacts): $(grep '^loss of control' "$RUN_OUT/summary.txt")"

# 3. The default ride.
run_scenario default "$LG_REPO/config/scenarios/default.yaml" lockstep --no-plots
states=$(summary_value '^states: \([0-9]*\).*')
lg_check "default: the whole ride was judged (12001 states, got ${states:-0})" test "${states:-0}" -eq 12001
max_level=$(summary_value '^max warning level: \(.*\)')
lg_check "default: nothing above LOW (max $max_level)" \
  test "$max_level" = WARNING_NONE -o "$max_level" = WARNING_LOW
lg_check "default: no loss of control" grep -qx 'loss of control: none' "$RUN_OUT/summary.txt"
lg_finish
