#!/usr/bin/env bash
# The default mission's survey (issue #5 targets) and the survey with agent 3 killed at 270 s.
set -u
swarm=$1 missions=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
domain=$(( ($$ % 150) + 60 ))
fail=0
"$swarm" run "$missions/pond_survey.yaml" --quiet --domain $domain --out "$tmp/a" || { echo "FAIL run"; exit 1; }
"$swarm" run "$missions/pond_survey.yaml" --quiet --domain $domain --out "$tmp/k" --fault kill:3@270 || { echo "FAIL run kill"; exit 1; }
python3 - "$tmp/a/report.json" "$tmp/k/report.json" <<'PY' || fail=1
import json, sys
a = json.load(open(sys.argv[1])); k = json.load(open(sys.argv[2]))
s = a["survey"]
print("default: coverage %.3f nrmse %.4f source errors %s obstacle contacts %d brownouts %d end %s at %.0f s"
      % (s["coverage_fraction"], s["map_nrmse"], s["source_errors_m"],
         sum(x["obstacle_contacts"] for x in a["agents"]), sum(x["brownouts"] for x in a["agents"]),
         a["end_reason"], a["sim_time_s"]))
assert s["coverage_fraction"] >= 0.95, "coverage"
assert s["map_nrmse"] <= 0.15, "map nrmse"
assert all(e <= 0.15 for e in s["source_errors_m"]) and len(s["source_errors_m"]) == 2, "sources"
assert all(x["obstacle_contacts"] == 0 for x in a["agents"]), "obstacle contacts"
assert all(x["brownouts"] == 0 for x in a["agents"]), "an agent browned out in the water"
ks = k["survey"]
print("kill:3@270: coverage %.3f, agent 3 %s, replans %d" % (ks["coverage_fraction"], k["agents"][3]["final_state"], ks["replans"]))
assert k["agents"][3]["firmware_state"] == "off"
assert k["agents"][3]["final_state"] == "lost"
assert ks["agents_lost_ids"] == [3], ks["agents_lost_ids"]
assert ks["replans"] >= 1
assert ks["coverage_fraction"] >= 0.90, "coverage with a killed agent"
print("ok")
PY
exit $fail
