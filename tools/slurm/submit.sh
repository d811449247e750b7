#!/usr/bin/env bash
# Submits an experiment as a Slurm job array: a training job (the forward models, once), an array
# of SHARDS shards after it (--dependency=afterok), and the aggregation after the whole array
# (--dependency=afterok). Prints the three job ids. See docs/cluster.md.
#
# usage: tools/slurm/submit.sh --shards N --out DIR [--sarnwalk PATH] [--kinds "sarn ..."]
#            [--cpus-per-task C] [--sbatch "OPTIONS"] -- EXPERIMENT [EXPERIMENT OPTIONS...]
#   --out       the output folder, on a file system every node sees (records in DIR/records,
#               models in DIR/models, logs in DIR/logs)
#   --kinds     the forward models to train and pass with --model (default: sarn adaptive-neuron)
#   --sbatch    further sbatch options for every job (e.g. "--partition=short --time=2:00:00")
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
sarnwalk=$(command -v sarnwalk || true)
shards="" out="" kinds="sarn adaptive-neuron" cpus=1 extra=""
while [ $# -gt 0 ]; do
  case $1 in
    --shards) shards=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --sarnwalk) sarnwalk=$2; shift 2 ;;
    --kinds) kinds=$2; shift 2 ;;
    --cpus-per-task) cpus=$2; shift 2 ;;
    --sbatch) extra=$2; shift 2 ;;
    --) shift; break ;;
    *) echo "submit.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
done
if [ -z "$shards" ] || [ -z "$out" ] || [ $# -lt 1 ]; then
  echo "usage: submit.sh --shards N --out DIR [--sarnwalk PATH] -- EXPERIMENT [OPTIONS...]" >&2
  exit 2
fi
case $shards in ''|*[!0-9]*) echo "submit.sh: --shards must be a positive integer, got '$shards'" >&2; exit 2 ;; esac
if [ "$shards" -lt 1 ]; then echo "submit.sh: --shards must be at least 1" >&2; exit 2; fi
if [ -z "$sarnwalk" ] || [ ! -x "$sarnwalk" ]; then
  echo "submit.sh: no sarnwalk executable (give --sarnwalk PATH)" >&2
  exit 2
fi
sarnwalk=$(cd "$(dirname "$sarnwalk")" && pwd)/$(basename "$sarnwalk")
mkdir -p "$out/logs" "$out/models"
out=$(cd "$out" && pwd)
models=()
for kind in $kinds; do models+=(--model "$out/models/$kind/forward_models.json"); done
# shellcheck disable=SC2086  # $extra: sbatch options, split on purpose
train=$(sbatch --parsable $extra --output="$out/logs/train-%j.out" \
  "$here/train.sbatch" "$sarnwalk" "$out/models" $kinds)
# shellcheck disable=SC2086
array=$(sbatch --parsable $extra --dependency="afterok:$train" --array="0-$((shards - 1))" \
  --cpus-per-task="$cpus" --output="$out/logs/shard-%A_%a.out" \
  "$here/shard.sbatch" "$sarnwalk" "$out" "$shards" "$@" "${models[@]}")
# shellcheck disable=SC2086
aggregate=$(sbatch --parsable $extra --dependency="afterok:$array" \
  --output="$out/logs/aggregate-%j.out" \
  "$here/aggregate.sbatch" "$sarnwalk" "$out" "$@" "${models[@]}")
echo "train $train"
echo "array $array"
echo "aggregate $aggregate"
