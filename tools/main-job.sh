#!/usr/bin/env bash
# The main job behind `make run`: a short CPG demo for each gait of the gait table.
set -euo pipefail
bin=$1
out=${2:-runs}
mkdir -p "$out"
for gait in wave tetrapod caterpillar tripod; do
  "$bin" cpg --gait "$gait" --steps 600 --out "$out/cpg_$gait.csv"
done
echo "CPG time series are in $out/ (columns: step, time_s, cpg_o1, cpg_o2, pcpg_1, pcpg_2, TR0 ... BJ)"
