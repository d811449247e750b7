#!/usr/bin/python3
"""Plots an experiment folder written by `sarnwalk experiment NAME --out DIR` into DIR/plot.png.

elastic-terrain: mean success time (min) per elasticity with one-SD whiskers, one panel per forward
model, in the style of Dasgupta et al. 2015 Fig. 9. behaviours: success rate per course for the
SARN forward models and for the control condition. gap-width: success rate against the gap width,
one line per forward model, with the 80 % line of the summary.
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(folder):
    data = json.load(open(f"{folder}/conditions.json"))
    conds = data["conditions"]
    if data["experiment"] == "elastic-terrain":
        models = sorted({c["forward_model"] for c in conds}, key=lambda m: m != "sarn")
        # one y scale for both panels, so the bars compare across models
        fig, axes = plt.subplots(1, len(models), figsize=(4.5 * len(models), 3.6), sharey=True)
        for ax, model, letter in zip(axes, models, "ab"):
            cs = sorted((c for c in conds if c["forward_model"] == model), key=lambda c: c["elasticity"])
            names = {1.0: "hard\n(1.0)", 5.0: "moderate\n(5.0)", 10.0: "high\n(10.0)"}
            x = range(len(cs))
            mean = [(c["mean_success_time_s"] or 0) / 60 for c in cs]
            sd = [(c["sd_success_time_s"] or 0) / 60 for c in cs]
            ax.bar(x, mean, yerr=sd, capsize=6, color="0.6", edgecolor="k")
            ax.set_xticks(list(x), [names.get(c["elasticity"], str(c["elasticity"])) for c in cs])
            for i, c in enumerate(cs):
                ax.text(i, mean[i] + sd[i], f"{c['successes']}/{c['trials']}", ha="center", va="bottom", fontsize=8)
            ax.set_ylabel("success time (min)")
            ax.set_title(f"({letter}) {'reservoir (SARN)' if model == 'sarn' else 'adaptive neuron'}")
    elif data["experiment"] == "gap-width":
        fig, ax = plt.subplots(figsize=(6, 3.6))
        names = {"none": "control (no forward model)", "sarn": "SARN", "adaptive-neuron": "adaptive neuron"}
        for model in dict.fromkeys(c["forward_model"] for c in conds):
            cs = sorted((c for c in conds if c["forward_model"] == model), key=lambda c: float(c["width"]))
            ax.plot([float(c["width"]) for c in cs], [c["successes"] / c["trials"] for c in cs],
                    marker="o", label=names.get(model, model))
        ax.axhline(data["summary"]["criterion"], color="k", linestyle="--", linewidth=0.8)
        ax.set_xlabel("gap width (m)")
        ax.set_ylabel("success rate")
        ax.set_ylim(-0.05, 1.05)
        ax.legend(fontsize=8)
    else:
        courses = []
        for c in conds:
            if c["course"] not in courses:
                courses.append(c["course"])
        fig, ax = plt.subplots(figsize=(7, 3.6))
        width = 0.38
        for k, (model, color) in enumerate([("sarn", "C0"), ("none", "0.7")]):
            rate = []
            for course in courses:
                c = next(c for c in conds if c["course"] == course and c["forward_model"] == model)
                rate.append(c["successes"] / c["trials"])
            ax.bar([i + (k - 0.5) * width for i in range(len(courses))], rate, width,
                   label="SARN forward models" if model == "sarn" else "control (no forward model)",
                   color=color, edgecolor="k")
        ax.set_xticks(range(len(courses)), courses)
        ax.set_ylabel("success rate")
        ax.set_ylim(0, 1.25)  # room above the bars for the legend
        ax.legend(fontsize=8, loc="upper center", ncol=2)
    fig.tight_layout()
    fig.savefig(f"{folder}/plot.png", dpi=100)


if __name__ == "__main__":
    main(sys.argv[1])
