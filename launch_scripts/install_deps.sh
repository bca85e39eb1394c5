#!/usr/bin/env bash
# Installs LeanGuard's build, test and run dependencies from Debian 12's packages. Idempotent:
# packages already present are left alone and apt-get runs only when something is missing.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools libssl-dev   # Fast DDS 2.9 + codegen + CLI
  default-jre-headless                                                 # fastddsgen runs on Java
  cyclonedds-dev cyclonedds-tools                                      # 2nd DDS vendor (interop test; idlc)
  libeigen3-dev libyaml-cpp-dev libsundials-dev libtinyxml2-dev        # maths, config, ODEs, XML
  libcli11-dev libspdlog-dev libfmt-dev                                # flags, logging
  googletest libgtest-dev                                              # tests
  clang libclang-rt-14-dev llvm                                        # sanitizers, libFuzzer, symbolizer
  gnuplot-nox                                                          # plots
  tcpdump iproute2 procps                                              # traffic checks, netns, ps
  nftables                                                             # packet loss and partitions between netns hosts
  gdb                                                                  # stacks of a process that ignores SIGTERM
  python3                                                              # idl/ros2_package.py (the ROS 2 interface package)
  openssl                                                              # make_certs.sh (DDS Security)
)

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "install_deps: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
