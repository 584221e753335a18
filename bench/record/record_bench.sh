#!/usr/bin/env bash
# What `--record` costs (issue #15: at most 10 % of the default mission's wall time): hyperfine
# runs the default mission (lockstep, rendering on) RUNS times without and RUNS times with
# `--record` (all of one, then all of the other, each after a warm-up run) and writes the medians to bench/results/record.md and the raw runs to bench/results/record.json.
#
#   bench/record/record_bench.sh SWARM [RUNS]      # RUNS defaults to 5
set -eu
swarm=$(realpath "$1") runs=${2:-5}
root=$(cd "$(dirname "$0")/../.." && pwd)
source "$root/tests/lib/dds_test_env.sh"
swima_lock_domain record_bench 1 230 $$
swima_work_dir record_bench
mission=$root/missions/pond_survey.yaml
cd "$work"
nice -n 10 hyperfine --runs "$runs" --warmup 1 --export-json "$work/record.json" \
  -n "without --record" "$swarm run $mission --quiet --domain $domain --out $work/plain" \
  -n "with --record" "$swarm run $mission --quiet --domain $domain --out $work/rec --record $work/rec/run.mcap" \
  >"$work/hyperfine.log"
cp "$work/record.json" "$root/bench/results/record.json"
python3 - "$work/record.json" "$work/rec" "$runs" "$(git -C "$root" rev-parse --short HEAD)" \
  >"$root/bench/results/record.md" <<'PY'
import json, os, statistics, sys
res = json.load(open(sys.argv[1]))["results"]
rec_dir, runs, commit = sys.argv[2], sys.argv[3], sys.argv[4]
med = {r["command"]: statistics.median(r["times"]) for r in res}
plain, rec = med["without --record"], med["with --record"]
report = json.load(open(os.path.join(rec_dir, "report.json")))
msgs = sum(report["record"]["messages"].values())
size = os.path.getsize(os.path.join(rec_dir, "run.mcap"))
print("# What `swarm run --record` costs\n")
print(f"`bench/record/record_bench.sh build/bin/swarm {runs}` on commit {commit}: the default "
      f"mission (missions/pond_survey.yaml, seed 1, lockstep, rendering on), {runs} runs each "
      "after one warm-up, under `nice -n 10` on the shared 2-core machine (hyperfine; raw "
      "times in record.json).\n")
print("| | median wall s | min | max |\n|---|---:|---:|---:|")
for r in res:
    print(f"| {r['command']} | {statistics.median(r['times']):.2f} | {min(r['times']):.2f} | "
          f"{max(r['times']):.2f} |")
print(f"\nRecording costs {100 * (rec - plain) / plain:+.1f} % of the wall time "
      f"(target: at most +10 %); the file holds {msgs:,} messages in {size / 1e6:.1f} MB.")
PY
cat "$root/bench/results/record.md"
