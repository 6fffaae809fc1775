# Sourced: a one-node Slurm cluster on this machine, in a scratch folder, and its teardown.
#   slurm_start DIR   munged, slurmctld and slurmd with their keys, state, logs and sockets in DIR;
#                     exports SLURM_CONF for the client commands (sbatch, squeue, scontrol)
#   slurm_stop        stops the daemons slurm_start started, by their process ids
# The node has this machine's CPUs; without cgroup v2 support in the container, processes are
# tracked by their parents (proctrack/linuxproc) and tasks are not bound (task/none).

slurm_pids=()

slurm_start() {
  local dir=$1 host cpus mem port
  host=$(hostname -s)
  cpus=$(nproc)
  mem=$(($(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 * 9 / 10))
  port=$((20000 + RANDOM % 20000))
  mkdir -p "$dir"/{munge,state,spool,log}
  chmod 700 "$dir/munge"
  dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
  chmod 400 "$dir/munge/munge.key"
  munged --force --key-file="$dir/munge/munge.key" --socket="$dir/munge/socket" \
    --pid-file="$dir/munge/munged.pid" --log-file="$dir/log/munged.log" --seed-file="$dir/munge/seed"
  slurm_pids+=("$(cat "$dir/munge/munged.pid")")
  cat > "$dir/slurm.conf" <<CONF
ClusterName=cytosol-test
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$dir/munge/socket
CredType=cred/munge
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
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
KillWait=30
SchedulerParameters=defer_batch=0
NodeName=$host CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF=$dir/slurm.conf
  slurmctld -f "$SLURM_CONF"
  slurmd -f "$SLURM_CONF"
  local i
  for i in $(seq 100); do
    [ -s "$dir/slurmctld.pid" ] && [ -s "$dir/slurmd.pid" ] && break
    sleep 0.1
  done
  slurm_pids+=("$(cat "$dir/slurmctld.pid")" "$(cat "$dir/slurmd.pid")")
  for i in $(seq 300); do
    sinfo -h -o %t 2>/dev/null | grep -q idle && return 0
    sleep 0.2
  done
  echo "slurm: the node never came up (logs in $dir/log)" >&2
  tail -n 20 "$dir"/log/*.log >&2
  return 1
}

slurm_stop() {
  local pid dir
  dir=$(dirname "$SLURM_CONF")
  # The jobs first, so that their step daemons end before slurmd does: the spool holds one
  # socket per running step.
  scancel --user=root 2>/dev/null || true
  for _ in $(seq 600); do
    [ -z "$(squeue -h 2>/dev/null)" ] && [ -z "$(find "$dir/spool" -type s 2>/dev/null)" ] && break
    sleep 0.1
  done
  for pid in "${slurm_pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${slurm_pids[@]}"; do
    for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$pid" 2>/dev/null || true
  done
  slurm_pids=()
}
