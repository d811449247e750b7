"""Shared helpers of the Python package's tests: the CLI binary of the same build
($SARNWALK_BINARY, set by the CTest test Python.Pytest) to compare with."""
import json
import os
import pathlib
import subprocess

import pytest

# summary fields that are not reproducible (wall clock) or name the program that ran
UNREPRODUCIBLE = {"wall_time_s", "realtime_factor", "provenance"}


def cli_binary() -> str:
    path = os.environ.get("SARNWALK_BINARY")
    if not path:
        here = pathlib.Path(__file__).resolve().parents[2]
        path = str(here / "build" / "sarnwalk")
    return path


def run_cli(*args, check=True) -> subprocess.CompletedProcess:
    return subprocess.run([cli_binary(), *map(str, args)], capture_output=True, text=True,
                          check=check)


def reproducible(summary: dict) -> dict:
    return {k: v for k, v in summary.items() if k not in UNREPRODUCIBLE}


@pytest.fixture
def cli():
    return run_cli


@pytest.fixture(scope="session")
def cli_json():
    def run(*args):
        return json.loads(run_cli(*args).stdout)
    return run
