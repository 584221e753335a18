# Sourced by the shell tests that run `swarm` against the shipped missions: their arguments, a
# DDS domain and a work directory (tests/lib/dds_test_env.sh), and waiting on what they start.
#
#   source tests/lib/swarm_test_env.sh
#   swima_swarm_test NAME SWARM MISSIONS_DIR [NODE NODE_MODULES]
#       # sets $swarm $missions $node $modules, $domain (one of 1-230) and $work (pids+=())
#   swima_wait_for_file FILE LOG      # up to 30 s for FILE to be written, else FAIL and exit 1
#   swima_reap PID                    # waits for a started PID, drops it from pids, returns its rc
source "$(dirname "${BASH_SOURCE[0]}")/dds_test_env.sh"

swima_swarm_test() {
  local name=$1
  swarm=$2 missions=$3 node=${4:-} modules=${5:-}
  swima_lock_domain "$name" 1 230 $$
  swima_work_dir "$name"
}

swima_wait_for_file() {
  local file=$1 log=$2
  for _ in $(seq 300); do [[ -s "$file" ]] && return 0; sleep 0.1; done
  echo "FAIL: no $(basename "$file") within 30 s"
  tail -20 "$log"
  exit 1
}

swima_reap() {
  local pid=$1 rc kept=() p
  wait "$pid"
  rc=$?
  for p in "${pids[@]}"; do [[ $p == "$pid" ]] || kept+=("$p"); done
  pids=("${kept[@]}")
  return $rc
}
