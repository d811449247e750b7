"""sarnwalk.view: a live window on a running trial (mujoco.viewer.launch_passive).

The C++ controller steps the MjModel/MjData the viewer shows (sarnwalk/_stepping.py); the window
is synced after each control tick and the loop waits to keep to real time (times `speed`).
"""
from __future__ import annotations

import json
import threading
import time


def view(course: str = "flat", *, speed: float = 1.0, close_at_end: bool = False,
         on_tick=None, course_params=None, models=None, config=None, **trial_params) -> dict:
    """Runs a trial in a live viewer window; returns its summary when the trial ends (or the
    window is closed). Same parameters as run_trial. on_tick(trial, viewer), if given, is called
    after every tick (e.g. to take a screenshot). speed: simulated seconds per wall second
    (0 = as fast as possible)."""
    import mujoco
    import mujoco.viewer

    from ._stepping import RUNNING, SharedTrial

    trial = SharedTrial(course, course_params=course_params, models=models, config=config,
                        **trial_params)
    before = set(threading.enumerate())
    with mujoco.viewer.launch_passive(trial.model, trial.data) as viewer:
        viewer.cam.type = mujoco.mjtCamera.mjCAMERA_TRACKING
        viewer.cam.trackbodyid = trial.rear_body_id
        viewer.cam.distance, viewer.cam.elevation, viewer.cam.azimuth = 1.6, -25.0, 135.0
        start = time.perf_counter()
        outcome = RUNNING
        while viewer.is_running() and outcome == RUNNING:
            with viewer.lock():
                outcome = trial.step()
            viewer.sync()
            if on_tick is not None:
                on_tick(trial, viewer)
            if speed > 0:
                ahead = trial.time / speed - (time.perf_counter() - start)
                if ahead > 0:
                    time.sleep(ahead)
        while viewer.is_running() and not close_at_end:
            time.sleep(0.05)
    # the viewer's thread tears its window down after close(): wait for it, so that neither the
    # end of this trial nor the end of the interpreter pulls the model from under it
    for thread in set(threading.enumerate()) - before:
        thread.join(timeout=10)
    return json.loads(trial.summary_json())
