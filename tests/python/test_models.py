"""Training and model files: Python's training equals the CLI's, files round-trip."""
import json

import pytest

import sarnwalk

from conftest import reproducible, run_cli

SMALL = {"gait_block": 400, "cycles": 1, "eval_ticks": 50}  # 1200 ticks: one pre-training window


@pytest.fixture(scope="module")
def trained():
    return sarnwalk.train("sarn", **SMALL)


def test_training_equals_cli(tmp_path, trained):
    out = tmp_path / "train"
    sets = [a for k, v in SMALL.items() for a in ("--set", f"{k}={v}")]
    run_cli("train", "--out", out, *sets)
    assert trained.status == "ok"
    assert trained.models.to_json() == (out / "forward_models.json").read_text()
    assert list(trained.series.columns) == (out / "training.csv").read_text().split("\n")[0].split(",")
    assert trained.mse.shape == (6, 3)


def test_model_file_round_trip(tmp_path, trained):
    path = tmp_path / "models.json"
    trained.models.save(path)
    loaded = sarnwalk.load_models(path)
    assert loaded.kind == "sarn"
    assert loaded.to_json() == trained.models.to_json()
    assert sarnwalk.Models.from_json(loaded.to_json()).to_json() == loaded.to_json()


def test_trial_with_models_equals_cli(tmp_path, trained):
    path = tmp_path / "models.json"
    trained.models.save(path)
    out = tmp_path / "run"
    run_cli("run", "flat", "--controller", "adaptive", "--model", path, "--duration", "2",
            "--out", out)
    cli = json.loads((out / "summary.json").read_text())
    from_object, _ = sarnwalk.run_trial("flat", controller="adaptive", models=trained.models,
                                        duration=2)
    from_file, _ = sarnwalk.run_trial("flat", controller="adaptive", models=path, duration=2)
    assert reproducible(from_object) == reproducible(cli) == reproducible(from_file)


def test_corrupt_model_file_raises_value_error(tmp_path, trained):
    path = tmp_path / "bad.json"
    doc = json.loads(trained.models.to_json())
    doc["checksum"] = "fnv1a64:0000000000000000"
    path.write_text(json.dumps(doc))
    with pytest.raises(ValueError, match="checksum"):
        sarnwalk.load_models(path)
    with pytest.raises(ValueError):
        sarnwalk.load_models(tmp_path / "missing.json")


def test_bad_training_argument():
    with pytest.raises(ValueError, match=r"gait_block must be in \[100, 1000000\] ticks, got 5"):
        sarnwalk.train(gait_block=5)
