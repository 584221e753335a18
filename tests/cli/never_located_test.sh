#!/usr/bin/env bash
# issue #17 item 5: the server reports the agents it never located. A tracker that loses agent 2
# from t = 0 for the whole run: report.json's survey.agents_never_located is [2]; without the
# fault it is [].
set -u
swarm=$1 missions=$2
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../lib/dds_test_env.sh"
swima_lock_domain never_located 1 230 $$
swima_work_dir never_located
common=(--quiet --no-render --duration 10 --domain "$domain")
"$swarm" run "$missions/pond_survey.yaml" "${common[@]}" --out "$work/lost" \
  --fault tracker_dropout:2,duration_s=1000@0 || { echo "FAIL: run with the dropout"; exit 1; }
"$swarm" run "$missions/pond_survey.yaml" "${common[@]}" --out "$work/all" ||
  { echo "FAIL: run without it"; exit 1; }
python3 - "$work/lost/report.json" "$work/all/report.json" <<'PY'
import json, sys
lost = json.load(open(sys.argv[1]))["survey"]
seen = json.load(open(sys.argv[2]))["survey"]
print("tracker_dropout:2@0: agents_never_located %s; no fault: %s"
      % (lost.get("agents_never_located"), seen.get("agents_never_located")))
assert lost.get("agents_never_located") == [2], "agent 2 not reported"
assert seen.get("agents_never_located") == [], "an agent reported without a fault"
print("ok")
PY
