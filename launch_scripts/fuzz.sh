#!/usr/bin/env bash
# Builds the libFuzzer targets (launch_scripts/lib/checked_build.sh) and runs each for a bounded
# time from its seeds (tests/fuzz/targets.txt), then prints one line per target: executions,
# coverage, inputs added to its corpus and findings. Any crash, sanitizer report, leak, timeout
# (one input over --timeout seconds) or memory blow-up (over 2 GiB) is a finding; the script
# exits 1 when there is one, naming the input libFuzzer saved for it.
#   fuzz.sh [--seconds N] [--timeout S] [--no-build] [TARGET...]   (default: every target, 20 s)
# Work corpora and findings go to <build>/fuzz/work/<target>/ and <build>/fuzz/findings/<target>/;
# a later run starts from the corpus an earlier one grew. Replay a finding with
#   <build>/fuzz/<target>_fuzz <build>/fuzz/findings/<target>/crash-...
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib/checked_build.sh"
repo="$lg_checked_repo"
manifest="$repo/tests/fuzz/targets.txt"

seconds=20
timeout_s=10
build=1
targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds="$2"; shift 2 ;;
    --timeout) timeout_s="$2"; shift 2 ;;
    --no-build) build=0; shift ;;
    -h|--help) sed -n '2,11p' "$0"; exit 0 ;;
    -*) echo "fuzz.sh: unknown option $1" >&2; exit 2 ;;
    *) targets+=("$1"); shift ;;
  esac
done

declare -A seeds=()
order=()
while read -r name folders; do
  case "$name" in ''|'#'*) continue ;; esac
  seeds[$name]="$folders"
  order+=("$name")
done < "$manifest"
[ ${#targets[@]} -eq 0 ] && targets=("${order[@]}")
for t in "${targets[@]}"; do
  [ -n "${seeds[$t]+set}" ] || { echo "fuzz.sh: no target $t in $manifest" >&2; exit 2; }
done

if [ "$build" -eq 1 ]; then
  lg_checked_build $(printf '%s_fuzz ' "${targets[@]}")
fi

fuzz_dir="$LG_CHECKED_BUILD_DIR/fuzz"
failed=0
printf '%-22s %10s %8s %8s %8s  %s\n' target executions exec/s cov new findings
for t in "${targets[@]}"; do
  work="$fuzz_dir/work/$t"
  findings="$fuzz_dir/findings/$t"
  mkdir -p "$work/corpus" "$findings"
  dirs=()
  [ -d "$repo/tests/fuzz/corpus/$t" ] && dirs+=("$repo/tests/fuzz/corpus/$t")
  for folder in ${seeds[$t]}; do dirs+=("$repo/$folder"); done
  before="$(find "$work/corpus" -type f | wc -l)"
  log="$work/fuzz.log"
  code=0
  # The working directory is the target's own: scenario_yaml and fleet_yaml write their input
  # trees there.
  (cd "$work" && "$fuzz_dir/${t}_fuzz" -max_total_time="$seconds" -timeout="$timeout_s" \
     -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$findings/" \
     "$work/corpus" "${dirs[@]}") > "$log" 2>&1 || code=$?
  # A run that stops at its first seed prints no statistics: the fields stay "?".
  runs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)"
  speed="$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)"
  cov="$( (grep -o 'cov: [0-9]*' "$log" || true) | tail -1 | cut -d' ' -f2)"
  after="$(find "$work/corpus" -type f | wc -l)"
  found=()
  while IFS= read -r f; do found+=("$f"); done < <(sed -n 's/.*Test unit written to \(.*\)$/\1/p' "$log")
  verdict="none"
  if [ "$code" -ne 0 ] || [ ${#found[@]} -gt 0 ]; then
    failed=1
    verdict="exit $code: $(grep -m1 -oE 'ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer|UndefinedBehaviorSanitizer)[^(]*|runtime error:.*|FINDING:.*' "$log" || echo 'see log')"
  fi
  printf '%-22s %10s %8s %8s %8s  %s\n' "$t" "${runs:-?}" "${speed:-?}" "${cov:-?}" \
    "$((after - before))" "$verdict"
  for f in "${found[@]}"; do echo "    input: $f  (log: $log)"; done
done
exit "$failed"
