#!/usr/bin/env bash
# A single-node Slurm on this machine for tests (tests/app/slurm_cli_test.cpp): munged,
# slurmctld and slurmd on localhost, everything (config, state, sockets, logs, pid files)
# under DIR, nothing in /etc changed. Needs root and Debian's slurm-wlm and munge.
#   local_cluster.sh start DIR   # prints nothing on success; SLURM_CONF=DIR/slurm.conf
#   local_cluster.sh stop DIR    # ends the daemons it started (by their pid files)
# ProctrackType=proctrack/linuxproc and TaskPlugin=task/none: no cgroups needed.
set -euo pipefail
cmd=$1
dir=$2
stop() {
  for p in slurmd slurmctld munged; do
    if [ -f "$dir/$p.pid" ]; then
      kill "$(cat "$dir/$p.pid")" 2>/dev/null || true
      rm -f "$dir/$p.pid"
    fi
  done
}
if [ "$cmd" = stop ]; then
  stop
  exit 0
fi
[ "$cmd" = start ] || { echo "usage: local_cluster.sh start|stop DIR" >&2; exit 2; }
[ "$(id -u)" -eq 0 ] || { echo "local Slurm needs root (SlurmUser=root)" >&2; exit 3; }
for b in munged mungekey slurmctld slurmd sbatch sinfo; do
  command -v "$b" >/dev/null || { echo "$b not found: install slurm-wlm and munge" >&2; exit 3; }
done
mkdir -p "$dir/state" "$dir/spool"
chmod 700 "$dir"
host=$(hostname -s)
# Free ports: the kernel's pick for two listening sockets.
ports=$(python3 -c 'import socket
s=[socket.socket() for _ in range(2)]
[x.bind(("127.0.0.1",0)) for x in s]
print(" ".join(str(x.getsockname()[1]) for x in s))')
read -r ctld_port d_port <<<"$ports"
[ -f "$dir/munge.key" ] || mungekey --create --keyfile="$dir/munge.key" >/dev/null 2>&1 ||
  { dd if=/dev/urandom of="$dir/munge.key" bs=1024 count=1 2>/dev/null; }
chmod 600 "$dir/munge.key"
munged --force --socket="$dir/munge.socket" --key-file="$dir/munge.key" \
  --pid-file="$dir/munged.pid" --log-file="$dir/munged.log" --seed-file="$dir/munge.seed"
cpus=$(nproc)
cat >"$dir/slurm.conf" <<CONF
ClusterName=balancelabtest
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$dir/munge.socket
CredType=cred/munge
SlurmctldPort=$ctld_port
SlurmdPort=$d_port
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
ReturnToService=2
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
SlurmctldTimeout=30
SlurmdTimeout=30
NodeName=$host CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP OverSubscribe=YES
CONF
export SLURM_CONF=$dir/slurm.conf
slurmctld -c -f "$dir/slurm.conf"
slurmd -f "$dir/slurm.conf"
for _ in $(seq 1 60); do
  state=$(sinfo -h -o %t 2>/dev/null || true)
  case "$state" in idle*|mix*|alloc*) exit 0 ;; esac
  sleep 0.5
done
echo "the local node did not become idle (state '${state:-none}'); see $dir/*.log" >&2
stop
exit 3
