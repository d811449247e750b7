"""The live viewer opens under a virtual X server and shows the robot."""
import os
import pathlib
import shutil
import subprocess
import sys

import numpy as np
import pytest

EXAMPLE = pathlib.Path(__file__).resolve().parents[2] / "examples" / "live_viewer.py"


@pytest.mark.skipif(shutil.which("xvfb-run") is None, reason="xvfb-run is not installed")
def test_viewer_opens_under_xvfb(tmp_path):
    shot = tmp_path / "viewer.png"
    env = dict(os.environ, MUJOCO_GL="glfw")
    env.pop("PYOPENGL_PLATFORM", None)
    done = subprocess.run(["xvfb-run", "-a", "-s", "-screen 0 1280x720x24", sys.executable,
                           str(EXAMPLE), "--course", "flat", "--duration", "2.5", "--at", "1",
                           "--screenshot", str(shot)], env=env, capture_output=True, text=True,
                          timeout=240)
    assert done.returncode == 0, done.stderr
    from PIL import Image

    image = np.asarray(Image.open(shot).convert("RGB"), dtype=float)
    assert image.shape[2] == 3 and image.std() > 10  # not a blank screen
