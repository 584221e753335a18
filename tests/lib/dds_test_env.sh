# Sourced by the shell tests that start DDS processes: a DDS domain no other test holds, and a
# work directory whose background processes are stopped and removed on exit.
#
#   source tests/lib/dds_test_env.sh
#   swima_lock_domain NAME FIRST LAST [OFFSET]   # sets $domain; the lock lives as long as we do
#   swima_work_dir NAME                          # sets $work; add background PIDs to pids+=()

# Takes the first free domain of FIRST..LAST, trying from FIRST + OFFSET % (LAST - FIRST + 1).
swima_lock_domain() {
  local name=$1 first=$2 last=$3 offset=${4:-0} span k d
  span=$((last - first + 1))
  domain=""
  for ((k = 0; k < span; k++)); do
    d=$((first + (offset + k) % span))
    exec {lock_fd}>"/tmp/swima-dds-domain-$d.lock" || continue
    if flock -n "$lock_fd"; then domain=$d; return 0; fi
    exec {lock_fd}>&-
  done
  echo "$name: no free test domain in $first-$last" >&2
  exit 2
}

swima_work_dir() {
  work=$(mktemp -d "/tmp/swima-$1.XXXXXX")
  pids=()
  trap _swima_cleanup EXIT
  trap 'exit 130' INT TERM
}

_swima_cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null; done
  rm -rf "$work"
}
