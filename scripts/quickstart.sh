#!/usr/bin/env bash
# Installs what is missing, builds, and runs the default job.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh --build-only
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
build/bin/swarm experiment all --out out/experiments
echo "Time series in out/experiments/"
