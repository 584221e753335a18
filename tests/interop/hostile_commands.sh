#!/usr/bin/env bash
# Hostile samples on the command topic against a real run: rejected and counted, nothing
# crashes, no agent takes a NaN heading, the run ends normally.
set -u
swarm=$1 hostile=$2 mission=$3
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
domain=$(( ($$ % 150) + 61 ))
timeout -k 2 90 "$swarm" run "$mission" --realtime 1 --duration 20 --quiet --no-render \
  --domain $domain --out "$tmp/run" 2>"$tmp/run.err" &
run=$!
sleep 2
timeout -k 2 40 "$hostile" --domain $domain --agents 8 --rate-hz 10000 --seconds 3 || echo "hostile publisher failed"
wait $run; rc=$?
[[ $rc -eq 0 ]] || { echo "FAIL: swarm run exited $rc: $(cat "$tmp/run.err")"; exit 1; }
python3 - "$tmp/run/report.json" "$tmp/run/telemetry.csv" <<'PY'
import csv, json, math, sys
r = json.load(open(sys.argv[1]))
d = r["dds"]
rejected = sum(a["commands_rejected"] for a in r["agents"])
print("nonfinite rejected %d, unknown agent %d, rejected in total %d" % (d["commands_nonfinite"], d["commands_unknown_agent"], rejected))
assert d["commands_nonfinite"] >= 3, d
assert d["commands_unknown_agent"] >= 1, d
assert rejected >= d["commands_nonfinite"]
for row in csv.DictReader(open(sys.argv[2])):
    assert math.isfinite(float(row["psi_d_rad"])), row
assert all(a["firmware_state"] != "off" for a in r["agents"])
print("ok: every psi_d finite, %d telemetry rows" % sum(1 for _ in open(sys.argv[2])))
PY
