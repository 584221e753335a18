#!/usr/bin/env bash
# A real one-node Slurm cluster on this machine (Debian's munged, slurmctld and slurmd, every
# file in a directory made here, every daemon stopped by the pid in its pid file): a 6-run
# sweep submitted with --slurm as one job array gives the same table, outside the timing
# column, as the same sweep run locally with --jobs 2.
#   sweep_slurm_test.sh SWARM MISSIONS_DIR
# Exit 77 (skipped) when slurm-wlm or munge is not installed (scripts/install_deps.sh).
set -euo pipefail
swarm=$(realpath "$1") missions=$(realpath "$2")
here=$(cd "$(dirname "$0")" && pwd)
for b in munged slurmctld slurmd sbatch squeue scontrol sinfo runuser; do
  command -v "$b" > /dev/null || { echo "SKIP: $b not installed (apt-get install slurm-wlm munge)"; exit 77; }
done
id munge > /dev/null 2>&1 || { echo "SKIP: no munge user (the munge package makes it)"; exit 77; }
[[ $(id -u) -eq 0 ]] || { echo "SKIP: slurmctld with SlurmUser=root needs root"; exit 77; }

dir=$(mktemp -d /tmp/swima-slurm.XXXXXX)
chmod 711 "$dir"
daemon_pidfiles=()
stop_daemons() {
  local f pid
  for f in "${daemon_pidfiles[@]}"; do
    [[ -s "$f" ]] || continue
    pid=$(cat "$f")
    kill -TERM "$pid" 2>/dev/null || continue
    for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  done
  rm -rf "$dir"
}
trap stop_daemons EXIT
trap 'exit 130' INT TERM
why() {  # a daemon did not come up: say exactly why, from its own log
  echo "FAIL: $1 could not run here; its log:"; tail -20 "$2" 2>/dev/null || echo "(no log)"
  exit 1
}

# munge: its own key, socket and pid file, as the munge user
mkdir -m 700 "$dir/munge"
dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$dir/munge/munge.key"
mkdir -m 755 "$dir/munge-run"  # the socket's directory: munged wants it searchable by all
chown -R munge:munge "$dir/munge" "$dir/munge-run"
daemon_pidfiles=("$dir/munge-run/munged.pid")
runuser -u munge -- munged --socket="$dir/munge-run/socket" --key-file="$dir/munge/munge.key" \
  --pid-file="$dir/munge-run/munged.pid" --log-file="$dir/munge/munged.log" \
  --seed-file="$dir/munge/munged.seed" || why munged "$dir/munge/munged.log"

host=$(hostname -s)
read -r ctld_port node_port < <(python3 -c '
import socket
ss = [socket.socket() for _ in range(2)]
for s in ss: s.bind(("127.0.0.1", 0))
print(*[s.getsockname()[1] for s in ss])')
mkdir "$dir/state" "$dir/spool"
cat > "$dir/slurm.conf" <<EOF2
ClusterName=swimatest
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmctldPort=$ctld_port
SlurmdPort=$node_port
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge-run/socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
MinJobAge=600
NodeName=$host NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=swima Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF2
export SLURM_CONF="$dir/slurm.conf"
daemon_pidfiles=("$dir/slurmd.pid" "$dir/slurmctld.pid" "$dir/munge-run/munged.pid")
slurmctld -f "$SLURM_CONF" || why slurmctld "$dir/slurmctld.log"
slurmd -f "$SLURM_CONF" || why slurmd "$dir/slurmd.log"
state=""
for _ in $(seq 150); do
  state=$(sinfo -h -o %T 2>/dev/null || true)
  [[ "$state" == idle ]] && break
  sleep 0.2
done
[[ "$state" == idle ]] || { echo "node state '$state'"; why slurmd "$dir/slurmd.log"; }
echo "ok one-node cluster up: $(sinfo -h -o '%P %D %T %C')"

fail=0
rc=0; "$swarm" sweep "$here/sweep_six.yaml" --slurm --max-parallel 2 --out "$dir/slurm_out" \
  2> "$dir/slurm_sweep.err" || rc=$?
cat "$dir/slurm_sweep.err" | tr '\r' '\n' | grep -v '^$' | tail -4
[[ $rc -eq 0 ]] || { echo "FAIL: swarm sweep --slurm exited $rc"; tail -20 "$dir/slurmctld.log"; fail=1; }
grep -q 'submitted slurm job [0-9]* (array 0-5)' "$dir/slurm_sweep.err" || { echo "FAIL: no job array 0-5 submitted"; fail=1; }
tasks=$(grep -l '"slurm_task"' "$dir"/slurm_out/runs/*/status.json 2>/dev/null | wc -l)
[[ $tasks -eq 6 ]] || { echo "FAIL: $tasks of 6 runs were Slurm array tasks"; fail=1; }
"$swarm" sweep "$here/sweep_six.yaml" --jobs 2 --out "$dir/local_out" 2> "$dir/local_sweep.err" || fail=1
"$swarm" sweep "$here/sweep_six.yaml" --collect --out "$dir/slurm_out"
"$swarm" sweep "$here/sweep_six.yaml" --collect --out "$dir/local_out"
# the same table outside the timing column (run_wall_s, the last)
strip() { sed 's/,[^,]*$//' "$1"; }
if diff <(strip "$dir/slurm_out/sweep.csv") <(strip "$dir/local_out/sweep.csv"); then
  echo "ok the Slurm table equals the local one ($(($(wc -l < "$dir/local_out/sweep.csv") - 1)) rows)"
else
  echo "FAIL: the tables differ"; fail=1
fi
head -3 "$dir/slurm_out/sweep.csv"
exit $fail
