#!/usr/bin/env bash
# One task of the job array: shard SLURM_ARRAY_TASK_ID of SHARDS of an experiment, its records in
# OUT/records (one folder on a shared file system for all tasks). The shard is passed explicitly
# (--shard K/N), so a resubmitted task (sbatch --array=K) runs the same trials. Submitted by
# submit.sh, after the training job.
# usage: sbatch --array=0-(SHARDS-1) shard.sbatch SARNWALK OUT SHARDS EXPERIMENT [OPTIONS...]
#   OPTIONS: the experiment's options (--trials, --duration, --set, --param, --model ...), the same
#   for every task and for the aggregation
#SBATCH --job-name=sarnwalk-shard
#SBATCH --ntasks=1
set -euo pipefail
sarnwalk=$1
out=$2
shards=$3
shift 3
status=0
"$sarnwalk" experiment "$@" --out "$out" --shard "$SLURM_ARRAY_TASK_ID/$shards" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" || status=$?
# 3: some trial ended unstable or in an error; it is recorded, and the aggregation lists it
if [ "$status" -eq 3 ]; then status=0; fi
exit "$status"
