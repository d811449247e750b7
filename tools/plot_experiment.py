#!/usr/bin/python3
"""Plots an experiment folder written by `sarnwalk experiment NAME --out DIR` into DIR/plot.png.

elastic-terrain: Kaplan-Meier curves of the success time per elasticity, one line per arm (forward
model / reflex rule), in plot.png, and box plots of the success times per arm in boxes.png, both
with the paper's Fig. 9 statement. behaviours: success rate per course for the SARN forward models
and for the control condition. gap-width: success rate against the gap width, one line per forward
model, with the 80 % line of the summary.
"""
import csv
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


ARM_STYLE = {"sarn": "-", "adaptive-neuron": "--", "none": ":"}
RULE_COLOR = {"dead-band": "C0", "manoonpong2013": "C1", "dasgupta2015": "C2", "none": "0.4"}
PAPER = ("paper (Fig. 9, 10 trials per surface): SARN about 25 % faster than the adaptive neuron,\n"
         "mean success times 1.86 min shorter on hard and about 2 min on highly elastic ground")


def arm_name(c):
    return "none" if c["forward_model"] == "none" else f"{c['forward_model']} / {c['reflex_rule']}"


def elastic(folder, result):
    """plot.png: Kaplan-Meier curves of the success time per elasticity, one line per arm;
    boxes.png: success times per arm and elasticity (failures: the count below each box)."""
    rough = [c for c in result["conditions"] if c["course"] == "rough"]
    protocol = ("calibrated thresholds (q = %g)" % result["calibration"][0]["quantile"]
                if result.get("calibration") else "fixed thresholds")
    es = sorted({c["elasticity"] for c in rough})
    fig, axes = plt.subplots(1, len(es), figsize=(5 * len(es), 4.6), sharey=True)
    for ax, e in zip(axes, es):
        for c in (c for c in rough if c["elasticity"] == e):
            t = [p[0] for p in c["survival"]] + [c["tau_s"]]
            s = [p[1] for p in c["survival"]]
            s.append(s[-1])
            ax.step(t, s, where="post", ls=ARM_STYLE[c["forward_model"]],
                    color=RULE_COLOR[c["reflex_rule"]], label=arm_name(c) + (" (own)" if c["registry_pairing"] else ""))
        ax.set_title(f"elasticity {e:g}")
        ax.set_xlabel("time (s)")
    axes[0].set_ylabel("fraction not yet across (Kaplan-Meier)")
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, fontsize=8, loc="lower center", ncol=4)
    fig.suptitle(PAPER + "\nhere: " + protocol, fontsize=9)
    fig.tight_layout(rect=(0, 0.12, 1, 1))
    fig.savefig(f"{folder}/plot.png", dpi=100)
    trials = [r for r in csv.DictReader(open(f"{folder}/trials.csv")) if r["course"] == "rough"]
    arms = [arm_name(c) for c in rough if c["elasticity"] == es[0]]
    fig, axes = plt.subplots(len(es), 1, figsize=(10, 3 * len(es)), sharex=True)
    for ax, e in zip(axes, es):
        data, notes = [], []
        for arm in arms:
            rs = [r for r in trials if float(r["elasticity"]) == e and
                  ("none" if r["forward_model"] == "none" else f"{r['forward_model']} / {r['reflex_rule']}") == arm]
            data.append([float(r["traverse_time_s"]) for r in rs if r["success"] == "1"])
            notes.append(f"{len(data[-1])}/{len(rs)}")
        ax.boxplot([d if d else [float("nan")] for d in data], labels=arms)
        for i, n in enumerate(notes):
            ax.text(i + 1, 1.0, n, transform=ax.get_xaxis_transform(), ha="center", va="bottom", fontsize=8)
        ax.set_ylabel(f"success time (s)\nelasticity {e:g}")
    axes[-1].tick_params(axis="x", labelrotation=20, labelsize=8)
    fig.suptitle(PAPER + "\nhere: " + protocol + "; numbers: successes / trials", fontsize=9)
    fig.tight_layout()
    fig.savefig(f"{folder}/boxes.png", dpi=100)


def main(folder):
    data = json.load(open(f"{folder}/conditions.json"))
    conds = data["conditions"]
    if data["experiment"] == "elastic-terrain":
        elastic(folder, data)
        return
    if data["experiment"] == "gap-width":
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
        fig.tight_layout()
        fig.savefig(f"{folder}/plot.png", dpi=100)
        return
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
