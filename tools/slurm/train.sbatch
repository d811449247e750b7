#!/usr/bin/env bash
# Trains the forward models an experiment uses, once, before the shards start (each task of the
# array would otherwise train its own). Submitted by submit.sh.
# usage: sbatch train.sbatch SARNWALK MODELS_DIR KIND...
#   writes MODELS_DIR/KIND/forward_models.json for each KIND (sarn, adaptive-neuron)
#SBATCH --job-name=sarnwalk-train
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
set -euo pipefail
sarnwalk=$1
models=$2
shift 2
for kind in "$@"; do
  "$sarnwalk" train --forward-model "$kind" --out "$models/$kind" >/dev/null
  echo "trained $kind forward models: $models/$kind/forward_models.json"
done
