"""Where the package finds the repository's files (the robot model)."""
from __future__ import annotations

import functools
import os
import pathlib


def _root() -> pathlib.Path | None:
    try:
        from . import _paths  # written into the build tree's package by cmake/python.cmake
    except ImportError:
        return None
    return pathlib.Path(_paths.root)


@functools.cache
def robot_model_path() -> pathlib.Path:
    """models/amos2.xml: $SARNWALK_ROBOT, the build's repository, or the copy in a wheel."""
    if "SARNWALK_ROBOT" in os.environ:
        return pathlib.Path(os.environ["SARNWALK_ROBOT"])
    root = _root()
    if root is not None and (root / "models" / "amos2.xml").exists():
        return root / "models" / "amos2.xml"
    return pathlib.Path(__file__).parent / "models" / "amos2.xml"


def robot_xml(path=None) -> str:
    """The robot model's text (`path`, or robot_model_path())."""
    p = pathlib.Path(path) if path is not None else robot_model_path()
    if not p.exists():
        raise ValueError(f"robot model '{p}' not found")
    return p.read_text()
