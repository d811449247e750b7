#!/usr/bin/env bash
# The tables of an experiment from the records of all its shards (no trial runs): trials.csv,
# conditions.json and the plot in OUT. Submitted by submit.sh with --dependency=afterok on the
# array; exits 4 and lists the missing trials if a shard did not finish.
# usage: sbatch aggregate.sbatch SARNWALK OUT EXPERIMENT [OPTIONS...]
#SBATCH --job-name=sarnwalk-aggregate
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
set -euo pipefail
sarnwalk=$1
out=$2
shift 2
"$sarnwalk" experiment "$@" --out "$out" --aggregate
