#!/usr/bin/env bash
# The cluster path against a real Slurm (issue 31), on a one-node cluster of this machine:
#  1. the quick tiers of two cases as one job array (ci/cluster), merged by the dependent job,
#     give the direct runs' results: the same measures to the bit, the same checks and statuses;
#  2. a task requeued mid-point (scontrol requeue: Slurm's SIGTERM, as before a time limit or a
#     preemption) saves its checkpoint, resumes from it on its next start, and still gives the
#     direct run's result to the bit.
# Installs Slurm and munge if missing (ci/deps-slurm), stops every daemon it started and removes
# its scratch folder. CYTOSOL_SKIP_SLURM=1 skips it (exit 77, ctest's SKIP) for local runs.
set -euo pipefail
if [ "${CYTOSOL_SKIP_SLURM:-0}" = 1 ]; then
  echo "test_slurm: skipped (CYTOSOL_SKIP_SLURM=1)"
  exit 77
fi
root=$(cd "$(dirname "$0")/../.." && pwd)
cd "$root"
export CYTOSOL=${CYTOSOL:-$root/build/harness/cytosol}
export OMP_NUM_THREADS=1
ci/deps-slurm
scratch=$(mktemp -d "${TMPDIR:-/tmp}/cytosol-slurm.XXXXXX")
# shellcheck source=tests/cluster/one_node_slurm.sh
source tests/cluster/one_node_slurm.sh
cleanup() {
  slurm_stop
  rm -rf "$scratch"
}
trap cleanup EXIT
start=$SECONDS
slurm_start "$scratch/slurm"

# Waits until job $1 (all its array tasks) has left the queue.
wait_for_job() {
  for _ in $(seq 1200); do
    [ -z "$(squeue -h -j "$1" 2>/dev/null)" ] && return 0
    sleep 0.5
  done
  echo "test_slurm: job $1 still queued after 10 min" >&2
  return 1
}

# A direct run of the same tier; a failed check (exit 1) is the results' to compare.
direct() {
  "$CYTOSOL" run "$@" --out "$scratch/direct" --quiet > /dev/null || [ $? -eq 1 ]
}

echo "== the quick tiers of two cases as one array, merged"
ci/cluster cases/empty_channel_viscosity.json cases/phi_overlap.json --tier quick --out "$scratch/array"
wait_for_job "$(cat "$scratch/array/merge_job")"
cat "$scratch"/array/logs/merge_*.log
for c in empty_channel_viscosity phi_overlap; do
  direct "cases/$c.json" --tier quick
  /usr/bin/python3 tests/cluster/same_result.py "$scratch/array/$c.quick.json" "$scratch/direct/$c.quick.json"
done

echo "== a task requeued mid-point resumes from its checkpoint"
long=(--set steps=40000 --set sample_every=500)
ci/cluster cases/long_run_drift.json --tier quick "${long[@]}" --out "$scratch/requeue"
task="$(cat "$scratch/requeue/array_job")_0"
for _ in $(seq 600); do
  [ "$(squeue -h -j "$task" -o %t)" = R ] && break
  sleep 0.1
done
sleep 3  # well inside the point: 40,000 steps take 10-20 s here
scontrol requeue "$task"
# A requeued job waits out a begin time of about two minutes; the test need not.
for _ in $(seq 600); do
  [ "$(squeue -h -j "$task" -o %t)" = PD ] && break
  sleep 0.1
done
scontrol update jobid="$task" StartTime=now
wait_for_job "$(cat "$scratch/requeue/merge_job")"
log=$(cat "$scratch"/requeue/logs/*_0.log)
echo "$log"
grep -q "stopped by SIGTERM (SIGTERM: checkpoint .* saved at step [1-9]" <<<"$log" ||
  { echo "test_slurm: the task did not save a checkpoint on SIGTERM" >&2; exit 1; }
grep -q "resuming from .* at step [1-9]" <<<"$log" ||
  { echo "test_slurm: the requeued task did not resume from its checkpoint" >&2; exit 1; }
direct cases/long_run_drift.json --tier quick "${long[@]}"
/usr/bin/python3 tests/cluster/same_result.py "$scratch/requeue/long_run_drift.quick.json" \
  "$scratch/direct/long_run_drift.quick.json"
echo "test_slurm: passed in $((SECONDS - start)) s"
