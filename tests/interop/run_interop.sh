#!/usr/bin/env bash
# Interop check: a swima_dds publisher (N participants in one process, telemetry at 10 Hz)
# and two outside subscribers -- plain Cyclone C and eProsima Fast DDS -- that must each see
# all N agents within W seconds of their start.
#
#   run_interop.sh --bin DIR --config FILE [--agents N] [--within W] [--late L] [--no-fastdds]
#
# --late L starts the subscribers L seconds after the publisher (an outside tool joining a
# running swarm) instead of together with it.
#
# Bounded: every child runs under timeout(1) and is killed on exit. The domain id is taken
# with the same /tmp/swima-dds-domain-<id>.lock files as tests/dds/test_domain.h.
set -uo pipefail

bin=""
config=""
agents=50
within=5
late=0
fastdds=1
while (($#)); do
  case "$1" in
    --bin) bin="$2"; shift 2 ;;
    --config) config="$2"; shift 2 ;;
    --agents) agents="$2"; shift 2 ;;
    --within) within="$2"; shift 2 ;;
    --late) late="$2"; shift 2 ;;
    --swarm) swarm="$2"; shift 2 ;;
    --mission) mission="$2"; shift 2 ;;
    --no-fastdds) fastdds=0; shift ;;
    *) echo "run_interop: unknown argument $1" >&2; exit 2 ;;
  esac
done
[[ -n "$bin" && -f "$config" ]] || { echo "run_interop: need --bin DIR --config FILE" >&2; exit 2; }
for exe in telemetry_publisher c_subscriber; do
  [[ -x "$bin/$exe" ]] || { echo "run_interop: missing $bin/$exe" >&2; exit 2; }
done
if ((fastdds)) && [[ ! -x "$bin/fastdds_subscriber" ]]; then
  echo "run_interop: missing $bin/fastdds_subscriber" >&2
  exit 2
fi

# A free test domain (1..230), starting from one derived from our PID.
source "$(dirname "${BASH_SOURCE[0]}")/../lib/dds_test_env.sh"
swima_lock_domain run_interop 1 230 $$
swima_work_dir interop

export CYCLONEDDS_URI="file://$(realpath "$config")"
limit=$((within + late + 10))  # hard stop for any child

echo "run_interop: domain $domain, $agents agents, within $within s, subscribers start" \
  "$late s after the publisher, CYCLONEDDS_URI=$CYCLONEDDS_URI"
if [[ -n "${swarm:-}" ]]; then
  # the real simulation: swarm run = the pond process (50 agent participants + the pond's)
  # and the mission server process, in real time
  timeout -k 2 "$limit" "$swarm" run "$mission" --agents "$agents" --realtime 1 --quiet \
    --duration "$((within + late + 4))" --domain "$domain" --out "$work/run" \
    >"$work/p.out" 2>"$work/p.err" &
else
  timeout -k 2 "$limit" "$bin/telemetry_publisher" --agents "$agents" --rate-hz 10 \
    --duration "$((within + late + 2))" --domain "$domain" >"$work/p.out" 2>"$work/p.err" &
fi
p_pid=$!; pids+=("$p_pid")
sleep "$late"
verify=(); [[ -n "${swarm:-}" ]] && verify=(--verify sim)
timeout -k 2 "$limit" "$bin/c_subscriber" "${verify[@]}" --expect "$agents" --timeout "$within" --domain "$domain" \
  >"$work/c.out" 2>"$work/c.err" &
c_pid=$!; pids+=("$c_pid")
if ((fastdds)); then
  timeout -k 2 "$limit" "$bin/fastdds_subscriber" "${verify[@]}" --expect "$agents" --timeout "$within" \
    --domain "$domain" >"$work/f.out" 2>"$work/f.err" &
  f_pid=$!; pids+=("$f_pid")
fi

status=0
report() {  # name pid out err
  local name=$1 pid=$2 out=$3 err=$4 rc
  wait "$pid"; rc=$?
  local summary
  summary=$(grep '^{' "$out" | tail -n 1)
  echo "run_interop: $name exit $rc: ${summary:-no summary}"
  if ((rc != 0)); then
    status=1
    sed 's/^/  | /' "$err" | tail -n 20
    grep -c 'first seen' "$out" | sed 's/^/  | agents seen: /'
  fi
}
report c_subscriber "$c_pid" "$work/c.out" "$work/c.err"
if ((fastdds)); then report fastdds_subscriber "$f_pid" "$work/f.out" "$work/f.err"; fi
kill "$p_pid" 2>/dev/null
wait "$p_pid"
echo "run_interop: publisher: $(tr '\n' ' ' <"$work/p.out")"
if [[ -s "$work/p.err" ]]; then sed 's/^/  | /' "$work/p.err" | tail -n 20; fi
exit $status
