"""GridVectorEnv's thread pool (issue 31, item 5): every thread count gives the bytes of the
one-thread loop, through many steps and auto-resets, in float32 and float64; the count is
checked and reported."""
import os

import numpy as np
import pytest

import mindgraph as mg


def _trajectory(arch, n, threads, dtype, steps, seed=3):
    venv = mg.GridVectorEnv(arch, num_envs=n, seed=seed, dtype=dtype, threads=threads)
    assert venv.threads == min(threads, n)
    actions = np.random.default_rng(7).integers(0, 5, (steps, n))
    obs, _ = venv.reset()
    out = [obs]
    for t in range(steps):
        obs, reward, terminated, truncated, info = venv.step(actions[t])
        out += [obs, reward, terminated, truncated, info["energy"], info["position"]]
    return out


@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_threads_give_the_one_thread_bytes(exp06, dtype):
    # 1000 rows: 16 chunks of 64, the last one short; max_steps 40 and the fast metabolism:
    # every row ends (dies or is truncated) and restarts many times within the window.
    arch = mg.load(exp06, overrides={"run.max_steps": 40})
    n, steps = 1000, 300
    one = _trajectory(arch, n, 1, dtype, steps)
    ends = sum(int(np.sum(x)) for x in one[3::6]) + sum(int(np.sum(x)) for x in one[4::6])
    assert ends > 3 * n  # auto-resets happened on every thread's share
    for threads in (2, 3):
        other = _trajectory(arch, n, threads, dtype, steps)
        assert len(other) == len(one)
        for k, (a, b) in enumerate(zip(one, other)):
            assert a.dtype == b.dtype and a.tobytes() == b.tobytes(), (threads, k)


def test_the_workers_take_part_with_the_same_bytes(exp06):
    """Large calls (20,000 rows: 313 chunks, milliseconds each), so that the pool's worker
    takes chunks even on a busy machine; the bytes are still the one-thread loop's."""
    arch = mg.load(exp06, overrides={"run.max_steps": 25})
    one = _trajectory(arch, 20000, 1, np.float32, 30)
    two = mg.GridVectorEnv(arch, num_envs=20000, seed=3, threads=2)
    actions = np.random.default_rng(7).integers(0, 5, (30, 20000))
    out = [two.reset()[0]]
    for t in range(30):
        obs, reward, terminated, truncated, info = two.step(actions[t])
        out += [obs, reward, terminated, truncated, info["energy"], info["position"]]
    chunks = two._core._chunks_run
    assert sum(chunks) == 30 * 313 and chunks[1] > 0, chunks
    assert all(a.tobytes() == b.tobytes() for a, b in zip(one, out))


def test_thread_count(exp06):
    v = mg.GridVectorEnv(exp06, num_envs=4, seed=0, threads=8)
    assert v.threads == 4  # never more threads than rows
    default = mg.GridVectorEnv(exp06, num_envs=1024, seed=0)
    assert default.threads == max(1, min(os.cpu_count(), 1024 // 256))
    assert mg.GridVectorEnv(exp06, num_envs=100, seed=0).threads == 1  # < 256 rows a thread
    with pytest.raises(ValueError, match=r"threads must be >= 1 \(or None: the default\), got 0"):
        mg.GridVectorEnv(exp06, num_envs=4, threads=0)
    with pytest.raises(TypeError, match="threads must be an integer >= 1 or None, got 2.5"):
        mg.GridVectorEnv(exp06, num_envs=4, threads=2.5)


def test_bad_action_moves_no_row_with_threads(exp06):
    venv = mg.GridVectorEnv(exp06, num_envs=600, seed=0, threads=2)
    obs, _ = venv.reset()
    actions = np.zeros(600, dtype=np.int64)
    actions[599] = 9
    with pytest.raises(ValueError, match=r"action 9 of env 599 is outside 0..4"):
        venv.step(actions)
    assert (venv._core.info()["step"] == 0).all()  # checked before any row moved
