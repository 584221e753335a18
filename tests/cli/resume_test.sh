#!/usr/bin/env bash
# Nothing lost, and resume (issue #8): kill -9 of the server at random times, each run resumed
# with `swarm run --resume DIR`; a server_crash fault with a restart; bad --resume inputs.
# Real binaries, real DDS on loopback, lockstep. Usage: resume_test.sh SWARM MISSIONS_DIR [SEED]
set -u
swarm=$1 missions=$2
seed=${3:-$(( $$ % 1000 ))}
RANDOM=$seed
fail=0
ok() { echo "ok   $*"; }
bad() { echo "FAIL $*"; fail=1; }
tmp=$(mktemp -d)
domain=$(( 210 + ($$ % 10) ))  # this test's DDS domains: 210-219
trap 'rm -rf "$tmp"' EXIT
mission="$missions/pond_survey.yaml"
dur=300
echo "random seed $seed, DDS domain $domain"

# every (agent_id, seq) from 1 to the agent's samples_sent, once; and the same file as a reference
check_samples() {  # DIR [REFERENCE_DIR]
  python3 - "$@" <<'PY'
import csv, json, sys
d = sys.argv[1]
sent = {a["id"]: a["samples_sent"] for a in json.load(open(d + "/sim_report.json"))["agents"]}
rows = [(int(r["agent_id"]), int(r["seq"])) for r in csv.DictReader(open(d + "/samples.csv"))]
dups = len(rows) - len(set(rows))
missing = sum(1 for a, n in sent.items() for s in range(1, n + 1) if (a, s) not in set(rows))
extra = sum(1 for a, s in set(rows) if not 1 <= s <= sent.get(a, 0))
same = ""
if len(sys.argv) > 2:
    same = ", identical to the uninterrupted run" if open(d + "/samples.csv").read() == \
        open(sys.argv[2] + "/samples.csv").read() else ", DIFFERENT from the uninterrupted run"
print("%d samples of %d sent: %d missing, %d duplicated, %d unknown%s"
      % (len(rows), sum(sent.values()), missing, dups, extra, same))
sys.exit(0 if missing == dups == extra == 0 and "DIFFERENT" not in same else 1)
PY
}
report_field() { python3 -c "import json,sys; r=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))" "$@"; }

# --- an uninterrupted reference run
"$swarm" run "$mission" --duration $dur --quiet --no-render --domain $domain --out "$tmp/ref" \
  || bad "reference run"

# --- three runs, the server killed with SIGKILL at a random moment, each resumed
for i in 1 2 3; do
  d="$tmp/kill$i"
  "$swarm" run "$mission" --duration $dur --quiet --no-render --domain $domain --out "$d" \
    2>"$d.err" &
  run=$!
  # wait until the server has logged a few steps, then a random 0-2 s of the run (about 4 s)
  for _ in $(seq 200); do
    [[ $(stat -c %s "$d/mission.log" 2>/dev/null || echo 0) -gt 20000 ]] && break; sleep 0.05
  done
  sleep "$(( RANDOM % 2 )).$(( RANDOM % 10 ))$(( RANDOM % 10 ))"
  server=$(pgrep -P $run -f "swarm server" | head -1)
  if [[ -z "$server" ]]; then bad "kill $i: no server process to kill (run over already?)"; wait $run; continue; fi
  kill -9 "$server"
  wait $run; rc=$?
  [[ $rc -ne 0 ]] && grep -q -- "--resume $d" "$d.err" \
    && ok "kill $i: swarm run exits $rc and says: $(grep -- --resume "$d.err" | head -1)" \
    || bad "kill $i: rc=$rc $(cat "$d.err")"
  [[ $i -eq 2 ]] && printf 'torn!!' >> "$d/mission.log"  # a half-written last record
  "$swarm" run --resume "$d" --domain $domain --quiet || bad "kill $i: resume failed"
  at=$(report_field "$d/report.json" 'r["resumed_from_step"]')
  line=$(report_field "$d/report.json" '"mismatches: %d commands, %d samples; %d torn bytes dropped" % (r["resume"]["server"]["command_mismatches"], r["resume"]["server"]["sample_mismatches"], r["resume"]["server"]["log_dropped_bytes"])')
  if out=$(check_samples "$d" "$tmp/ref"); then
    ok "kill $i at simulated t=$(( at / 10 )).$(( at % 10 )) s (step $at), resumed: $out; $line"
  else
    bad "kill $i at step $at: $out; $line"
  fi
  cmp -s "$d/telemetry.csv" "$tmp/ref/telemetry.csv" && ok "kill $i: telemetry.csv identical too" \
    || bad "kill $i: telemetry.csv differs from the uninterrupted run"
  [[ "$line" == "mismatches: 0 commands, 0 samples"* ]] || bad "kill $i: $line"
  [[ $i -ne 2 || "$line" != *"; 0 torn bytes dropped" ]] || bad "kill 2: the torn tail was not dropped"
done

# --- a server_crash fault without a restart: non-zero; --resume goes on past the crash time
d="$tmp/crash"
"$swarm" run "$mission" --duration $dur --quiet --no-render --domain $domain --out "$d" \
  --fault server_crash@50 2>"$d.err"
rc=$?
[[ $rc -ne 0 ]] && grep -q "server_crash fault without restart_after_s" "$d.err" \
  && ok "server_crash@50 without restart: exit $rc" || bad "server_crash@50: rc=$rc $(cat "$d.err")"
"$swarm" run --resume "$d" --domain $domain --quiet 2>"$d.err2" && out=$(check_samples "$d" "$tmp/ref") \
  && ok "server_crash@50, resumed from step $(report_field "$d/report.json" 'r["resumed_from_step"]'): $out" \
  || bad "server_crash@50 resume: $(cat "$d.err2") ${out:-}"

# --- the default mission with a server_crash fault and a restart: a correct report, nothing lost
"$swarm" run "$mission" --quiet --domain $domain --out "$tmp/def" || bad "default mission"
d="$tmp/restart"
if "$swarm" run "$mission" --quiet --domain $domain --out "$d" \
     --fault "server_crash,restart_after_s=2@150" 2>"$d.err"; then
  ok "default mission with server_crash,restart_after_s=2@150: exit 0"
else
  bad "default mission with a server restart: $(cat "$d.err")"
fi
python3 - "$d/report.json" "$tmp/def/report.json" <<'PY' || fail=1
import json, sys
r = json.load(open(sys.argv[1])); ref = json.load(open(sys.argv[2]))
s = r["survey"]; res = r["resume"]
print("restart: end %s at %.1f s, coverage %.3f (uninterrupted %.3f), nrmse %.4f, crashes %d, "
      "restarts %d, resumed from step %d, samples %d/%d"
      % (r["end_reason"], r["sim_time_s"], s["coverage_fraction"],
         ref["survey"]["coverage_fraction"], s["map_nrmse"], res["server_crashes"],
         res["server_restarts"], r["resumed_from_step"], r["dds"]["samples_received"],
         r["dds"]["samples_sent"]))
assert res["server_crashes"] == 1 and res["server_restarts"] == 1, res
assert r["resumed_from_step"] >= 1490, "the crash was at 150 s"
assert s["coverage_fraction"] >= 0.90, "coverage"
assert r["dds"]["samples_received"] == r["dds"]["samples_sent"] > 0, "samples lost"
assert res["server"]["command_mismatches"] == 0 and res["server"]["sample_mismatches"] == 0
assert r["end_reason"] == ref["end_reason"] and r["sim_time_s"] == ref["sim_time_s"], "other end"
print("ok   server_crash with restart: report correct")
PY
out=$(check_samples "$d" "$tmp/def") && ok "server_crash with restart: $out" || bad "restart: $out"

# --- bad --resume inputs: exit 2 and a message naming the file and the problem
mkdir -p "$tmp/nolog" "$tmp/magic" "$tmp/version" "$tmp/header"
printf 'hello, this is not a log' > "$tmp/magic/mission.log"
head -c 16 "$tmp/ref/mission.log" | python3 -c "import sys; b=bytearray(sys.stdin.buffer.read()); b[8]=99; sys.stdout.buffer.write(b)" > "$tmp/version/mission.log"
head -c 40 "$tmp/ref/mission.log" > "$tmp/header/mission.log"
for case in "missing:$tmp/missing:no such directory" "nolog:$tmp/nolog:no mission log" \
            "magic:$tmp/magic:not a swima mission log" "version:$tmp/version:format version 99" \
            "header:$tmp/header:corrupt header"; do
  IFS=: read -r name dir want <<<"$case"
  out=$("$swarm" run --resume "$dir" --quiet 2>&1); rc=$?
  if [[ $rc -eq 2 && "$out" == *"$want"* && "$out" == *"$dir"* ]]; then ok "--resume $name: exit 2: $out"
  else bad "--resume $name: rc=$rc: $out"; fi
done
out=$("$swarm" run --resume "$tmp/ref" --seed 3 --quiet 2>&1); rc=$?
[[ $rc -eq 2 && "$out" == *"--seed"* ]] && ok "--resume with --seed: exit 2: $out" || bad "--resume --seed: rc=$rc $out"
exit $fail
