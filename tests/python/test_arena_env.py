"""The arena (issue 28, item 6) through the same Gymnasium-style env and vector env as the
grid: an architecture of architectures/arena/ is an env over its own world (the World
interface), its observation the learner's tile features, its actions the robot's four; the
vector env steps several, and check_env passes."""
import pathlib

import numpy as np
import pytest

import mindgraph as mg

REPO = pathlib.Path(__file__).resolve().parents[2]
ARENA_M1 = str(REPO / "architectures" / "arena" / "m1_one_need.yaml")
ARENA_M2_II = str(REPO / "architectures" / "arena" / "m2_scenario_ii.yaml")


def test_an_arena_architecture_is_an_env():
    env = mg.GridEnv(ARENA_M1, seed=0)
    assert env.world_kind == "world" and env.action_space.n == 4
    obs, info = env.reset()
    assert obs.shape == (1105,) and env.observation_space.contains(obs)
    assert int(obs.sum()) == 11  # 2 tilings + 8 rays + the bias: binary tile features
    assert sorted(info) == ["levels", "place", "step"]
    steps = 0
    for _ in range(200):
        obs, reward, terminated, truncated, info = env.step(0)  # forward, into a wall
        steps += 1
        assert env.observation_space.contains(obs) and np.isfinite(reward)
        if terminated or truncated:
            break
    assert info["step"] == steps and 0.0 <= info["levels"][0] <= 1.0
    with pytest.raises(ValueError, match=r"action 4 is outside 0..3"):
        env.step(4)


def test_two_needs_in_the_vector_env():
    venv = mg.GridVectorEnv(ARENA_M2_II, num_envs=3, seed=5)
    obs, infos = venv.reset()
    assert obs.shape[0] == 3
    for _ in range(50):
        obs, rewards, terminated, truncated, infos = venv.step(np.array([0, 1, 3]))
        assert rewards.shape == (3,) and np.all(np.isfinite(rewards))
    # The same seeds, one env at a time: the same rewards (the vector env is those envs).
    singles = [mg.GridEnv(ARENA_M2_II, seed=5 + i) for i in range(3)]
    venv2 = mg.GridVectorEnv(ARENA_M2_II, num_envs=3, seed=5)
    venv2.reset()
    for s in singles:
        s.reset()
    for _ in range(20):
        _, r, _, _, _ = venv2.step(np.array([0, 2, 0]))
        rs = [s.step(a)[1] for s, a in zip(singles, [0, 2, 0])]
        assert np.array_equal(r, np.array(rs))


def test_check_env_over_the_arena():
    from test_gym_conformance import check_env
    check_env(mg.GridEnv(ARENA_M1, seed=0))
