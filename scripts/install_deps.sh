#!/usr/bin/env bash
# Installs every Debian 12 package swima-swarm needs to build, test and benchmark.
# Idempotent: packages already present are skipped. This is the only place packages are named.
set -euo pipefail

build_pkgs=(
  build-essential cmake pkg-config clang-format
  cyclonedds-dev cyclonedds-tools          # DDS C API + idlc
  libbox2d-dev                             # pond physics (2.4)
  libeigen3-dev                            # mapping (GP regression)
  libompl-dev                              # path planning (1.5.2)
  libosmesa6-dev libglu1-mesa-dev          # offscreen rendering
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libspdlog-dev
  libpng-dev libcpp-httplib-dev libsqlite3-dev
  libturbojpeg0-dev                        # JPEG frames for the MJPEG stream
  libzstd-dev                              # MCAP chunk compression (mcap/)
  libwebsocketpp-dev libasio-dev           # Foxglove WebSocket server (mission_server/foxglove)
  openssl                                  # DDS Security credentials (scripts/make_security.sh)
  libgtest-dev libgmock-dev libbenchmark-dev
  clang libclang-rt-14-dev llvm            # sanitizer + libFuzzer build (build-san), symbolizer
)
test_pkgs=(
  libfastrtps-dev fastddsgen               # second DDS vendor for interop tests
  chromium                                 # headless browser for the web UI test
  time hyperfine                           # bench/
  python3-matplotlib                       # bench/scale plot (PNG)
  slurm-wlm munge                          # the one-node Slurm cluster of tests/cli/sweep_slurm_test.sh
)

want=("${build_pkgs[@]}")
if [[ "${1:-}" != "--build-only" ]]; then want+=("${test_pkgs[@]}"); fi

missing=()
for p in "${want[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]})); then
  echo "install_deps: installing ${missing[*]}" >&2
  SUDO=""
  if [[ $(id -u) -ne 0 ]]; then SUDO=sudo; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
else
  echo "install_deps: all packages present" >&2
fi
