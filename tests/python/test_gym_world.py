"""mg.GymWorld: a Gymnasium-style Python object as a mindgraph world, trained by
mg.Experiment(..., world=...) through the CLI's run machinery (docs/python.md, "Worlds from
Python")."""
import json
import pathlib
import sys

import pytest

import mindgraph as mg

REPO = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "examples" / "python_world"))
from corridor_env import Box, CorridorEnv, Discrete  # noqa: E402

M1_VECTOR = str(REPO / "architectures" / "generic" / "m1_vector.yaml")
TIMING = {"wall_time_s", "train_wall_time_s", "test_wall_time_s", "steps_per_second"}


def _world(**kw):
    return mg.GymWorld(CorridorEnv(**kw), needs=CorridorEnv.NEEDS, places=CorridorEnv.PLACES,
                       test_seeds=[0, 1, 2])


def _run(out, seed=3, episodes=60, **kw):
    return mg.Experiment(mg.load(M1_VECTOR), seed=seed, world=_world()).run(
        episodes=episodes, max_steps=100, test_episodes=3, test_max_steps=100, out=str(out),
        **kw)


def _files(d):
    return sorted(p.name for p in pathlib.Path(d).iterdir() if p.name != "run.lock")


def _run_json(d):
    j = json.loads((pathlib.Path(d) / "run.json").read_text())
    for k in TIMING:
        j.pop(k, None)
    return j


def test_a_python_env_trains_end_to_end(tmp_path):
    s = _run(tmp_path / "a")
    assert s["completed"] and s["train_steps"] > 0
    names = _files(tmp_path / "a")
    for n in ("train.csv", "test.csv", "test_trace.csv", "run.json"):
        assert n in names
    test = (tmp_path / "a" / "test.csv").read_text().splitlines()
    assert len(test) == 1 + 3  # header, one row per test seed
    info = _run_json(tmp_path / "a")
    assert info["completed"] is True
    assert info["world"]["actions"] == 3


def test_same_seed_same_bytes(tmp_path):
    _run(tmp_path / "a")
    _run(tmp_path / "b")
    assert _files(tmp_path / "a") == _files(tmp_path / "b")
    for n in _files(tmp_path / "a"):
        if n.endswith(".csv"):
            assert (tmp_path / "a" / n).read_bytes() == (tmp_path / "b" / n).read_bytes(), n
    assert _run_json(tmp_path / "a") == _run_json(tmp_path / "b")
    _run(tmp_path / "c", seed=4)
    assert (tmp_path / "a" / "train.csv").read_bytes() != (tmp_path / "c" / "train.csv").read_bytes()


def test_interrupted_and_resumed_gives_the_same_files(tmp_path):
    _run(tmp_path / "whole", checkpoint_every=10)

    class Stop(Exception):
        pass

    def cb(e, s):
        if s["phase"] == "train" and e == 25:
            raise Stop()

    with pytest.raises(Stop):
        _run(tmp_path / "cut", on_episode=cb, checkpoint_every=10)
    assert _run_json(tmp_path / "cut")["completed"] is False
    again = mg.Experiment(mg.load(M1_VECTOR), seed=3, world=_world()).run(
        resume=str(tmp_path / "cut"))
    assert again["completed"] and again["resumed"]
    for n in _files(tmp_path / "whole"):
        if n.endswith(".csv"):
            assert (tmp_path / "whole" / n).read_bytes() == (tmp_path / "cut" / n).read_bytes(), n


def test_wrong_action_count_is_a_clear_error(tmp_path):
    env = CorridorEnv()
    env.action_space = Discrete(2)
    w = mg.GymWorld(env, needs=CorridorEnv.NEEDS)
    with pytest.raises(mg.InputError) as e:
        mg.Experiment(mg.load(M1_VECTOR), seed=1, world=w).run(episodes=5, out=str(tmp_path / "r"))
    text = str(e.value)
    assert "m1_vector.yaml" in text and "2 actions" in text and "3" in text


class BadShape(CorridorEnv):
    def step(self, action):
        obs, r, term, trunc, info = super().step(action)
        return obs + [0.5], r, term, trunc, info


def test_wrong_observation_shape_names_the_env_and_the_shape(tmp_path):
    w = mg.GymWorld(BadShape(), needs=CorridorEnv.NEEDS)
    with pytest.raises(RuntimeError) as e:
        mg.Experiment(mg.load(M1_VECTOR), seed=1, world=w).run(episodes=5, out=str(tmp_path / "r"))
    text = str(e.value)
    assert "GymWorld(BadShape).step" in text and "(3,)" in text and "(2,)" in text


class NoNeeds(CorridorEnv):
    def _info(self):
        return {"where": self.x}


def test_needs_missing_from_info_is_a_clear_error(tmp_path):
    w = mg.GymWorld(NoNeeds(), needs=CorridorEnv.NEEDS)
    with pytest.raises(RuntimeError) as e:
        mg.Experiment(mg.load(M1_VECTOR), seed=1, world=w).run(episodes=5, out=str(tmp_path / "r"))
    text = str(e.value)
    assert "GymWorld(NoNeeds).reset" in text and "'energy'" in text and 'info["needs"]' in text


def test_needs_as_a_sequence_and_a_numpy_observation(tmp_path):
    np = pytest.importorskip("numpy")

    class Seq(CorridorEnv):
        def _obs(self):
            return np.array(super()._obs())

        def _info(self):
            return {"needs": [self.energy], "place": 0 if self.x == self.food else -1}

    a = mg.Experiment(mg.load(M1_VECTOR), seed=3,
                      world=mg.GymWorld(Seq(), needs=CorridorEnv.NEEDS, places=["food"],
                                        test_seeds=[0, 1, 2])).run(
        episodes=60, max_steps=100, test_episodes=3, test_max_steps=100,
        out=str(tmp_path / "seq"))
    assert a["completed"]
    _run(tmp_path / "dict")
    # The same world, told its needs and place another way: the same run.
    for n in ("train.csv", "test.csv", "test_trace.csv"):
        assert (tmp_path / "seq" / n).read_bytes() == (tmp_path / "dict" / n).read_bytes(), n


def test_bad_env_and_bad_world_argument():
    class NoSpace:
        def reset(self, seed=None):
            return [0.0], {}

        def step(self, a):
            return [0.0], 0.0, False, False, {}

    with pytest.raises(TypeError, match="action_space"):
        mg.GymWorld(NoSpace())
    env = CorridorEnv()
    env.observation_space = Box(0, 1, (2, 2))
    with pytest.raises(ValueError, match=r"observation_space.shape is \(2, 2\)"):
        mg.GymWorld(env)
    with pytest.raises(TypeError, match="GymWorld"):
        mg.Experiment(mg.load(M1_VECTOR), world=CorridorEnv())


def test_a_file_with_another_world_refuses_a_provided_one(tmp_path):
    arch = mg.load(str(REPO / "architectures" / "experiments" / "exp06.yaml"))
    with pytest.raises(mg.InputError, match="world.*type 'grid'"):
        mg.Experiment(arch, seed=1, world=_world()).run(episodes=2, out=str(tmp_path / "r"))


def test_world_type_external(tmp_path):
    f = tmp_path / "ext.yaml"
    f.write_text(f"extends: {M1_VECTOR}\nname: M1_external\nworld: {{type: external}}\n")
    s = mg.Experiment(mg.load(str(f)), seed=3, world=_world()).run(
        episodes=10, max_steps=50, test_max_steps=50, out=str(tmp_path / "r"))
    assert s["completed"]
    with pytest.raises(mg.InputError) as e:
        mg.Experiment(mg.load(str(f)), seed=3).run(episodes=2, out=str(tmp_path / "none"))
    assert "ext.yaml:3" in str(e.value) and "no world was provided by the program" in str(e.value)


def test_record_through_a_python_world(tmp_path):
    s = mg.Experiment(mg.load(M1_VECTOR), seed=1, world=_world(), record="drive,level").run(
        episodes=20, max_steps=50, test_episodes=1, out=str(tmp_path / "r"))
    assert s["completed"]
    rows = (tmp_path / "r" / "train_record.csv").read_text().splitlines()
    assert rows[0] == "episode,drive_mean,level_mean" and len(rows) == 21
    assert (tmp_path / "r" / "test_record.csv").exists()
