#!/usr/bin/env bash
# Issue #15 item 3, "done means": `swarm run --serve` read live by Foxglove's own client
# (foxglove_live_test.mjs). The default mission at 4x real time, so the run lasts while the
# client connects twice (each subprotocol), subscribes and decodes.
#
#   foxglove_live_test.sh SWARM MISSIONS_DIR NODE NODE_MODULES
set -u
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../../lib/swarm_test_env.sh"
swima_swarm_test foxglove_live "$@"

"$swarm" run "$missions/pond_survey.yaml" --realtime 4 --duration 40 --quiet \
  --domain "$domain" --out "$work/run" --serve 127.0.0.1:0 --url-file "$work/ui.url" \
  --foxglove-url-file "$work/fox.url" >"$work/run.log" 2>&1 &
runner=$!
pids+=("$runner")
swima_wait_for_file "$work/fox.url" "$work/run.log"
"$node" "$here/foxglove_live_test.mjs" "$(cat "$work/fox.url")" "$modules"
rc=$?
swima_reap "$runner" || { echo "FAIL: the run exited $?"; tail -20 "$work/run.log"; rc=1; }
exit $rc
