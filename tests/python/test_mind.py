"""mg.load, Architecture, Mind: loading, errors, stepping, memory read and write."""
import subprocess

import numpy as np
import pytest

import mindgraph as mg


def test_load_applies_overrides(exp06):
    a = mg.load(exp06, overrides={"world.distance": "manhattan", "run.episodes": 12})
    assert a.name == "EXP06" and a.model == "M1"
    assert a.run["episodes"] == 12
    assert "world.distance=manhattan" in a.overrides


def test_bad_override_is_the_cli_report(exp06, cli):
    with pytest.raises(mg.InputError) as e:
        mg.load(exp06, overrides={"world.distanc": "manhattan"})
    assert isinstance(e.value, ValueError)
    cli_run = subprocess.run([cli, "run", exp06, "--set", "world.distanc=manhattan"],
                             capture_output=True, text=True)
    assert cli_run.returncode == 2
    assert str(e.value).strip() == cli_run.stderr.strip()
    assert "did you mean 'distance'" in str(e.value)


def test_bad_file_names_file_and_line(tmp_path):
    f = tmp_path / "bad.yaml"
    f.write_text("extends: nowhere.yaml\nname: X\n")
    with pytest.raises(mg.InputError, match=r"bad\.yaml:1"):
        mg.load(str(f))


def test_step_and_names(exp06):
    mind = mg.load(exp06).build(seed=42)
    assert "drive" in mind.memories and "weights" in mind.memories
    assert "learner" in mind.codelets and "features" in mind.codelets
    assert mind.cycle == 0
    mind.step()
    mind.step(4)
    assert mind.cycle == 5


def test_reads_are_typed_copies(exp06):
    mind = mg.load(exp06).build(seed=42)
    mind.step(2)
    assert isinstance(mind["drive"], float)
    assert isinstance(mind["action"], int)
    w = mind["weights"]
    assert isinstance(w, np.ndarray) and w.shape == (5, 50) and w.dtype == np.float64
    w[:] = 0  # a copy: the memory is unchanged
    assert np.any(mind["weights"] != 0)
    f = mind["features"]
    assert f.shape == (50,)
    assert mind["world"]["step"] == 2


def test_writes_and_their_errors(exp06):
    mind = mg.load(exp06).build(seed=42)
    w = np.full((5, 50), 0.25)
    mind["weights"] = w
    assert np.array_equal(mind["weights"], w)
    mind["epsilon"] = 0.5
    assert mind["epsilon"] == 0.5
    with pytest.raises(TypeError, match="shape"):
        mind["weights"] = np.zeros((5, 49))
    with pytest.raises(TypeError, match="2-D"):
        mind["weights"] = np.zeros(250)
    with pytest.raises(TypeError, match="expected a number"):
        mind["epsilon"] = "high"
    with pytest.raises(TypeError, match="expected an integer"):
        mind["action"] = 1.5
    with pytest.raises(KeyError, match="did you mean 'drive'"):
        mind["drve"]
    with pytest.raises(KeyError):
        mind["nothing_like_it"] = 1.0


def test_same_seed_same_bits(exp06):
    a = mg.load(exp06)
    m1, m2 = a.build(seed=3), a.build(seed=3)
    m1.step(500)
    m2.step(500)
    assert np.array_equal(m1["weights"], m2["weights"])
    m3 = a.build(seed=4)
    m3.step(500)
    assert not np.array_equal(m1["weights"], m3["weights"])
