#!/usr/bin/env bash
# scenario_info and keep_all_profiles, the tools launch_scripts/run_scenario.sh reads a scenario
# and writes the recorder's profiles with, against what the test itself wrote into their input:
#  1. scenario_info prints the fields asked for, in that order, with the scenario's own values;
#     relative files resolve against the scenario's folder; a bad value exits 2 naming the
#     file, line and key; an unknown field exits 2;
#  2. keep_all_profiles makes exactly the named data_reader profiles KEEP_ALL with the given
#     limits and leaves the writer of the same name alone; an unknown profile name and a
#     malformed file exit 2 naming them.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
info="$LG_BIN/scenario_info"
keep_all="$LG_BIN/keep_all_profiles"
lg_require_executables "$info" "$keep_all"
work="$LG_LOG_DIR/work"
mkdir -p "$work/scenarios"
config="$(cd "$LG_REPO/config" && pwd)"

# 1. A scenario of the test's own, its files named relative to its folder.
cp "$config/vehicles/sport_tourer.yaml" "$config/roads/mountain_pass.yaml" \
   "$config/riders/default.yaml" "$work/"
cat > "$work/scenarios/probe.yaml" <<'YAML'
name: probe_ride
vehicle: ../sport_tourer.yaml
road: ../mountain_pass.yaml
rider: ../default.yaml
initial: {s_m: 12.0, speed_kph: 36.0}
speed_profile:
  along: distance
  points:
    - {s_m: 0.0, speed_kph: 36.0}
duration_s: 12.5
output_rate_hz: 50.0
YAML
expected="duration_s=12.5
name=probe_ride
vehicle_file=$work/sport_tourer.yaml
road_file=$work/mountain_pass.yaml
rider_file=$work/default.yaml
output_rate_hz=50
initial_s_m=12
initial_speed_mps=10"
got="$("$info" "$work/scenarios/probe.yaml" --field duration_s --field name --field vehicle_file \
  --field road_file --field rider_file --field output_rate_hz --field initial_s_m \
  --field initial_speed_mps 2>&1)"
lg_check "scenario_info: the fields asked for, in order, with the scenario's values" \
  test "$got" = "$expected"
[ "$got" = "$expected" ] || diff <(echo "$expected") <(echo "$got") >&2
# Every field at once, run from another folder with a relative argument: the same values.
all="$(cd "$work" && "$info" scenarios/probe.yaml)"
lg_check "scenario_info: all fields by default, paths absolute from any folder" \
  grep -qx "vehicle_file=$work/sport_tourer.yaml" <<< "$all"
lg_check "scenario_info: one line per field ($(wc -l <<< "$all") lines, all key=value)" \
  bash -c "[ \$(grep -c '^[a-z_]*=' <<< \"\$1\") -eq \$(wc -l <<< \"\$1\") ]" _ "$all"

# A bad value on line 10 of the file: exit 2 and the loader's located message.
sed 's/^duration_s: 12.5$/duration_s: -4/' "$work/scenarios/probe.yaml" > "$work/scenarios/bad.yaml"
rc=0; message="$("$info" "$work/scenarios/bad.yaml" 2>&1 > /dev/null)" || rc=$?
lg_check "scenario_info: a bad duration_s exits 2 (got $rc)" test "$rc" -eq 2
lg_check "scenario_info: ... naming file:line and key ($message)" \
  grep -q "bad.yaml:10:.*duration_s" <<< "$message"
rc=0; "$info" "$work/scenarios/probe.yaml" --field no_such_field > /dev/null 2>&1 || rc=$?
lg_check "scenario_info: an unknown field exits 2 (got $rc)" test "$rc" -eq 2
rc=0; "$info" "$work/scenarios/missing.yaml" > /dev/null 2>&1 || rc=$?
lg_check "scenario_info: a missing scenario exits 2 (got $rc)" test "$rc" -eq 2

# 2. A profiles file of the test's own: two readers and a writer named like the first.
cat > "$work/profiles.xml" <<'XML'
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <data_writer profile_name="a">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>10</max_samples><max_samples_per_instance>1</max_samples_per_instance></resourceLimitsQos>
      </topic>
    </data_writer>
    <data_reader profile_name="a">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>10</max_samples><max_samples_per_instance>1</max_samples_per_instance></resourceLimitsQos>
      </topic>
      <qos><reliability><kind>BEST_EFFORT</kind></reliability></qos>
    </data_reader>
    <data_reader profile_name="b">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>10</max_samples><max_samples_per_instance>1</max_samples_per_instance></resourceLimitsQos>
      </topic>
    </data_reader>
  </profiles>
</dds>
XML
# The text of one profile element (tag, name) of an XML file, on one line, without the
# whitespace between tags (the copy is re-indented).
profile_text() {
  tr -d '\n' < "$1" | sed 's/>[[:space:]]*</></g' | grep -o "<$2 profile_name=\"$3\">.*" |
    sed "s|</$2>.*|</$2>|"
}
rc=0; "$keep_all" --profiles "$work/profiles.xml" --out "$work/copy.xml" --reader a \
  --max-samples 500 --max-samples-per-instance 50 || rc=$?
lg_check "keep_all_profiles: exit 0 (got $rc)" test "$rc" -eq 0
reader_a="$(profile_text "$work/copy.xml" data_reader a)"
lg_check "keep_all_profiles: reader a is KEEP_ALL with the given limits ($reader_a)" bash -c '
  grep -q "<kind>KEEP_ALL</kind>" <<< "$1" && grep -q "<max_samples>500</max_samples>" <<< "$1" &&
  grep -q "<max_samples_per_instance>50</max_samples_per_instance>" <<< "$1" &&
  grep -q "<kind>BEST_EFFORT</kind>" <<< "$1"' _ "$reader_a"
lg_check "keep_all_profiles: the writer named a is still KEEP_LAST" \
  grep -q "<kind>KEEP_LAST</kind>" <<< "$(profile_text "$work/copy.xml" data_writer a)"
lg_check "keep_all_profiles: the writer named a is unchanged" \
  test "$(profile_text "$work/copy.xml" data_writer a)" = "$(profile_text "$work/profiles.xml" data_writer a)"
lg_check "keep_all_profiles: reader b is unchanged" \
  test "$(profile_text "$work/copy.xml" data_reader b)" = "$(profile_text "$work/profiles.xml" data_reader b)"
rc=0; message="$("$keep_all" --profiles "$work/profiles.xml" --out "$work/copy2.xml" --reader a \
  --reader c 2>&1)" || rc=$?
lg_check "keep_all_profiles: an unknown reader exits 2 naming it (got $rc: $message)" \
  bash -c '[ "$1" -eq 2 ] && grep -q "reader c" <<< "$2"' _ "$rc" "$message"
lg_check "keep_all_profiles: ... and writes no copy" test ! -e "$work/copy2.xml"
head -c 200 "$work/profiles.xml" > "$work/cut.xml"
rc=0; message="$("$keep_all" --profiles "$work/cut.xml" --out "$work/copy3.xml" --reader a 2>&1)" || rc=$?
lg_check "keep_all_profiles: a malformed file exits 2 naming file:line (got $rc: $message)" \
  bash -c '[ "$1" -eq 2 ] && grep -q "cut.xml:[0-9]" <<< "$2"' _ "$rc" "$message"
lg_finish
