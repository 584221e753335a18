#!/usr/bin/env bash
# Profiles the stepping phase of a lockstep run with perf (Linux perf, `perf record`).
#
#   bench/scale/profile_scale.sh [--swarm build/bin/swarm] [--agents 1000] [--duration 10]
#                                [--seconds 30] [--out /tmp/swima-scale-profile] [--dwarf]
#
# Starts `swarm server` and `swarm sim` (lockstep, pinned to cores 0,1 like run_scale.sh),
# waits until the sim has stepped past t = 0.5 s (the server's initial planning is over),
# then records both processes for --seconds and prints the top symbols per process and per
# thread. --dwarf records DWARF call graphs (bigger files) instead of flat samples.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
swarm="${SWARM:-$repo/build/bin/swarm}"
mission="$repo/missions/scale_pond.yaml"
agents=1000 duration=10 seconds=30 out=/tmp/swima-scale-profile domain=229 cpus=0,1 dwarf=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    --swarm) swarm="$2"; shift 2 ;;
    --mission) mission="$2"; shift 2 ;;
    --agents) agents="$2"; shift 2 ;;
    --duration) duration="$2"; shift 2 ;;
    --seconds) seconds="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --domain) domain="$2"; shift 2 ;;
    --cpus) cpus="$2"; shift 2 ;;
    --dwarf) dwarf=1; shift ;;
    *) echo "profile_scale.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
command -v perf >/dev/null || { echo "profile_scale.sh: perf is not installed (linux-perf)" >&2; exit 2; }
# never delete what we were given: --out must be new or empty
if [[ -e "$out" && -n "$(ls -A "$out" 2>/dev/null)" ]]; then
  echo "profile_scale.sh: --out $out exists and is not empty (give a new directory)" >&2; exit 2
fi
mkdir -p "$out/run"
flags=("$mission" --agents "$agents" --duration "$duration" --quiet --out "$out/run" --domain "$domain")
taskset -c "$cpus" "$swarm" server "${flags[@]}" 2>"$out/server.stderr" & srv=$!
taskset -c "$cpus" "$swarm" sim "${flags[@]}" 2>"$out/sim.stderr" & sim=$!
cleanup() { kill "$sim" "$srv" 2>/dev/null || true; }
trap cleanup EXIT

# stepping has begun once telemetry.csv holds a line past t = 0.5 s
t0=$SECONDS
until [[ -f "$out/run/telemetry.csv" ]] &&
      awk -F, 'NR > 1 && $3 + 0 > 0.5 { found = 1; exit } END { exit !found }' "$out/run/telemetry.csv"; do
  kill -0 "$sim" 2>/dev/null || { echo "the sim ended before stepping:" >&2; tail -3 "$out/sim.stderr" >&2; exit 1; }
  sleep 1
done
echo "stepping after $((SECONDS - t0)) s; recording ${seconds} s" >&2
# per-thread CPU over the window (from /proc), and how busy the whole machine was
thread_cpu() {  # pid -> "tid comm ticks" lines
  for t in /proc/"$1"/task/*; do
    [[ -r $t/stat ]] || continue
    awk -v tid="${t##*/}" '{ s = $0; sub(/^.*\) /, "", s); split(s, f, " ");
      c = $0; sub(/^[^(]*\(/, "", c); sub(/\).*$/, "", c);
      print tid, c, f[12] + f[13] }' "$t/stat"
  done
}
machine_ticks() { awk '/^cpu / { print $2 + $3 + $4 + $7 + $8, $2 + $3 + $4 + $5 + $6 + $7 + $8 }' /proc/stat; }
thread_cpu "$sim" > "$out/sim.threads.0"; thread_cpu "$srv" > "$out/server.threads.0"
read -r m_busy0 m_all0 < <(machine_ticks)
cg=(-g)
[[ $dwarf == 1 ]] && cg=(--call-graph dwarf,16384)
perf record -F 199 "${cg[@]}" -p "$sim" -o "$out/sim.perf.data" -- sleep "$seconds" 2>"$out/perf_sim.stderr" &
perf record -F 199 "${cg[@]}" -p "$srv" -o "$out/server.perf.data" -- sleep "$seconds" 2>"$out/perf_server.stderr"
thread_cpu "$sim" > "$out/sim.threads.1" || true; thread_cpu "$srv" > "$out/server.threads.1" || true
read -r m_busy1 m_all1 < <(machine_ticks)
wait
trap - EXIT
hz=$(getconf CLK_TCK)
{
  echo "=== cores used per thread over the ${seconds} s window (CPU s / wall s)"
  for p in sim server; do
    join <(sort "$out/$p.threads.0") <(sort "$out/$p.threads.1") |
      awk -v p="$p" -v hz="$hz" -v w="$seconds" '{ d = ($5 - $3) / hz / w; tot[$2] += d; all += d }
        END { for (c in tot) if (tot[c] >= 0.005) printf "  %-7s %-14s %.2f\n", p, c, tot[c];
              printf "  %-7s %-14s %.2f\n", p, "(all)", all }'
  done
  awk -v b="$((m_busy1 - m_busy0))" -v a="$((m_all1 - m_all0))" -v n="$(nproc)" \
    'BEGIN { printf "  machine busy: %.0f%% of %d cores (all processes, not only these)\n", 100 * b / a, n }'
} | tee "$out/threads.txt"
for p in sim server; do
  {
    echo "=== $p: share of samples by thread and library"
    perf report -i "$out/$p.perf.data" --no-children --sort comm,dso --stdio -g none 2>/dev/null |
      { grep -v '^#' | grep -v '^$' | head -15 || true; }
    echo "=== $p: top symbols"
    perf report -i "$out/$p.perf.data" --no-children --sort comm,dso,symbol --stdio -g none 2>/dev/null |
      { grep -v '^#' | grep -v '^$' | head -40 || true; }
  } | tee "$out/$p.top.txt"
done
echo "perf data and reports in $out/" >&2
