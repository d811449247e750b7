"""The SARN reservoir in the spirit of ReservoirPy, on numpy arrays.

``SARN`` is a reservoir of Dasgupta et al. 2015 (eq. 1-2) with a linear readout of the features
``[r; 1]`` (the rates and a constant; ``bias=False``: the rates alone), all in the C++ core
(reservoir/). Hyperparameters are keyword arguments with the ranges of the CLI's field list
(``reservoir.*`` and ``rls.*``); a bad value raises ValueError naming it and its range.

    esn = sarnwalk.SARN(units=100, spectral_radius=0.9, preset="benchmark", seed=1)
    esn.fit(u_train, y_train, warmup=200)          # ridge regression
    y_pred = esn.run(u_test)
    esn.train(u, y)                                # online RLS (eq. 3-6), continues on each call
    esn.pretrain(u, timescale=True)                # intrinsic plasticity and tau adaptation
"""
from __future__ import annotations

import functools
import json

import numpy as np

from . import _core
from ._params import assignments


@functools.cache
def _sections() -> dict[str, str]:
    """Field name -> its path in the SARN's field list ("units" -> "reservoir.units")."""
    out = {}
    for f in _core.fields("sarn"):
        out[f["path"].rsplit(".", 1)[-1]] = f["path"]
    return out


def _as_2d(a, name: str) -> np.ndarray:
    a = np.asarray(a, dtype=np.float64)
    if a.ndim == 1:
        a = a[:, None]
    if a.ndim != 2:
        raise ValueError(f"{name} must be 1-D or 2-D (timesteps x dimensions), got {a.ndim}-D")
    return np.ascontiguousarray(a)


class SARN:
    """A self-adaptive reservoir network with a linear readout.

    Keyword arguments: every field of the reservoir (units, inputs, g, connectivity,
    spectral_radius, input_scaling, bias_scale, dt, tau_init, tau_min, tau_max, seed) and of the
    RLS readout (delta, forgetting, resymmetrize_every, p_trace_limit); the defaults are the
    paper's forward model (``preset="forward-model"``) or the benchmarks' (``preset="benchmark"``:
    spectral radius 0.9, input scaling 0.2, bias 0.2, tau 1, RLS delta 1e-6). ``ridge`` is the
    regularization of fit() (default 1e-6), ``bias`` whether the readout has a constant feature.
    """

    def __init__(self, units: int | None = None, *, preset: str = "forward-model",
                 ridge: float = 1e-6, bias: bool = True, **hyperparameters):
        if preset not in ("forward-model", "benchmark"):
            raise ValueError(f"preset must be one of: forward-model, benchmark, got '{preset}'")
        if units is not None:
            hyperparameters["units"] = units
        sections = _sections()
        named = {sections.get(k, k): v for k, v in hyperparameters.items()}
        self._core = _core.Sarn(assignments(named), preset == "benchmark", bias)
        self.ridge = float(ridge)
        self.preset = preset

    # --- the reservoir ---------------------------------------------------------------------
    @property
    def units(self) -> int:
        return self._core.units

    @property
    def hypers(self) -> dict:
        """Every hyperparameter with its value (as the CLI's --show-config lists them)."""
        return {f["path"]: f["value"] for f in self._core.params()}

    def step(self, u) -> np.ndarray:
        """One reservoir step with input u (K): the rates r(t+1) (N)."""
        return self._core.step(np.atleast_1d(np.asarray(u, dtype=np.float64)))

    def states(self, u) -> np.ndarray:
        """The rates after each timestep of u (T x K or T): T x N. The state carries on."""
        return self._core.states(_as_2d(u, "u"))

    def reset(self) -> "SARN":
        """Back to x = 0 (weights, gains, offsets and time constants are kept)."""
        self._core.reset()
        return self

    def pretrain(self, u, *, ip: bool = True, timescale: bool = True, **params) -> dict:
        """Unsupervised pre-training on u: intrinsic plasticity (gains and offsets) and
        time-constant adaptation (epochs, window, washout, ip_rule__*, timescale_rule__*); returns
        the KL and AIS before and after. Leaves the reservoir reset."""
        params.update(ip=ip, timescale=timescale)
        return self._core.pretrain(_as_2d(u, "u"), assignments(params))

    # --- the readout -----------------------------------------------------------------------
    def fit(self, u, y, warmup: int = 0) -> "SARN":
        """Ridge regression of y (T x M) on the features after each step of u; the first
        `warmup` steps only drive the state."""
        self._core.fit(_as_2d(u, "u"), _as_2d(y, "y"), int(warmup), self.ridge)
        return self

    def train(self, u, y, warmup: int = 0) -> np.ndarray:
        """Online RLS on y, one update per step after `warmup`, continuing the last train();
        returns the a-priori predictions (T x M)."""
        return self._core.train(_as_2d(u, "u"), _as_2d(y, "y"), int(warmup))

    partial_fit = train

    def run(self, u) -> np.ndarray:
        """The readout's prediction after each step of u (T x M). The state carries on."""
        return self._core.run(_as_2d(u, "u"))

    @property
    def w_out(self) -> np.ndarray:
        """The readout weights (features x M): rows the N rates, then the constant if bias."""
        return self._core.w_out

    @w_out.setter
    def w_out(self, w) -> None:
        self._core.w_out = _as_2d(w, "w_out")

    # the reservoir's weights and state, read only
    w_in = property(lambda self: self._core.w_in)
    w_rec = property(lambda self: self._core.w_rec)
    gains = property(lambda self: self._core.a)
    offsets = property(lambda self: self._core.b)
    tau = property(lambda self: self._core.tau)
    x = property(lambda self: self._core.x)
    r = property(lambda self: self._core.r)
    spectral_radius = property(lambda self: self._core.spectral_radius)

    def __repr__(self) -> str:
        return f"SARN(units={self.units}, preset='{self.preset}')"


def nrmse(prediction, target) -> float:
    """RMSE / standard deviation of the target, averaged over outputs (the benchmarks' NRMSE)."""
    p, t = _as_2d(prediction, "prediction"), _as_2d(target, "target")
    sd = np.sqrt(((t - t.mean(axis=0)) ** 2).mean(axis=0))
    rmse = np.sqrt(((p - t) ** 2).mean(axis=0))
    return float(np.mean(np.where(sd > 0, rmse / np.where(sd > 0, sd, 1), rmse)))


def run_benchmark(task: str = "narma10", *, units: int = 30, seed: int = 1, readout: str = "rls",
                  adapt: str = "none", **params) -> dict:
    """`sarnwalk reservoir-bench` from Python: the same result (task, units, seed, nrmse or
    memory_capacity, us_per_step, readout, adapt, status, spectral_radius). More parameters:
    washout, train, test, ridge, mc_max_delay, mg_horizon, reservoir__*, rls__*, pretrain__*."""
    params = dict(task=task, readout=readout, adapt=adapt, **params)
    sets = assignments(params) + assignments({"units": units, "seed": seed}, "reservoir.")
    return json.loads(_core.run_benchmark(sets))


def benchmark_data(task: str = "narma10", *, seed: int = 1, **params) -> tuple[np.ndarray, np.ndarray]:
    """The input u (T) and target y (T x M) a benchmark runs on (the data seed is seed + 4096,
    as in run_benchmark), T = washout + train + test (defaults 200 + 2000 + 2000)."""
    params = dict(task=task, **params)
    return _core.benchmark_data(assignments(params) + [f"reservoir.seed={seed}"])


def narma10(u) -> np.ndarray:
    """The NARMA-10 series y (T + 1) for the inputs u (T), y(0..9) = 0."""
    return _core.narma10(np.asarray(u, dtype=np.float64))


def mackey_glass(samples: int, x0: float = 1.2) -> np.ndarray:
    """The Mackey-Glass series (tau 17) at unit spacing after 1000 units of transient."""
    return _core.mackey_glass(int(samples), float(x0))
