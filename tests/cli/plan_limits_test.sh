#!/usr/bin/env bash
# issue #17 item 2: a survey the planner cannot finish ends the run with a message, not a stall.
#   1. survey.swath_m: 0.000001 on the default pond: the loader refuses it (exit 2) with the lane
#      count, before any process starts;
#   2. a survey whose planning outlasts survey.plan_time_limit_s: `swarm run` exits non-zero and
#      says the limit was exceeded (the mission server's error), long before the 120 s timeout.
set -u
swarm=$1 missions=$2
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../lib/dds_test_env.sh"
swima_lock_domain plan_limits 1 230 $$
swima_work_dir plan_limits
fail=0

sed 's/^  swath_m: 0.12 /  swath_m: 0.000001 /' "$missions/pond_survey.yaml" > "$work/tiny_swath.yaml"
grep -q '^  swath_m: 0.000001 ' "$work/tiny_swath.yaml" || { echo "FAIL: no swath_m line to edit"; exit 1; }
timeout 120 "$swarm" run "$work/tiny_swath.yaml" --quiet --domain "$domain" --out "$work/a" \
  2> "$work/a.err"
rc=$?
cat "$work/a.err"
if [[ $rc -ne 2 ]] || ! grep -q "tiny_swath.yaml:[0-9]*:[0-9]*: survey.swath_m: a 1e-06 m swath over the .* survey region makes up to .* lanes (at most 2000)" "$work/a.err"; then
  echo "FAIL: tiny swath: exit $rc, expected 2 and the lane count"; fail=1
else
  echo "ok: tiny swath refused by the loader (exit 2)"
fi

# a 1 ms limit: the default survey at a 0.02 m swath (about 110 lanes) takes far longer to plan
sed -e 's/^  swath_m: 0.12 /  swath_m: 0.02\n  plan_time_limit_s: 0.001\n  #/' \
  "$missions/pond_survey.yaml" > "$work/slow_plan.yaml"
grep -q '^  plan_time_limit_s: 0.001' "$work/slow_plan.yaml" || { echo "FAIL: no limit line"; exit 1; }
timeout 120 "$swarm" run "$work/slow_plan.yaml" --quiet --domain "$domain" --out "$work/b" \
  2> "$work/b.err"
rc=$?
cat "$work/b.err"
if [[ $rc -eq 0 || $rc -eq 124 ]] ||
   ! grep -q "planning exceeded its time limit of 0.001 s (survey.plan_time_limit_s)" "$work/b.err"; then
  echo "FAIL: plan time limit: exit $rc, expected a failure naming survey.plan_time_limit_s"; fail=1
else
  echo "ok: planning past survey.plan_time_limit_s ends the run (exit $rc)"
fi
exit $fail
