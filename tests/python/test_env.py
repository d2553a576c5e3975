"""mg.GridEnv and mg.GridVectorEnv: determinism, equality with the composed mind, the
vector env's rows and auto-reset, the spaces."""
import numpy as np
import pytest

import mindgraph as mg


def _rollout(env, actions, seed=None):
    obs, info = env.reset(seed=seed)
    out = [(obs, 0.0, False, False, info)]
    for a in actions:
        step = env.step(a)
        out.append(step)
        if step[2] or step[3]:
            break
    return out


def test_spaces_and_reset(exp06):
    env = mg.GridEnv(exp06, seed=0)
    obs, info = env.reset()
    # float32 by default (issue 31: Gymnasium's usual dtype); float64 on request.
    assert obs.dtype == np.float32 and obs.shape == env.observation_space.shape == (50,)
    assert env.observation_space.dtype == np.float32
    assert env.action_space.n == 5
    assert env.action_space.contains(4) and not env.action_space.contains(5)
    assert env.observation_space.contains(obs)
    assert set(info) >= {"energy", "position", "station"}
    assert env.reward_kind == "R1"
    assert env.max_steps == 5000
    assert env.feature_names[:2] == ["D1", "MinDist"]
    if not mg.spaces.HAVE_GYMNASIUM:  # the plain path (Debian 12 has no gymnasium)
        assert isinstance(env.action_space, mg.spaces.Discrete)
        assert isinstance(env.observation_space, mg.spaces.Box)
        assert env.action_space.sample() in range(5)
    env64 = mg.GridEnv(exp06, seed=0, dtype=np.float64)
    obs64, _ = env64.reset()
    assert obs64.dtype == np.float64 and env64.observation_space.dtype == np.float64
    assert np.array_equal(obs64.astype(np.float32), obs)


def test_same_seed_and_actions_same_trajectory(exp06):
    actions = np.random.default_rng(0).integers(0, 5, 300)
    a = _rollout(mg.GridEnv(exp06, seed=11), actions)
    b = _rollout(mg.GridEnv(exp06, seed=11), actions)
    assert len(a) == len(b)
    for x, y in zip(a, b):
        assert np.array_equal(x[0], y[0]) and x[1:4] == y[1:4] and x[4] == y[4]
    c = _rollout(mg.GridEnv(exp06, seed=12), actions)
    assert not np.array_equal(a[0][0], c[0][0]) or a[0][4] != c[0][4]
    # reset(seed=s) restarts the stream of a fresh env seeded s.
    env = mg.GridEnv(exp06, seed=99)
    env.reset()
    d = _rollout(env, actions, seed=11)
    assert all(np.array_equal(x[0], y[0]) for x, y in zip(a, d))


def test_errors(exp06, repo):
    env = mg.GridEnv(exp06, seed=0)
    with pytest.raises(ValueError, match="reset"):
        env.step(0)
    env.reset()
    with pytest.raises(ValueError, match="action 7 is outside 0..4"):
        env.step(7)
    # Issue 31: 2.7 was taken as action 2; a non-integer is now a TypeError.
    with pytest.raises(TypeError, match=r"action 2.7 \(float\) is not an integer"):
        env.step(2.7)
    # Issue 31, item 2: an architecture with another reward (mood) is no longer refused; its
    # own mind computes it (tests/python/test_any_env.py).
    mood = mg.GridEnv(str(repo / "architectures/extensions/m2_mood.yaml"))
    assert not mood._fast and mood.reward_kind == "memory:reward"


@pytest.mark.parametrize("fixture, kind", [("exp06", "R1"), ("exp07", "R2")])
def test_equal_to_the_composed_mind(fixture, kind, request):
    """The mind steps with its own (epsilon-greedy) actions; the env replays them from the
    same start: every obs is the mind's features memory, bit for bit, every reward its
    reward memory, and info its world."""
    path = request.getfixturevalue(fixture)
    arch = mg.load(path)
    mind = arch.build(seed=5)
    env = mg.GridEnv(arch, seed=0, dtype=np.float64)  # float64: the features' own bits
    assert env.reward_kind == kind
    liked = 0
    for start in [(4, 2, 20.0), (3, 4, 20.0), (15, 15, 45.0), (0, 19, 8.0)]:
        mind["world"] = {"x": start[0], "y": start[1], "energy": start[2]}
        mind.settle("world")
        obs, info = env.reset(options={"start": start[:2], "levels": [start[2]]})
        assert np.array_equal(obs, mind["features"])
        assert info["position"] == start[:2] and info["energy"] == start[2]
        for t in range(400):
            mind.step()
            obs, reward, terminated, truncated, info = env.step(mind["action"])
            w = mind["world"]
            assert np.array_equal(obs, mind["features"]), t
            assert reward == mind["reward"], t
            assert info["energy"] == w["energy"] and info["position"] == (w["x"], w["y"])
            assert info["station"] == w["station"]
            assert terminated == w["dead"]
            liked += info["station"] >= 0
            if terminated:
                break
    assert liked > 0  # steps in a station: for M2 the reward compared includes the liking


def test_truncation_at_the_protocol_step_limit(exp06):
    arch = mg.load(exp06, overrides={"run.max_steps": 7, "world.metabolism": "slow"})
    env = mg.GridEnv(arch, seed=0)
    env.reset(options={"start": (10, 10), "levels": [40]})
    flags = [env.step(0)[2:4] for _ in range(7)]
    assert flags[:6] == [(False, False)] * 6 and flags[6] == (False, True)
    with pytest.raises(ValueError, match="reset"):
        env.step(0)


@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_vector_rows_equal_single_envs(exp06, dtype):
    n, seed, steps = 6, 40, 700
    venv = mg.GridVectorEnv(exp06, num_envs=n, seed=seed, dtype=dtype)
    rng = np.random.default_rng(1)
    actions = rng.integers(0, 5, (steps, n))
    obs, info = venv.reset()
    assert obs.shape == (n, 50) and venv.single_action_space.n == 5
    assert obs.dtype == dtype
    singles = [mg.GridEnv(exp06, seed=seed + i, dtype=dtype) for i in range(n)]
    first = [e.reset() for e in singles]
    for i in range(n):
        assert np.array_equal(obs[i], first[i][0])
        assert info["energy"][i] == first[i][1]["energy"]
    done = [False] * n
    resets = 0
    for t in range(steps):
        obs, rew, term, trunc, info = venv.step(actions[t])
        for i, e in enumerate(singles):
            if done[i]:  # next-step auto-reset: this call reset row i, its action ignored
                o, inf = e.reset()
                r, te, tr = 0.0, False, False
                resets += 1
            else:
                o, r, te, tr, inf = e.step(actions[t, i])
            done[i] = te or tr
            assert np.array_equal(obs[i], o), (t, i)
            assert rew[i] == r and term[i] == te and trunc[i] == tr
            assert info["energy"][i] == inf["energy"]
            assert tuple(info["position"][i]) == inf["position"]
            assert info["station"][i] == inf["station"]
    assert resets > 0  # EXP06's fast metabolism: episodes end within the window


def test_vector_errors(exp06):
    venv = mg.GridVectorEnv(exp06, num_envs=3, seed=0)
    with pytest.raises(ValueError, match="reset"):
        venv.step([0, 0, 0])
    venv.reset()
    with pytest.raises(ValueError, match="3 actions"):
        venv.step([0, 0])
    with pytest.raises(ValueError, match=r"action 5 of env 1 is outside 0..4 \(Discrete\(5\)\)"):
        venv.step([0, 5, 0])
    with pytest.raises(TypeError, match="actions must be integers in 0..4.*dtype float64"):
        venv.step([0, 2.7, 0])
    with pytest.raises(ValueError, match="num_envs must be >= 1, got 0"):
        mg.GridVectorEnv(exp06, num_envs=0)
