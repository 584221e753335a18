#!/usr/bin/env bash
# DDS liveliness (issue #8): in real time, an agent whose radio link is cut for 30 simulated s
# (7.5 s of wall time at --realtime 4, against the telemetry writers' 2 s lease) is seen to
# lose liveliness at the server, which marks it lost and re-plans; the run still ends well.
# A lockstep run never counts a lapse (silence there is judged on simulated time).
set -u
swarm=$1 missions=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
domain=$(( ($$ % 20) + 65 ))
"$swarm" run "$missions/pond_survey.yaml" --quiet --domain $domain --out "$tmp/rt" --realtime 4 \
  --duration 80 --fault dds_loss:2,duration_s=30,loss_fraction=1@20 || { echo "FAIL real-time run"; exit 1; }
"$swarm" run "$missions/pond_survey.yaml" --quiet --domain $domain --out "$tmp/ls" --duration 80 \
  --fault dds_loss:2,duration_s=30,loss_fraction=1@20 || { echo "FAIL lockstep run"; exit 1; }
python3 - "$tmp/rt/report.json" "$tmp/ls/report.json" <<'PY'
import json, sys
rt = json.load(open(sys.argv[1])); ls = json.load(open(sys.argv[2]))
print("real time: liveliness lapses %d, agents lost %d, replans %d; lockstep: lapses %d"
      % (rt["dds"]["liveliness_lost"], rt["survey"]["agents_lost"], rt["survey"]["replans"],
         ls["dds"]["liveliness_lost"]))
assert rt["dds"]["liveliness_lost"] >= 1, "no liveliness lapse seen in real time"
assert rt["survey"]["agents_lost"] >= 1 and rt["survey"]["replans"] >= 1
assert ls["dds"]["liveliness_lost"] == 0, "lockstep counted a wall-clock lapse"
print("ok")
PY
