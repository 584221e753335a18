#!/usr/bin/env bash
# Installs what is missing, builds with warnings as errors, and runs every test.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DSWIMA_WERROR=ON -DSWIMA_EXCLUDE=
cmake --build build -j"$(nproc)"
# tests take their own DDS domains (tests/dds/test_domain.h); timing-bound ones are RUN_SERIAL
ctest --test-dir build --output-on-failure --timeout 900 -j"$(nproc)"

# Sanitizer stage (SWIMA_TEST_SANITIZE=0 skips it): the whole project again with clang, ASan and
# UBSan on every target (cmake/swima_sanitize.cmake) in its own build dir, which also builds the
# libFuzzer targets of tests/fuzz/ (each a bounded ctest run, label "fuzz"); then every test
# under it. Suppressions for third-party code: tests/sanitizers/.
if [[ ${SWIMA_TEST_SANITIZE:-1} != 0 ]]; then
  source tests/sanitizers/env.sh
  # bench/ has no tests: left out to save build time; -O1 and line tables only (what ASan's
  # reports need) build much faster than -O2 -g on 2 cores
  CC=clang CXX=clang++ cmake -S . -B build-san -DCMAKE_BUILD_TYPE= -DCMAKE_C_FLAGS=-O1 \
    -DCMAKE_CXX_FLAGS=-O1 -DSWIMA_WERROR=ON -DSWIMA_SANITIZE=address,undefined -DSWIMA_EXCLUDE=bench \
    -DSWIMA_OTHER_SWARM="$PWD/build/bin/swarm"  # determinism.cross_compiler: gcc against clang
  cmake --build build-san -j"$(nproc)"
  # tests take their own DDS domains (tests/dds/test_domain.h), so they may run side by side
  # -LE no_sanitize: tests whose assertions are figures of the release (gcc) build; each label
  # says why next to its add_test
  ctest --test-dir build-san --output-on-failure --timeout 900 -j"$(nproc)" -LE no_sanitize
fi
