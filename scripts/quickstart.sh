#!/usr/bin/env bash
# Installs what is missing, builds, and runs the default mission (missions/pond_survey.yaml).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh --build-only
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)" --target swarm
build/bin/swarm run missions/pond_survey.yaml --out out
echo "Results in out/: report.json, telemetry.csv, samples.csv"
