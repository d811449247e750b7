"""Trains the six SARN forward models (the paper's protocol, or a short one with --quick) and
plots, for one leg, the foot contact and the model's prediction over the last ticks of each gait,
with pandas and matplotlib; then walks the gap course with the trained models.

    python examples/train_and_plot.py --quick --out train.png
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import sarnwalk  # noqa: E402

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--quick", action="store_true", help="400 ticks per gait, one cycle")
parser.add_argument("--leg", default="R0")
parser.add_argument("--ticks", type=int, default=300, help="ticks shown per gait")
parser.add_argument("--out", default="train.png")
args = parser.parse_args()

GAITS = ["wave", "tetrapod", "caterpillar"]  # the training walk's gait slots
params = dict(gait_block=400, cycles=1, eval_ticks=50) if args.quick else {}
result = sarnwalk.train("sarn", **params)
print(result, "\nprediction MSE per leg and gait:\n", result.mse)

s = result.series  # tick, gait, ctr_<leg>, fc_<leg>, rf_<leg>, err_<leg>, wnorm_<leg>
fig, axes = plt.subplots(3, 1, figsize=(9, 7), sharey=True)
for ax, (slot, block) in zip(axes, s.groupby("gait")):
    tail = block.tail(args.ticks)
    ax.plot(tail["tick"], tail[f"fc_{args.leg}"], label="foot contact FC")
    ax.plot(tail["tick"], tail[f"rf_{args.leg}"], label="prediction RF", linestyle="--")
    ax.set_title(f"leg {args.leg}, {GAITS[int(slot)]} gait")
    ax.set_xlabel("tick")
axes[0].legend(loc="upper right")
fig.tight_layout()
fig.savefig(args.out, dpi=100)
print("wrote", args.out)

summary, signals = sarnwalk.run_trial("gap", controller="adaptive", models=result.models,
                                      duration=15, seed=1)
print({k: summary[k] for k in ("success", "traverse_time_s", "distance_m", "fell")})
print(signals[["time_s", "x", f"contact_{args.leg}"]].tail())
