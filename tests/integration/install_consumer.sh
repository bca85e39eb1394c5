#!/usr/bin/env bash
# install_consumer.sh BUILD_DIR: LeanGuard as a customer gets it (docs/install.md).
#  1. `cmake --install BUILD_DIR` into a fresh prefix puts the binaries, libraries, headers,
#     package config and share/leanguard in place, and nothing installed names the source or
#     build tree;
#  2. a project of its own (tests/install_consumer, copied out of the repo) configures with
#     find_package(LeanGuard) against that prefix only, builds, and its checks against the
#     shipped files' own numbers pass (road curvature 1/R, safe speed sqrt(mu g R), ...);
#  3. an installed node finds its configs from the prefix: --help shows the prefix's
#     share/leanguard, and no installed program's --help names the source tree; LEANGUARD_CONFIG_DIR, when set, comes first; started
#     with LEANGUARD_CONFIG_DIR unset, road_map reads its shipped config and profiles from the
#     prefix and joins the domain;
#  4. `cpack -G DEB` makes one .deb whose contents hold bin/, share/leanguard and the package
#     config under /usr.
# The prefix, the consumer build and the package go to a scratch folder removed on exit.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
build="${1:?usage: install_consumer.sh BUILD_DIR}"
build="$(cd "$build" && pwd)"
repo="$(cd "$LG_REPO" && pwd)"
scratch="$(mktemp -d -t leanguard_install.XXXXXX)"
trap 'lg_stop_all >/dev/null 2>&1 || true; rm -rf "$scratch"' EXIT
prefix="$scratch/prefix"
share="$prefix/share/leanguard"

# Shows a step's log when it failed, then ends the test: the later steps need its result.
step() {
  local name="$1"; shift
  local t0=$SECONDS rc=0
  "$@" > "$LG_LOG_DIR/$name.log" 2>&1 || rc=$?
  echo "  ($name: $((SECONDS - t0)) s)"
  if [ "$rc" -ne 0 ]; then
    tail -n 40 "$LG_LOG_DIR/$name.log" >&2
    lg_fail "$name exits 0 (got $rc)"
    lg_finish
  fi
}

# 1. The install.
step install cmake --install "$build" --prefix "$prefix"
for file in bin/road_map bin/risk_estimator bin/warning_arbiter bin/road_tool bin/health_monitor \
            lib/cmake/LeanGuard/LeanGuardConfig.cmake include/components/road/road.hpp \
            include/components/common/config/config_dir.hpp include/leanguard_idl/RoadPosition.h \
            share/leanguard/nodes/road_map.yaml share/leanguard/dds/leanguard_profiles.xml \
            share/leanguard/ros2/leanguard_msgs/package.xml \
            share/leanguard/ros2/leanguard_msgs/msg/VehicleState.idl; do
  lg_check "installed: $file" test -e "$prefix/$file"
done
lg_check "installed: no build- or source-tree path in the exported CMake files" \
  bash -c '! grep -rlF "$1" "$2/lib/cmake"' _ "$repo" "$prefix"
# The configs' old default was the checkout's config/, compiled in; now no binary carries it.
lg_check "installed: no binary carries the checkout's config/ path" \
  bash -c '! grep -lF "$1/config" "$2"/bin/*' _ "$repo" "$prefix"

# 2. The consumer, outside the repository so that nothing can reach into it by accident.
cp -r "$repo/tests/install_consumer" "$scratch/consumer_src"
launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
step consumer_configure cmake -S "$scratch/consumer_src" -B "$scratch/consumer_build" \
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release -DCMAKE_EXPORT_COMPILE_COMMANDS=ON \
  "${launcher[@]}"
step consumer_build cmake --build "$scratch/consumer_build" -j2
lg_check "consumer: compiled against the prefix only (no source or build path in its commands)" \
  bash -c '! grep -F "$1" "$2/compile_commands.json" "$2"/CMakeFiles/install_consumer.dir/link.txt' \
  _ "$repo" "$scratch/consumer_build"
rc=0
env -u LEANGUARD_CONFIG_DIR "$scratch/consumer_build/install_consumer" \
  > "$LG_LOG_DIR/consumer_run.log" 2>&1 || rc=$?
sed 's/^/    /' "$LG_LOG_DIR/consumer_run.log"
lg_check "consumer: its checks pass (exit $rc)" test "$rc" -eq 0
lg_check "consumer: read the prefix's share/leanguard" \
  grep -qF "straight_circle_r60" "$LG_LOG_DIR/consumer_run.log"

# 3. An installed node's config lookup.
help="$(env -u LEANGUARD_CONFIG_DIR "$prefix/bin/road_map" --help 2>&1)"
lg_check "road_map --help: the default --config is the prefix's share/leanguard" \
  grep -qF "$share/nodes/road_map.yaml" <<< "$help"
lg_check "road_map --help: the default profiles are the prefix's share/leanguard" \
  grep -qF "$share/dds/leanguard_profiles.xml" <<< "$help"
lg_check "road_map --help: no source-tree path" bash -c '! grep -qF "$1" <<< "$2"' _ "$repo" "$help"
# Every installed program: --help works from the prefix and names no source-tree path.
for exe in "$prefix"/bin/*; do
  out="$(env -u LEANGUARD_CONFIG_DIR "$exe" --help 2>&1)" && rc=0 || rc=$?
  lg_check "${exe##*/} --help: exit 0 (got $rc), no source-tree path" \
    bash -c '[ "$1" -eq 0 ] && ! grep -qF "$2" <<< "$3"' _ "$rc" "$repo" "$out"
done
help_env="$(LEANGUARD_CONFIG_DIR="$scratch/elsewhere" "$prefix/bin/road_map" --help 2>&1)"
lg_check "road_map --help: LEANGUARD_CONFIG_DIR comes before the prefix" \
  grep -qF "$scratch/elsewhere/nodes/road_map.yaml" <<< "$help_env"
lg_start road_map env -u LEANGUARD_CONFIG_DIR "$prefix/bin/road_map" --log-level info
lg_check "road_map from the prefix, shipped config and profiles: joins the domain" \
  wait_for_line "joined domain" "$LG_LOG_DIR/road_map.log" 20
lg_check "road_map: its profiles came from the prefix" \
  grep -qF "$share/dds/leanguard_profiles.xml" "$LG_LOG_DIR/road_map.log"
rc=0
lg_stop road_map || rc=$?
lg_check "road_map: stops on SIGTERM with exit 0 (got $rc)" test "$rc" -eq 0
[ "$rc" -eq 0 ] || sed 's/^/    road_map: /' "$LG_LOG_DIR/road_map.log" >&2

# 4. The Debian package.
step cpack cpack -G DEB --config "$build/CPackConfig.cmake" -B "$scratch/package"
debs=("$scratch"/package/*.deb)
lg_check "cpack: one .deb (${debs[*]##*/})" test "${#debs[@]}" -eq 1 -a -f "${debs[0]}"
contents="$(dpkg-deb -c "${debs[0]}" 2>&1)"
for entry in ./usr/bin/road_map ./usr/share/leanguard/nodes/road_map.yaml \
             ./usr/lib/cmake/LeanGuard/LeanGuardConfig.cmake ./usr/include/components/road/road.hpp; do
  lg_check "deb: holds $entry" grep -qE " $entry\$" <<< "$contents"
done
lg_check "deb: Depends names the runtime libraries ($(dpkg-deb -f "${debs[0]}" Depends | cut -c1-60)...)" \
  bash -c 'dpkg-deb -f "$1" Depends | grep -q libfastrtps' _ "${debs[0]}"
lg_finish
