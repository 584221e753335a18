#!/usr/bin/env bash
# bench/soak/soak_bench.py still works end to end (a few agents for 20 simulated seconds):
# the series has rows with both processes' memory, the run ended ok and lost no sample.
# Figures of the real soak are in bench/results/soak.md; none is checked here.
set -euo pipefail
swarm="$1"
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
source "$repo/tests/lib/dds_test_env.sh"
swima_lock_domain soak_smoke 180 199 $$
swima_work_dir soak_smoke
mkdir "$work/out" "$work/run"
py=python3; [[ -x /usr/bin/python3 ]] && py=/usr/bin/python3
"$py" "$repo/bench/soak/soak_bench.py" --swarm "$swarm" --agents 5 --duration 20 --every 0.5 \
  --battery-mah 20 --out "$work/out" --work "$work/run" --domain "$domain"
"$py" - "$work/out" <<'PY'
import csv, json, sys
out = sys.argv[1]
run = json.load(open(f"{out}/soak.json"))["run"]
assert run["status"] == "ok", run["status"]
assert run["sim_time_s"] == 20.0, run["sim_time_s"]
dds = run["dds"]
assert dds["samples_sent"] > 0 and dds["samples_sent"] == dds["samples_received"], dds
rows = list(csv.DictReader(open(f"{out}/soak.csv")))
both = [r for r in rows if r["sim_rss_kb"] and r["server_rss_kb"]]
assert len(both) >= 2, f"{len(both)} rows with both processes' RSS"
assert all(float(r["server_rss_kb"]) > 10000 for r in both), "server RSS below 10 MB?"
text = open(f"{out}/soak.md").read()
assert "| server |" in text and "| sim |" in text, text
print(f"soak smoke: {len(rows)} rows, {len(both)} with both RSS, "
      f"{dds['samples_received']} samples, status {run['status']}")
PY
