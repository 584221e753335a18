#!/usr/bin/env bash
# Issue #17 item 6: a compacted mission log resumes with nothing lost. The default mission
# with outputs.log_checkpoint_every_s: 10 (the server checkpoints its state to mission.ckpt and
# compacts mission.log every 10 simulated s): (1) run through, its outputs are those of the
# plain mission and its log is smaller; (2) its server killed with SIGKILL after a compaction,
# then `swarm run --resume DIR`: the server restores the checkpoint, replays only the steps
# after it, and samples.csv and telemetry.csv are byte for byte the uninterrupted run's; (3) a
# server_crash with a restart restores the checkpoint into a live pond. Lockstep, real DDS.
# Usage: resume_compacted_test.sh SWARM MISSIONS_DIR
set -u
swarm=$1 missions=$2
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../lib/dds_test_env.sh"
swima_lock_domain resume_compacted 1 230 $$
swima_work_dir resume_compacted
fail=0
ok() { echo "ok   $*"; }
bad() { echo "FAIL $*"; fail=1; }
dur=300
mission="$work/compacted.yaml"
sed 's/^\(  log_checkpoint_every_s:\) *[0-9.]*/\1 10/' "$missions/pond_survey.yaml" >"$mission"
grep -q "^  log_checkpoint_every_s: 10 " "$mission" || { echo "FAIL: no outputs.log_checkpoint_every_s in the mission"; exit 1; }
run() { "$swarm" run "$@" --duration $dur --quiet --no-render --domain "$domain"; }
same() { cmp -s "$1/$3" "$2/$3"; }

run "$missions/pond_survey.yaml" --out "$work/ref" || bad "reference run"

# (1) checkpoints change no output; the log keeps full inputs for the last 10 s only
run "$mission" --out "$work/full" || bad "run with checkpoints"
for f in samples.csv telemetry.csv; do
  same "$work/full" "$work/ref" $f && ok "with checkpoints: $f identical" || bad "with checkpoints: $f differs"
done
ref_b=$(stat -c %s "$work/ref/mission.log") full_b=$(stat -c %s "$work/full/mission.log")
[[ -f "$work/full/mission.ckpt" && $full_b -lt $((ref_b / 3)) ]] &&
  ok "mission.log $full_b bytes with checkpoints, $ref_b without; mission.ckpt $(stat -c %s "$work/full/mission.ckpt") bytes" ||
  bad "mission.log $full_b bytes with checkpoints, $ref_b without (expected < a third)"

# (2) killed after a compaction, resumed
d="$work/kill"
# swarm run itself in the background (not the function's subshell): its server is its child
"$swarm" run "$mission" --duration $dur --quiet --no-render --domain "$domain" --out "$d" \
  2>"$work/kill.err" &
runpid=$!
pids+=("$runpid")
for _ in $(seq 400); do
  grep -aq '"compacted_through_step":[1-9]' "$d/mission.log" 2>/dev/null && break; sleep 0.02
done
sleep 0.3
server=$(ps -o pid=,args= --ppid "$runpid" | awk '$3 == "server" {print $1}')
[[ -n "$server" ]] || { echo "FAIL: no server to kill (run over already?)"; cat "$work/kill.err"; exit 1; }
kill -9 "$server"
wait "$runpid"
grep -aq '"compacted_through_step":[1-9]' "$d/mission.log" && ok "killed after a compaction" ||
  bad "the killed run's log was never compacted"
"$swarm" run --resume "$d" --domain "$domain" --quiet 2>"$work/resume.err" ||
  bad "resume: $(tail -5 "$work/resume.err")"
python3 - "$d/report.json" <<'PY' || fail=1
import json, sys
r = json.load(open(sys.argv[1])); s = r["resume"]["server"]
print("resumed from step %d: checkpoint of step %d restored, %d steps replayed; mismatches: "
      "%d commands, %d samples" % (s["resumed_from_step"], s["checkpoint_step"],
      s["replayed_steps"], s["command_mismatches"], s["sample_mismatches"]))
assert s["checkpoint_step"] > 0, "no checkpoint restored"
assert s["replayed_steps"] == s["resumed_from_step"] - s["checkpoint_step"], "replayed from the start"
assert s["command_mismatches"] == 0 and s["sample_mismatches"] == 0
PY
for f in samples.csv telemetry.csv; do
  same "$d" "$work/ref" $f && ok "resumed: $f identical to the uninterrupted run" ||
    bad "resumed: $f differs from the uninterrupted run"
done

# (2b) killed (server_crash fault, no restart) at 55 s, between the checkpoints of 50 and 60 s:
# the resume restores step 500 and replays the log's steps after it
d="$work/crash"
run "$mission" --out "$d" --fault server_crash@55 2>"$work/crash.err" && bad "server_crash@55: exit 0"
"$swarm" run --resume "$d" --domain "$domain" --quiet 2>"$work/crash_resume.err" ||
  bad "server_crash@55 resume: $(tail -5 "$work/crash_resume.err")"
python3 - "$d/report.json" <<'PY' || fail=1
import json, sys
s = json.load(open(sys.argv[1]))["resume"]["server"]
print("server_crash@55, resumed from step %d: checkpoint of step %d, %d steps replayed"
      % (s["resumed_from_step"], s["checkpoint_step"], s["replayed_steps"]))
assert s["checkpoint_step"] == 500 and s["replayed_steps"] > 0, "expected a replay after step 500"
assert s["command_mismatches"] == 0 and s["sample_mismatches"] == 0
PY
for f in samples.csv telemetry.csv; do
  same "$d" "$work/ref" $f && ok "server_crash@55 resumed: $f identical to the uninterrupted run" ||
    bad "server_crash@55 resumed: $f differs from the uninterrupted run"
done

# a log compacted past its checkpoint (mission.ckpt deleted) is refused, naming both
rm "$d/mission.ckpt"
out=$("$swarm" run --resume "$d" --domain "$domain" --quiet 2>&1) && bad "resume without mission.ckpt: exit 0"
[[ "$out" == *"compacted through step"*"no usable checkpoint"* ]] &&
  ok "resume without mission.ckpt refused: $(grep -m1 'compacted through' <<<"$out")" ||
  bad "resume without mission.ckpt: $out"

# (3) a server_crash with a restart: the new server restores the checkpoint into a live pond
d="$work/restart"
run "$mission" --out "$d" --fault "server_crash,restart_after_s=2@150" 2>"$work/restart.err" ||
  bad "server_crash with a restart: $(tail -5 "$work/restart.err")"
python3 - "$d/report.json" <<'PY' || fail=1
import json, sys
r = json.load(open(sys.argv[1])); res = r["resume"]; s = res["server"]
print("restart: crashes %d, restarts %d, checkpoint of step %d restored, %d steps replayed, "
      "samples %d/%d" % (res["server_crashes"], res["server_restarts"], s["checkpoint_step"],
      s["replayed_steps"], r["dds"]["samples_received"], r["dds"]["samples_sent"]))
assert res["server_restarts"] == 1 and s["checkpoint_step"] >= 1400, "the crash was at 150 s"
assert s["command_mismatches"] == 0 and s["sample_mismatches"] == 0
assert r["dds"]["samples_received"] == r["dds"]["samples_sent"] > 0, "samples lost"
PY
same "$d" "$work/ref" samples.csv && ok "restart: samples.csv identical to the uninterrupted run" ||
  bad "restart: samples.csv differs from the uninterrupted run"
exit $fail
