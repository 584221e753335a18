#!/usr/bin/env bash
# Issue #15 item 2: `swarm replay FILE.mcap --serve` of a short recorded lockstep run (its
# mission from the recording's swarm_mission metadata). Bad seeks (outside the recording's
# span, not a number, no time), a kill and broken JSON each get a 400 naming the problem, and
# the replay goes on serving; then replay_serve_browser_test.mjs drives the page in headless
# Chromium: the time slider to two times, each showing the recorded step's simulated time and
# frame (telemetry.csv's times), play and pause. SIGTERM ends the replay with exit 0.
#
#   replay_serve_test.sh SWARM MISSIONS_DIR NODE CHROMIUM NODE_MODULES
set -u
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../lib/swarm_test_env.sh"
swima_swarm_test replay_serve "$1" "$2" "$3" "$5"
chromium=$4
fail() { echo "FAIL: $*"; exit 1; }

# 1. a 20 s lockstep run of pond_survey, recorded; every step's time from telemetry.csv
"$swarm" run "$missions/pond_survey.yaml" --lockstep --duration 20 --quiet --domain "$domain" \
  --out "$work/run" --record "$work/run.mcap" >"$work/run.log" 2>&1 ||
  { tail -20 "$work/run.log"; fail "swarm run --record"; }
tail -n +2 "$work/run/telemetry.csv" | cut -d, -f3 | sort -gu >"$work/times.txt"
(($(wc -l <"$work/times.txt") >= 150)) || fail "only $(wc -l <"$work/times.txt") step times"

# 2. the replay's UI on a free port
"$swarm" replay "$work/run.mcap" --serve 127.0.0.1:0 --url-file "$work/url" --realtime 1 \
  >"$work/replay.out" 2>"$work/replay.err" &
replay_pid=$!
pids+=("$replay_pid")
swima_wait_for_file "$work/url" "$work/replay.err"
url=$(cat "$work/url")
echo "replay at $url: $(cat "$work/replay.err")"

# 3. refusals: 400 and a message naming the problem; nothing else changes
control() {  # BODY -> "STATUS BODY"
  curl -s -m 5 -o "$work/body" -w '%{http_code}' -H 'Content-Type: application/json' \
    --data-binary "$1" "${url}api/control"
  echo " $(cat "$work/body")"
}
expect_400() {  # BODY WORDS
  local got
  got=$(control "$1")
  [[ $got == "400 "* && $got == *"$2"* ]] || fail "$1: expected 400 naming '$2', got: $got"
  echo "  $1 -> $got"
}
expect_400 '{"command": "seek", "value": 1e6}' "within the recording's 0.1 .. 20.0 s, got 1000000"
expect_400 '{"command": "seek", "value": -0.5}' "within the recording's"
expect_400 '{"command": "seek", "value": "ten"}' "must be a number, got string"
expect_400 '{"command": "seek", "value": null}' "must be a number, got null"
expect_400 '{"command": "seek"}' "needs field 'value'"
expect_400 '{"command": "seek", "value": 5' "not valid JSON"
expect_400 '{"command": "kill", "agent_id": 2}' "cannot change a recorded run"
state=$(curl -s -m 5 -o /dev/null -w '%{http_code}' "${url}api/state")
[[ $state == 200 ]] && kill -0 "$replay_pid" || fail "after the refusals: /api/state $state"
echo "ok: 7 bad requests refused with 400 naming the problem; the replay still serves"

# 4. the page in headless Chromium
"$node" "$here/replay_serve_browser_test.mjs" --url "$url" --times "$work/times.txt" \
  --chromium "$chromium" --modules "$modules" || fail "replay_serve_browser_test.mjs"

# 5. SIGTERM: the replay ends, exit 0
kill -TERM "$replay_pid"
for _ in $(seq 100); do kill -0 "$replay_pid" 2>/dev/null || break; sleep 0.1; done
kill -0 "$replay_pid" 2>/dev/null && fail "swarm replay --serve still running 10 s after SIGTERM"
swima_reap "$replay_pid"
rc=$?
((rc == 0)) || { cat "$work/replay.err"; fail "swarm replay --serve exit $rc after SIGTERM"; }
echo "ok: swarm replay --serve ended on SIGTERM (exit 0)"
