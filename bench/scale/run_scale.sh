#!/usr/bin/env bash
# Scaling benchmark of swima-swarm (issue "Scale on 2 cores").
#
#   bench/scale/run_scale.sh [--swarm build/bin/swarm] [--quick] [--agents 10 100 ...]
#                            [--reps 3] [--duration 100:60,1000:10,3000:5,*:2]
#                            [--rt-duration 1000:20,*:5] [--timeout-min 8] [--out bench/results]
#
# Writes bench/results/scale.json, scale.md and (with matplotlib or gnuplot) scale.png.
# Needs bash, python3 (standard library), taskset (util-linux) and GNU time (/usr/bin/time).
# All options are scale_bench.py's: run with --help for the list; README.md explains them.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"

swarm="${SWARM:-$repo/build/bin/swarm}"
args=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --swarm) swarm="$2"; shift 2 ;;
    *) args+=("$1"); shift ;;
  esac
done

for tool in python3 taskset; do
  command -v "$tool" >/dev/null || { echo "run_scale.sh: $tool is needed" >&2; exit 2; }
done
[[ -x /usr/bin/time ]] || { echo "run_scale.sh: GNU time (/usr/bin/time, Debian package 'time') is needed" >&2; exit 2; }

# Debian's python3 has python3-matplotlib (scripts/install_deps.sh) for scale.png
py=python3; [[ -x /usr/bin/python3 ]] && py=/usr/bin/python3
exec "$py" "$here/scale_bench.py" --swarm "$swarm" "${args[@]+"${args[@]}"}"
