"""Gymnasium conformance of mg.GridEnv and mg.GridVectorEnv (issue 31, deliverable 1), without
gymnasium installed: the checks of gymnasium.utils.env_checker.check_env (passive and active:
spaces, reset return type and seeding determinism, options, step return types, step
determinism, render) and of Gymnasium's vector env tests (batched spaces, seeding by int and
list, info masks, the declared next-step autoreset), written out here against the same
attributes. With gymnasium importable the same tests run on Gymnasium's own classes, and
gymnasium's check_env too (tried with Gymnasium 1.4.0's source on PYTHONPATH: all pass)."""
import copy
import inspect

import numpy as np
import pytest

import mindgraph as mg
from mindgraph import env as mg_env


def _data_equivalence(a, b, exact=False):
    """gymnasium.utils.env_checker.data_equivalence."""
    if type(a) is not type(b):
        return False
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(_data_equivalence(a[k], b[k], exact) for k in a)
    if isinstance(a, (tuple, list)):
        return len(a) == len(b) and all(_data_equivalence(x, y, exact) for x, y in zip(a, b))
    if isinstance(a, np.ndarray):
        if a.shape != b.shape or a.dtype != b.dtype:
            return False
        return bool(np.all(a == b)) if exact else np.allclose(a, b, rtol=1e-5, atol=1e-5)
    return bool(a == b)


def _check_spaces(env):
    """check_action_space / check_observation_space / check_space_limit."""
    a, o = env.action_space, env.observation_space
    assert isinstance(a, mg.spaces.Discrete) or mg.spaces.HAVE_GYMNASIUM
    assert 0 < a.n and a.shape == () and a.dtype == np.int64 and a.start == 0
    assert o.low.shape == o.shape and o.high.shape == o.shape
    assert o.low.dtype == o.dtype and o.high.dtype == o.dtype
    assert not np.any(np.equal(o.low, -np.inf)) and not np.any(np.equal(o.high, np.inf))
    assert np.all(o.low <= o.high) and not np.all(o.low == o.high)
    assert o.is_bounded("both")


def _check_obs(obs, space):
    """passive_env_checker.check_obs for a Box: a numpy array of the space's dtype, in it."""
    assert isinstance(obs, np.ndarray)
    assert obs.dtype == space.dtype, (obs.dtype, space.dtype)
    assert obs in space


def _check_reset_seed_determinism(env):
    """env_checker.check_reset_seed_determinism, with exact equality (the env is
    deterministic)."""
    sig = inspect.signature(env.reset)
    assert sig.parameters["seed"].default is None and "options" in sig.parameters
    assert sig.parameters["seed"].kind is inspect.Parameter.KEYWORD_ONLY
    obs_1, _ = env.reset(seed=123)
    assert obs_1 in env.observation_space
    assert env.unwrapped._np_random is not None
    rng_1 = copy.deepcopy(env.unwrapped._np_random)
    obs_2, _ = env.reset()
    assert obs_2 in env.observation_space
    obs_3, _ = env.reset(seed=123)
    rng_3 = copy.deepcopy(env.unwrapped._np_random)
    obs_4, _ = env.reset()
    assert _data_equivalence(obs_1, obs_3, exact=True)
    assert _data_equivalence(obs_2, obs_4, exact=True)
    assert rng_1.bit_generator.state == rng_3.bit_generator.state
    obs_5, _ = env.reset(seed=456)
    assert obs_5 in env.observation_space
    assert env.unwrapped._np_random.bit_generator.state != rng_1.bit_generator.state
    assert not np.array_equal(obs_5, obs_1)  # another start (energy, x, y) for this seed


def _check_step(env, action):
    """passive_env_checker.env_step_passive_checker."""
    result = env.step(action)
    assert isinstance(result, tuple) and len(result) == 5
    obs, reward, terminated, truncated, info = result
    assert isinstance(terminated, (bool, np.bool_)) and isinstance(truncated, (bool, np.bool_))
    _check_obs(obs, env.observation_space)
    assert np.issubdtype(type(reward), np.floating) or np.issubdtype(type(reward), np.integer)
    assert np.isfinite(reward)
    assert isinstance(info, dict)
    return result


def _check_step_determinism(env, seed=123):
    """env_checker.check_step_determinism."""
    env.action_space.seed(seed)
    action = env.action_space.sample()
    env.reset(seed=seed)
    obs_0, rew_0, term_0, trunc_0, info_0 = env.step(action)
    orig = env.unwrapped._np_random
    seeded = copy.deepcopy(orig)
    env.reset(seed=seed)
    obs_1, rew_1, term_1, trunc_1, info_1 = env.step(action)
    assert orig.bit_generator.state == seeded.bit_generator.state
    assert _data_equivalence(obs_0, obs_1, exact=True)
    assert _data_equivalence(rew_0, rew_1, exact=True)
    assert _data_equivalence(term_0, term_1, exact=True)
    assert trunc_0 is False and trunc_1 is False
    assert _data_equivalence(info_0, info_1, exact=True)


def _check_render(env):
    """passive_env_checker.env_render_passive_checker and _check_render_return."""
    modes = env.metadata["render_modes"]
    assert isinstance(modes, (list, tuple)) and all(isinstance(m, str) for m in modes)
    fps = env.metadata["render_fps"]
    assert np.issubdtype(type(fps), np.integer) or np.issubdtype(type(fps), np.floating)
    assert fps > 0
    assert env.render_mode is None or env.render_mode in modes
    out = env.render()
    if env.render_mode is None:
        assert out is None
    elif env.render_mode == "ansi":
        assert isinstance(out, str)
    elif env.render_mode == "rgb_array":
        assert isinstance(out, np.ndarray) and out.dtype == np.uint8
        assert out.ndim == 3 and out.shape[2] == 3
    return out


def check_env(env):
    """gymnasium.utils.env_checker.check_env, written out (no gymnasium needed)."""
    assert isinstance(env, mg_env.Env)
    assert env.unwrapped is env and env.spec is None
    _check_spaces(env)
    result = env.reset()
    assert isinstance(result, tuple) and len(result) == 2
    assert result[0] in env.observation_space and isinstance(result[1], dict)
    _check_reset_seed_determinism(env)
    env.reset(options={})
    obs, info = env.reset()
    _check_obs(obs, env.observation_space)
    assert isinstance(info, dict)
    _check_step(env, env.action_space.sample())
    _check_step_determinism(env)
    _check_render(env)
    env.close()
    env.close()  # closing twice is allowed


@pytest.mark.parametrize("dtype", [np.float32, np.float64])
@pytest.mark.parametrize("render_mode", [None, "ansi", "rgb_array"])
def test_check_env(exp06, dtype, render_mode):
    check_env(mg.GridEnv(exp06, seed=0, dtype=dtype, render_mode=render_mode))


def test_check_env_m2(exp07):
    check_env(mg.GridEnv(exp07, seed=3))


@pytest.mark.skipif(not mg.spaces.HAVE_GYMNASIUM, reason="gymnasium is not installed")
def test_gymnasium_own_check_env(exp06):  # pragma: no cover - no gymnasium on Debian 12
    import gymnasium
    from gymnasium.utils.env_checker import check_env as gym_check_env
    import warnings
    for mode in (None, "ansi", "rgb_array"):
        env = mg.GridEnv(exp06, seed=0, render_mode=mode)
        assert isinstance(env, gymnasium.Env)
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            gym_check_env(env)
        # The one warning expected: the env is not made by gymnasium.make (spec None).
        assert [str(w.message) for w in caught if "spec" not in str(w.message)] == []
    venv = mg.GridVectorEnv(exp06, num_envs=3, seed=0)
    assert isinstance(venv, gymnasium.vector.VectorEnv)
    assert venv.metadata["autoreset_mode"] is gymnasium.vector.AutoresetMode.NEXT_STEP


def test_base_class_api(exp06):
    env = mg.GridEnv(exp06, seed=0)
    assert env.metadata == {"render_modes": ["ansi", "rgb_array"], "render_fps": 4}
    assert env.render_mode is None and env.render() is None
    # Seeded at construction (seed, else run.seed): np_random as seeding.np_random(seed).
    expect = np.random.Generator(np.random.PCG64(np.random.SeedSequence(0)))
    assert env.np_random.bit_generator.state == expect.bit_generator.state
    assert env.np_random_seed == 0
    env.reset(seed=7)
    assert env.np_random_seed == 7
    env.np_random = np.random.default_rng(1)
    assert env.np_random_seed == -1
    with mg.GridEnv(exp06, seed=0) as e:
        assert e.get_wrapper_attr("max_steps") == 5000 and e.has_wrapper_attr("feature_names")
        assert "GridEnv" in str(e)
    if not mg.spaces.HAVE_GYMNASIUM:
        assert type(env).__mro__[1] is mg_env.Env and mg_env.Env.__module__ == "mindgraph._compat"


def test_seed_checks(exp06):
    env = mg.GridEnv(exp06, seed=0)
    a, _ = env.reset(seed=np.int64(5))  # numpy integers are seeds too
    b, _ = env.reset(seed=5)
    assert np.array_equal(a, b)
    with pytest.raises(ValueError, match=r"seed must be in 0 <= seed < 2\*\*64, got -1"):
        env.reset(seed=-1)
    with pytest.raises(TypeError, match=r"seed must be an integer, got 1.5 \(float\)"):
        env.reset(seed=1.5)
    with pytest.raises(TypeError, match="seed must be an integer, got '3'"):
        mg.GridEnv(exp06, seed="3")


def test_options(exp06):
    env = mg.GridEnv(exp06, seed=0, dtype=np.float64)
    obs, info = env.reset(options={"start": (3, 7), "levels": [12]})
    assert info["position"] == (3, 7) and info["energy"] == 12
    assert obs[0] == 12 - 30  # D1, the drive: energy - homeostasis
    with pytest.raises(ValueError, match=r"unknown reset option\(s\) \['colour'\]"):
        env.reset(options={"colour": 1})
    with pytest.raises(ValueError,
                       match=r"level 60 of need 'energy' is outside its range \[0, 50\]"):
        env.reset(options={"start": (0, 0), "levels": [60]})
    with pytest.raises(ValueError, match=r"start cell \(20, 0\) is outside the 20 x 20 grid"):
        env.reset(options={"start": (20, 0)})
    with pytest.raises(ValueError, match="'levels' needs 'start'"):
        env.reset(options={"levels": [3]})


# --- actions -------------------------------------------------------------------------------

@pytest.mark.parametrize("value, ok", [
    (2, True), (np.int64(2), True), (np.int32(4), True), (np.array(2), True), (0, True),
    (2.0, False), (np.float64(2), False), ("2", False), (None, False), (np.array([2]), False),
    (5, False), (-1, False), (np.uint8(7), False), (2.7, False)])
def test_discrete_contains_is_gymnasiums(value, ok):
    space = mg.spaces.Discrete(5)
    assert space.contains(value) is ok and (value in space) is ok


@pytest.mark.parametrize("action, error, message", [
    (2.7, TypeError, r"action 2.7 \(float\) is not an integer: expected an integer in 0..4"),
    ("2", TypeError, r"action '2' \(str\) is not an integer"),
    (None, TypeError, r"action None \(NoneType\) is not an integer"),
    (2.0, TypeError, r"action 2.0 \(float\) is not an integer"),
    (np.float32(1), TypeError, r"action 1.0 \(float32\) is not an integer"),
    (5, ValueError, r"action 5 is outside 0..4: expected an integer in 0..4 \(Discrete\(5\): "
                    r"0 Stop, 1 Up, 2 Down, 3 Left, 4 Right\)"),
    (np.int64(-1), ValueError, r"action -1 is outside 0..4")])
def test_strict_actions(exp06, action, error, message):
    env = mg.GridEnv(exp06, seed=0)
    env.reset()
    before = env._core.info()
    with pytest.raises(error, match=message):
        env.step(action)
    assert env._core.info() == before  # nothing was stepped


def test_action_space_sample(exp06):
    env = mg.GridEnv(exp06, seed=0)
    env.action_space.seed(42)
    draws = [env.action_space.sample() for _ in range(200)]
    assert all(type(a) is np.int64 for a in draws)
    assert set(int(a) for a in draws) == set(range(5))
    env.action_space.seed(42)
    assert [env.action_space.sample() for _ in range(200)] == draws
    env.reset()
    for a in draws[:50]:  # a sample is always an action the env takes
        _, _, term, trunc, _ = env.step(a)
        if term or trunc:
            env.reset()


# --- observation bounds --------------------------------------------------------------------

ARCH_VARIANTS = [
    ("exp06", {}),
    ("exp07", {}),
    ("exp06", {"world.metabolism": "slow"}),
    ("exp06", {"world.distance": "manhattan"}),
    ("exp06", {"codelets.features.params.drive_mode": "absolute"}),
]


@pytest.mark.parametrize("fixture, overrides", ARCH_VARIANTS)
def test_observations_lie_in_the_bounds_and_reach_them(fixture, overrides, request):
    """The bounds are sound (every observation of long random rollouts lies within them, in
    float64 and float32) and tight (each is reached: every cell for the cell features,
    the need's extremes for the drive)."""
    arch = mg.load(request.getfixturevalue(fixture), overrides=overrides or None)
    env = mg.GridEnv(arch, seed=1, dtype=np.float64)
    env32 = mg.GridEnv(arch, seed=1)
    space, space32 = env.observation_space, env32.observation_space
    assert np.array_equal(space.low.astype(np.float32), space32.low)
    assert np.array_equal(space.high.astype(np.float32), space32.high)
    lo = np.full(space.shape, np.inf)
    hi = np.full(space.shape, -np.inf)
    rng = np.random.default_rng(0)
    for e in (env, env32):
        obs, _ = e.reset()
        for a in rng.integers(0, 5, 20000):
            assert obs in e.observation_space
            if e is env:
                lo, hi = np.minimum(lo, obs), np.maximum(hi, obs)
            obs, _, term, trunc, _ = e.step(int(a))
            if term or trunc:
                obs, _ = e.reset()
    # Every cell, at the need's extremes: the lowest drive is a step from the minimum
    # level outside any station (energy min - decay), the highest the maximum level.
    names = env.feature_names
    for x in range(env.model["width"]):
        for y in range(env.model["height"]):
            for level in (0.0, 50.0):
                obs, info = env.reset(options={"start": (x, y), "levels": [level]})
                assert obs in space
                lo, hi = np.minimum(lo, obs), np.maximum(hi, obs)
                if info["station"] < 0:
                    obs, *_ = env.step(0)
                    assert obs in space
                    lo, hi = np.minimum(lo, obs), np.maximum(hi, obs)
    assert np.array_equal(lo, space.low), [t for t in zip(names, lo, space.low) if t[1] != t[2]]
    assert np.array_equal(hi, space.high), [t for t in zip(names, hi, space.high) if t[1] != t[2]]


def test_bounds_of_exp06_follow_its_world(exp06):
    """EXP06: energy in [0, 50], homeostasis 30, fast metabolism (decay 3): D1 in
    [0 - 3 - 30, 50 - 30]; MinDist over the 20 x 20 cells up to the farthest cell's distance
    to its nearest station; bits and one-hot columns in [0, 1]."""
    env = mg.GridEnv(exp06, seed=0, dtype=np.float64)
    low, high = env.observation_space.low, env.observation_space.high
    assert (low[0], high[0]) == (-33.0, 20.0)
    stations = [(s["x0"] + (s["width"] - 1) / 2, s["y0"] + (s["height"] - 1) / 2)
                for s in env.model["stations"]]
    far = max(min(np.hypot(x - cx, y - cy) for cx, cy in stations)
              for x in range(20) for y in range(20))
    assert (low[1], high[1]) == (0.0, far)
    assert np.all(low[2:] == 0) and np.all(high[2:] == 1)


def test_box_sample_is_inside_and_seeded(exp06):
    space = mg.GridEnv(exp06, seed=0).observation_space
    space.seed(3)
    samples = [space.sample() for _ in range(500)]
    assert all(s.dtype == np.float32 and s in space for s in samples)
    space.seed(3)
    assert all(np.array_equal(s, space.sample()) for s in samples)
    assert np.ptp(np.array(samples)[:, 0]) > 20  # spread over D1's range, not near 1e6
    box = mg.spaces.Box(0, np.inf, (3,))
    assert all(s in box for s in (box.sample() for _ in range(100)))


def test_bad_dtype_and_render_mode(exp06):
    with pytest.raises(ValueError, match="dtype must be np.float32 .* or np.float64, got int64"):
        mg.GridEnv(exp06, dtype=np.int64)
    with pytest.raises(ValueError, match=r"render_mode 'human' is not supported: GridEnv renders "
                                         r"\['ansi', 'rgb_array'\] or None"):
        mg.GridEnv(exp06, render_mode="human")
    with pytest.raises(ValueError, match="render_mode 'rgb'"):
        mg.GridVectorEnv(exp06, num_envs=2, render_mode="rgb")


# --- rendering -----------------------------------------------------------------------------

def test_render_ansi(exp06):
    env = mg.GridEnv(exp06, seed=0, render_mode="ansi")
    env.reset(options={"start": (0, 0), "levels": [25]})
    text = env.render()
    rows = text.splitlines()
    assert len(rows) == 20 + 3 and rows[0] == rows[21] == "#" * 22
    assert rows[20] == "#@" + "." * 19 + "#"  # (0, 0) at the bottom left (Up is y + 1)
    assert rows[22] == "step 0  energy 25  at (0, 0)  station -"
    # Station A's 2 x 2 block at (4, 2): rows y = 2, 3 are text rows 18, 17.
    assert rows[18][5:7] == "AA" and rows[17][5:7] == "AA" and rows[19][5:7] == ".."
    assert sum(r.count(n) for r in rows[1:21] for n in "ABCD") == 16
    env.reset(options={"start": (4, 2)})
    env.step(1)  # Up to (4, 3), still in A
    rows = env.render().splitlines()
    assert rows[17][5:7] == "@A" and rows[22].endswith("at (4, 3)  station A")


def test_render_rgb_array(exp06):
    env = mg.GridEnv(exp06, seed=0, render_mode="rgb_array")
    env.reset(options={"start": (0, 0)})
    img = env.render()
    c = mg_env.CELL_PIXELS
    assert img.shape == (22 * c, 22 * c, 3) and img.dtype == np.uint8
    assert tuple(img[0, 0]) == (64, 64, 64)  # the wall
    cell = lambda x, y: img[(20 - y) * c + c // 2, (x + 1) * c + c // 2]  # noqa: E731
    assert tuple(cell(0, 0)) == (0, 0, 0)  # the agent
    assert tuple(cell(1, 0)) == (235, 235, 235)  # the floor
    a, b = tuple(cell(4, 2)), tuple(cell(13, 4))
    assert a == tuple(cell(5, 3)) and a != b and a not in [(0, 0, 0), (235, 235, 235)]
    env.step(4)
    img = env.render()
    assert tuple(cell(0, 0)) == (235, 235, 235) and tuple(cell(1, 0)) == (0, 0, 0)


def test_render_before_reset(exp06):
    with pytest.raises(ValueError, match=r"call reset\(\) before render\(\)"):
        mg.GridEnv(exp06, render_mode="ansi").render()


# --- the vector env ------------------------------------------------------------------------

def test_vector_spaces_and_types(exp06):
    n = 4
    venv = mg.GridVectorEnv(exp06, num_envs=n, seed=0)
    assert isinstance(venv, mg_env.VectorEnv) and venv.unwrapped is venv and venv.spec is None
    single = venv.single_observation_space
    assert single == mg.GridEnv(exp06).observation_space
    assert venv.observation_space == mg.spaces.batch_space(single, n)
    assert venv.observation_space.shape == (n, 50) and venv.observation_space.dtype == np.float32
    assert np.array_equal(venv.observation_space.low, np.tile(single.low, (n, 1)))
    assert venv.single_action_space == mg.spaces.Discrete(5)
    assert venv.action_space == mg.spaces.MultiDiscrete([5] * n)
    obs, info = venv.reset(seed=0)
    assert obs in venv.observation_space and obs.dtype == np.float32
    for _ in range(30):
        actions = venv.action_space.sample()
        assert actions.dtype == np.int64 and actions in venv.action_space
        obs, rew, term, trunc, info = venv.step(actions)
        assert obs in venv.observation_space and obs.dtype == venv.observation_space.dtype
        assert rew.shape == term.shape == trunc.shape == (n,)
        assert rew.dtype == np.float64 and term.dtype == np.bool_ and trunc.dtype == np.bool_
        assert isinstance(info, dict)
    venv.close()
    venv.close()
    assert venv.closed


def test_vector_metadata_and_autoreset_mode(exp06):
    venv = mg.GridVectorEnv(exp06, num_envs=2)
    mode = venv.metadata["autoreset_mode"]
    assert mode is mg_env.AutoresetMode.NEXT_STEP and mode.value == "NextStep"
    if not mg.spaces.HAVE_GYMNASIUM:
        assert mode == "NextStep"  # the plain enum is a str, as the value Gymnasium 1.x uses
    assert venv.metadata["render_modes"] == ["ansi", "rgb_array"]
    assert venv.metadata["render_fps"] > 0 and venv.render_mode is None and venv.render() is None


def test_vector_next_step_autoreset(exp06):
    """The declared mode, honoured: a row truncated at the step limit is reset by the next
    step (its action ignored; reward 0, not terminated, not truncated, step 0)."""
    arch = mg.load(exp06, overrides={"run.max_steps": 3, "world.metabolism": "slow"})
    venv = mg.GridVectorEnv(arch, num_envs=2, seed=5, dtype=np.float64)
    venv.reset(options={"start": (10, 10), "levels": [40]})
    for t in range(3):
        obs, rew, term, trunc, info = venv.step([1, 2])
    assert list(trunc) == [True, True] and list(info["step"]) == [3, 3]
    obs, rew, term, trunc, info = venv.step([4, 4])
    assert list(rew) == [0.0, 0.0] and not term.any() and not trunc.any()
    assert list(info["step"]) == [0, 0]
    singles = [mg.GridEnv(arch, seed=5 + i, dtype=np.float64) for i in range(2)]
    for i, e in enumerate(singles):  # the next episode's start, from the row's stream
        o, inf = e.reset()
        assert np.array_equal(obs[i], o) and tuple(info["position"][i]) == inf["position"]


def test_vector_reset_seeds(exp06):
    n = 3
    venv = mg.GridVectorEnv(exp06, num_envs=n, seed=0, dtype=np.float64)

    def single(seed):
        return mg.GridEnv(exp06, seed=seed, dtype=np.float64).reset()[0]

    obs, _ = venv.reset(seed=10)  # an int: row i from 10 + i
    assert all(np.array_equal(obs[i], single(10 + i)) for i in range(n))
    rng_10 = copy.deepcopy(venv.np_random)
    again, _ = venv.reset(seed=10)
    assert np.array_equal(obs, again)
    assert venv.np_random.bit_generator.state == rng_10.bit_generator.state
    venv.reset(seed=11)
    assert venv.np_random.bit_generator.state != rng_10.bit_generator.state
    obs, _ = venv.reset(seed=[7, 3, 99])  # a list: row i from seed[i]
    assert all(np.array_equal(obs[i], single(s)) for i, s in enumerate([7, 3, 99]))
    # None: the row goes on with its stream (as GridEnv.reset() does).
    e = mg.GridEnv(exp06, seed=3, dtype=np.float64)
    e.reset()
    second = e.reset()[0]
    obs, _ = venv.reset(seed=[None, 3, None])
    obs, _ = venv.reset(seed=[None, None, None])
    assert np.array_equal(obs[1], second)
    with pytest.raises(ValueError, match="the length must match num_envs=3 but got length=2"):
        venv.reset(seed=[1, 2])
    with pytest.raises(TypeError, match=r"seed\[1\] must be an integer, got 'a'"):
        venv.reset(seed=[1, "a", 2])


def test_vector_info_masks(exp06):
    n = 4
    venv = mg.GridVectorEnv(exp06, num_envs=n, seed=0)
    _, info = venv.reset()
    keys = {"energy", "position", "station", "step"}
    assert set(info) == keys | {"_" + k for k in keys}
    for k in keys:
        assert info["_" + k].dtype == np.bool_ and info["_" + k].shape == (n,)
        assert info["_" + k].all() and len(info[k]) == n
    obs, *_, info = venv.step([0] * n)
    assert all(info["_" + k].all() for k in keys)
    # reset_mask: those rows reset, the others keep their episode (and report nothing).
    mask = np.array([True, False, True, False])
    for _ in range(3):
        obs, *_ = venv.step([1] * n)
    before = venv._core.info()
    obs2, info = venv.reset(options={"reset_mask": mask})
    for k in keys:
        assert np.array_equal(info["_" + k], mask)
    assert list(info["step"][mask]) == [0, 0]
    assert np.array_equal(obs2[~mask], obs[~mask])
    assert np.array_equal(info["step"][~mask], before["step"][~mask])
    with pytest.raises(TypeError, match=r"`options\['reset_mask'\]` must be a numpy array"):
        venv.reset(options={"reset_mask": [True] * n})
    with pytest.raises(ValueError, match=r"must have shape `\(4,\)`, got \(3,\)"):
        venv.reset(options={"reset_mask": np.ones(3, dtype=bool)})
    with pytest.raises(TypeError, match="must have `dtype=np.bool_`, got int64"):
        venv.reset(options={"reset_mask": np.ones(n, dtype=np.int64)})
    with pytest.raises(ValueError, match="at least one True value"):
        venv.reset(options={"reset_mask": np.zeros(n, dtype=bool)})


def test_vector_reset_options_start(exp06):
    venv = mg.GridVectorEnv(exp06, num_envs=3, seed=0)
    _, info = venv.reset(options={"start": (2, 5), "levels": [11]})
    assert info["position"].tolist() == [[2, 5]] * 3 and info["energy"].tolist() == [11] * 3
    with pytest.raises(ValueError, match=r"unknown reset option\(s\) \['foo'\]: the options are "
                                         r"\['levels', 'reset_mask', 'start'\]"):
        venv.reset(options={"foo": 1})


def test_vector_render(exp06):
    venv = mg.GridVectorEnv(exp06, num_envs=2, seed=0, render_mode="ansi")
    venv.reset(options={"start": (0, 0)})
    frames = venv.render()
    assert isinstance(frames, tuple) and len(frames) == 2
    single = mg.GridEnv(exp06, render_mode="ansi")
    single.reset(options={"start": (0, 0)})
    assert frames[0] == frames[1] == single.render()
    rgb = mg.GridVectorEnv(exp06, num_envs=2, seed=0, render_mode="rgb_array")
    rgb.reset()
    frames = rgb.render()
    assert len(frames) == 2 and all(f.dtype == np.uint8 and f.shape[2] == 3 for f in frames)
