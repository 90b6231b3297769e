#!/usr/bin/env bash
# A one-node Slurm cluster on this machine, for the tests (tests/integration/cluster_test.cpp)
# and for trying `mbm slurm` without a cluster: Debian's slurm-wlm and munge, every file under
# DIR (a munge key, slurm.conf naming this machine and its cores, state, spool, logs), its own
# ports, run as the current user (root in CI). Usage:
#   scripts/slurm-cluster.sh start DIR   # starts munged, slurmctld, slurmd; waits for the node
#   export SLURM_CONF=DIR/slurm.conf     # then sbatch, squeue, mbm slurm ... --submit use it
#   scripts/slurm-cluster.sh stop DIR    # stops the daemons it started
# Environment: MBM_SLURM_PORT (default 16817; slurmd uses the next port).
set -euo pipefail
what="${1:-}"
dir="${2:-}"
[ -n "$what" ] && [ -n "$dir" ] || { echo "usage: $0 start|stop DIR" >&2; exit 2; }
mkdir -p "$dir"
dir="$(cd "$dir" && pwd)"

stop() {
  if [ -f "$dir/slurm.conf" ]; then
    SLURM_CONF="$dir/slurm.conf" scontrol shutdown >/dev/null 2>&1 || true
  fi
  for pidfile in "$dir/slurmd.pid" "$dir/slurmctld.pid" "$dir/munge/munged.pid"; do
    [ -f "$pidfile" ] || continue
    pid="$(cat "$pidfile" 2>/dev/null || true)"
    [ -n "$pid" ] || continue
    for _ in $(seq 1 50); do kill -0 "$pid" 2>/dev/null || break; kill "$pid" 2>/dev/null || true; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
    rm -f "$pidfile"
  done
}

case "$what" in
stop)
  stop
  exit 0
  ;;
start) ;;
*)
  echo "usage: $0 start|stop DIR" >&2
  exit 2
  ;;
esac

for program in munged mungekey slurmctld slurmd sinfo; do
  command -v "$program" >/dev/null 2>&1 || { echo "$0: $program not found (install slurm-wlm and munge)" >&2; exit 1; }
done
stop  # a cluster left running in DIR
port="${MBM_SLURM_PORT:-16817}"
host="$(hostname -s)"  # the daemons talk over 127.0.0.1: no name resolution needed
cpus="$(nproc)"
memory="$(awk '/MemTotal/ { printf "%d", $2 / 1024 * 0.8 }' /proc/meminfo)"
user="$(id -un)"
mkdir -p "$dir/munge" "$dir/state" "$dir/spool" "$dir/log"
chmod 700 "$dir/munge"
[ -f "$dir/munge/munge.key" ] || mungekey -c -k "$dir/munge/munge.key" -b 1024
chmod 600 "$dir/munge/munge.key"
munged --key-file="$dir/munge/munge.key" --socket="$dir/munge/munge.socket" --pid-file="$dir/munge/munged.pid" \
  --log-file="$dir/munge/munged.log" --seed-file="$dir/munge/seed" --force
cat >"$dir/slurm.conf" <<EOF
# One node, this machine: written by mbm's scripts/slurm-cluster.sh.
ClusterName=mbm
SlurmctldHost=$host(127.0.0.1)
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket
SlurmctldPort=$port
SlurmdPort=$((port + 1))
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
SchedulerType=sched/backfill
SlurmctldTimeout=30
SlurmdTimeout=30
NodeName=$host NodeAddr=127.0.0.1 NodeHostname=$host CPUs=$cpus RealMemory=$memory State=UNKNOWN
PartitionName=mbm Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$dir/slurm.conf"
slurmctld
slurmd
for _ in $(seq 1 100); do
  state="$(sinfo -h -N -o %t 2>/dev/null | head -1 || true)"
  case "$state" in idle* | mix* | alloc*) echo "slurm-cluster.sh: node $host up ($cpus cores), SLURM_CONF=$SLURM_CONF"; exit 0 ;; esac
  sleep 0.2
done
echo "$0: the node did not come up; see $dir/log" >&2
tail -5 "$dir/log/slurmctld.log" "$dir/log/slurmd.log" >&2 || true
stop
exit 1
