#!/usr/bin/env bash
# Two builds of swarm (gcc and clang; issue #17, item 9) must agree: the default mission's
# first 60 s, seed 1, with byte-identical telemetry.csv and samples.csv. Until the OMPL
# sampler drew its x and y in one call's unsequenced arguments, clang's run left gcc's at
# t = 45.3 s (agent 4's commanded heading, 6.6354 against 6.63547 rad).
#
#   cross_compiler.sh SWARM_A SWARM_B MISSIONS_DIR
set -u
swarm_a=$1 swarm_b=$2 missions=$3
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../lib/dds_test_env.sh"
swima_lock_domain cross_compiler 1 230 $$
swima_work_dir cross_compiler

for b in a b; do
  bin_var=swarm_$b
  if [[ ! -x ${!bin_var} ]]; then
    echo "FAIL: no swarm binary at ${!bin_var} (the release build comes first: scripts/test.sh)" >&2
    exit 1
  fi
  if ! "${!bin_var}" run "$missions/pond_survey.yaml" --seed 1 --duration 60 --no-render --quiet \
    --domain "$domain" --out "$work/$b" >"$work/$b.log" 2>&1; then
    echo "FAIL: ${!bin_var} run (log below)" >&2; tail -20 "$work/$b.log" >&2; exit 1
  fi
done

status=0
for f in telemetry.csv samples.csv; do
  ha=$(sha256sum <"$work/a/$f") hb=$(sha256sum <"$work/b/$f")
  if [[ $ha != "$hb" ]]; then
    echo "FAIL: $f differs between $swarm_a and $swarm_b; first differing lines:" >&2
    diff "$work/a/$f" "$work/b/$f" | head -4 >&2
    status=1
  fi
done
rows=$(($(wc -l <"$work/a/telemetry.csv") - 1))
last_t=$(tail -1 "$work/a/telemetry.csv" | cut -d, -f3)
if [[ $rows -lt 4000 ]] || ! awk -v t="$last_t" 'BEGIN { exit !(t >= 59) }'; then
  echo "FAIL: telemetry has $rows rows to t = $last_t s (expected 60 s of 8 agents)" >&2
  status=1
fi
[[ $status == 0 ]] && echo "ok: $rows telemetry rows to t = $last_t s identical in both builds"
exit $status
