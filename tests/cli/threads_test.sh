#!/usr/bin/env bash
# Issue #17 item 8: `--threads N` for `run`, `sim` and `server`. N outside 1..1024 (or not a
# whole number) is refused with exit code 2 and a message naming the flag, before any process
# starts; `swarm run --threads 1` hands it to both children, whose reports say what they used
# (report.json timing.threads: the pond's agents; timing.server_threads: the plan and the map).
set -u
swarm=$1 missions=$2
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../lib/dds_test_env.sh"
swima_lock_domain threads 1 230 $$
swima_work_dir threads

for cmd in run sim server; do
  for bad in 0 -1 abc 1025; do
    "$swarm" $cmd "$missions/pond_survey.yaml" --threads "$bad" --domain "$domain" \
      --out "$work/bad" >"$work/bad.log" 2>&1
    rc=$?
    [ "$rc" -eq 2 ] || { echo "FAIL: swarm $cmd --threads $bad exited $rc, not 2"; cat "$work/bad.log"; exit 1; }
    grep -q -- "--threads" "$work/bad.log" ||
      { echo "FAIL: swarm $cmd --threads $bad: the message does not name --threads"; cat "$work/bad.log"; exit 1; }
  done
done
echo "swarm run|sim|server --threads 0|-1|abc|1025: exit 2, e.g.: $(head -1 "$work/bad.log")"
[ ! -e "$work/bad" ] || { echo "FAIL: a refused run wrote $work/bad"; exit 1; }

"$swarm" run "$missions/pond_survey.yaml" --threads 1 --duration 5 --no-render --quiet \
  --domain "$domain" --out "$work/run" >"$work/run.log" 2>&1 ||
  { echo "FAIL: swarm run --threads 1"; tail -20 "$work/run.log"; exit 1; }
python3 - "$work/run/report.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
t = r["timing"]
print("swarm run --threads 1: sim_time_s %.1f, timing.threads %s, timing.server_threads %s"
      % (r["sim_time_s"], t.get("threads"), t.get("server_threads")))
assert r["sim_time_s"] >= 4.9, "the run did not reach its 5 s"
assert t.get("threads") == 1, "the pond did not run its agents on 1 thread"
assert t.get("server_threads") == 1, "the server did not plan and map on 1 thread"
PY
[ $? -eq 0 ] || exit 1
echo ok
