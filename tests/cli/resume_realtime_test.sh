#!/usr/bin/env bash
# Issue #17 item 10: a fast real-time run resumes. `swarm run --realtime 20` (the default
# mission, rendering on), its server killed with SIGKILL 12 s (wall) in, then
# `swarm run --resume DIR`. A real-time server that falls behind the pond decides only the
# newest clock it has, so its mission.log skips steps; the resume must take that log (it was
# refused: "step 3 follows step 1 (a lockstep log has no gaps)"), the pond holding the last
# command over each skipped step, and lose nothing: every sample the pond sent is received,
# and the resumed run goes on to its end. Usage: resume_realtime_test.sh SWARM MISSIONS_DIR
set -u
swarm=$1 missions=$2
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../lib/dds_test_env.sh"
swima_lock_domain resume_realtime 1 230 $$
swima_work_dir resume_realtime
d="$work/run"

"$swarm" run "$missions/pond_survey.yaml" --realtime 20 --quiet --domain "$domain" --out "$d" \
  2>"$work/run.err" &
run=$!
pids+=("$run")
sleep 12
# the server is a child of the `swarm run` this test started: found by parent pid, killed by pid
server=$(ps -o pid=,args= --ppid "$run" | awk '$3 == "server" {print $1}')
[[ -n "$server" ]] || { echo "FAIL: no server process 12 s in (run over already?)"; cat "$work/run.err"; exit 1; }
kill -9 "$server"
wait "$run"
rc=$?
[[ $rc -ne 0 ]] && grep -q -- "--resume $d" "$work/run.err" ||
  { echo "FAIL: killed run: rc=$rc"; cat "$work/run.err"; exit 1; }
echo "server killed 12 s in: swarm run exits $rc and says: $(grep -- --resume "$work/run.err" | head -1)"

"$swarm" run --resume "$d" --domain "$domain" --quiet >"$work/resume.log" 2>&1 ||
  { echo "FAIL: swarm run --resume $d"; tail -20 "$work/resume.log"; exit 1; }

python3 - "$d/report.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
res, dds = r["resume"], r["dds"]
pond_steps, server_steps = res["replayed_steps"], res["server"]["replayed_steps"]
print("resumed from step %d: the log holds %d of its %d steps; end %s at %.1f s, coverage %.3f, "
      "samples %d of %d received" % (r["resumed_from_step"], server_steps, pond_steps,
      r["end_reason"], r["sim_time_s"], r["survey"]["coverage_fraction"],
      dds["samples_received"], dds["samples_sent"]))
assert r["mode"] == "realtime", r["mode"]
# 12 s at 20x is up to 240 simulated seconds; less the start-up (planning, discovery)
assert pond_steps >= 200, "the server logged too little before the kill to test a resume"
assert server_steps < pond_steps, \
    "the log has no gaps: the server kept up, so this run does not test a real-time log's gaps"
# the resumed run goes on to its end: survey complete, or its time limit (real time at 20x on
# two loaded cores guides late: seen 873.9 s to complete, and once 0.966 coverage at 1800 s)
assert r["end_reason"] == "survey_complete" or \
    (r["end_reason"] == "time_limit" and r["sim_time_s"] >= 1800 - 0.1), \
    "the resumed run did not reach its end: %s at %.1f s" % (r["end_reason"], r["sim_time_s"])
assert dds["samples_received"] == dds["samples_sent"] > 0, "samples lost"
print("ok")
PY
