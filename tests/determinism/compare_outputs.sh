#!/usr/bin/env bash
# Byte-identical outputs across a refactor (issue #13): runs seeds 1-3 of the default mission
# and missions/fault_drill.yaml (lockstep) and hashes telemetry.csv, samples.csv and report.json
# with every "timing" object taken out (wall-clock figures), one line per file.
#
#   compare_outputs.sh hash SWARM MISSIONS_DIR            # print the hashes
#   compare_outputs.sh check SWARM MISSIONS_DIR REF_FILE  # compare with a stored hash file
#
# tests/determinism/reference_outputs.sha256 was made by `hash` from the build of the commit
# before the restructure (addbb5e); a commit that changes it says why (tests/README.md).
set -u
mode=$1 swarm=$2 missions=$3 ref=${4:-}
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../lib/dds_test_env.sh"
swima_lock_domain determinism 200 209 $$
swima_work_dir determinism

# fault_drill is a real-time mission: the same pond, faults and seed in lockstep
sed 's/^\(  mode:\) realtime/\1 lockstep/' "$missions/fault_drill.yaml" >"$work/fault_drill_lockstep.yaml"

runs=("default_s1 $missions/pond_survey.yaml --seed 1" "default_s2 $missions/pond_survey.yaml --seed 2"
      "default_s3 $missions/pond_survey.yaml --seed 3" "fault_drill $work/fault_drill_lockstep.yaml")
for r in "${runs[@]}"; do
  set -- $r
  name=$1; shift
  if ! "$swarm" run "$@" --quiet --domain "$domain" --out "$work/$name" >"$work/$name.log" 2>&1; then
    echo "FAIL: swarm run $* (log below)" >&2; tail -20 "$work/$name.log" >&2; exit 1
  fi
done

python3 - "$work" "${runs[@]%% *}" >"$work/hashes" <<'PY'
import hashlib, json, sys
work, names = sys.argv[1], sys.argv[2:]
def untimed(v):
    if isinstance(v, dict):
        return {k: untimed(x) for k, x in v.items() if k != "timing"}
    if isinstance(v, list):
        return [untimed(x) for x in v]
    return v
for n in names:
    for f in ("telemetry.csv", "samples.csv"):
        print(hashlib.sha256(open(f"{work}/{n}/{f}", "rb").read()).hexdigest(), f"{n}/{f}")
    r = json.dumps(untimed(json.load(open(f"{work}/{n}/report.json"))), sort_keys=True)
    print(hashlib.sha256(r.encode()).hexdigest(), f"{n}/report.json (without timing)")
PY

case $mode in
  hash) cat "$work/hashes" ;;
  check)
    if diff "$ref" "$work/hashes" >"$work/diff"; then
      echo "ok: $(wc -l <"$ref") output files byte-identical to $(basename "$ref")"
    else
      echo "FAIL: outputs differ from $ref:" >&2; cat "$work/diff" >&2; exit 1
    fi ;;
  *) echo "usage: $0 hash|check SWARM MISSIONS_DIR [REF_FILE]" >&2; exit 2 ;;
esac
