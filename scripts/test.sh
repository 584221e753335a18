#!/usr/bin/env bash
# Installs what is missing, builds with warnings as errors, and runs every test.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DSWIMA_WERROR=ON -DSWIMA_EXCLUDE=
cmake --build build -j"$(nproc)"
ctest --test-dir build --output-on-failure --timeout 900
