#!/usr/bin/env bash
# The mission suite (missions/suite/, missions/sweeps/suite.yaml) in short: every pond over
# seeds 1 and 2 for 20 simulated s (tests/cli/suite_smoke.yaml), at --jobs 2. Checks that the
# suite's sweep file expands (8 missions x 20 seeds, every mission validated), that every run
# ran, and that sweep.csv, pass_rates.csv and sweep.html are written and well formed: a row per
# run with its mission, seed and why it failed (the survey's pass rule; at 20 s no run can
# pass), a pass rate per mission, and the reasons printed per run. With node and chromium,
# the page is opened in headless Chromium (sweep_html_browser_test.mjs).
#   suite_smoke_test.sh SWARM MISSIONS_DIR [NODE CHROMIUM NODE_MODULES]
set -euo pipefail
swarm=$(realpath "$1") missions=$(realpath "$2")
node=${3:-} chromium=${4:-} modules=${5:-}
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../lib/dds_test_env.sh"
swima_work_dir suite_smoke
fail=0
check() { if eval "$2"; then echo "ok $1"; else echo "FAIL $1 ($2)"; fail=1; fi; }

n_missions=$(ls "$missions"/suite/*.yaml | wc -l)
check "at least 8 suite missions ($n_missions)" "[[ $n_missions -ge 8 ]]"
"$swarm" sweep "$missions/sweeps/suite.yaml" --dry-run > "$work/dry.txt"
check "the suite is every mission x seeds 1..20" \
  "grep -q ': $((n_missions * 20)) runs, each checked by the mission loader' '$work/dry.txt'"

rc=0
"$swarm" sweep "$here/suite_smoke.yaml" --jobs 2 --out "$work/out" > "$work/out.txt" \
  2> "$work/err.txt" || rc=$?
check "the sweep ran every run (exit 0)" "[[ $rc -eq 0 ]]"
tail -5 "$work/err.txt" | tr '\r' '\n' | tail -3
head -3 "$work/out.txt"; tail -$((n_missions + 2)) "$work/out.txt"

python3 - "$work/out" "$n_missions" "$work/out.txt" <<'PY' || fail=1
import csv, html.parser, json, sys
out, n_missions, printed = sys.argv[1], int(sys.argv[2]), open(sys.argv[3]).read()
bad = []
def check(ok, what):
    print(("ok " if ok else "FAIL ") + what)
    if not ok: bad.append(what)
rows = list(csv.DictReader(open(f"{out}/sweep.csv")))
check(len(rows) == 2 * n_missions, f"sweep.csv: a row per run ({len(rows)})")
for col in ("run", "mission", "seed", "state", "pass", "fail_reason", "end_reason",
            "survey.agents_retrieved", "agents.time_stalled_s", "run_wall_s"):
    check(col in rows[0], f"sweep.csv has column {col}")
check(all(r["state"] == "done" for r in rows), "every run done")
check(len({r["mission"] for r in rows}) == n_missions, "every mission has rows")
check(all(r["pass"] == "false" and "not survey_complete" in r["fail_reason"] for r in rows),
      "every run fails, saying why (ended at the 20 s limit)")
check(all(f"run {r['run']} mission={r['mission']} seed={r['seed']}: {r['fail_reason']}" in printed
          for r in rows), "each run's reasons printed")
rates = list(csv.DictReader(open(f"{out}/pass_rates.csv")))
per_mission = [r for r in rates if r["axis"] == "mission"]
check(len(per_mission) == n_missions and all(r["runs"] == "2" and float(r["pass_rate"]) == 0
                                              for r in per_mission),
      f"pass_rates.csv: a rate per mission ({len(per_mission)})")
page = open(f"{out}/sweep.html").read()
class P(html.parser.HTMLParser):
    def __init__(self):
        super().__init__(); self.ids = set(); self.data = None; self._in = False
    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if "id" in a: self.ids.add(a["id"])
        self._in = a.get("id") == "sweep-data"
    def handle_data(self, d):
        if self._in: self.data = (self.data or "") + d
    def handle_endtag(self, tag): self._in = False
p = P(); p.feed(page)
for i in ("pass-plots", "pass-rates", "not-passed", "runs", "dist-plots"):
    check(i in p.ids, f"sweep.html has #{i}")
data = json.loads(p.data)
check(len(data["rows"]) == len(rows) and data["axes"] == ["mission", "seed"],
      "sweep.html's data: every row, axes mission and seed")
check(len([r for r in data["passRates"] if r["axis"] == "mission"]) == n_missions,
      "sweep.html's data: a pass rate per mission")
sys.exit(1 if bad else 0)
PY

if [[ -n "$node" && -n "$chromium" && -n "$modules" ]]; then
  "$node" "$here/sweep_html_browser_test.mjs" --html "$work/out/sweep.html" \
    --runs $((2 * n_missions)) --failed 0 --axes 2 --chromium "$chromium" \
    --modules "$(realpath "$modules")" || fail=1
fi
exit $fail
