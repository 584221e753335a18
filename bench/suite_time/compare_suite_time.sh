#!/usr/bin/env bash
# The release suite's ctest time at BASE_COMMIT and at HEAD, side by side in one run (issue #13:
# "the suite does not get slower by more than 5 %"). Both commits are exported (git archive) into
# one scratch directory, configured and built the way scripts/test.sh's release stage does, and
# the tests both suites share run alternately base, head, base, head... K times each, with CI's
# ctest flags. DDS tests of the two sides never run at the same time: one ctest runs at a time.
#
#   compare_suite_time.sh BASE_COMMIT [--runs K] [--tests REGEX] [--out DIR]
#
#   --runs K       rounds of the common set per side (default 3)
#   --tests REGEX  only the tests matching REGEX (ctest -R), to try the script quickly
#   --out DIR      where suite_time.{md,json} go (default bench/results of this tree)
#
# Order: the whole base suite once (its failures leave the common set), K alternating rounds of
# the common set, the whole head suite once. The results are rewritten after every ctest run, so
# an interrupted measurement leaves the rounds it finished. Runs itself under nice -n 10.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repo=$(git -C "$here" rev-parse --show-toplevel)

if (($(nice) < 10)); then exec nice -n $((10 - $(nice))) bash "$0" "$@"; fi

usage() { echo "usage: $0 BASE_COMMIT [--runs K] [--tests REGEX] [--out DIR]" >&2; exit 2; }
(($# >= 1)) || usage
base_arg=$1; shift
runs=3 tests_regex='' out_dir=$repo/bench/results
while (($#)); do
  case $1 in
    --runs) runs=${2:?}; shift 2 ;;
    --tests) tests_regex=${2:?}; shift 2 ;;
    --out) out_dir=${2:?}; shift 2 ;;
    *) usage ;;
  esac
done
[[ $runs =~ ^[1-9][0-9]*$ ]] || usage
base_rev=$(git -C "$repo" rev-parse --verify "$base_arg^{commit}")
head_rev=$(git -C "$repo" rev-parse HEAD)
jobs=$(nproc)  # as CI: scripts/test.sh runs ctest -j"$(nproc)"
ctest_flags=(--output-on-failure --timeout 900 -j"$jobs")

# ccache keys hold paths relative to CCACHE_BASEDIR: the scratch trees must sit below it to hit
# the cache the worktrees filled
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-/work}
scratch=$(mktemp -d "${SUITE_TIME_TMPDIR:-$CCACHE_BASEDIR}/suite_time.XXXXXX")
trap 'rm -rf -- "$scratch"' EXIT
mkdir -p "$scratch/runs" "$out_dir"
load_start=$(uptime)
echo "scratch $scratch; base ${base_rev:0:7}, head ${head_rev:0:7}; load: $load_start"

launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
for side in base head; do
  rev=${side}_rev
  mkdir "$scratch/$side"
  git -C "$repo" archive "${!rev}" | tar -x -C "$scratch/$side"
  echo "building $side (log: $scratch/$side/build.log)"
  # the release stage of scripts/test.sh (its install_deps step is left out: nothing to install)
  if ! { cmake -S "$scratch/$side" -B "$scratch/$side/build" -DCMAKE_BUILD_TYPE=Release \
           -DSWIMA_WERROR=ON -DSWIMA_EXCLUDE= "${launcher[@]}" &&
         cmake --build "$scratch/$side/build" -j"$jobs"; } >"$scratch/$side/build.log" 2>&1; then
    echo "FAIL: $side does not build; last lines:" >&2; tail -20 "$scratch/$side/build.log" >&2
    exit 1
  fi
done

# test names of one side, one a line (ctest -N: "  Test  #12: name")
list_tests() {
  ctest --test-dir "$scratch/$1/build" -N ${tests_regex:+-R "$tests_regex"} |
    sed -n 's/^ *Test *#[0-9]*: //p' | sort
}
list_tests base >"$scratch/base.tests"
list_tests head >"$scratch/head.tests"
comm -12 "$scratch/base.tests" "$scratch/head.tests" >"$scratch/common.tests"
echo "tests: base $(wc -l <"$scratch/base.tests"), head $(wc -l <"$scratch/head.tests")," \
  "common $(wc -l <"$scratch/common.tests")"

# ctest -R for exactly the names in a file
exact_regex() { python3 -c 'import re,sys; print("^(" + "|".join(re.escape(l.strip()) for l in open(sys.argv[1]) if l.strip()) + ")$")' "$1"; }

# run_ctest SIDE LABEL NAMES_FILE: one ctest run, its wall time and per-test junit in runs/
run_ctest() {
  local side=$1 label=$2 names=$3 t0 t1 rc=0
  local stem=$scratch/runs/$label
  cat /proc/loadavg >"$stem.load_before"
  t0=$(date +%s.%N)
  ctest --test-dir "$scratch/$side/build" "${ctest_flags[@]}" -R "$(exact_regex "$names")" \
    --output-junit "$stem.xml" >"$stem.log" 2>&1 || rc=$?
  t1=$(date +%s.%N)
  cat /proc/loadavg >"$stem.load_after"
  echo "$side $label $t0 $t1 $rc" >>"$scratch/runs/index"
  echo "$(date -u +%H:%M:%S) $label: $(python3 -c "print(f'{$t1 - $t0:.1f}')") s, ctest rc $rc"
}

report() {
  python3 "$here/summarise.py" --scratch "$scratch" --out "$out_dir" --runs "$runs" \
    --base "$base_rev" --head "$head_rev" --ctest-flags "${ctest_flags[*]}" \
    --tests-regex "$tests_regex" --load-start "$load_start" --load-end "$(uptime)" "$@"
}

run_ctest base whole_base "$scratch/base.tests"
# tests failing on the base commit leave the common set (summarise.py lists them)
python3 "$here/summarise.py" --failed-of "$scratch/runs/whole_base.xml" >"$scratch/base_failed.tests"
grep -vxF -f "$scratch/base_failed.tests" "$scratch/common.tests" >"$scratch/measured.tests" || true
for ((k = 1; k <= runs; k++)); do
  run_ctest base "common_base_$k" "$scratch/measured.tests"
  run_ctest head "common_head_$k" "$scratch/measured.tests"
  report --partial || echo "summarise.py failed (the runs go on)" >&2
done
run_ctest head whole_head "$scratch/head.tests"
report
echo "load at end: $(uptime)"
