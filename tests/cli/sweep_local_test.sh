#!/usr/bin/env bash
# swarm sweep on this machine, with real `swarm run` children:
#  - a 6-run sweep at --jobs 2, stopped (SIGTERM) after two runs and started again, reruns only
#    the four that were not finished (the finished runs' status.json are untouched);
#  - a second sweep at the same time, beside a plain `swarm run` on a domain this test holds
#    (as every test holds its own): no two runs that overlap in time share a domain, and no run
#    takes the held one;
#  - --collect writes sweep.csv (a row per run) and sweep.html, checked in headless Chromium.
#   sweep_local_test.sh SWARM MISSIONS_DIR NODE CHROMIUM NODE_MODULES
set -euo pipefail
swarm=$(realpath "$1") missions=$(realpath "$2") node=$3 chromium=$4 modules=$(realpath "$5")
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../lib/dds_test_env.sh"
swima_lock_domain sweep_local 100 110  # the sweeps' first choice: they must go around it
swima_work_dir sweep_local
held=$domain
fail=0
check() { if eval "$2"; then echo "ok $1"; else echo "FAIL $1 ($2)"; fail=1; fi; }

cat > "$work/b.yaml" <<EOF2
name: beside
base: $missions/pond_survey.yaml
set: {end.max_time_s: 15, outputs.render: false, seed: 4, agents.count: 2}
axes:
  faults: [[], [{kind: server_crash, at_s: 3}]]   # the second run fails: exit 1
EOF2

# 1. start, stop after two runs are done
"$swarm" sweep "$here/sweep_six.yaml" --jobs 2 --out "$work/a" 2> "$work/a1.err" &
sweep_pid=$!; pids+=("$sweep_pid")
for _ in $(seq 600); do
  n=$( (grep -l "\"state\": \"done\"" "$work"/a/runs/*/status.json 2>/dev/null || true) | wc -l)
  [[ $n -ge 2 ]] && break
  kill -0 "$sweep_pid" 2>/dev/null || break
  sleep 0.1
done
kill -TERM "$sweep_pid"
rc=0; wait "$sweep_pid" || rc=$?
check "stopped sweep exits 130" "[[ $rc -eq 130 ]]"
done_before=$(grep -l '"state": "done"' "$work"/a/runs/*/status.json | sort)
n_before=$(wc -l <<<"$done_before")
md5_before=$(md5sum $done_before)
check "some but not all runs done when stopped ($n_before)" "[[ $n_before -ge 2 && $n_before -lt 6 ]]"

# 2. restart it, and a second sweep, beside a plain swarm run on the held domain
"$swarm" run "$missions/pond_survey.yaml" --duration 15 --no-render --quiet --domain "$held" \
  --out "$work/plain" > "$work/plain.log" 2>&1 &
plain_pid=$!; pids+=("$plain_pid")
"$swarm" sweep "$work/b.yaml" --jobs 2 --out "$work/b" 2> "$work/b.err" &
b_pid=$!; pids+=("$b_pid")
rc=0; "$swarm" sweep "$here/sweep_six.yaml" --jobs 2 --out "$work/a" 2> "$work/a2.err" || rc=$?
check "restarted sweep finishes (exit 0)" "[[ $rc -eq 0 ]]"
check "restart reruns only the unfinished runs" \
  "grep -q '6 runs, $n_before already done, $((6 - n_before)) to run' '$work/a2.err'"
md5_after=$(md5sum $done_before)
check "finished runs untouched" '[[ "$md5_after" == "$md5_before" ]]'
check "progress line with ETA" "grep -q 'done, 0 failed, .* running, ETA ' '$work/a2.err'"
rc=0; wait "$b_pid" || rc=$?
check "second sweep exits 1 (one run fails)" "[[ $rc -eq 1 ]]"
wait "$plain_pid" || true

# domains: runs that overlap in time never share one, and none took the held domain
python3 - "$held" "$work"/a/runs/*/status.json "$work"/b/runs/*/status.json <<'PY' || fail=1
import json, sys
held = int(sys.argv[1])
runs = [json.load(open(f)) | {"file": f} for f in sys.argv[2:]]
bad = [r["file"] for r in runs if r["domain"] == held]
clash = [(a["file"], b["file"]) for i, a in enumerate(runs) for b in runs[i + 1:]
         if a["domain"] == b["domain"] and a["started_unix_s"] < b["ended_unix_s"]
         and b["started_unix_s"] < a["ended_unix_s"]]
overlaps = sum(1 for i, a in enumerate(runs) for b in runs[i + 1:]
               if a["started_unix_s"] < b["ended_unix_s"] and b["started_unix_s"] < a["ended_unix_s"])
print(f"domains: {sorted(r['domain'] for r in runs)}, held {held}, {overlaps} overlapping pairs")
ok = not bad and not clash and overlaps >= 2
print(("ok" if ok else "FAIL") + f" no shared domain (held used by {bad}, clashes {clash})")
sys.exit(0 if ok else 1)
PY

# 3. collect
"$swarm" sweep "$here/sweep_six.yaml" --out "$work/a" --collect
check "sweep.csv has a header and 6 rows" "[[ \$(wc -l < '$work/a/sweep.csv') -eq 7 ]]"
check "every row done and has coverage" \
  "[[ \$(awk -F, 'NR>1 && \$5==\"done\" && \$10!=\"\"' '$work/a/sweep.csv' | wc -l) -eq 6 ]]"
head -3 "$work/a/sweep.csv"
"$swarm" sweep "$work/b.yaml" --out "$work/b" --collect
"$node" "$here/sweep_html_browser_test.mjs" --html "$work/a/sweep.html" --runs 6 --failed 0 \
  --axes 2 --chromium "$chromium" --modules "$modules" || fail=1
"$node" "$here/sweep_html_browser_test.mjs" --html "$work/b/sweep.html" --runs 2 --failed 1 \
  --axes 1 --chromium "$chromium" --modules "$modules" || fail=1
pids=()  # every process started here has been waited for
exit $fail
