#!/usr/bin/env python3
"""Draws the figures of a sarnwalk reproduction report from its data files.

    python3 tools/report/plots.py DIR

DIR is the folder `sarnwalk reproduce --out DIR` wrote: report.json and one folder per figure with
its data (CSV and JSON files; docs/report.md lists them). One drawing function per figure id,
each writing the PNG images its panels list in report.json. Exits non-zero, naming the image, if a
panel lists an image that no function drew. Needs numpy and matplotlib (Debian's
python3-matplotlib); no other package.
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import plot_experiment  # noqa: E402  (tools/plot_experiment.py: the generalization panels)

BACKBONE_DEG = 45.0  # degrees per normalized backbone unit
GAITS = ["wave", "tetrapod", "caterpillar"]
COLORS = {"sarn": "#1f77b4", "adaptive-neuron": "#d62728", "none": "#7f7f7f"}


def read_csv(path):
    """The columns of a numeric CSV file (header line first) as numpy arrays, by name."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    data = np.array([[float(v) if v != "" else np.nan for v in r] for r in body], dtype=float)
    if data.size == 0:
        data = np.zeros((0, len(header)))
    return {name: data[:, i] for i, name in enumerate(header)}


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def save(fig, out, name):
    path = os.path.join(out, name)
    fig.savefig(path + ".tmp.png", dpi=110, bbox_inches="tight")
    os.replace(path + ".tmp.png", path)
    plt.close(fig)
    return name


def frames(out, figure, name):
    """A strip of the rendered frames listed in <figure>/<name>_frames.csv."""
    rows = read_rows(os.path.join(out, figure, name + "_frames.csv"))
    fig, axes = plt.subplots(1, len(rows), figsize=(3.2 * len(rows), 2.8), squeeze=False)
    for ax, row in zip(axes[0], rows):
        ax.imshow(mpimg.imread(os.path.join(out, figure, row["file"])))
        ax.set_title("%s  (t = %.1f s)" % (row["label"], float(row["time_s"])), fontsize=9)
        ax.axis("off")
    fig.tight_layout()
    return save(fig, out, "%s/%s_frames.png" % (figure, name))


def panel_numbers(report, panel_id):
    for f in report["figures"]:
        for p in f["panels"]:
            if p["id"] == panel_id:
                return p["numbers"]
    return {}


def sweep(ax, data, key, xlabel, mark, log=False):
    values = np.unique(data[key])
    means = [np.nanmean(data["mse"][data[key] == v]) for v in values]
    sds = [np.nanstd(data["mse"][data[key] == v], ddof=1) for v in values]
    ax.errorbar(values, means, yerr=sds, marker="o", capsize=3, color="#1f77b4",
                label="mean +- SD over reservoir seeds")
    for v in values:
        y = data["mse"][data[key] == v]
        ax.plot(np.full(len(y), v), y, ".", color="#999999", markersize=3)
    ax.axvline(mark, ls="--", color="k", lw=1, label="the paper's choice (%g)" % mark)
    if log:
        ax.set_xscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("prediction MSE (R0, mean of 3 gaits)")
    ax.legend(fontsize=8)


def fig3(out, report):
    made = []
    fig, ax = plt.subplots(figsize=(5.5, 3.6))
    sweep(ax, read_csv(os.path.join(out, "fig3/g_sweep.csv")), "g",
          "g (spectral radius of g W^rec)", 0.95)
    ax.set_title("Fig. 3a: error against g")
    made.append(save(fig, out, "fig3/fig3a.png"))
    fig, ax = plt.subplots(figsize=(5.5, 3.6))
    sweep(ax, read_csv(os.path.join(out, "fig3/n_sweep.csv")), "units", "reservoir size N", 30,
          log=True)
    ax.set_title("Fig. 3b: error against N")
    made.append(save(fig, out, "fig3/fig3b.png"))

    d = read_csv(os.path.join(out, "fig3/ip_states.csv"))
    before = np.concatenate([v for k, v in d.items() if k.startswith("before_")])
    after = np.concatenate([v for k, v in d.items() if k.startswith("after_")])
    target = panel_numbers(report, "fig3c").get("target_mean_s", 0.2)
    fig, axes = plt.subplots(1, 3, figsize=(11, 3.2))
    axes[0].hist(d["input"], bins=40, color="#777777")
    axes[0].set_title("input: CTr efference copy m_C")
    bins = np.linspace(0, 1, 41)
    s = np.linspace(0, 1, 200)
    pdf = np.exp(-s / target) / (target * (1 - np.exp(-1 / target)))
    for ax, r, title in ((axes[1], before, "before IP"), (axes[2], after, "after IP")):
        ax.hist((1 + r) / 2, bins=bins, density=True, color="#1f77b4", alpha=0.8,
                label="firing rates, all neurons")
        ax.plot(s, pdf, "r-", label="exponential target (mean %.2f)" % target)
        ax.set_title(title)
        ax.set_xlabel("(1 + r) / 2")
        ax.legend(fontsize=7)
    fig.suptitle("Fig. 3c: R0's reservoir on the wave block", fontsize=10)
    fig.tight_layout()
    made.append(save(fig, out, "fig3/fig3c.png"))

    t = read_csv(os.path.join(out, "fig3/tau.csv"))
    fig, ax = plt.subplots(figsize=(5.5, 3.4))
    bins = np.linspace(0, max(21, t["tau_after"].max() + 1), 40)
    ax.hist(t["tau_before"], bins=bins, color="#999999", label="before (all at tau_init)")
    ax.hist(t["tau_after"], bins=bins, color="#1f77b4", alpha=0.8, label="after adaptation")
    ax.set_xlabel("time constant tau (ticks)")
    ax.set_ylabel("neurons (6 legs x N)")
    ax.set_title("Fig. 3d: time constants")
    ax.legend(fontsize=8)
    made.append(save(fig, out, "fig3/fig3d.png"))
    return made


def gait_bands(ax, ticks, gait):
    """Shades each gait block (wave, tetrapod, caterpillar) lightly."""
    shades = ["#ffffff", "#f0f0f0", "#e0e0e0"]
    start = 0
    for i in range(1, len(ticks) + 1):
        if i == len(ticks) or gait[i] != gait[start]:
            ax.axvspan(ticks[start], ticks[i - 1], color=shades[int(gait[start])], lw=0)
            start = i


def fig4(out, report):
    d = read_csv(os.path.join(out, "fig4/weights.csv"))
    ticks, gait = d["tick"], d["gait"]
    fig, axes = plt.subplots(4, 1, figsize=(9, 8), sharex=True)
    for z in range(3):
        ax = axes[z]
        gait_bands(ax, ticks, gait)
        for k in sorted(k for k in d if k.startswith("z%d_w" % (z + 1))):
            ax.plot(ticks, d[k], lw=0.6)
        ax.set_ylabel("weights to z%d\n(%s)" % (z + 1, GAITS[z]), fontsize=9)
    ax = axes[3]
    gait_bands(ax, ticks, gait)
    for z in range(3):
        w = np.array([d[k] for k in d if k.startswith("z%d_w" % (z + 1))])
        ax.plot(ticks, np.linalg.norm(w, axis=0), label="|w to z%d| (%s)" % (z + 1, GAITS[z]))
    ax.set_ylabel("norm")
    ax.set_xlabel("tick of the training walk (shading: wave, tetrapod, caterpillar blocks)")
    ax.legend(fontsize=8, ncol=3)
    axes[0].set_title("Fig. 4: readout weights of R0 (the paper's R1) during online learning")
    fig.tight_layout()
    return [save(fig, out, "fig4/fig4.png")]


def fig5(out, report):
    made = []
    d = read_csv(os.path.join(out, "fig5/signals.csv"))
    fig, axes = plt.subplots(3, 3, figsize=(11, 6.5), sharey="row")
    for g in range(3):
        m = d["gait"] == g
        t = d["tick"][m] - d["tick"][m][0]
        axes[0][g].plot(t, d["ctr_R0"][m], color="#333333")
        axes[0][g].set_title("%s gait" % GAITS[g])
        axes[1][g].plot(t, d["fc_R0"][m], color="#2ca02c")
        axes[2][g].plot(t, d["rf_R0"][m], color="#1f77b4", label="SARN")
        axes[2][g].plot(t, d["rf_adaptive_neuron_R0"][m], color="#d62728", lw=0.8, ls="--",
                        label="adaptive neuron")
        axes[2][g].set_xlabel("ticks (end of the last block)")
    axes[0][0].set_ylabel("(a-c) m_C, CTr\nefference copy")
    axes[1][0].set_ylabel("(d-f) FC, foot\ncontact")
    axes[2][0].set_ylabel("(g-i) RF,\nprediction")
    axes[2][0].legend(fontsize=7)
    fig.suptitle("Fig. 5a-i: right front leg R0 (the paper's R1)", fontsize=10)
    fig.tight_layout()
    made.append(save(fig, out, "fig5/fig5a-i.png"))
    legs = ["R0", "R1", "R2", "L0", "L1", "L2"]
    fig, axes = plt.subplots(6, 3, figsize=(11, 10), sharey=True)
    for row, leg in enumerate(legs):
        for g in range(3):
            m = d["gait"] == g
            t = d["tick"][m] - d["tick"][m][0]
            ax = axes[row][g]
            ax.plot(t, d["fc_" + leg][m], ":", color="#2ca02c", label="FC")
            ax.plot(t, d["rf_" + leg][m], color="#1f77b4", lw=1, label="RF, SARN")
            ax.plot(t, d["rf_adaptive_neuron_" + leg][m], color="#d62728", lw=0.7, ls="--",
                    label="RF, adaptive neuron")
            if row == 0:
                ax.set_title("%s gait" % GAITS[g])
            if g == 0:
                ax.set_ylabel(leg)
    axes[0][0].legend(fontsize=6, loc="lower left")
    axes[5][1].set_xlabel("ticks (end of each gait's last block of the training walk)")
    fig.suptitle("Fig. 5, every leg: contact and prediction", fontsize=10)
    fig.tight_layout()
    made.append(save(fig, out, "fig5/legs.png"))
    for name, title in (("fig5j", "Fig. 5j: 2 % noise, ticks 300-350"),
                        ("fig5k", "Fig. 5k: input missing, ticks 280-320")):
        d = read_csv(os.path.join(out, "fig5/%s.csv" % name))
        n = panel_numbers(report, name)
        lo, hi = n.get("start", 0), n.get("start", 0) + n.get("length", 0)
        fig, axes = plt.subplots(2, 1, figsize=(8, 4.5), sharex=True)
        for ax in axes:
            ax.axvspan(lo, hi, color="#ffeb8a", lw=0)
        axes[0].plot(d["tick"], d["input_clean"], color="#999999", lw=0.8, label="clean")
        axes[0].plot(d["tick"], d["input"], color="#333333", lw=0.9, label="corrupted")
        axes[0].set_ylabel("CTr motor signal")
        axes[0].legend(fontsize=7)
        axes[1].plot(d["tick"], d["fc"], ":", color="#1f77b4", label="target FC")
        axes[1].plot(d["tick"], d["clean"], color="#999999", lw=0.8, label="prediction, clean")
        axes[1].plot(d["tick"], d["corrupted"], color="#d62728", label="prediction, corrupted")
        axes[1].set_ylabel("foot contact")
        axes[1].set_xlabel("tick (tetrapod, R0)")
        axes[1].legend(fontsize=7)
        axes[0].set_title(title)
        fig.tight_layout()
        made.append(save(fig, out, "fig5/%s.png" % name))
    return made


def mark_ticks(ax, ticks):
    for t in ticks:
        if t is not None and t >= 0:
            ax.axvline(t, color="#aaaaaa", lw=0.8, ls="--")


def fig6(out, report):
    made = [frames(out, "fig6", "rough")]
    d = read_csv(os.path.join(out, "fig6/rough/series.csv"))
    leave = panel_numbers(report, "fig6-leave").get("leave_tick")
    t = np.arange(len(d["time_s"]))
    fig, axes = plt.subplots(4, 1, figsize=(9, 7), sharex=True)
    axes[0].plot(t, d["rf_R0"], color="#1f77b4")
    axes[0].set_ylabel("(a) RF, prediction")
    axes[1].plot(t, d["fc_R0"], color="#2ca02c")
    axes[1].set_ylabel("(b) FC, contact")
    axes[2].plot(t, d["delta_R0"], color="#333333", lw=0.7)
    axes[2].set_ylabel("(c) Delta = RF - FC")
    axes[3].plot(t, d["search_R0"], color="#d62728", label="S (searching)")
    axes[3].plot(t, d["elevate_R0"], color="#9467bd", label="E (elevation)")
    axes[3].set_ylabel("(d) accumulators")
    axes[3].legend(fontsize=7)
    axes[3].set_xlabel("tick (tetrapod gait, right front leg R0)")
    for ax in axes:
        mark_ticks(ax, [leave])
    axes[0].set_title("Fig. 6: rough terrain, seed 1 (dashed: leaves the patch)")
    fig.tight_layout()
    made.append(save(fig, out, "fig6/fig6.png"))
    return made


def fig7(out, report):
    made = [frames(out, "fig7", "gap")]
    d = read_csv(os.path.join(out, "fig7/gap/series.csv"))
    n = panel_numbers(report, "fig7-timing")
    events = [n.get("up_tick"), n.get("down_tick"), n.get("normal_tick"), n.get("second_gap_tick")]
    t = np.arange(len(d["time_s"]))
    fig, axes = plt.subplots(5, 1, figsize=(9, 9), sharex=True)
    axes[0].plot(t, d["search_R0"], color="k", lw=0.8, label="accumulated error S")
    axes[0].plot(t, d["search_peak_prev_R0"], color="r", label="maximum of the previous step")
    axes[0].set_ylabel("(a) R0 error")
    axes[0].legend(fontsize=7)
    axes[1].plot(t, BACKBONE_DEG * d["angle_BJ"], color="#1f77b4")
    axes[1].set_ylabel("(b) backbone (deg)")
    for ax, col, label in ((axes[2], "angle_TR0", "(c) TC"), (axes[3], "angle_CR0", "(d) CTr"),
                           (axes[4], "angle_FR0", "(e) FTi")):
        ax.plot(t, d[col], color="#333333", lw=0.8)
        ax.set_ylabel(label + " R0")
    for ax in axes:
        mark_ticks(ax, events)
    axes[4].set_xlabel("tick (caterpillar gait; dashed: up, down, normal, second gap)")
    axes[0].set_title("Fig. 7: two gaps (15 cm, 11 cm), seed 1")
    fig.tight_layout()
    made.append(save(fig, out, "fig7/fig7.png"))
    return made


def fig8(out, report):
    made = []
    for course in ("obstacle", "stairs"):
        made.append(frames(out, "fig8", course))
        d = read_csv(os.path.join(out, "fig8/%s/series.csv" % course))
        t = np.arange(len(d["time_s"]))
        fig, axes = plt.subplots(3, 1, figsize=(9, 5.5), sharex=True)
        axes[0].plot(t, BACKBONE_DEG * d["angle_BJ"], color="#1f77b4")
        axes[0].set_ylabel("backbone (deg)")
        axes[1].plot(t, d["range_FR"], label="range FR")
        axes[1].plot(t, d["range_FL"], label="range FL")
        axes[1].set_ylabel("range sensors")
        axes[1].legend(fontsize=7)
        axes[2].plot(t, d["climb_n0"], label="n0: low-passed range")
        axes[2].plot(t, d["climb_n4"], label="n4: front-foot loss")
        axes[2].set_ylabel("climbing units")
        axes[2].legend(fontsize=7)
        axes[2].set_xlabel("tick (wave gait)")
        axes[0].set_title("Fig. 8: %s, seed 1" % course)
        fig.tight_layout()
        made.append(save(fig, out, "fig8/%s.png" % course))
    return made


def fig9(out, report):
    comparisons = json.load(open(os.path.join(out, "fig9/comparisons.json")))
    rules = ["own", "dead-band", "manoonpong2013", "dasgupta2015"]
    names = {"own": "own rules\n(paper's setting)", "dead-band": "dead-band",
             "manoonpong2013": "manoonpong2013", "dasgupta2015": "dasgupta2015"}
    fig, ax = plt.subplots(figsize=(9, 4))
    colors = {1.0: "#1f77b4", 5.0: "#ff7f0e", 10.0: "#2ca02c"}
    for i, rule in enumerate(rules):
        for j, e in enumerate([1.0, 5.0, 10.0]):
            c = next((c for c in comparisons if c["reflex_rule"] == rule and c["elasticity"] == e),
                     None)
            if c is None or c["ratio_of_means"] is None:
                continue
            x = i + (j - 1) * 0.22
            lo = c["ratio_of_means"] - (c["ratio_ci_lo"] if c["ratio_ci_lo"] is not None else
                                        c["ratio_of_means"])
            hi = (c["ratio_ci_hi"] if c["ratio_ci_hi"] is not None else
                  c["ratio_of_means"]) - c["ratio_of_means"]
            ax.errorbar(x, c["ratio_of_means"], yerr=[[lo], [hi]], marker="o", capsize=3,
                        color=colors[e], label="elasticity %g" % e if i == 0 else None)
    ax.axhline(1.0, color="k", lw=1)
    ax.axhline(0.75, color="#d62728", ls="--", lw=1, label="the paper: about 0.75")
    ax.set_xticks(range(len(rules)))
    ax.set_xticklabels([names[r] for r in rules])
    ax.set_ylabel("mean success time, SARN / adaptive neuron\n(95 % paired bootstrap CI)")
    ax.set_title("Fig. 9: SARN against the adaptive neuron on uneven terrain (%d seeds per arm)"
                 % comparisons[0]["pairs"], fontsize=10)
    ax.legend(fontsize=8)
    fig.tight_layout()
    return [save(fig, out, "fig9/fig9.png")]


def behaviours(out, report):
    counts = json.load(open(os.path.join(out, "behaviours/counts.json")))
    courses = []
    for c in counts:
        if c["course"] not in courses:
            courses.append(c["course"])
    fig, ax = plt.subplots(figsize=(9, 3.8))
    width = 0.38
    for j, fm in enumerate(["sarn", "none"]):
        xs, ys, lo, hi = [], [], [], []
        for i, course in enumerate(courses):
            c = next(c for c in counts if c["course"] == course and c["forward_model"] == fm)
            rate = c["successes"] / c["trials"]
            xs.append(i + (j - 0.5) * width)
            ys.append(rate)
            lo.append(rate - c["success_ci95"][0])
            hi.append(c["success_ci95"][1] - rate)
        ax.bar(xs, ys, width, yerr=[lo, hi], capsize=3, color=COLORS[fm],
               label="SARN forward models" if fm == "sarn" else "none (control condition)")
    ax.set_xticks(range(len(courses)))
    ax.set_xticklabels(courses)
    ax.set_ylim(0, 1.05)
    ax.set_ylabel("success rate (95 % Wilson interval)")
    ax.set_title("Behaviours: %d seeds per condition" % counts[0]["trials"])
    ax.legend(fontsize=8)
    fig.tight_layout()
    return [save(fig, out, "behaviours/behaviours.png")]


def gap_width(out, report):
    counts = json.load(open(os.path.join(out, "gap-width/counts.json")))
    fig, ax = plt.subplots(figsize=(8, 3.8))
    for k, (fm, label) in enumerate((("sarn", "SARN forward models"),
                                     ("adaptive-neuron", "adaptive neuron"),
                                     ("none", "none (control condition)"))):
        rows = sorted((float(c["width"]), c) for c in counts if c["forward_model"] == fm)
        w = np.array([r[0] for r in rows]) + (k - 1) * 0.002  # apart, so equal rates show
        rate = np.array([r[1]["successes"] / r[1]["trials"] for r in rows])
        lo = rate - np.array([r[1]["success_ci95"][0] for r in rows])
        hi = np.array([r[1]["success_ci95"][1] for r in rows]) - rate
        ax.errorbar(w, rate, yerr=[lo, hi], marker="o", capsize=3, color=COLORS[fm], label=label)
    ax.axhline(0.8, ls=":", color="k", lw=1, label="80 %: counts as crossed")
    ax.axvline(0.15, ls="--", color="#555555", lw=1, label="the paper's maximum, 0.15 m")
    ax.set_xlabel("gap width (m), platforms 0.40 m deep")
    ax.set_ylabel("success rate (95 % Wilson interval)")
    ax.set_ylim(-0.05, 1.05)
    ax.set_title("The widest gap: %d seeds per width" % counts[0]["trials"])
    ax.legend(fontsize=7)
    fig.tight_layout()
    made = [save(fig, out, "gap-width/gap-width.png")]
    # the control condition's walks (GapControlWalks): one strip of frames each
    for name in sorted(os.listdir(os.path.join(out, "gap-width"))):
        if name.startswith("control_") and name.endswith("_frames.csv"):
            made.append(frames(out, "gap-width", name[:-len("_frames.csv")]))
    return made


def generalization(out, report):
    # the experiment's own plot of its conditions.json (written by the figure's producer)
    folder = os.path.join(out, "generalization")
    data = json.load(open(os.path.join(folder, "conditions.json")))
    plot_experiment.generalization(folder, data, out="generalization.png")
    return ["generalization/generalization.png"]


PLOTS = {"fig3": fig3, "fig4": fig4, "fig5": fig5, "fig6": fig6, "fig7": fig7, "fig8": fig8,
         "fig9": fig9, "gap-width": gap_width, "behaviours": behaviours,
         "generalization": generalization}


def main(argv):
    if len(argv) != 2:
        print("usage: plots.py DIR (a folder written by sarnwalk reproduce)", file=sys.stderr)
        return 2
    out = argv[1]
    report = json.load(open(os.path.join(out, "report.json")))
    made = set()
    for figure in report["figures"]:
        draw = PLOTS.get(figure["id"])
        if draw is None:
            print("plots.py: no drawing for figure '%s'" % figure["id"], file=sys.stderr)
            return 1
        made.update(draw(out, report))
    missing = [img for f in report["figures"] for p in f["panels"] for img in p["images"]
               if img not in made]
    for img in missing:
        print("plots.py: %s is listed in report.json but was not drawn" % img, file=sys.stderr)
    print("plots.py: drew %d images in %s" % (len(made), out))
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
