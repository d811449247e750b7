"""tools/terrain_confusion.py: every tick with truth counted once in its row and column."""
import json
import pathlib
import subprocess
import sys

import matplotlib.image

TOOL = pathlib.Path(__file__).resolve().parents[2] / "tools" / "terrain_confusion.py"


def write_run(folder, rows):
    folder.mkdir()
    lines = ["time_s,terrain_truth,x,terrain_state"]
    lines += [f"{0.04 * k},{t},0,{s}" for k, (t, s) in enumerate(rows)]
    (folder / "series.csv").write_text("\n".join(lines) + "\n")


def test_the_ticks_of_every_run_are_counted_by_truth_and_estimate(tmp_path):
    # run a: 3 flat ticks estimated flat, 1 flat tick estimated step, 2 gap ticks estimated gap;
    # run b: 2 stairs ticks estimated step, 1 tick without truth (left out)
    write_run(tmp_path / "a", [(0, 0), (0, 0), (0, 0), (0, 1), (4, 2), (4, 2)])
    write_run(tmp_path / "b", [(2, 1), (2, 1), (-1, 3)])
    out = tmp_path / "m.png"
    counts_file = tmp_path / "m.json"
    printed = subprocess.run([sys.executable, str(TOOL), str(tmp_path / "a"), str(tmp_path / "b"),
                              "--out", str(out), "--json", str(counts_file)],
                             check=True, capture_output=True, text=True).stdout
    counts = json.loads(counts_file.read_text())
    assert counts["truth"] == ["flat", "rough", "stairs", "obstacle", "gap"]
    assert counts["estimate"] == ["flat", "step", "gap", "rough"]
    assert counts["counts"] == [[3, 1, 0, 0], [0, 0, 0, 0], [0, 2, 0, 0], [0, 0, 0, 0],
                                [0, 0, 2, 0]]
    assert "75%" in printed  # 3 of the 4 flat ticks
    image = matplotlib.image.imread(out)
    assert image.shape[0] > 300 and image.shape[1] > 400


def test_a_run_without_the_columns_is_refused_by_name(tmp_path):
    (tmp_path / "r").mkdir()
    (tmp_path / "r" / "series.csv").write_text("time_s,x\n0,0\n")
    result = subprocess.run([sys.executable, str(TOOL), str(tmp_path / "r")],
                            capture_output=True, text=True)
    assert result.returncode != 0
    assert "terrain_state" in result.stderr and "terrain_truth" in result.stderr
