"""The reservoir API against `sarnwalk reservoir-bench` (same seed, same numbers)."""
import numpy as np
import pytest

import sarnwalk

from conftest import run_cli


def bench_cli(*args):
    import json
    return json.loads(run_cli("reservoir-bench", "--format", "json", *args).stdout)


def without_timing(d):
    return {k: v for k, v in d.items() if k not in ("us_per_step", "spectral_radius")}


@pytest.mark.parametrize("task,readout,adapt", [("narma10", "rls", "none"),
                                                ("narma10", "ridge", "ip"),
                                                ("mackey-glass", "ridge", "none"),
                                                ("memory-capacity", "rls", "none")])
def test_run_benchmark_equals_cli(task, readout, adapt):
    cli = bench_cli("--task", task, "--readout", readout, "--adapt", adapt, "--seed", "3",
                    "--units", "40")
    py = sarnwalk.run_benchmark(task, readout=readout, adapt=adapt, seed=3, units=40)
    assert without_timing(py) == without_timing(cli)


@pytest.mark.parametrize("readout", ["ridge", "rls"])
def test_sarn_api_reproduces_cli_narma10(readout):
    """The ReservoirPy-style API on the benchmark's own data gives the CLI's NRMSE."""
    cli = bench_cli("--readout", readout, "--seed", "2")
    u, y = sarnwalk.benchmark_data("narma10", seed=2)
    esn = sarnwalk.SARN(30, preset="benchmark", seed=2)
    if readout == "ridge":
        esn.fit(u[:2200], y[:2200], warmup=200)
    else:
        esn.train(u[:2200], y[:2200], warmup=200)
    pred = esn.run(u[2200:])
    # the predictions are the CLI's bit for bit; numpy sums the NRMSE in another order
    assert sarnwalk.nrmse(pred, y[2200:]) == pytest.approx(cli["nrmse"], rel=1e-12)


def test_pretrain_then_fit_reproduces_cli():
    cli = bench_cli("--readout", "ridge", "--adapt", "ip+tau", "--seed", "4")
    u, y = sarnwalk.benchmark_data("narma10", seed=4)
    esn = sarnwalk.SARN(preset="benchmark", seed=4)
    report = esn.pretrain(u[:2200], ip=True, timescale=True)
    assert set(report) >= {"kl_before", "kl_after", "tau_mean_before", "tau_mean_after"}
    esn.fit(u[:2200], y[:2200], warmup=200)
    assert sarnwalk.nrmse(esn.run(u[2200:]), y[2200:]) == pytest.approx(cli["nrmse"], rel=1e-12)


def test_shapes_step_states_and_partial_fit():
    esn = sarnwalk.SARN(units=20, seed=5)
    assert esn.units == 20 and esn.hypers["reservoir.units"] == "20"
    assert esn.step(0.1).shape == (20,)
    u = np.sin(np.arange(300) / 10.0)
    assert esn.reset().states(u).shape == (300, 20)
    y = np.stack([np.roll(u, -1), u], axis=1)
    z1 = esn.train(u[:150], y[:150])
    z2 = esn.partial_fit(u[150:], y[150:])  # RLS continues
    assert z1.shape == (150, 2) and z2.shape == (150, 2)
    assert esn.w_out.shape == (21, 2)
    assert np.abs(z2[-50:] - y[-50:]).mean() < np.abs(z1[:50] - y[:50]).mean()


@pytest.mark.parametrize("kwargs,message", [
    ({"units": 0}, "reservoir.units must be in [1, 100000], got 0"),
    ({"connectivity": 1.5}, "reservoir.connectivity must be in (0, 1], got 1.5"),
    ({"forgetting": 0.0}, "rls.forgetting must be in (0, 1], got 0"),
    ({"no_such": 1}, "no_such"),
])
def test_bad_hyperparameters_raise_value_error(kwargs, message):
    with pytest.raises(ValueError) as e:
        sarnwalk.SARN(**kwargs)
    assert message in str(e.value)


def test_bad_benchmark_arguments_name_the_range():
    with pytest.raises(ValueError, match=r"one of"):
        sarnwalk.run_benchmark("narma11")
    with pytest.raises(ValueError, match=r"train must be in \[1, 100000000\] steps, got 0"):
        sarnwalk.run_benchmark(train=0)


def test_run_before_training_and_bad_shapes():
    esn = sarnwalk.SARN(units=10)
    with pytest.raises(ValueError, match="not trained"):
        esn.run(np.zeros(5))
    with pytest.raises(ValueError, match="same number of rows"):
        esn.fit(np.zeros(5), np.zeros(6))
    with pytest.raises(ValueError, match="warmup"):
        esn.fit(np.zeros(5), np.zeros(5), warmup=5)


def test_narma10_series():
    u = np.full(20, 0.25)
    y = sarnwalk.narma10(u)
    assert y.shape == (21,) and np.all(y[:10] == 0)
    # y(10) = 0.3 * 0 + 0.05 * 0 * 0 + 1.5 * u(0) u(9) + 0.1
    assert y[10] == pytest.approx(1.5 * 0.25 * 0.25 + 0.1)
