#!/usr/bin/env bash
# A 50-agent `swarm run` shows at least 52 participants in discovery (50 agents, the pond,
# the server), as `swarm topics` sees them from a third process.
set -u
swarm=$1 mission=$2 agents=$3
domain=$(( ($$ % 200) + 20 ))
work=$(mktemp -d)
trap 'kill $run_pid 2>/dev/null; wait 2>/dev/null; rm -rf "$work"' EXIT
timeout -k 2 40 "$swarm" run "$mission" --agents "$agents" --realtime 1 --duration 15 --quiet \
  --domain "$domain" --out "$work/run" >"$work/run.log" 2>&1 &
run_pid=$!
sleep 2
out=$(timeout 20 "$swarm" topics --domain "$domain" --wait 4)
echo "$out" | sed -n '/participants discovered/,$p'
agents_seen=$(echo "$out" | awk '/swima-agent-/ {print $3}')
pond=$(echo "$out" | awk '/swima-pond/ {print $3}')
server=$(echo "$out" | awk '/swima-mission-server/ {print $3}')
total=$(( ${agents_seen:-0} + ${pond:-0} + ${server:-0} ))
echo "agents=${agents_seen:-0} pond=${pond:-0} server=${server:-0} total=$total"
if (( total >= agents + 2 )); then echo "ok: $total >= $((agents + 2))"; exit 0; fi
echo "FAIL: $total < $((agents + 2))"; exit 1
