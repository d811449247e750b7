"""Trials, training, forward-model files, experiments and courses of the C++ core.

``run_trial`` is ``sarnwalk run``: the same parameters (keyword arguments for the trial's field
list, ``course_params`` for the course's), the same summary and the same per-tick signals, bit
for bit.
"""
from __future__ import annotations

import io
import json
import os
import pathlib

import numpy as np
import pandas as pd

from . import _core
from ._files import robot_xml
from ._params import assignments, value_text


class Models:
    """The trained forward models of the six legs (a model file, forward_model/model_file.h)."""

    def __init__(self, core: "_core.ModelSet"):
        self._core = core

    @classmethod
    def load(cls, path) -> "Models":
        """Reads a model file (sarnwalk train's forward_models.json); ValueError if bad."""
        return cls(_core.ModelSet.load(os.fspath(path)))

    @classmethod
    def from_json(cls, text: str) -> "Models":
        return cls(_core.ModelSet.from_json(text))

    def save(self, path) -> None:
        """Writes the model file (atomically)."""
        self._core.save(os.fspath(path))

    def to_json(self) -> str:
        """The model file's text."""
        return self._core.to_json()

    @property
    def kind(self) -> str:
        """The forward-model kind: sarn or adaptive-neuron."""
        return self._core.kind

    def __repr__(self) -> str:
        return f"Models(kind='{self.kind}')"


def load_models(path) -> Models:
    return Models.load(path)


def default_models(kind: str = "sarn") -> Models:
    """The cached default models of a kind (what ``run --controller adaptive`` uses), trained
    first when there are none."""
    return Models(_core.default_models(kind, robot_xml()))


def _spec(course, course_params, models, config, record, trial_params) -> "_core.TrialSpec":
    spec = _core.TrialSpec()
    spec.course = course
    spec.course_params = [f"{k}={value_text(v)}" for k, v in (course_params or {}).items()]
    spec.config_file = os.fspath(config) if config is not None else ""
    spec.sets = assignments(trial_params)
    if isinstance(models, Models):
        spec.models = models._core
    elif models is not None:
        spec.model_path = os.fspath(models)
    spec.record = record
    return spec


def dictionary_frame(csv_text: str) -> pd.DataFrame:
    """columns.csv as a DataFrame indexed by column name: unit, meaning, symbol."""
    return pd.read_csv(io.StringIO(csv_text), keep_default_na=False).set_index("name")


def run_trial(course: str = "flat", *, course_params: dict | None = None, models=None,
              config=None, record: bool = True, **trial_params):
    """Runs one trial as ``sarnwalk run COURSE`` does; returns (summary, signals).

    summary: the dict of summary.json (success, traverse_time_s, distance_m, fell, ...,
    trial_params, provenance). signals: a DataFrame with one row per tick (row 0 the start) and
    one column per recorded signal (series.csv: time_s, pose, joint angles, contacts, range
    sensors, motor commands and every signal of the controller); its ``attrs["dictionary"]`` is
    columns.csv (unit, meaning). None when record is False.

    trial_params: the trial's fields (duration, seed, controller, gait, forward_model, backbone,
    start_shift, ..., sections as ``reflex={"rule": ...}`` or ``reflex__rule=...``), as ``--set``.
    course_params: ``{"width": 0.2}`` as ``--param width=0.2``. models: a Models, a model file
    path, or None for the cached default models (trained first if there are none). config: a TOML
    file as ``--config``.
    """
    spec = _spec(course, course_params, models, config, record, trial_params)
    out = _core.run_trial(spec, robot_xml())
    summary = json.loads(out["summary"])
    if not record:
        return summary, None
    series = out["series"]
    frame = pd.DataFrame(series["rows"], columns=series["columns"])
    frame.attrs["dictionary"] = dictionary_frame(out["dictionary"])
    return summary, frame


def trial_params(course: str = "flat") -> pd.DataFrame:
    """Every trial parameter with its course default, unit, range and meaning."""
    return pd.DataFrame(_core.fields(f"trial:{course}")).set_index("path")


class TrainingResult:
    """What train() returns: status, reason, models, mse and weight_change (legs x gaits), and
    the per-tick training series (training.csv)."""

    def __init__(self, out: dict):
        self.status = out["status"]
        self.reason = out["reason"]
        self.models = Models(out["models"]) if "models" in out else None
        legs, gaits = ["R0", "R1", "R2", "L0", "L1", "L2"], ["wave", "tetrapod", "caterpillar"]
        self.mse = pd.DataFrame(out["mse"], index=legs, columns=gaits)
        self.weight_change = pd.DataFrame(out["weight_change"], index=legs, columns=gaits)
        s = out["series"]
        self.series = pd.DataFrame(s["rows"], columns=s["columns"])

    def __repr__(self) -> str:
        return f"TrainingResult(status='{self.status}', ticks={len(self.series)})"


def train(forward_model: str = "sarn", **params) -> TrainingResult:
    """Trains the six forward models as ``sarnwalk train`` does (gait_block, cycles,
    eval_ticks, sarn__*, adaptive_neuron__*, sim__* as keyword arguments)."""
    params = dict(forward_model=forward_model, **params)
    return TrainingResult(_core.train(assignments(params), robot_xml()))


def courses() -> list[dict]:
    """Every course: name, doc, default gait and backbone mode, parameters (path, value, unit,
    range, doc)."""
    return _core.courses()


def experiments() -> list[dict]:
    """Every experiment of ``sarnwalk experiment``: name, doc, default_trials."""
    return _core.experiments()


def run_experiment(name: str, *, trials: int = 0, jobs: int = 0, duration: float = 0.0,
                   out=None, course_params: dict | None = None, **trial_params):
    """Runs an experiment as ``sarnwalk experiment NAME`` does; returns (trials, conditions):
    the trials.csv DataFrame and the conditions.json dict. out: a folder whose records/ keeps
    (and reuses) each trial's record. trials 0 = the experiment's default."""
    cp = [f"{k}={value_text(v)}" for k, v in (course_params or {}).items()]
    r = _core.run_experiment(name, int(trials), int(jobs), float(duration),
                             assignments(trial_params), cp,
                             os.fspath(out) if out is not None else "", robot_xml())
    return pd.read_csv(io.StringIO(r["trials_csv"])), json.loads(r["conditions_json"])
