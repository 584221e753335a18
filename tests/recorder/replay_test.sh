#!/usr/bin/env bash
# Issue #15: `swarm replay` of a recorded lockstep run publishes the recorded telemetry again,
# in order: `swarm echo agent_telemetry` receives every sample, with the agent, sequence number
# and time telemetry.csv has for it; the Fast DDS subscriber from tests/interop (when it is
# built) decodes them. `--final-png` renders from the recorded poses and telemetry a frame
# byte-identical to the run's final.png (the one-agent run, and 8 agents of pond_survey, whose
# mission comes from the recording's swarm_mission metadata).
# Then damaged copies of the recording (corrupt_mcap) are each refused with exit 2 and one
# line naming the byte offset.
#
#   replay_test.sh SWARM MISSIONS_DIR CORRUPT_MCAP [FASTDDS_SUBSCRIBER]
set -u
swarm=$1 missions=$2 corrupt=$3 fastdds=${4:-}
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../lib/dds_test_env.sh"
swima_lock_domain replay 1 230 $(($$ + 7))
swima_work_dir replay
fail() { echo "FAIL: $*"; exit 1; }

# 1. a short lockstep run of the one-agent mission, recorded
"$swarm" run "$missions/single_agent.yaml" --lockstep --duration 8 --quiet \
  --domain "$domain" --out "$work/run" --record "$work/run.mcap" >"$work/run.log" 2>&1 ||
  { tail -20 "$work/run.log"; fail "swarm run --record"; }
csv=$(find "$work/run" -name telemetry.csv | head -1)
[[ -s $csv ]] || fail "no telemetry.csv"
# agent_id,seq,time_s of every row (time to the millisecond: the CSV has 6 digits)
tail -n +2 "$csv" | awk -F, '{ printf "%d,%d,%.3f\n", $1, $2, $3 }' >"$work/expected.txt"
rows=$(wc -l <"$work/expected.txt")
((rows >= 50)) || fail "only $rows telemetry rows"

# 2. replay to swarm echo (and Fast DDS) in real time: the topic is keep-last 1, so a reader
# that takes later than the next sample of the same agent loses one (at 4x it did, once)
"$swarm" echo agent_telemetry --domain "$domain" --count "$rows" --timeout 60 \
  >"$work/echo.jsonl" 2>"$work/echo.err" &
echo_pid=$!
pids+=("$echo_pid")
readers=1
if [[ -n $fastdds && -x $fastdds ]]; then
  "$fastdds" --verify sim --expect 1 --timeout 60 --domain "$domain" \
    >"$work/fastdds.out" 2>"$work/fastdds.err" &
  fastdds_pid=$!
  pids+=("$fastdds_pid")
  readers=2
fi
"$swarm" replay "$work/run.mcap" --domain "$domain" --realtime 1 --wait-readers "$readers" \
  --final-png "$work/final.png" --mission "$missions/single_agent.yaml" --duration 8 \
  >"$work/replay.out" 2>"$work/replay.err" || { cat "$work/replay.err"; fail "swarm replay"; }
cat "$work/replay.out"
wait "$echo_pid" || { cat "$work/echo.err"; fail "swarm echo got fewer than $rows samples"; }
python3 -c '
import json, sys
for line in open(sys.argv[1]):
    s = json.loads(line)
    print("%d,%d,%.3f" % (s["agent_id"], s["seq"], s["time_s"]))' "$work/echo.jsonl" \
  >"$work/received.txt"
if ! cmp -s "$work/expected.txt" "$work/received.txt"; then
  diff "$work/expected.txt" "$work/received.txt" | head -10
  fail "the replayed telemetry differs from telemetry.csv"
fi
echo "ok: swarm echo received the $rows recorded telemetry samples in order, as telemetry.csv has them"
if ((readers == 2)); then
  wait "$fastdds_pid" || { cat "$work/fastdds.out" "$work/fastdds.err"; fail "Fast DDS subscriber"; }
  grep -q '"decode_errors":0' "$work/fastdds.out" || fail "Fast DDS decode errors"
  echo "ok: the Fast DDS subscriber decoded the replayed telemetry: $(tail -1 "$work/fastdds.out")"
fi

# 3. the final frame from the recorded inputs, as the server rendered it: the one-agent run's
# mission given by --mission (an override), the pond_survey run's from the recording itself
# (its swarm_mission metadata: the mission file's text, --seed, --agents, --duration)
cmp "$work/final.png" "$work/run/final.png" ||
  fail "the replay's final frame differs from the run's final.png (single_agent)"
"$swarm" run "$missions/pond_survey.yaml" --lockstep --duration 30 --seed 3 --quiet \
  --domain "$domain" --out "$work/pond" --record "$work/pond.mcap" >"$work/pond.log" 2>&1 ||
  { tail -20 "$work/pond.log"; fail "swarm run --record pond_survey"; }
"$swarm" replay "$work/pond.mcap" --domain "$domain" --realtime 0 --final-png "$work/pond.png" \
  >"$work/pond_replay.out" 2>&1 ||
  { cat "$work/pond_replay.out"; fail "swarm replay --final-png pond_survey (mission from the file)"; }
cmp "$work/pond.png" "$work/pond/final.png" ||
  fail "the replay's final frame differs from the run's final.png (pond_survey, seed 3)"
echo "ok: the replays' final frames are byte-identical to final.png" \
  "($(stat -c %s "$work/final.png") and $(stat -c %s "$work/pond.png") bytes; $(tail -1 "$work/pond_replay.out"))"
# a recording without the metadata: --final-png needs --mission (exit 2, saying so), and works
# with it
"$corrupt" --strip-metadata "$work/pond.mcap" "$work/bare.mcap" || fail "corrupt_mcap --strip-metadata"
"$swarm" replay "$work/bare.mcap" --domain "$domain" --realtime 0 --final-png "$work/bare.png" \
  --quiet >/dev/null 2>"$work/bare.err"
rc=$?
((rc == 2)) && grep -q 'no swarm_mission metadata.*--mission' "$work/bare.err" ||
  fail "no metadata, no --mission: exit $rc ($(cat "$work/bare.err"))"
"$swarm" replay "$work/bare.mcap" --domain "$domain" --realtime 0 --final-png "$work/bare.png" \
  --mission "$missions/pond_survey.yaml" --duration 30 --seed 3 --quiet ||
  fail "swarm replay --mission of a recording without metadata"
cmp "$work/bare.png" "$work/pond/final.png" || fail "the --mission replay's final frame differs"
echo "ok: without metadata: $(cat "$work/bare.err"); with --mission the same final frame"

# 4. damaged copies: exit 2, one line, the offset named, within 20 s each
mkdir -p "$work/bad"
"$corrupt" "$work/run.mcap" "$work/bad" >"$work/bad.list" || fail "corrupt_mcap"
count=0
while read -r f; do
  timeout -k 2 20 "$swarm" replay "$f" --domain "$domain" --realtime 0 >/dev/null 2>"$work/err"
  rc=$?
  msg=$(cat "$work/err")
  ((rc == 2)) || fail "$(basename "$f"): exit $rc, not 2 ($msg)"
  [[ $(wc -l <"$work/err") -eq 1 && $msg == *offset* ]] ||
    fail "$(basename "$f"): not one line naming the offset: $msg"
  echo "  $(basename "$f"): ${msg#swarm replay: }"
  count=$((count + 1))
done <"$work/bad.list"
((count >= 20)) || fail "only $count damaged files"
echo "ok: $count damaged recordings refused with exit 2 and the offset"
