#!/usr/bin/env bash
# Issue #17 item 12: report.html of a real run (the default mission with a brown-out and a
# tracker dropout, so the page has faults to show and a target to miss), checked in headless
# Chromium by report_html_browser_test.mjs. The full-page screenshot is saved in the test's
# work directory and copied to KEEP_DIR (for a person to look at; the work directory goes).
#
#   report_html_browser_test.sh SWARM MISSIONS_DIR NODE CHROMIUM NODE_MODULES KEEP_DIR
set -u
swarm=$1 missions=$2 node=$3 chromium=$4 modules=$5 keep=$6
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../lib/dds_test_env.sh"
swima_lock_domain report_html 1 230 $$
swima_work_dir report_html

"$swarm" run "$missions/pond_survey.yaml" --quiet --domain "$domain" --out "$work/run" \
  --fault brownout:1,duration_s=2@60 --fault tracker_dropout:2,duration_s=20@100 \
  >"$work/run.log" 2>&1 || { echo "FAIL: swarm run"; tail -20 "$work/run.log"; exit 1; }
"$node" "$here/report_html_browser_test.mjs" --run "$work/run" --screenshot "$work/report.png" \
  --chromium "$chromium" --modules "$modules"
rc=$?
if [[ -s "$work/report.png" ]]; then
  mkdir -p "$keep" && cp "$work/report.png" "$keep/report.png" && echo "screenshot: $keep/report.png"
fi
exit $rc
