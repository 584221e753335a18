#!/usr/bin/env bash
# A longer fuzzing campaign for one libFuzzer target of tests/fuzz/ (ctest runs each only for
# SWIMA_FUZZ_SECONDS). Builds the clang sanitizer build in BUILD_DIR if needed.
#
#   scripts/fuzz.sh TARGET [SECONDS] [-- extra libFuzzer flags]
#   scripts/fuzz.sh fuzz_http_server 600
#   scripts/fuzz.sh all 120            # every target in turn
#
# New inputs collect in BUILD_DIR/tests/fuzz/work/TARGET/corpus, crashes in .../artifacts/.
# A crash input that shows a real bug belongs in tests/fuzz/corpus/TARGET/ with the fix, as
# the regression input (ctest replays the seed corpus first on every run).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
target=${1:?usage: scripts/fuzz.sh TARGET|all [SECONDS] [-- libFuzzer flags]}
seconds=${2:-300}
shift $(( $# >= 2 ? 2 : 1 ))
[[ ${1:-} == "--" ]] && shift
build=${BUILD_DIR:-build-san}
jobs=${JOBS:-$(nproc)}

source tests/sanitizers/env.sh
if [[ ! -f $build/CMakeCache.txt ]]; then
  CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DSWIMA_SANITIZE=address,undefined -DSWIMA_EXCLUDE=
fi

if [[ $target == all ]]; then
  targets=$(sed -n 's/^ *swima_fuzz_target(\(fuzz_[a-z_]*\).*/\1/p' tests/fuzz/CMakeLists.txt)
else
  targets=$target
fi
for t in $targets; do
  cmake --build "$build" -j"$jobs" --target "$t"
  work=$build/tests/fuzz/work/$t
  mkdir -p "$work/corpus" "$work/artifacts"
  dict=()
  d=$(sed -n "s/^ *swima_fuzz_target($t .*DICT \([a-z_.]*\).*/\1/p" tests/fuzz/CMakeLists.txt)
  [[ -n $d ]] && dict=(-dict="$root/tests/fuzz/$d")
  echo "== $t for $seconds s"
  "$build/bin/$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$work/artifacts/" "${dict[@]}" "$@" "$work/corpus" "tests/fuzz/corpus/$t"
done
