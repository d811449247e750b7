"""sarnwalk for Python: the C++ core of sarnwalk (SARN forward models on the simulated AMOS II
hexapod in MuJoCo) with a ReservoirPy-style reservoir API, trials returning pandas DataFrames,
Gymnasium environments (sarnwalk.gym) and a live viewer (sarnwalk.view). docs/python.md.
"""
from ._core import __commit__, __version__
from .reservoir import (SARN, benchmark_data, mackey_glass, narma10, nrmse,  # noqa: F401
                        run_benchmark)
from .trial import (Models, TrainingResult, courses, default_models,  # noqa: F401
                    experiments, load_models, run_experiment, run_trial, train, trial_params)
from .viewer import view  # noqa: F401

__all__ = ["SARN", "Models", "TrainingResult", "benchmark_data", "courses", "default_models",
           "experiments", "load_models", "mackey_glass", "narma10", "nrmse", "run_benchmark",
           "run_experiment", "run_trial", "train", "trial_params", "view"]
