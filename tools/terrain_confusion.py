#!/usr/bin/env python3
"""The autonomous controller's terrain estimator against the truth under its front legs.

Reads the series.csv of runs of `sarnwalk run mixed --controller autonomous ... --out DIR` (the
columns terrain_truth, written by every trial on a course that lists its stretches, and
terrain_state, written by the autonomous controller), counts every tick once, and writes the
confusion matrix: one row per true kind of terrain (sim/world.h kStretchKinds), one column per
estimated situation (control/terrain_estimator.h kTerrainNames), as counts and as shares of the
row. Ticks without truth (-1: a course that lists no stretches) are left out.

    tools/terrain_confusion.py DIR [DIR ...] [--out confusion.png] [--json confusion.json]
"""
import argparse
import csv
import json
import pathlib
import sys

TRUTH = ["flat", "rough", "stairs", "obstacle", "gap"]  # terrain_truth 0..4
STATES = ["flat", "step", "gap", "rough"]               # terrain_state 0..3


def count(run_dirs):
    """counts[truth][state] over every tick of the runs' series.csv."""
    counts = [[0] * len(STATES) for _ in TRUTH]
    for run in run_dirs:
        path = pathlib.Path(run) / "series.csv"
        if not path.exists():
            raise SystemExit(f"terrain_confusion: no series.csv in {run}")
        with path.open() as f:
            reader = csv.DictReader(f)
            missing = {"terrain_truth", "terrain_state"} - set(reader.fieldnames or [])
            if missing:
                raise SystemExit(f"terrain_confusion: {path} has no column {', '.join(sorted(missing))}"
                                 " (a run of the autonomous controller on the mixed course has both)")
            for row in reader:
                truth = int(float(row["terrain_truth"]))
                if truth < 0:
                    continue
                counts[truth][int(float(row["terrain_state"]))] += 1
    return counts


def shares(counts):
    return [[c / sum(row) if sum(row) else 0.0 for c in row] for row in counts]


def table(counts):
    lines = ["truth \\ estimate " + "".join(f"{s:>16}" for s in STATES) + f"{'ticks':>10}"]
    for name, row, share in zip(TRUTH, counts, shares(counts)):
        cells = "".join(f"{c:>8} ({p:4.0%})" for c, p in zip(row, share))
        lines.append(f"{name:<17}{cells}{sum(row):>10}")
    return "\n".join(lines)


def plot(counts, path, runs):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    share = shares(counts)
    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    ax.imshow(share, cmap="Blues", vmin=0.0, vmax=1.0)
    for i, row in enumerate(counts):
        for j, c in enumerate(row):
            ax.text(j, i, f"{share[i][j]:.0%}\n{c}", ha="center", va="center", fontsize=8,
                    color="white" if share[i][j] > 0.6 else "black")
    ax.set_xticks(range(len(STATES)), STATES)
    ax.set_yticks(range(len(TRUTH)), [f"{t} ({sum(r)} ticks)" for t, r in zip(TRUTH, counts)])
    ax.set_xlabel("estimated situation")
    ax.set_ylabel("true terrain under and ahead of the front body")
    ax.set_title(f"terrain estimator, {runs} runs: share of each row's ticks")
    fig.tight_layout()
    fig.savefig(path, dpi=100)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+", help="run folders with series.csv")
    parser.add_argument("--out", help="PNG of the matrix")
    parser.add_argument("--json", help="JSON of the counts")
    args = parser.parse_args(argv)
    counts = count(args.runs)
    print(table(counts))
    if args.json:
        pathlib.Path(args.json).write_text(json.dumps(
            {"truth": TRUTH, "estimate": STATES, "counts": counts, "runs": len(args.runs)}, indent=2))
    if args.out:
        plot(counts, args.out, len(args.runs))


if __name__ == "__main__":
    main(sys.argv[1:])
