#!/usr/bin/env bash
# DDS Security end to end: real `swarm run` processes on loopback, outside participants with
# and without credentials (security_probe), assertions on what each saw and on the run's files.
#
#   run_security_test.sh --swarm EXE --probe EXE --config FILE --mission FILE [--mode secure|open|files]
#
# secure: `swarm run --secure DIR` (DIR made by the run itself via scripts/make_security.sh);
#   while it runs, a participant WITHOUT credentials reads telemetry (must get 0 samples) and
#   writes a marker heading command to every agent (no agent may take it: telemetry.csv
#   psi_d_rad); the "viewer" tool WITH its credentials reads telemetry (must get > 0); agent
#   1's identity may not create a telemetry writer in agent 2's partition, but may in its own.
# open: the same run without --secure: the uncredentialed reader gets telemetry and its marker
#   command reaches the agents (the documented open behaviour; proves the checks can fail).
# files: --secure with a directory that lacks a file fails before any process, naming it.
#
# Bounded: every child runs under timeout(1). Domain ids 160-179 via /tmp/swima-dds-domain-<id>.lock
# (as tests/dds/test_domain.h).
set -uo pipefail

mode=secure
while (($#)); do
  case "$1" in
    --swarm) swarm="$2"; shift 2 ;;
    --probe) probe="$2"; shift 2 ;;
    --config) config="$2"; shift 2 ;;
    --mission) mission="$2"; shift 2 ;;
    --mode) mode="$2"; shift 2 ;;
    *) echo "run_security_test: unknown argument $1" >&2; exit 2 ;;
  esac
done
[[ -x "${swarm:-}" && -x "${probe:-}" && -f "${config:-}" && -f "${mission:-}" ]] ||
  { echo "run_security_test: need --swarm EXE --probe EXE --config FILE --mission FILE" >&2; exit 2; }
script="$(cd "$(dirname "$0")/../.." && pwd)/scripts/make_security.sh"

source "$(dirname "${BASH_SOURCE[0]}")/../lib/dds_test_env.sh"
swima_lock_domain run_security_test 160 179
swima_work_dir security
export CYCLONEDDS_URI="file://$(realpath "$config")"

failures=0
check() {  # description, then a command that must succeed
  local what="$1"; shift
  if "$@"; then echo "  ok: $what"; else echo "  FAIL: $what"; failures=$((failures + 1)); fi
}
json() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))$2)" "$1"; }

agents=4
marker=2.2222  # a heading no mission server sends by chance
echo "run_security_test: mode $mode, domain $domain, $agents agents"

if [[ "$mode" == files ]]; then
  bash "$script" "$work/sec" --agents 2 2>/dev/null
  timeout 60 "$swarm" run "$mission" --agents "$agents" --duration 2 --domain "$domain" --quiet \
    --no-render --secure "$work/sec" --out "$work/run" >"$work/run.out" 2>"$work/run.err"
  rc=$?
  cat "$work/run.err"
  check "swarm run fails (rc $rc)" test "$rc" -ne 0
  check "the message names the missing file" grep -q "identities/agent-2.pem is missing" "$work/run.err"
  check "no process started (no report)" test ! -f "$work/run/report.json"
  ((failures == 0)) && echo "run_security_test: PASS" || echo "run_security_test: $failures FAILED"
  exit $((failures != 0))
fi

secure_args=()
# secure: also recording and the Foxglove server, both fed by the server's recorder, which
# reads every topic with the server's identity
[[ "$mode" == secure ]] && secure_args=(--secure "$work/sec" --record "$work/run.mcap"
                                        --foxglove 127.0.0.1:0 --foxglove-url-file "$work/fox.url")
# sanitized builds: Cyclone's security path leaks (tests/sanitizers/lsan_secure.supp says what)
if [[ "$mode" == secure && "${LSAN_OPTIONS:-}" == *suppressions=* ]]; then
  san_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/../sanitizers" && pwd)
  export LSAN_OPTIONS="suppressions=$san_dir/lsan_secure.supp:print_suppressions=0"
fi
# real time, 20 simulated s: long enough for outside participants to join and try
start_ns=$(date +%s%N)
timeout -k 2 90 "$swarm" run "$mission" --agents "$agents" --duration 20 --realtime 1 \
  --domain "$domain" --no-render --quiet "${secure_args[@]}" --out "$work/run" \
  >"$work/run.out" 2>"$work/run.err" &
run_pid=$!; pids+=("$run_pid")
if [[ "$mode" == secure ]]; then  # the run creates DIR first (a few seconds of openssl)
  for ((k = 0; k < 300; k++)); do [[ -f "$work/sec/permissions/viewer.p7s" ]] && break; sleep 0.1; done
fi
sleep 1
timeout 40 "$probe" read --domain "$domain" --seconds 14 >"$work/outsider_read.json" 2>"$work/outsider_read.err" &
pids+=($!); p_read=$!
timeout 40 "$probe" inject --domain "$domain" --seconds 14 --agents "$agents" --heading "$marker" \
  >"$work/outsider_inject.json" 2>"$work/outsider_inject.err" &
pids+=($!); p_inject=$!
if [[ "$mode" == secure ]]; then
  timeout 40 "$probe" read --domain "$domain" --seconds 14 --secure "$work/sec" --tool viewer \
    >"$work/viewer_read.json" 2>"$work/viewer_read.err" &
  pids+=($!); p_viewer=$!
  timeout 40 "$probe" foreign --domain "$domain" --secure "$work/sec" --agent 1 --other 2 \
    >"$work/foreign.json" 2>"$work/foreign.err"
fi
wait "$p_read"; wait "$p_inject"
[[ "$mode" == secure ]] && wait "$p_viewer"
wait "$run_pid"; run_rc=$?
wall_s=$(( ($(date +%s%N) - start_ns) / 1000000 ))

for f in outsider_read outsider_inject viewer_read foreign; do
  [[ -f "$work/$f.json" ]] && echo "  $f: $(cat "$work/$f.json") $(head -c 300 "$work/$f.err")"
done
check "swarm run succeeded (rc $run_rc)" test "$run_rc" -eq 0
[[ "$run_rc" -eq 0 ]] || { echo "  swarm run's stderr (last 30 lines):"; tail -30 "$work/run.err" | sed 's/^/    /'; }
[[ -f "$work/run/report.json" ]] || { cat "$work/run.err"; echo "run_security_test: no report"; exit 1; }
startup=$(json "$work/run/report.json" "['timing']['startup_s']")
received=$(json "$work/run/report.json" "['dds']['telemetry_received']")
echo "  run: startup (pond until all matched) $startup s, server received $received telemetry," \
  "wall $((wall_s / 1000)).$((wall_s % 1000 / 100)) s"
marked=$(awk -F, -v m="$marker" 'NR > 1 && ($6 - m < 1e-4 && m - $6 < 1e-4) { n++ } END { print n + 0 }' \
  "$work/run/telemetry.csv")
outsider=$(json "$work/outsider_read.json" "['telemetry_samples']")
echo "  telemetry rows with the marker heading $marker: $marked"
check "the server received telemetry" test "$received" -gt 0

if [[ "$mode" == secure ]]; then
  check "outsider without credentials read no telemetry ($outsider)" test "$outsider" -eq 0
  check "no agent took the outsider's marker heading ($marked rows)" test "$marked" -eq 0
  viewer=$(json "$work/viewer_read.json" "['telemetry_samples']")
  viewer_agents=$(json "$work/viewer_read.json" "['agents_seen']")
  echo "  viewer first telemetry after $(json "$work/viewer_read.json" "['first_sample_after_s']") s"
  check "viewer with credentials read telemetry ($viewer samples, $viewer_agents agents)" \
    test "$viewer" -gt 0 -a "$viewer_agents" -eq "$agents"
  nodes=$(json "$work/viewer_read.json" "['ros_nodes']")
  check "viewer sees the server's and the pond's ROS 2 nodes on ros_discovery_info ($nodes)" \
    test "$nodes" = "swima_mission_server swima_pond"
  check "the Foxglove server listened ($(cat "$work/fox.url" 2>/dev/null))" \
    grep -q '^ws://127.0.0.1:[0-9]*$' "$work/fox.url"
  python3 - "$work/run/report.json" <<'PY' && recorded=ok || recorded=bad
import json, sys
r = json.load(open(sys.argv[1]))
counts = r["record"]["messages"]
print("  recorded under --secure:", json.dumps(counts))
# what a real-time run publishes (step_ack: lockstep only; sim_control: the web UI's; nothing
# writes mission_status yet), from the pond and from the server itself (heading_command)
topics = ["agent_telemetry", "clock", "heading_command", "pollution_sample", "tracker_pose"]
assert all(counts.get("/swarm/" + t, 0) > 0 for t in topics), "a topic recorded nothing"
assert "foxglove" in r["timing"], "no timing.foxglove"
PY
  check "--record under --secure: every topic the run published was recorded" \
    test "$recorded" = ok
  check "agent 1 may not write telemetry in agent 2's partition" \
    grep -q '"other_partition":"refused"' "$work/foreign.json"
  check "agent 1 may write telemetry in its own partition" \
    grep -q '"own_partition":"allowed"' "$work/foreign.json"
  # discovery cost: a lockstep run waits until every participant matched the server
  timeout -k 2 60 "$swarm" run "$mission" --agents "$agents" --duration 5 --domain "$domain" \
    --no-render --quiet --secure "$work/sec" --out "$work/lockstep" >/dev/null 2>&1
  echo "  lockstep secure run: startup $(json "$work/lockstep/report.json" "['timing']['startup_s']") s" \
    "(pond process until all $((agents + 1)) of its participants matched the server)," \
    "run wall $(json "$work/lockstep/report.json" "['timing']['run_wall_s']") s"
else
  check "outsider without credentials read telemetry ($outsider)" test "$outsider" -gt 0
  check "the outsider's marker heading reached the agents ($marked rows)" test "$marked" -gt 0
fi
((failures == 0)) && echo "run_security_test: PASS" || echo "run_security_test: $failures FAILED"
exit $((failures != 0))
