#!/usr/bin/env bash
# The wire as rmw_cyclonedds writes it, checked on a live `swarm run --record` (pond, N agents,
# mission server, recorder) from a third process, tests/interop/rmw_reader.c, that reads as a
# ROS 2 node does; tests/interop/rmw_wire_check.py asserts on what it printed.
#
#   rmw_wire.sh SWARM RMW_READER PRINT_TYPE_HASHES MISSION AGENTS CYCLONEDDS_XML
set -uo pipefail
swarm=$1 reader=$2 hashes=$3 mission=$4 agents=$5
export CYCLONEDDS_URI="file://$(realpath "$6")"  # everyone on the project's loopback config
here=$(dirname "${BASH_SOURCE[0]}")
source "$here/../lib/dds_test_env.sh"
swima_lock_domain rmw_wire 1 230 $$
swima_work_dir rmw_wire

"$hashes" >"$work/hashes.txt" || { echo "rmw_wire: print_type_hashes failed" >&2; exit 1; }
timeout -k 2 60 "$swarm" run "$mission" --agents "$agents" --realtime 1 --quiet --duration 40 \
  --domain "$domain" --out "$work/run" --record "$work/run.mcap" >"$work/run.out" 2>"$work/run.err" &
run_pid=$!; pids+=("$run_pid")
# until every agent is heard and both nodes (pond, server) are announced, at most 40 s
timeout -k 2 50 "$reader" --domain "$domain" --agents "$agents" --nodes 2 --timeout 40 \
  >"$work/reader.jsonl" 2>"$work/reader.err"
reader_rc=$?
kill "$run_pid" 2>/dev/null; wait "$run_pid" 2>/dev/null
echo "rmw_wire: domain $domain, $agents agents, rmw_reader exit $reader_rc"
if [[ -s "$work/reader.err" ]]; then sed 's/^/  reader| /' "$work/reader.err" | tail -n 20; fi
python3 "$here/rmw_wire_check.py" --reader "$work/reader.jsonl" --hashes "$work/hashes.txt" \
  --agents "$agents"
status=$?
if ((status != 0)); then sed 's/^/  run| /' "$work/run.err" | tail -n 20; fi
((reader_rc == 0)) || status=1
exit $status
