#!/usr/bin/env bash
# Regenerates docs/images/web_ui_live.png: the project's own web UI (`swarm run --serve`) during
# a live run of the default mission, with the Foxglove server of the same run listening next to
# it, in headless Chromium (scripts/screenshot_web_ui.mjs). The script refuses a PNG of 250 kB
# or more (the repository keeps it small): make the viewport in the .mjs smaller then.
#
#   scripts/screenshot_web_ui.sh [BUILD_DIR] [OUT.png]    (defaults: build, docs/images/web_ui_live.png)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
out=${2:-$root/docs/images/web_ui_live.png}
chromium=${CHROMIUM:-/usr/bin/chromium}
source "$root/tests/lib/dds_test_env.sh"
swima_lock_domain screenshot_web_ui 200 230  # a DDS domain no test holds now
work=$(mktemp -d /tmp/swima-screenshot.XXXXXX)
run_pid=""
cleanup() {
  [[ -n $run_pid ]] && kill "$run_pid" 2>/dev/null && wait "$run_pid" 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT

"$build/bin/swarm" run "$root/missions/pond_survey.yaml" --seed 1 --realtime 8 --duration 400 \
  --quiet --domain "$domain" --out "$work/run" --serve 127.0.0.1:0 \
  --url-file "$work/ui.url" --foxglove-url-file "$work/fox.url" >"$work/run.log" 2>&1 &
run_pid=$!
for _ in $(seq 300); do [[ -s "$work/ui.url" ]] && break; sleep 0.1; done
[[ -s "$work/ui.url" ]] || { echo "screenshot_web_ui: no UI URL"; tail "$work/run.log"; exit 1; }
echo "screenshot_web_ui: UI $(cat "$work/ui.url"), Foxglove $(cat "$work/fox.url" 2>/dev/null)"
node "$root/scripts/screenshot_web_ui.mjs" "$(cat "$work/ui.url")" "$work/shot.png" \
  "$root/web_ui_static/node_modules" "$chromium" 240
size=$(stat -c %s "$work/shot.png")
((size < 250000)) || { echo "screenshot_web_ui: $size bytes, not under 250 kB"; exit 1; }
mkdir -p "$(dirname "$out")"
cp "$work/shot.png" "$out"
echo "screenshot_web_ui: $out, $size bytes"
