"""Trials from Python against the same trials from the CLI, bit for bit."""
import json

import numpy as np
import pandas as pd
import pytest

import sarnwalk
from sarnwalk._stepping import RUNNING, SharedTrial

from conftest import reproducible, run_cli

CASES = [
    ("flat", [], {"duration": 3, "seed": 2}),
    ("gap", ["width=0.12"], {"duration": 4, "seed": 5, "controller": "adaptive",
                             "forward_model": "none"}),
    ("rough", [], {"duration": 2, "seed": 7, "gait": "wave", "sim__substeps": 10}),
]


def cli_args(course, course_params, params):
    args = ["run", course]
    for p in course_params:
        args += ["--param", p]
    for k, v in params.items():
        args += ["--set", f"{k.replace('__', '.')}={v}"]
    return args


@pytest.mark.parametrize("course,course_params,params", CASES)
def test_trial_equals_cli(tmp_path, course, course_params, params):
    out = tmp_path / "run"
    run_cli(*cli_args(course, course_params, params), "--out", out)
    cli_summary = json.loads((out / "summary.json").read_text())
    cp = dict(p.split("=") for p in course_params)
    summary, signals = sarnwalk.run_trial(course, course_params=cp, **params)
    assert reproducible(summary) == reproducible(cli_summary)
    # series.csv holds %.9g text: the same text from the same doubles
    cli_text = (out / "series.csv").read_text().splitlines()
    assert cli_text[0] == ",".join(signals.columns)
    py_text = [",".join("%.9g" % v for v in row) for row in signals.to_numpy()]
    assert py_text == cli_text[1:]
    columns = pd.read_csv(out / "columns.csv", keep_default_na=False).set_index("name")
    assert signals.attrs["dictionary"].equals(columns)


def test_stepped_trial_equals_run_trial():
    """Stepping tick by tick on the MjData shared with Python gives the trial's result."""
    params = {"duration": 3, "seed": 4, "controller": "adaptive", "forward_model": "none"}
    summary, _ = sarnwalk.run_trial("gap", record=False, **params)
    trial = SharedTrial("gap", **params)
    while trial.step() == RUNNING:
        pass
    assert reproducible(json.loads(trial.summary_json())) == reproducible(summary)
    # the Python MjData is the simulation's state
    assert trial.data.time == pytest.approx(trial.time)
    assert np.isfinite(trial.data.qpos).all()


def test_shared_data_is_the_simulated_state():
    trial = SharedTrial("flat", duration=1)
    before = trial.data.qpos.copy()
    trial.step()
    assert not np.array_equal(before, trial.data.qpos)
    assert trial.data.qpos[0] == pytest.approx(trial.position[0], abs=0.2)


@pytest.mark.parametrize("kwargs,message", [
    ({"duration": 0}, "duration must be in (0, 3600] s, got 0"),
    ({"fall_tilt_deg": 5}, "fall_tilt_deg must be in [10, 180] deg, got 5"),
    ({"controller": "magic"}, "unknown controller 'magic'; valid:"),
    ({"reflex__rule": "nope"}, "one of"),
    ({"not_a_key": 1}, "not_a_key"),
])
def test_bad_trial_arguments_raise_value_error(kwargs, message):
    with pytest.raises(ValueError) as e:
        sarnwalk.run_trial("flat", **kwargs)
    assert message in str(e.value)


def test_bad_course_and_course_parameter():
    with pytest.raises(ValueError, match="valid: flat, gap"):
        sarnwalk.run_trial("moon")
    with pytest.raises(ValueError, match="width"):
        sarnwalk.run_trial("gap", course_params={"width": -1.0})


def test_courses_and_experiments_listed():
    names = [c["name"] for c in sarnwalk.courses()]
    assert names == ["flat", "gap", "rough", "obstacle", "stairs", "mixed"]
    gap = next(c for c in sarnwalk.courses() if c["name"] == "gap")
    assert any(p["path"] == "width" for p in gap["params"])
    assert {e["name"] for e in sarnwalk.experiments()} >= {"behaviours", "elastic-terrain",
                                                           "gap-width"}
    table = sarnwalk.trial_params("gap")
    assert table.loc["duration", "range"].startswith("(0, 3600]")
