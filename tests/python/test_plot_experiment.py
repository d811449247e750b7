"""tools/plot_experiment.py on a sweep folder: one bar per condition with its interval and counts."""
import json
import pathlib
import subprocess
import sys

import matplotlib.image

TOOL = pathlib.Path(__file__).resolve().parents[2] / "tools" / "plot_experiment.py"


def test_a_sweep_is_plotted_one_bar_per_condition(tmp_path):
    conditions = [
        {"gait": "wave", "forward_model": "sarn", "trials": 20, "successes": 20, "falls": 0,
         "timeouts": 0, "errors": 0, "mean_traverse_time_s": 394.6},
        {"gait": "wave", "forward_model": "none", "trials": 20, "successes": 4, "falls": 0,
         "timeouts": 16, "errors": 0, "mean_traverse_time_s": 624.8},
    ]
    (tmp_path / "conditions.json").write_text(
        json.dumps({"experiment": "sweep", "conditions": conditions}))
    subprocess.run([sys.executable, str(TOOL), str(tmp_path)], check=True)
    image = matplotlib.image.imread(tmp_path / "plot.png")
    assert image.shape[0] > 300 and image.shape[1] > 400


def test_sweeps_are_compared_in_one_plot(tmp_path):
    for name, conds in [("a", [{"controller": "autonomous", "trials": 20, "successes": 17,
                               "falls": 3, "timeouts": 0, "errors": 0,
                               "mean_traverse_time_s": 385.1}]),
                        ("b", [{"gait": "wave", "forward_model": "sarn", "trials": 20,
                                "successes": 20, "falls": 0, "timeouts": 0, "errors": 0,
                                "mean_traverse_time_s": 394.6}])]:
        (tmp_path / name).mkdir()
        (tmp_path / name / "conditions.json").write_text(
            json.dumps({"experiment": "sweep", "conditions": conds}))
    out = tmp_path / "both.png"
    subprocess.run([sys.executable, str(TOOL), str(tmp_path / "a"), "--with", str(tmp_path / "b"),
                    "--out", str(out)], check=True)
    assert matplotlib.image.imread(out).shape[1] > 400
