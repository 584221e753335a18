#!/usr/bin/env bash
# Issue #17 item 1: the web UI says the speed the run was asked for, and the speed it keeps.
# `swarm run --realtime 4 --serve 127.0.0.1:0`; /api/state (read over HTTP from the real
# server) must say realtime_factor 4 (it said 1.0) and a measured_realtime_factor, the
# server's simulated over wall seconds of the last few seconds, within [2, 6] (4 as asked; a
# loaded two-core machine may lag, and a run that ignored the factor would keep 1 or 20+).
set -u
swarm=$1 missions=$2
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../lib/dds_test_env.sh"
swima_lock_domain realtime_factor 1 230 $$
swima_work_dir realtime_factor

"$swarm" run "$missions/pond_survey.yaml" --realtime 4 --duration 60 --quiet \
  --serve 127.0.0.1:0 --url-file "$work/url" --domain "$domain" --out "$work/run" \
  >"$work/run.log" 2>&1 &
run=$!
pids+=("$run")
python3 - "$work/url" <<'PY'
import json, os, sys, time, urllib.request
url_file = sys.argv[1]
deadline = time.time() + 90
while not os.path.exists(url_file):
    assert time.time() < deadline, "the server never wrote its URL"
    time.sleep(0.2)
url = open(url_file).read().strip().rstrip("/") + "/api/state"
first = None  # (wall, sim) of the first state with the pond running
while True:
    assert time.time() < deadline, "no running state within 90 s"
    try:
        s = json.load(urllib.request.urlopen(url, timeout=5))
    except Exception:
        time.sleep(0.5)
        continue
    t = s.get("sim_time_s")
    if isinstance(t, (int, float)) and t > 0:
        if first is None:
            first = (time.time(), t)
        elif time.time() - first[0] >= 5:  # the measure spans its full window by now
            break
    time.sleep(0.5)
print("/api/state at t=%.1f s: mode %s, realtime_factor %s, measured_realtime_factor %s"
      % (s["sim_time_s"], s.get("mode"), s.get("realtime_factor"),
         s.get("measured_realtime_factor")))
assert s.get("mode") == "realtime"
assert s.get("realtime_factor") == 4, "the requested factor did not reach the server"
m = s.get("measured_realtime_factor")
assert isinstance(m, (int, float)) and 2 <= m <= 6, "measured factor %r not in [2, 6]" % m
PY
rc=$?
wait "$run" || { echo "FAIL: swarm run"; tail -20 "$work/run.log"; exit 1; }
[ $rc -eq 0 ] || exit 1
echo ok
