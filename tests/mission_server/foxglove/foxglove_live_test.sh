#!/usr/bin/env bash
# Issue #15 item 3, "done means": `swarm run --serve` read live by Foxglove's own client
# (foxglove_live_test.mjs). The default mission at 4x real time, so the run lasts while the
# client connects twice (each subprotocol), subscribes and decodes.
#
#   foxglove_live_test.sh SWARM MISSIONS_DIR NODE NODE_MODULES
set -u
swarm=$1 missions=$2 node=$3 modules=$4
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../../lib/dds_test_env.sh"
swima_lock_domain foxglove_live 1 230 $$
swima_work_dir foxglove_live

"$swarm" run "$missions/pond_survey.yaml" --realtime 4 --duration 40 --quiet \
  --domain "$domain" --out "$work/run" --serve 127.0.0.1:0 --url-file "$work/ui.url" \
  --foxglove-url-file "$work/fox.url" >"$work/run.log" 2>&1 &
runner=$!
pids+=("$runner")
for _ in $(seq 300); do [[ -s "$work/fox.url" ]] && break; sleep 0.1; done
[[ -s "$work/fox.url" ]] || { echo "FAIL: no Foxglove URL within 30 s"; tail "$work/run.log"; exit 1; }
"$node" "$here/foxglove_live_test.mjs" "$(cat "$work/fox.url")" "$modules"
rc=$?
wait "$runner" || { echo "FAIL: the run exited $?"; tail -20 "$work/run.log"; rc=1; }
pids=()
exit $rc
