#!/usr/bin/env bash
# Issue #15: `swarm run --record` on the default mission, and the file read back by the MCAP and
# ROS 2 CDR npm packages Foxglove uses (record_mcap_test.mjs).
#
#   record_mcap_test.sh SWARM MISSIONS_DIR NODE NODE_MODULES
set -u
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../lib/swarm_test_env.sh"
swima_swarm_test record_mcap "$@"

"$swarm" run "$missions/pond_survey.yaml" --quiet --no-render --domain "$domain" \
  --out "$work/run" --record "$work/rec/run.mcap" >"$work/run.log" 2>&1 ||
  { echo "FAIL: swarm run --record"; tail -20 "$work/run.log"; exit 1; }
"$node" "$here/record_mcap_test.mjs" "$work/rec/run.mcap" "$work/run" "$modules" \
  "$missions/pond_survey.yaml"
