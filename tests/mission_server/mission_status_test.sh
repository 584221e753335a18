#!/usr/bin/env bash
# rt/swarm/mission_status from a live lockstep run (mission_server/server_status.cpp), read by
# `swarm echo mission_status`: one echo from before the run gets samples in time order, the
# last one done with report.json's end_reason; with the pond stopped mid-run (SIGSTOP: the
# server's step clock stands still) a late joiner gets at once the last sample the first echo
# got (transient-local); the recording's mission_status channel holds every sample sent.
# (record_mcap_test.mjs checks the once-a-second steps on the recording of a whole mission.)
#
#   mission_status_test.sh SWARM MISSIONS_DIR
set -u
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../lib/swarm_test_env.sh"
swima_swarm_test mission_status "$@"
sim=""
fail() { [[ -n $sim ]] && kill -CONT "$sim" 2>/dev/null; echo "FAIL: $*"; exit 1; }

"$swarm" echo mission_status --domain "$domain" --timeout 240 >"$work/early.jsonl" 2>"$work/early.err" &
early=$!
pids+=("$early")
"$swarm" run "$missions/single_agent.yaml" --lockstep --duration 120 --quiet --no-render \
  --domain "$domain" --out "$work/run" --record "$work/run.mcap" >"$work/run.log" 2>&1 &
run=$!
pids+=("$run")

for _ in $(seq 600); do (($(wc -l <"$work/early.jsonl") >= 3)) && break; sleep 0.05; done
(($(wc -l <"$work/early.jsonl") >= 3)) || fail "swarm echo got no 3 mission status samples in 30 s"
# the pond is a child of the `swarm run` this test started: found by parent pid, stopped by pid
sim=$(ps -o pid=,args= --ppid "$run" | awk '$3 == "sim" {print $1}')
[[ -n $sim ]] || fail "no sim process (run over already?)"
kill -STOP "$sim"
# the last sample sent before the stop reaches the early echo (reliable): wait until it is quiet
lines=-1
while [[ $lines != $(wc -l <"$work/early.jsonl") ]]; do lines=$(wc -l <"$work/early.jsonl"); sleep 1; done
"$swarm" echo mission_status --domain "$domain" --count 1 --timeout 10 >"$work/late.jsonl" 2>&1 ||
  fail "the late joiner got nothing: $(cat "$work/late.jsonl")"
kill -CONT "$sim"
sim=""
swima_reap "$run" || { tail -20 "$work/run.log"; fail "swarm run"; }
for _ in $(seq 100); do grep -q '"done":true' "$work/early.jsonl" && break; sleep 0.1; done
kill "$early"
swima_reap "$early"

python3 - "$work" <<'PY'
import json, sys
work = sys.argv[1]
early = [json.loads(l) for l in open(f"{work}/early.jsonl")]
late = [json.loads(l) for l in open(f"{work}/late.jsonl")]
r = json.load(open(f"{work}/run/report.json"))
paused_at = [s for s in early if s["time_s"] <= late[0]["time_s"]]
print("early echo: %d samples, %.1f..%.1f s; late joiner: %s; report: %s at %.1f s, %d sent, %s recorded"
      % (len(early), early[0]["time_s"], early[-1]["time_s"], late[0], r["end_reason"], r["sim_time_s"],
         r["dds"]["status_sent"], r["record"]["messages"].get("/swarm/mission_status")))
def check(ok, what):
    if not ok:
        print("FAIL: " + what); sys.exit(1)
check(len(late) == 1 and late[0] == paused_at[-1] and not late[0]["done"],
      "the late joiner's sample is the last one sent before the pond stopped")
check(all(b["time_s"] >= a["time_s"] for a, b in zip(early, early[1:])), "samples in time order")
check(all(s["agents_total"] == 1 and s["phase"] in ("surveying", "adaptive", "homing", "parked")
          for s in early[:-1]), "phases and agent counts of the running samples")
last = early[-1]
check(last["done"] and last["phase"] == "done" and last["end_reason"] == r["end_reason"] and
      abs(last["time_s"] - r["sim_time_s"]) < 1e-9, "the last sample ends the run as report.json does")
check(r["dds"]["status_sent"] >= r["sim_time_s"] - 1 and
      r["record"]["messages"]["/swarm/mission_status"] == r["dds"]["status_sent"],
      "one sample a simulated second at least, each one recorded")
print("ok")
PY
