#!/usr/bin/env python3
"""Loads the per-tick time series of `sarnwalk run COURSE --out DIR` and its column dictionary.

    from load_series import load
    series, columns = load("DIR")      # two pandas DataFrames
    columns.set_index("name").loc["delta_R0", "meaning"]

Run as a script, it checks that the dictionary has one entry for every column of series.csv, in
the same order, and none more, and prints "N columns, M rows, dictionary ok" (exit 1 otherwise).
"""
import sys
from pathlib import Path

import pandas


def load(folder):
    """series.csv and columns.csv of a run's output folder, as DataFrames.

    Empty units and symbols stay empty strings (not NaN)."""
    folder = Path(folder)
    series = pandas.read_csv(folder / "series.csv")
    columns = pandas.read_csv(folder / "columns.csv", keep_default_na=False)
    return series, columns


def main(argv):
    if len(argv) != 2:
        print("usage: load_series.py DIR", file=sys.stderr)
        return 2
    series, columns = load(argv[1])
    names = list(columns["name"])
    problems = []
    if list(columns.columns) != ["name", "unit", "meaning", "symbol"]:
        problems.append("dictionary header is " + ",".join(columns.columns))
    if len(set(names)) != len(names):
        problems.append("dictionary names a column twice")
    missing = [c for c in series.columns if c not in set(names)]
    extra = [n for n in names if n not in set(series.columns)]
    if missing:
        problems.append("no dictionary entry for " + ", ".join(missing))
    if extra:
        problems.append("dictionary entries without a column: " + ", ".join(extra))
    if not missing and not extra and names != list(series.columns):
        problems.append("dictionary order differs from the columns'")
    if (columns["meaning"] == "").any():
        problems.append("a column without a meaning")
    for p in problems:
        print(p, file=sys.stderr)
    if problems:
        return 1
    print(f"{len(series.columns)} columns, {len(series)} rows, dictionary ok")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
