#!/usr/bin/env bash
# swarm run: outputs, lockstep reproducibility under load, bad mission files, a dying process.
set -u
swarm=$1 missions=$2
fail=0
ok() { echo "ok   $*"; }
bad() { echo "FAIL $*"; fail=1; }
tmp=$(mktemp -d)
domain=$(( ($$ % 150) + 60 ))
cleanup() { [[ -n "${burn:-}" ]] && kill "$burn" 2>/dev/null; rm -rf "$tmp"; }
trap cleanup EXIT

strip_timing() { python3 -c "import json,sys; r=json.load(open(sys.argv[1])); r.pop('timing',None); print(json.dumps(r,sort_keys=True))" "$1"; }

# two lockstep runs with the same seed, the second with the other core busy
"$swarm" run "$missions/pond_survey.yaml" --duration 60 --quiet --domain $domain --out "$tmp/a" || bad "run a"
( while :; do :; done ) & burn=$!
"$swarm" run "$missions/pond_survey.yaml" --duration 60 --quiet --domain $domain --out "$tmp/b" || bad "run b"
kill $burn; burn=""
"$swarm" run "$missions/pond_survey.yaml" --duration 60 --quiet --domain $domain --seed 2 --out "$tmp/c" || bad "run c"
grep -q "data:image/png;base64" "$tmp/a/report.html" && ! grep -qE "(src|href)=['\"]https?:" "$tmp/a/report.html" \
  && ok "report.html is self-contained with inline screenshots" || bad "report.html"
for f in report.json telemetry.csv samples.csv map_estimate.csv final.png map.png; do [[ -s "$tmp/a/$f" ]] && ok "writes $f" || bad "no $f"; done
[[ "$(strip_timing "$tmp/a/report.json")" == "$(strip_timing "$tmp/b/report.json")" ]] && ok "same seed, same report (other core busy)" || bad "reports differ"
cmp -s "$tmp/a/telemetry.csv" "$tmp/b/telemetry.csv" && ok "same seed, same telemetry.csv" || bad "telemetry differs"
cmp -s "$tmp/a/samples.csv" "$tmp/b/samples.csv" && ok "same seed, same samples.csv" || bad "samples differ"
[[ "$(strip_timing "$tmp/a/report.json")" != "$(strip_timing "$tmp/c/report.json")" ]] && ok "other seed, other report" || bad "seed ignored"
python3 - "$tmp/a/report.json" <<'PY' || fail=1
import json, sys
r = json.load(open(sys.argv[1]))
for k in ("mission", "seed", "mode", "sim_time_s", "end_reason", "agents", "survey", "dds", "timing"):
    assert k in r, k
for a in r["agents"]:
    for k in ("id", "distance_m", "energy_j", "brownouts", "final_state", "firmware_state",
              "distance_to_retrieval_m", "time_stalled_s", "obstacle_contacts"):
        assert k in a, k
    assert a["final_state"] in ("retrieved", "stopped", "lost", "browned_out"), a["final_state"]
# survey.agents_retrieved counts the agents that ended retrieved
assert r["survey"]["agents_retrieved"] == sum(a["final_state"] == "retrieved" for a in r["agents"])
assert r["dds"]["samples_received"] == r["dds"]["samples_sent"] > 0, r["dds"]
assert abs(r["sim_time_s"] - 60) < 1e-6
print("ok   report.json fields; every sample sent was received")
PY

# broken mission files: exit 2 and a message naming the file and the key
printf 'pond: [1, 2\n' > "$tmp/syntax.yaml"
printf 'name: n\npond:\n  boundary: [[0,0],[1,0],[1,1],[0,1]]\nagents:\n  count: -3\n  placement: {rule: grid}\n' > "$tmp/negative.yaml"
printf 'name: u\npond:\n  boundary: [[0,0],[1,0],[1,1],[0,1]]\nagents:\n  count: 2\n  colour: red\n' > "$tmp/unknown.yaml"
: > "$tmp/empty.yaml"
for f in syntax negative unknown empty missing; do
  out=$("$swarm" run "$tmp/$f.yaml" --quiet --domain $domain --out "$tmp/x" 2>&1); rc=$?
  want="$f.yaml"; [[ $f == negative ]] && want="agents.count"; [[ $f == unknown ]] && want="colour"
  if [[ $rc -eq 2 && "$out" == *"$f.yaml"* && "$out" == *"$want"* ]]; then ok "bad file $f: exit 2: ${out%%$'\n'*}"; else bad "bad file $f: rc=$rc: $out"; fi
done
out=$("$swarm" run "$missions/pond_survey.yaml" --agents -1 --quiet 2>&1); [[ $? -eq 2 ]] && ok "negative --agents: exit 2" || bad "negative --agents: $out"
# the real-time range is the one of mission/clock_limits.h (issue #17 item 7: 1e-300 was taken)
out=$("$swarm" run "$missions/pond_survey.yaml" --realtime 1e-300 --quiet 2>&1); rc=$?
[[ $rc -eq 2 && "$out" == *"real-time factor must be in"* ]] && ok "--realtime 1e-300: exit 2: ${out%%$'\n'*}" || bad "--realtime 1e-300: rc=$rc $out"

# the server dies: swarm run notices, stops the pond, names the dead one, exits non-zero
"$swarm" run "$missions/pond_survey.yaml" --realtime 1 --duration 60 --quiet --domain $domain --out "$tmp/d" 2>"$tmp/d.err" &
run=$!
sleep 3
# a run holds its domain's lock file, so a sweep (cli/sweep_domain.h) never takes the same domain
if flock -n "/tmp/swima-dds-domain-$domain.lock" true; then bad "swarm run --domain $domain does not hold the domain's lock"; else ok "swarm run holds the lock of domain $domain"; fi
# the server is a child of the `swarm run` this test started: found by parent pid, killed by pid
server_pid=$(ps -o pid=,args= --ppid "$run" | awk '$3 == "server" {print $1}')
[[ -n "$server_pid" ]] && kill -9 $server_pid
start=$(date +%s)
wait $run; rc=$?
took=$(( $(date +%s) - start ))
if [[ $rc -ne 0 && $took -le 10 ]] && grep -q "mission server" "$tmp/d.err"; then ok "server killed: exit $rc after ${took}s: $(head -1 "$tmp/d.err")"; else bad "server killed: rc=$rc took=${took}s $(cat "$tmp/d.err")"; fi
exit $fail
