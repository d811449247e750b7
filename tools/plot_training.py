#!/usr/bin/python3
"""Plots a training folder written by `sarnwalk train --out DIR` into DIR/training.png.

Top: the efference copy (CTr premotor), the foot contact and the forward model's prediction of the
right front leg R0 in the last 150 ticks of each gait of the last cycle (paper Fig. 5 a-i).
Bottom: the norm of each leg's readout weights of the active gait over the whole protocol (Fig. 4).
"""
import csv
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(folder):
    rows = list(csv.DictReader(open(f"{folder}/training.csv")))
    summary = json.load(open(f"{folder}/summary.json"))
    block = summary["params"]["gait_block"]
    total = len(rows)
    fig = plt.figure(figsize=(12, 7))
    gaits = ["wave", "tetrapod", "caterpillar"]
    for g, gait in enumerate(gaits):
        ax = fig.add_subplot(2, 3, g + 1)
        end = total - (2 - g) * block
        seg = rows[end - 150:end]
        t = [int(r["tick"]) for r in seg]
        ax.plot(t, [float(r["ctr_R0"]) for r in seg], ":", color="0.4", label="CTr efference copy")
        ax.plot(t, [float(r["fc_R0"]) for r in seg], "b-", label="foot contact")
        ax.plot(t, [float(r["rf_R0"]) for r in seg], "r--", label="prediction")
        mse = summary["legs"]["R0"][gait]["mse"]
        ax.set_title(f"R0 {gait} (MSE {mse:.3f})", fontsize=9)
        ax.set_xlabel("tick")
        if g == 0:
            ax.legend(fontsize=7, loc="lower left")
    ax = fig.add_subplot(2, 1, 2)
    t = [int(r["tick"]) for r in rows]
    for leg in ["R0", "R1", "R2", "L0", "L1", "L2"]:
        ax.plot(t, [float(r["wnorm_" + leg]) for r in rows], lw=0.7, label=leg)
    for x in range(0, total, block):
        ax.axvline(x, color="k", lw=0.3)
        ax.text(x + block / 2, ax.get_ylim()[1] * 0.95, gaits[(x // block) % 3], ha="center", fontsize=7)
    ax.set_xlabel("tick")
    ax.set_ylabel("|W_out| of the active gait")
    ax.legend(fontsize=7, ncol=6)
    fig.tight_layout()
    fig.savefig(f"{folder}/training.png", dpi=90)


if __name__ == "__main__":
    main(sys.argv[1])
