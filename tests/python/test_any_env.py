"""Any architecture with a world as an env (issue 31, item 2): the architecture's mind, its
selection and learning off, the caller's action written where its motor reads it; reward and
observation named by memory (defaults: the run's reward binding and the learner's features).
Two drives, mood, the reward and observation by name, a World-interface world (an
mg.GymWorld), the vector env, the bounds, and the errors."""
import pathlib
import sys

import numpy as np
import pytest

import mindgraph as mg

REPO = pathlib.Path(__file__).resolve().parents[2]
TWO_DRIVES = str(REPO / "architectures" / "extensions" / "two_drives.yaml")
MOOD = str(REPO / "architectures" / "extensions" / "m2_mood.yaml")
M1_VECTOR = str(REPO / "architectures" / "generic" / "m1_vector.yaml")
sys.path.insert(0, str(REPO / "examples" / "python_world"))
from corridor_env import CorridorEnv  # noqa: E402


@pytest.mark.parametrize("path, start", [
    (TWO_DRIVES, {"x": 4, "y": 2, "levels": [20.0, 12.0]}),
    (TWO_DRIVES, {"x": 15, "y": 15, "levels": [45.0, 3.0]}),
    (MOOD, {"x": 3, "y": 4, "levels": [20.0]}),
])
def test_equal_to_the_composed_mind(path, start):
    """A mind steps with its own actions; the env replays them from the same start: every
    obs is the mind's features bit for bit, every reward its reward (the mood's feedback
    through the previous cycle's reward included), and info its world."""
    arch = mg.load(path)
    mind = arch.build(seed=5)
    env = mg.GridEnv(arch, seed=0, dtype=np.float64)
    assert not env._fast and env.reward_memory == "reward" and env.observation_memory == "features"
    mind["world"] = dict(start)
    mind.settle("world")
    obs, info = env.reset(options={"start": (start["x"], start["y"]), "levels": start["levels"]})
    assert np.array_equal(obs, mind["features"])
    assert info["levels"] == start["levels"] and info["step"] == 0
    rewards = set()
    for t in range(300):
        mind.step()
        obs, reward, terminated, truncated, info = env.step(mind["action"])
        w = mind["world"]
        assert np.array_equal(obs, mind["features"]), t
        assert reward == mind["reward"], t
        assert info["levels"] == w["levels"] and info["position"] == (w["x"], w["y"])
        assert info["station"] == w["station"] and terminated == w["dead"]
        assert env.observation_space.contains(obs.astype(env.observation_space.dtype))
        rewards.add(reward)
        if terminated:
            break
    assert len(rewards) > 5


def test_two_drives_env_and_vector_env():
    env = mg.GridEnv(TWO_DRIVES, seed=3)
    assert env.observation_space.shape == (51,) and env.action_space.n == 5
    assert env.feature_names[:3] == ["D1", "D2", "MinDist"]
    assert env.needs == ["energy", "water"] and env.places == ["E1", "W1", "E2", "W2"]
    # D1 = energy - 30 over [0 - 1, 50], D2 = water - 20 over [0 - 0.5, 30]; MinDist spans the
    # distances to every station (the attended one is that of the need pressing most).
    low, high = env.observation_space.low, env.observation_space.high
    assert (low[0], high[0], low[1], high[1]) == (-31, 20, -20.5, 10)
    assert np.isfinite(low).all() and np.isfinite(high).all()
    obs, _ = env.reset()
    n, seen = 0, 0
    rng = np.random.default_rng(0)
    while n < 2000:
        obs, r, term, trunc, info = env.step(int(rng.integers(0, 5)))
        assert env.observation_space.contains(obs), n
        n += 1
        if term or trunc:
            seen += 1
            obs, _ = env.reset()
    assert seen > 0
    venv = mg.GridVectorEnv(TWO_DRIVES, num_envs=3, seed=3)
    assert venv.threads == 1 and venv.single_observation_space == env.observation_space
    singles = [mg.GridEnv(TWO_DRIVES, seed=3 + i) for i in range(3)]
    obs, info = venv.reset()
    assert info["levels"].shape == (3, 2) and info["_levels"].all()
    first = [e.reset()[0] for e in singles]
    assert all(np.array_equal(obs[i], first[i]) for i in range(3))
    actions = rng.integers(0, 5, (150, 3))
    done = [False] * 3
    for t in range(150):
        obs, rew, term, trunc, info = venv.step(actions[t])
        for i, e in enumerate(singles):
            if done[i]:
                o, r, te, tr = e.reset()[0], 0.0, False, False
            else:
                o, r, te, tr, _ = e.step(int(actions[t, i]))
            done[i] = te or tr
            assert np.array_equal(obs[i], o) and rew[i] == r and term[i] == te, (t, i)


def test_reward_and_observation_by_name():
    env = mg.GridEnv(TWO_DRIVES, seed=1, reward="thirst", observation="water",
                     dtype=np.float64)
    assert env.reward_memory == "thirst" and env.reward_kind == "memory:thirst"
    assert env.observation_space.shape == (1,) and env.feature_names == ["water"]
    assert np.isinf(env.observation_space.high).all()  # a plain double: bounds unknown
    obs, info = env.reset(options={"start": (10, 10), "levels": [40.0, 10.0]})
    assert obs.tolist() == [10.0]
    obs, reward, *_ = env.step(0)
    assert obs.tolist() == [9.5] and reward == 9.5 - 20  # D2 = water - 20 after one decay
    # The M1 fast path's own memories by name: the same core (bit for bit) as the default.
    e = mg.GridEnv(str(REPO / "architectures/experiments/exp06.yaml"), reward="reward",
                   observation="features")
    assert e._fast and e.reward_kind == "R1"
    # Another memory of an M1 file: the architecture's mind runs it.
    d = mg.GridEnv(str(REPO / "architectures/experiments/exp06.yaml"), reward="drive",
                   observation="features", dtype=np.float64)
    assert not d._fast and d.observation_space == mg.GridEnv(
        str(REPO / "architectures/experiments/exp06.yaml"), dtype=np.float64).observation_space
    obs, _ = d.reset(options={"start": (10, 10), "levels": [40.0]})
    assert d.step(0)[1] == 40.0 - 3 - 30  # the drive after EXP06's fast metabolism (3)


def test_unknown_names_are_value_errors_listing_the_memories():
    with pytest.raises(ValueError, match=r"no memory 'joy' for the reward: the architecture's "
                       r"memories of type double or int are action, battery, drive, "
                       r"epsilon, reward, reward_want, thirst, water"):
        mg.GridEnv(TWO_DRIVES, reward="joy")
    with pytest.raises(ValueError, match=r"no memory 'pixels' for the observation: .*vector, "
                       r"double or int are action, battery, drive, epsilon, features, q_values"):
        mg.GridVectorEnv(TWO_DRIVES, 2, observation="pixels")
    with pytest.raises(ValueError, match=r"memory 'percept' is a station_percept, not vector, "
                       r"double or int \(the observation\)"):
        mg.GridEnv(TWO_DRIVES, observation="percept")
    with pytest.raises(TypeError, match="reward must be a memory's name"):
        mg.GridEnv(TWO_DRIVES, reward=3)


def test_mood_env_and_its_episode_reset():
    env = mg.GridEnv(MOOD, seed=2, observation="mood", dtype=np.float64)
    obs, _ = env.reset(options={"start": (10, 10), "levels": [5.0]})
    moods = [env.step(0)[0][0] for _ in range(3)]
    assert moods[0] == 0.0 and moods[2] < moods[1] < 0  # punished: the mood falls
    obs, _ = env.reset(options={"start": (10, 10), "levels": [5.0]})
    assert env.step(0)[0][0] == 0.0  # the mood resets each episode (reset: episode)


def test_a_world_interface_world():
    """m1_vector over an mg.GymWorld (the World interface): the actions are the world's,
    the observation the RBF features in [0, 1]."""
    world = mg.GymWorld(CorridorEnv(), needs=CorridorEnv.NEEDS, places=CorridorEnv.PLACES)
    env = mg.GridEnv(M1_VECTOR, seed=4, world=world)
    assert env.world_kind == "world" and env.action_space.n == 3
    assert env.observation_space.low.min() == 0 and env.observation_space.high.max() == 1
    obs, info = env.reset()
    assert sorted(info) == ["levels", "place", "step"]
    total, steps = 0.0, 0
    for _ in range(50):
        obs, reward, terminated, truncated, info = env.step(2)
        assert env.observation_space.contains(obs)
        total += reward
        steps += 1
        if terminated or truncated:
            break
    assert steps > 0 and info["step"] == steps
    with pytest.raises(ValueError, match=r"action 3 is outside 0..2: expected an integer in "
                       r"0..2 \(Discrete\(3\)\)"):
        env.reset()
        env.step(3)
    with pytest.raises(ValueError, match="renders the grid only"):
        mg.GridEnv(M1_VECTOR, world=mg.GymWorld(CorridorEnv(), needs=CorridorEnv.NEEDS,
                                                places=CorridorEnv.PLACES), render_mode="ansi")
    with pytest.raises(ValueError, match="options 'start' and 'levels' place the agent on the "
                       "grid"):
        env.reset(options={"start": (0, 0)})


def test_an_architecture_without_a_world_is_refused():
    # m1_vector names no world: its world codelets refuse to be built (the file's report).
    with pytest.raises(mg.InputError, match=r"m1_vector.yaml:\d+:\d+: error: at 'codelets.motor'"
                       r".*needs a world \(the World interface\)"):
        mg.GridEnv(M1_VECTOR)


@pytest.mark.parametrize("render_mode", [None, "ansi", "rgb_array"])
@pytest.mark.parametrize("path", [TWO_DRIVES, MOOD])
def test_check_env_on_the_mind_path(path, render_mode):
    """The Gymnasium check_env equivalents of test_gym_conformance.py, on envs that run the
    architecture's mind."""
    from test_gym_conformance import check_env
    env = mg.GridEnv(path, seed=0, render_mode=render_mode)
    assert not env._fast
    check_env(env)


def test_check_env_over_a_world_interface_world():
    from test_gym_conformance import check_env
    world = mg.GymWorld(CorridorEnv(), needs=CorridorEnv.NEEDS, places=CorridorEnv.PLACES)
    check_env(mg.GridEnv(M1_VECTOR, seed=0, world=world))


@pytest.mark.parametrize("name", [
    "experiments/exp06.yaml", "experiments/exp07.yaml", "experiments/exp02.yaml",
    "extensions/closed_stations.yaml", "extensions/slippery.yaml", "extensions/grid30.yaml"])
def test_the_mind_path_gives_the_grid_cores_bytes(name):
    """On the architectures the grid core computes, the architecture's own mind (the path
    every other architecture takes) gives the same episodes: same starts from the same seed,
    and with the same actions the same observations (float64, bit for bit), rewards and
    ends, through several episodes."""
    arch = mg.load(str(REPO / "architectures" / name))
    core = mg._mindgraph._GridEnvCore(arch, 9, False)
    mind = mg._mindgraph._MindEnvCore(arch, 9, False, None, None, None)
    assert mind.model()["low"] == core.model()["low"]
    assert mind.model()["high"] == core.model()["high"]
    actions = np.random.default_rng(2).integers(0, 5, 3000)
    episodes = 0
    a, b = core.reset(), mind.reset()
    assert a.tobytes() == b.tobytes()
    for t in range(3000):
        x, y = core.step(int(actions[t])), mind.step(int(actions[t]))
        assert x[0].tobytes() == y[0].tobytes() and x[1:] == y[1:], (name, t)
        if x[2] or x[3]:
            episodes += 1
            assert core.reset().tobytes() == mind.reset().tobytes()
    assert episodes >= 2
