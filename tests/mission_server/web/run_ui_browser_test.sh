#!/usr/bin/env bash
# Runs ui_browser_test.mjs against a UI host started here on a free port of 127.0.0.1.
#
#   run_ui_browser_test.sh --agents N --script ui_browser_test.mjs [--node node]
#       [--chromium /usr/bin/chromium] [--modules web_ui_static/node_modules] -- HOST [ARGS...]
#
# HOST is started as `HOST ARGS... --serve 127.0.0.1:0 --url-file FILE` (swima_ui_dev_host's
# flags): it must write its URL to FILE once listening. It is stopped (SIGTERM, by its pid)
# when the script is done; the exit code is the script's.
set -euo pipefail

agents="" script="" node="node" chromium="/usr/bin/chromium" modules=""
while [[ $# -gt 0 && "$1" != "--" ]]; do
  case "$1" in
    --agents) agents="$2"; shift 2 ;;
    --script) script="$2"; shift 2 ;;
    --node) node="$2"; shift 2 ;;
    --chromium) chromium="$2"; shift 2 ;;
    --modules) modules="$2"; shift 2 ;;
    *) echo "run_ui_browser_test: unknown option $1" >&2; exit 2 ;;
  esac
done
[[ "${1:-}" == "--" ]] || { echo "run_ui_browser_test: missing -- HOST ..." >&2; exit 2; }
shift
[[ -n "$agents" && -n "$script" && $# -gt 0 ]] || { echo "run_ui_browser_test: need --agents, --script and a host" >&2; exit 2; }

tmp=$(mktemp -d)
host_pid=""
cleanup() {
  if [[ -n "$host_pid" ]] && kill -0 "$host_pid" 2>/dev/null; then
    kill -TERM "$host_pid" 2>/dev/null || true
    wait "$host_pid" 2>/dev/null || true
  fi
  rm -rf "$tmp"
}
trap cleanup EXIT

"$@" --serve 127.0.0.1:0 --url-file "$tmp/url" &
host_pid=$!
for _ in $(seq 200); do
  [[ -s "$tmp/url" ]] && break
  kill -0 "$host_pid" 2>/dev/null || { echo "run_ui_browser_test: the host exited before listening" >&2; exit 1; }
  sleep 0.1
done
[[ -s "$tmp/url" ]] || { echo "run_ui_browser_test: no URL from the host after 20 s" >&2; exit 1; }
url=$(cat "$tmp/url")

args=(--url "$url" --agents "$agents" --chromium "$chromium")
[[ -n "$modules" ]] && args+=(--modules "$modules")
set +e
"$node" "$script" "${args[@]}"
rc=$?
set -e
exit $rc
