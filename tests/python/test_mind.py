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
    # The same report, the overrides named as each front end takes them.
    assert str(e.value).strip() == cli_run.stderr.strip().replace("--set", "overrides")
    assert str(e.value).startswith("overrides: error: at 'world.distanc': ")
    assert "did you mean 'distance'" in str(e.value)


def test_override_errors_name_overrides_not_set(exp06):
    with pytest.raises(mg.InputError) as e:
        mg.load(exp06, overrides={"run.episodes": -1})
    assert str(e.value) == ("overrides: error: at 'run.episodes': run.episodes: expected an "
                            "int >= 0, found -1")
    with pytest.raises(mg.InputError) as e:
        mg.load(exp06, overrides=["nosuch"])
    assert str(e.value) == ("overrides: error: overrides 'nosuch': no '='; expected "
                            "path=value, e.g. world.metabolism=fast")
    with pytest.raises(mg.InputError) as e:
        mg.load(exp06, overrides={"extends": "x.yaml"})
    assert str(e.value).startswith("overrides: error: at 'extends': overrides "
                                   "'extends=x.yaml': extends cannot be overridden")
    assert "--set" not in str(e.value)


def test_a_file_without_run_is_a_part_checked_when_run(tmp_path):
    # As `mindgraph validate`: a file without run: is a part; its run settings are checked
    # when asked for (docs/python.md, mg.load).
    f = tmp_path / "part.yaml"
    f.write_text("name: part\nmemories:\n  x: double\n")
    a = mg.load(str(f))
    with pytest.raises(mg.InputError) as e:
        a.run
    assert str(e.value).startswith(f"{f}:1:1: error: at 'run.protocol': protocol "
                                   "'grid_episodic' drives a grid world, and the file "
                                   "declares none")
    bad = tmp_path / "bad_run.yaml"
    bad.write_text("name: part\nmemories:\n  x: double\nrun: {protocol: grid_episodic, "
                   "episodes: -3}\n")
    with pytest.raises(mg.InputError, match=r"bad_run\.yaml:4:.*run\.episodes: expected an "
                                            r"int >= 0, found -3"):
        mg.load(str(bad))


def test_find_data_file(repo, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # outside the repository: the source tree is found
    path = mg.find_data_file("architectures/experiments/exp06.yaml")
    assert path == str(repo / "architectures" / "experiments" / "exp06.yaml")
    with pytest.raises(mg.InputError, match=r"cannot find 'architectures/nope\.yaml'; "
                                            r"expected one of: .*nope\.yaml"):
        mg.find_data_file("architectures/nope.yaml")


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
