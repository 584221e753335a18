#!/usr/bin/env bash
# Issue #15, "done means": a hostile WebSocket client does not disturb the run. The default
# mission in lockstep twice, with the same seed: once plain, once with the Foxglove server
# (`--serve`) and foxglove_hostile_test.mjs attacking it while it runs; telemetry.csv and
# samples.csv must be byte-identical, and the server's report must count what it turned away.
#
#   foxglove_hostile_test.sh SWARM MISSIONS_DIR NODE NODE_MODULES
set -u
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../../lib/swarm_test_env.sh"
swima_swarm_test foxglove_hostile "$@"

run() {  # run OUT [FLAGS...]
  local out=$1
  shift
  "$swarm" run "$missions/pond_survey.yaml" --lockstep --seed 7 --quiet --domain "$domain" \
    --out "$work/$out" "$@" >"$work/$out.log" 2>&1
}
run plain || { echo "FAIL: the plain run"; tail -20 "$work/plain.log"; exit 1; }

run attacked --serve 127.0.0.1:0 --url-file "$work/ui.url" \
  --foxglove-url-file "$work/fox.url" &
runner=$!
pids+=("$runner")
swima_wait_for_file "$work/fox.url" "$work/attacked.log"
"$node" "$here/foxglove_hostile_test.mjs" "$(cat "$work/fox.url")" "$modules"
client_rc=$?
swima_reap "$runner"
run_rc=$?

fail=0
[[ $client_rc -eq 0 ]] || { echo "FAIL: the hostile client's checks"; fail=1; }
[[ $run_rc -eq 0 ]] || { echo "FAIL: the attacked run exited $run_rc"; tail -20 "$work/attacked.log"; fail=1; }
for f in telemetry.csv samples.csv; do
  if cmp -s "$work/plain/$f" "$work/attacked/$f"; then
    echo "ok: $f byte-identical with and without the hostile client ($(wc -l <"$work/plain/$f") lines)"
  else
    echo "FAIL: $f differs with the hostile client"
    fail=1
  fi
done
python3 - "$work/attacked/report.json" <<'PY' || fail=1
import json, sys
f = json.load(open(sys.argv[1]))["timing"].get("foxglove")
assert f, "report.json has no timing.foxglove"
print("foxglove:", json.dumps(f))
assert f["client_errors"] >= 8, f"client_errors {f['client_errors']} < 8"
assert f["connections_cut"] >= 1, "the huge frame cut no connection"
assert f["clients_refused"] >= 8, f"clients_refused {f['clients_refused']} < 8"
PY
exit $fail
