"""A trial stepped one control tick at a time, sharing its MuJoCo model and data with MuJoCo's
Python package (for the Gymnasium environments and the live viewer).

The C++ core compiles the course's world; ``mujoco.MjModel._from_model_ptr`` then takes that very
mjModel over (it owns it from then on) and a ``mujoco.MjData`` of it becomes the state the C++
controller steps. So ``model`` and ``data`` here are what the simulation runs on: a viewer or a
renderer reads them directly, nothing is copied per tick.
"""
from __future__ import annotations

import numpy as np

from . import _core
from ._files import robot_xml
from .trial import _spec

OBSERVATION_SIZE = _core.OBSERVATION_SIZE

# what step() returns
RUNNING, TIME_UP, FELL, UNSTABLE, GOAL = range(5)


class SharedTrial:
    """One trial: ``step()`` (the controller's tick), ``step_motors(cmd)`` (19 commands in
    [-1, 1]), ``step_modulated(mi, reflex_gain)``; each fills ``obs`` and returns an outcome code
    (RUNNING, TIME_UP, FELL, UNSTABLE, GOAL)."""

    def __init__(self, course: str = "flat", *, course_params=None, models=None, config=None,
                 **trial_params):
        import mujoco

        spec = _spec(course, course_params, models, config, False, trial_params)
        self._core = _core.Trial(spec, robot_xml())
        self.model = mujoco.MjModel._from_model_ptr(self._core.release_model())
        self.data = mujoco.MjData(self.model)
        self._core.use_data(self.model, self.data, self.data._address)
        self.obs = np.zeros(OBSERVATION_SIZE)
        self._core.observe(self.obs)

    def step(self) -> int:
        return self._core.step(self.obs)

    def step_motors(self, command) -> int:
        return self._core.step_motors(command, self.obs)

    def step_modulated(self, mi: float, reflex_gain: float) -> int:
        return self._core.step_modulated(mi, reflex_gain, self.obs)

    def __getattr__(self, name):  # time, position, ticks, max_ticks, goal_x, summary_json, ...
        return getattr(self._core, name)
