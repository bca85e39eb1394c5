#!/usr/bin/env bash
# Every node rejects bad flags, bad files and bad DDS profiles with exit code 2 and a message
# naming what is wrong (the flag, or file:line:key), and starts nothing; --help exits 0. The
# bench programs reject bad flags alike.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

work="$LG_LOG_DIR/files"
mkdir -p "$work"
printf '<?xml version="1.0"?>\n<dds>\n<profiles>\n<participant profile_name="x">\n</profiles>\n</dds>\n' > "$work/broken.xml"
cat > "$work/falls_back.xml" <<'XML'
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles"><profiles>
<participant profile_name="falls_back"><rtps><name>x</name></rtps></participant>
</profiles></dds>
XML
# A node's own required keys come first in its config files, so that the common keys' errors
# are what is being tested; the expected lines count them.
config_prefix() {
  case "$1" in
    road_map) echo "road_file: $LG_REPO/config/roads/mountain_pass.yaml" ;;
    plant) echo "scenario_file: $LG_REPO/config/scenarios/default.yaml" ;;
  esac
}
write_configs() {
  local node="$1" prefix
  prefix="$(config_prefix "$node")"
  prefix_lines=0
  [ -n "$prefix" ] && prefix_lines=1
  { [ -n "$prefix" ] && echo "$prefix"; printf 'health_period_s: 0.5\nhelth_period_s: 1\n'; } > "$work/unknown_key.yaml"
  { [ -n "$prefix" ] && echo "$prefix"; printf 'health_period_s: -1\n'; } > "$work/out_of_range.yaml"
  { [ -n "$prefix" ] && echo "$prefix"; printf 'health_period_s: [1, 2\n'; } > "$work/syntax.yaml"
  { [ -n "$prefix" ] && echo "$prefix"; printf 'serve_vehicles: "5-3"\n'; } > "$work/bad_slice.yaml"
}

# expect_rejection NODE EXPECTED_TEXT ARGS...: exit 2, EXPECTED_TEXT on stderr, quickly.
expect_rejection() {
  local node="$1" expected="$2"; shift 2
  local err="$LG_LOG_DIR/err.txt" rc=0
  timeout 10 "$LG_BIN/$node" "$@" > /dev/null 2> "$err" || rc=$?
  LG_CHECKS=$((LG_CHECKS + 1))
  if [ "$rc" -ne 2 ]; then
    lg_fail "$node $*: exit code $rc, expected 2 ($(head -c 300 "$err"))"
  elif ! grep -qF -- "$expected" "$err"; then
    lg_fail "$node $*: message does not name '$expected': $(head -c 300 "$err")"
  else
    lg_pass "$node $* -> 2: $(head -n 1 "$err")"
  fi
}

for node in plant road_map risk_estimator warning_arbiter; do
  write_configs "$node"
  expect_rejection "$node" "--bogus" --bogus
  expect_rejection "$node" "stray" stray
  expect_rejection "$node" "--domain" --domain 999
  expect_rejection "$node" "--domain" --domain seven
  expect_rejection "$node" "--mode" --mode fast
  expect_rejection "$node" "--log-level" --log-level loud
  expect_rejection "$node" "--config" --config "$work/does_not_exist.yaml"
  expect_rejection "$node" "unknown_key.yaml:$((prefix_lines + 2)):1: helth_period_s: unknown key" --config "$work/unknown_key.yaml"
  expect_rejection "$node" "out_of_range.yaml:$((prefix_lines + 1)):18: health_period_s:" --config "$work/out_of_range.yaml"
  expect_rejection "$node" "syntax.yaml:" --config "$work/syntax.yaml"
  expect_rejection "$node" "bad_slice.yaml:$((prefix_lines + 1)):17: serve_vehicles: range '5-3' ends below its start" --config "$work/bad_slice.yaml"
  expect_rejection "$node" "--serve-vehicles" --serve-vehicles 1-10,5
  expect_rejection "$node" "$work/missing.xml: DDS profiles file: cannot open file (no such file)" --dds-profiles "$work/missing.xml"
  expect_rejection "$node" "$work: DDS profiles file: not a regular file (a directory)" --dds-profiles "$work"
  expect_rejection "$node" "/dev/zero: DDS profiles file: not a regular file (a character device)" --dds-profiles /dev/zero
  expect_rejection "$node" "$work/broken.xml:4:" --dds-profiles "$work/broken.xml"
  expect_rejection "$node" "built-in transports" --dds-profiles "$work/falls_back.xml" --dds-profile falls_back
  expect_rejection "$node" "no participant profile named 'nosuch'" --dds-profile nosuch
  LEANGUARD_DOMAIN=abc expect_rejection "$node" "--domain" 
  LG_CHECKS=$((LG_CHECKS + 1))
  if "$LG_BIN/$node" --help | grep -q -- "--dds-profiles"; then lg_pass "$node --help"; else lg_fail "$node --help"; fi
done
# The bench programs take flags like the nodes: a mistake exits 2 and names it, before any
# measurement starts.
expect_rejection risk_bench "--bogus" --bogus
expect_rejection batch_bench "--bogus" --bogus
expect_rejection batch_bench "--profile" --profile
expect_rejection batch_bench "--profile" --profile fast
expect_rejection batch_bench "stray" "$LG_REPO/config/scenarios/default.yaml" stray
expect_rejection bare_chain "--bogus" --bogus x
expect_rejection bare_chain "--stage needs a value" --stage
lg_finish
