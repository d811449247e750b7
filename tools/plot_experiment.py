#!/usr/bin/python3
"""Plots an experiment folder written by `sarnwalk experiment NAME --out DIR` into DIR/plot.png.

elastic-terrain: Kaplan-Meier curves of the success time per elasticity, one line per arm (forward
model / reflex rule), in plot.png, and box plots of the success times per arm in boxes.png, both
with the paper's Fig. 9 statement. behaviours: success rate per course for the SARN forward models
and for the control condition. gap-width: success rate against the gap width, one line per forward
model, with the 80 % line of the summary. generalization: one panel per course family, the
success rate (with its 95 % Wilson interval) against the swept parameter for each forward model,
the paper's value and SARN's target range marked. sweep: one bar per condition (its grid values),
the success rate with its 95 % Wilson interval and the counts of successes, falls and time-outs.

    tools/plot_experiment.py DIR
    tools/plot_experiment.py DIR --with OTHER [OTHER ...] --out FILE.png   (sweeps: the conditions
        of the other sweep folders as bars after DIR's, in one plot)
"""
import csv
import json
import math
import os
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


MODEL_NAMES = {"sarn": "SARN", "adaptive-neuron": "adaptive neuron",
               "none": "control (no forward model)"}
MODEL_COLORS = {"sarn": "#1f77b4", "adaptive-neuron": "#d62728", "none": "#7f7f7f"}


def wilson(k, n, z=1.959963984540054):
    """the 95 % Wilson score interval of k successes in n trials"""
    if n == 0:
        return 0.0, 1.0
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z / (1 + z * z / n) * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return max(0.0, centre - half), min(1.0, centre + half)


def wilson_bars(conds):
    """the rates of conditions and their 95 % Wilson intervals as errorbar offsets (never negative:
    the interval's rounding can put a bound a hair past the rate)"""
    rate = [c["successes"] / c["trials"] if c["trials"] else 0.0 for c in conds]
    ci = [wilson(c["successes"], c["trials"]) for c in conds]
    return rate, [[max(0.0, r - lo) for r, (lo, _) in zip(rate, ci)],
                  [max(0.0, hi - r) for r, (_, hi) in zip(rate, ci)]]


def generalization(folder, result, out="plot.png"):
    """one panel per family: success rate against the swept value, per forward model"""
    conds = result["conditions"]
    families = result["summary"]["families"]
    cols = max(1, min(4, len(families)))  # --family may choose fewer than four
    rows = math.ceil(len(families) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.0 * rows), squeeze=False)
    models = list(dict.fromkeys(c["forward_model"] for c in conds))
    for ax, fam in zip(axes.flat, families):
        cs = [c for c in conds if c["family"] == fam["family"]]
        values = sorted({float(c["value"]) for c in cs})
        spread = (values[-1] - values[0]) * 0.006 if len(values) > 1 else 0.0
        for k, model in enumerate(models):
            rows_m = sorted((float(c["value"]), c) for c in cs if c["forward_model"] == model)
            x = [v + (k - 1) * spread for v, _ in rows_m]  # apart, so equal rates show
            rate, bars = wilson_bars([c for _, c in rows_m])
            ax.errorbar(x, rate, yerr=bars, marker="o", ms=3, capsize=2, lw=1.2,
                        color=MODEL_COLORS.get(model), label=MODEL_NAMES.get(model, model))
        lo, hi = fam["target"]
        ax.axvspan(lo, min(hi, values[-1]), color="C2", alpha=0.08, lw=0)
        ax.axhline(result["summary"]["criterion"], ls=":", color="k", lw=0.8)
        ax.axvline(fam["paper_value"], ls="--", color="#555555", lw=0.8)
        title = fam["family"] + (" (" + ", ".join(fam["fixed"]) + ")" if fam["fixed"] else "")
        ax.set_title(title + (": targets met" if fam["met"] else ": targets NOT met"), fontsize=9)
        unit = " (%s)" % fam["unit"] if fam["unit"] else ""
        ax.set_xlabel(fam["course"] + " " + fam["parameter"] + unit, fontsize=8)
        ax.set_ylim(-0.05, 1.05)
        ax.tick_params(labelsize=7)
    for ax in list(axes.flat)[len(families):]:
        ax.axis("off")
    axes.flat[0].set_ylabel("success rate (95 % Wilson)", fontsize=8)
    handles, labels = axes.flat[0].get_legend_handles_labels()
    handles += [plt.Line2D([], [], ls="--", color="#555555", lw=0.8),
                plt.Line2D([], [], ls=":", color="k", lw=0.8),
                plt.Rectangle((0, 0), 1, 1, color="C2", alpha=0.15)]
    labels += ["the paper's value", "80 %", "SARN's target range"]
    fig.legend(handles, labels, loc="lower center", ncol=len(labels), fontsize=8, frameon=False)
    n = conds[0]["trials"] if conds else 0
    fig.suptitle("Generalization: %d seed(s) per value; %d of %d families meet SARN's targets"
                 % (n, result["summary"]["families_met"], result["summary"]["families_total"]),
                 fontsize=10)
    height = 3.0 * rows  # inches: the legend and the title keep their room with one row too
    fig.tight_layout(rect=(0, 0.36 / height, 1, 1 - 0.27 / height))
    fig.savefig(f"{folder}/{out}", dpi=90)


def sweep(folder, result, out="plot.png"):
    """one bar per condition: success rate (95 % Wilson), successes / falls / time-outs"""
    conds = result["conditions"]
    labels = ["\n".join(f"{k}={v}" for k, v in c.items() if isinstance(v, str)) for c in conds]
    fig, ax = plt.subplots(figsize=(max(5.0, 1.1 * len(conds) + 1.5), 4.2))
    rate, bars = wilson_bars(conds)
    ax.bar(range(len(conds)), rate, 0.6, edgecolor="k",
           color=["0.7" if c.get("forward_model") == "none" else "C0" for c in conds])
    ax.errorbar(range(len(conds)), rate, yerr=bars, fmt="none", color="k", capsize=3)
    for i, c in enumerate(conds):
        ax.text(i, 1.08, f"{c['successes']}/{c['falls']}/{c['timeouts']}", ha="center",
                fontsize=7)
    ax.set_xticks(range(len(conds)), labels, fontsize=7)
    ax.set_ylabel("success rate (95 % Wilson)")
    ax.set_ylim(0, 1.18)
    ax.set_title("successes / falls / time-outs of "
                 f"{conds[0]['trials'] if conds else 0} trials per condition", fontsize=8)
    fig.tight_layout()
    fig.savefig(f"{folder}/{out}", dpi=100)


def main(folder):
    data = json.load(open(f"{folder}/conditions.json"))
    conds = data["conditions"]
    if data["experiment"] == "elastic-terrain":
        elastic(folder, data)
        return
    if data["experiment"] == "generalization":
        generalization(folder, data)
        return
    if data["experiment"] == "sweep":
        sweep(folder, data)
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


def compare(folder, others, out):
    """the sweep bars of `folder` and then of each folder of `others`, in one plot `out`"""
    merged = json.load(open(f"{folder}/conditions.json"))
    for other in others:
        data = json.load(open(f"{other}/conditions.json"))
        if data["experiment"] != "sweep" or merged["experiment"] != "sweep":
            raise SystemExit("plot_experiment: --with compares sweep folders only")
        merged["conditions"] += data["conditions"]
    sweep(os.path.dirname(os.path.abspath(out)), merged, os.path.basename(out))


if __name__ == "__main__":
    if "--with" in sys.argv:
        args = sys.argv[1:]
        if "--out" not in args or args.index("--with") != 1:
            raise SystemExit("usage: plot_experiment.py DIR [--with OTHER ... --out FILE.png]")
        out = args[args.index("--out") + 1]
        others = args[2:args.index("--out")]
        compare(args[0], others, out)
    else:
        main(sys.argv[1])
