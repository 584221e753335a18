#!/usr/bin/env bash
# The mission file's clock decides the run's mode (it was read and then ignored: a mission
# saying `mode: realtime` ran in lockstep): fault_drill.yaml says realtime at 4x, so its
# report.json says mode realtime; --lockstep replaces it; --lockstep with --realtime is refused.
set -u
swarm=$1 missions=$2
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../lib/dds_test_env.sh"
swima_lock_domain mission_clock 1 230 $$
swima_work_dir mission_clock
fail=0

mode_of() {  # report.json's mode
  python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["mode"])' "$1/report.json"
}
"$swarm" run "$missions/fault_drill.yaml" --duration 4 --no-render --quiet --domain "$domain" \
  --out "$work/file" >"$work/file.log" 2>&1 || { echo "FAIL: fault_drill run: rc $?"; cat "$work/file.log"; fail=1; }
got=$(mode_of "$work/file" 2>&1)
echo "fault_drill.yaml (clock.mode realtime): report.json mode $got"
[ "$got" = realtime ] || { echo "FAIL: the mission's clock was ignored"; fail=1; }

"$swarm" run "$missions/fault_drill.yaml" --duration 4 --no-render --quiet --lockstep \
  --domain "$domain" --out "$work/lock" >"$work/lock.log" 2>&1 || { echo "FAIL: --lockstep run: rc $?"; cat "$work/lock.log"; fail=1; }
got=$(mode_of "$work/lock" 2>&1)
echo "fault_drill.yaml --lockstep: report.json mode $got"
[ "$got" = lockstep ] || { echo "FAIL: --lockstep did not replace the mission's clock"; fail=1; }

"$swarm" run "$missions/pond_survey.yaml" --lockstep --realtime 2 --out "$work/both" \
  >"$work/both.log" 2>&1
rc=$?
echo "--lockstep --realtime 2: rc $rc: $(head -c 200 "$work/both.log")"
[ "$rc" -ne 0 ] && grep -q -- "--lockstep excludes --realtime\|--realtime excludes --lockstep" "$work/both.log" ||
  { echo "FAIL: --lockstep with --realtime not refused clearly"; fail=1; }
exit $fail
