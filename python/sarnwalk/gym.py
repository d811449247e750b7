"""Gymnasium environments of the AMOS II hexapod on the sarnwalk courses.

Registered on import (``import sarnwalk.gym``) as ``sarnwalk/AmosFlat-v0``, ``AmosGap-v0``,
``AmosRough-v0``, ``AmosObstacle-v0`` and ``AmosStairs-v0`` (one per course of the C++ core, with
the course's default parameters).

Observation (float64, 38): the 19 joint angles (normalized like the motor commands, about
[-1, 1]; order TR0 TR1 TR2 TL0 TL1 TL2, CR0 ... CL2, FR0 ... FL2, BJ), the 6 foot contacts
([0, 1]; R0 R1 R2 L0 L1 L2), body roll, pitch and yaw (rad), the 2 front range sensors ([0, 1],
right and left, 1 = near), the 6 leg infrared sensors ([0, 1]) and the 2 trunk contacts (rear
and front box, 1 = touching the ground; a sensor AMOS II does not have).

Actions (``action_mode``):
  * ``"motors"``: the 19 motor commands, each in [-1, 1] (the servo targets; the neural
    controller does not act);
  * ``"modulation"``: [MI, reflex gain] for the adaptive neural controller, which keeps walking:
    MI in [0, 0.5] is the CPG's modulatory input (its frequency: the gait), the reflex gain in
    [0, 2] scales the reflexes' joint offsets (1 = as the reflex rule computes them). The
    reflexes act only with forward models (``forward_model="sarn"``: the cached default models,
    trained on first use); the default is ``forward_model="none"``.

Reward: forward progress, the body's displacement along x in the tick divided by the control
period (m/s), and -1 on the tick the robot falls. An episode terminates on a fall, a numerical
failure or (with ``stop_at_goal=True``) at the goal line; it is truncated when the trial's
duration is up (``duration``, s; 538 ticks of 37.2 ms for the default 20 s).

Rendering: ``render_mode="rgb_array"`` renders the shared MjData with ``mujoco.Renderer`` from a
camera that tracks the robot (set MUJOCO_GL=egl or osmesa where there is no display).

Every other keyword argument is a trial parameter of ``run_trial`` (duration, gait, controller,
forward_model, reflex={...}, ...); ``course_params`` the course's. The trial's seed is the one
given to reset(), or drawn from the environment's generator.
"""
from __future__ import annotations

import math

import gymnasium
import numpy as np
from gymnasium import spaces

from ._stepping import FELL, GOAL, OBSERVATION_SIZE, RUNNING, TIME_UP, UNSTABLE, SharedTrial

ENVIRONMENTS = {"AmosFlat-v0": "flat", "AmosGap-v0": "gap", "AmosRough-v0": "rough",
                "AmosObstacle-v0": "obstacle", "AmosStairs-v0": "stairs", "AmosMixed-v0": "mixed"}
ACTION_MODES = ("motors", "modulation")
FALL_PENALTY = 1.0


def _observation_space() -> spaces.Box:
    inf = np.inf
    low = np.array([-inf] * 19 + [0.0] * 6 + [-math.pi] * 3 + [0.0] * 10)
    high = np.array([inf] * 19 + [1.0] * 6 + [math.pi] * 3 + [1.0] * 10)
    assert low.size == OBSERVATION_SIZE
    return spaces.Box(low, high, dtype=np.float64)


class AmosEnv(gymnasium.Env):
    """The AMOS II hexapod on one course (module doc)."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 27}

    def __init__(self, course: str = "flat", action_mode: str = "motors", render_mode=None,
                 width: int = 480, height: int = 360, course_params=None, models=None,
                 **trial_params):
        if action_mode not in ACTION_MODES:
            raise ValueError(f"action_mode must be one of: {', '.join(ACTION_MODES)}, "
                             f"got '{action_mode}'")
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be None or rgb_array, got '{render_mode}'")
        seed = int(trial_params.pop("seed", 1))  # the first trial's; reset(seed=) sets the others
        trial_params.setdefault("controller", "adaptive")
        trial_params.setdefault("forward_model", "none")
        self.course, self.action_mode, self.render_mode = course, action_mode, render_mode
        self._kwargs = dict(course_params=course_params, models=models, **trial_params)
        self._size = (height, width)
        self.observation_space = _observation_space()
        if action_mode == "motors":
            self.action_space = spaces.Box(-1.0, 1.0, (19,), dtype=np.float64)
        else:
            self.action_space = spaces.Box(np.array([0.0, 0.0]), np.array([0.5, 2.0]),
                                           dtype=np.float64)
        self.trial = None
        self._renderer = None
        self._renderer_model = None
        # checks the parameters now (a bad one raises ValueError here, not at reset)
        self._make_trial(seed)

    def _make_trial(self, seed: int) -> None:
        self.trial = SharedTrial(self.course, seed=seed, **self._kwargs)
        self._x = self.trial.position[0]

    @property
    def model(self):
        return self.trial.model

    @property
    def data(self):
        return self.trial.data

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        trial_seed = seed if seed is not None else int(self.np_random.integers(1, 2**31))
        self._make_trial(trial_seed)
        return self.trial.obs.copy(), self._info(RUNNING)

    def step(self, action):
        a = np.ascontiguousarray(action, dtype=np.float64)
        if self.action_mode == "motors":
            outcome = self.trial.step_motors(a)
        else:
            outcome = self.trial.step_modulated(float(a[0]), float(a[1]))
        x = self.trial.position[0]
        reward = (x - self._x) / self.trial.control_period
        self._x = x
        if outcome == FELL:
            reward -= FALL_PENALTY
        terminated = outcome in (FELL, UNSTABLE, GOAL)
        truncated = outcome == TIME_UP
        return self.trial.obs.copy(), reward, terminated, truncated, self._info(outcome)

    def _info(self, outcome: int) -> dict:
        return {"time_s": self.trial.time, "x": self._x, "ticks": self.trial.ticks,
                "outcome": ("running", "time_up", "fell", "unstable", "goal")[outcome]}

    def render(self):
        if self.render_mode != "rgb_array":
            return None
        import mujoco

        if self._renderer is None or self._renderer_model is not self.trial.model:
            if self._renderer is not None:
                self._renderer.close()
            self._renderer = mujoco.Renderer(self.trial.model, *self._size)
            self._renderer_model = self.trial.model
            self._camera = mujoco.MjvCamera()
            self._camera.type = mujoco.mjtCamera.mjCAMERA_TRACKING
            self._camera.trackbodyid = self.trial.rear_body_id
            self._camera.distance, self._camera.elevation = 1.6, -25.0
            self._camera.azimuth = 135.0
            self._option = mujoco.MjvOption()  # without the range sensors' rays
            self._option.flags[mujoco.mjtVisFlag.mjVIS_RANGEFINDER] = False
        self._renderer.update_scene(self.trial.data, camera=self._camera,
                                    scene_option=self._option)
        return self._renderer.render()

    def close(self):
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
            self._renderer_model = None


def register() -> None:
    """Registers the environments (done on import; safe to call again)."""
    for name, course in ENVIRONMENTS.items():
        env_id = f"sarnwalk/{name}"
        if env_id not in gymnasium.registry:
            gymnasium.register(id=env_id, entry_point="sarnwalk.gym:AmosEnv",
                               kwargs={"course": course})


register()
