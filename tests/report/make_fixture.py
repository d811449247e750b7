#!/usr/bin/python3
"""Writes a small reproduction report into DIR for the tests of tools/report/: DIR/report.json
(format sarnwalk-report/1) with two figures and three panels, four matplotlib PNGs under
DIR/fig7/ and DIR/fig9/, one table, and an empty-axes figure DIR/empty-axes.png that no panel
names (the blank-image tests put it in a panel's place).

Usage: make_fixture.py DIR
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

REPORT = {
    "format": "sarnwalk-report/1",
    "title": "sarnwalk: reproduction of Dasgupta et al. 2015 (test fixture)",
    "mode": "quick",
    "command": "sarnwalk reproduce --quick --out fixture",
    "provenance": {"sarnwalk": "0123abc+dirty", "mujoco": "4.0.1"},
    "figures": [
        {"id": "fig7", "title": "Fig. 7: crossing a 15 cm and an 11 cm gap",
         "panels": [
             {"id": "fig7-timing", "title": "backbone timing",
              "paper": "the backbone tilts up at about 680-850 ticks, down at 850, normal at 900",
              "measured": "up 702-781, down 781, normal 830",
              "numbers": {"up_start_tick": 702, "up_end_tick": 781, "normal_tick": 830,
                          "ticks": [702, 781, 830]},
              "verdict": "reproduced", "reason": "every event within 80 ticks of the paper's",
              "command": "sarnwalk reproduce --only fig7",
              "images": ["fig7/fig7.png", "fig7/joints.png"]},
             {"id": "fig7-second-gap", "title": "second gap <11 cm> & \"quotes\"",
              "paper": "the second gap is crossed at about 2100 ticks",
              "measured": "crossed at 2350 ticks",
              "numbers": {"crossing_tick": 2350},
              "verdict": "partly", "reason": "crossed, 250 ticks later than the paper",
              "command": "sarnwalk reproduce --only fig7 --seed 'a b'",
              "images": ["fig7/second gap.png"]}]},
        {"id": "fig9", "title": "Fig. 9: walking on elastic terrain",
         "panels": [
             {"id": "fig9-success", "title": "success time per elasticity",
              "paper": "success time rises with elasticity for the adaptive neuron, not for SARN",
              "measured": "SARN 2.1, 2.3, 2.2 min; adaptive neuron 2.0, 3.4, 5.1 min",
              "numbers": {"sarn_min": [2.1, 2.3, 2.2], "neuron_min": [2.0, 3.4, 5.1]},
              "verdict": "not reproduced", "reason": "SARN also slows down on high elasticity",
              "command": "sarnwalk reproduce --only fig9",
              "images": ["fig9/fig9.png"],
              "tables": [{"caption": "mean success time (min) over 5 trials",
                          "columns": ["elasticity", "SARN", "adaptive neuron", "trials"],
                          "rows": [["hard (1.0)", 2.1, 2.0, 5], ["moderate (5.0)", 2.3, 3.4, 5],
                                   ["high (10.0)", 2.2, 5.123456789, 5]]}]}]},
    ],
}


def save(fig, path):
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    plt.close(fig)


def main(folder):
    os.makedirs(folder, exist_ok=True)
    t = np.arange(0, 1200)
    fig, ax = plt.subplots(figsize=(7, 3))
    ax.plot(t, np.where((t > 702) & (t < 781), 0.4, 0.0) + 0.02 * np.sin(t / 9), label="backbone")
    ax.set_xlabel("tick")
    ax.set_ylabel("backbone joint (rad)")
    ax.legend()
    save(fig, f"{folder}/fig7/fig7.png")

    fig, axes = plt.subplots(3, 1, figsize=(7, 4), sharex=True)
    for k, ax in enumerate(axes):
        ax.plot(t, np.sin(t / 40 + k), color=f"C{k}")
        ax.grid(True)
        ax.set_ylabel(f"leg {k + 1}")
    save(fig, f"{folder}/fig7/joints.png")

    fig, ax = plt.subplots(figsize=(5, 3))
    ax.scatter([2350], [1], color="C3")
    ax.axvline(2100, color="0.5", ls="--")
    save(fig, f"{folder}/fig7/second gap.png")

    fig, axes = plt.subplots(1, 2, figsize=(7, 3), sharey=True)
    for ax, values in zip(axes, ([2.1, 2.3, 2.2], [2.0, 3.4, 5.1])):
        ax.bar(range(3), values, color="white", edgecolor="k")
        ax.set_xticks(range(3), ["hard", "moderate", "high"])
    save(fig, f"{folder}/fig9/fig9.png")

    fig, ax = plt.subplots(figsize=(7, 3))
    ax.set_xlabel("tick")
    ax.set_ylabel("backbone joint (rad)")
    save(fig, f"{folder}/empty-axes.png")

    with open(f"{folder}/report.json", "w", encoding="utf-8") as f:
        json.dump(REPORT, f, indent=1)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: make_fixture.py DIR")
    main(sys.argv[1])
