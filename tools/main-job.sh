#!/usr/bin/env bash
# The main job behind `make run`:
#   1. train the six SARN forward models on flat ground (paper section 4.1) -> OUT/train
#   2. run every default course 10 times with the forward models and without (the control
#      condition) -> OUT/behaviours, and print the table of successes and traverse times.
set -euo pipefail
bin=$1
out=${2:-runs}
python=/usr/bin/python3
[ -x "$python" ] || python=python3

"$bin" train --out "$out/train" > /dev/null
if "$python" tools/plot_training.py "$out/train" 2> /dev/null; then
  echo "wrote $out/train/training.png"
fi

echo
echo "== every default course, 10 trials each, with the SARN forward models and without"
"$bin" experiment behaviours --model "$out/train/forward_models.json" --out "$out/behaviours"
echo
echo "outputs: $out/train (forward_models.json, training.csv, summary.json, training.png),"
echo "         $out/behaviours (trials.csv, conditions.json, records/, plot.png)"
