#!/usr/bin/env python3
"""Speed of the Python front end (docs/python.md quotes these figures; not a timed test).

  PYTHONPATH=build/python /usr/bin/python3 python/bench/bench_vector_env.py [--envs 1024]

Prints the load average, then: GridVectorEnv environment steps per second with random
actions (drawn by numpy each call, and pre-drawn: the C++ loop alone), on one thread and on
the default thread pool (--threads N for another count), in float32 and float64; GridEnv
steps per second, and the cost per call of a Python codelet (a mind with and without one,
stepped the same number of cycles).
"""
import argparse
import os
import pathlib
import sys
import tempfile
import textwrap
import time

import numpy as np

import mindgraph as mg

REPO = pathlib.Path(__file__).resolve().parents[2]


def best_of(fn, repeats):
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def bench_vector(arch, n, calls, repeats, threads=None, dtype=np.float32):
    venv = mg.GridVectorEnv(arch, num_envs=n, seed=0, threads=threads, dtype=dtype)
    venv.reset()
    rng = np.random.default_rng(0)
    actions = int(venv.single_action_space.n)  # 5 on the grid, 4 in the arena
    pre = rng.integers(0, actions, (calls, n))

    def drawn():
        for _ in range(calls):
            venv.step(rng.integers(0, actions, n))

    def predrawn():
        for t in range(calls):
            venv.step(pre[t])

    return (n * calls / best_of(drawn, repeats), n * calls / best_of(predrawn, repeats),
            venv.threads)


def bench_single(arch, steps):
    env = mg.GridEnv(arch, seed=0)
    env.reset()
    acts = np.random.default_rng(0).integers(0, int(env.action_space.n), steps).tolist()
    t0 = time.perf_counter()
    for a in acts:
        _, _, term, trunc, _ = env.step(a)
        if term or trunc:
            env.reset()
    return steps / (time.perf_counter() - t0)


class Copy(mg.Codelet):
    manifest = mg.Manifest("bench.copy", "copies a double", inputs={"x": "double"},
                           outputs={"y": "double"})

    def proc(self):
        self.write("y", self.read("x"))


def bench_codelet(cycles, repeats):
    mg.register_codelet(Copy)
    base = REPO / "architectures" / "experiments" / "exp06.yaml"
    with tempfile.TemporaryDirectory() as d:
        f = pathlib.Path(d) / "with_py.yaml"
        f.write_text(textwrap.dedent(f"""\
            extends: {base}
            name: PYBENCH
            memories: {{copied: double}}
            codelets:
              copy: {{type: bench.copy, group: drive, inputs: {{x: drive}}, outputs: {{y: copied}}}}
            """))
        with_py = mg.load(str(f)).build(seed=1)
        without = mg.load(str(base)).build(seed=1)
        t_with = best_of(lambda: with_py.step(cycles), repeats)
        t_without = best_of(lambda: without.step(cycles), repeats)
    return (t_with - t_without) / cycles, t_without / cycles


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--envs", type=int, default=1024)
    p.add_argument("--calls", type=int, default=2000)
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--threads", type=int, default=None,
                   help="the pool's threads (default: GridVectorEnv's default)")
    p.add_argument("--architecture", default=str(REPO / "architectures/experiments/exp06.yaml"))
    a = p.parse_args()
    arch = mg.load(a.architecture)
    print("load average: {:.2f} {:.2f} {:.2f}".format(*os.getloadavg()))
    for dtype in (np.float32, np.float64):
        for threads in (1, a.threads):
            drawn, predrawn, used = bench_vector(arch, a.envs, a.calls, a.repeats, threads, dtype)
            print(f"GridVectorEnv N={a.envs} ({arch.name}, {np.dtype(dtype).name}, {used} "
                  f"thread(s)): {drawn / 1e6:.2f} M env steps/s with numpy-drawn random "
                  f"actions, {predrawn / 1e6:.2f} M with pre-drawn actions")
    print(f"GridEnv (one env, Python loop): {bench_single(arch, 100000) / 1e3:.0f} k steps/s")
    per_call, per_cycle = bench_codelet(100000, a.repeats)
    print(f"Python codelet: {per_call * 1e9:.0f} ns per call (a mind's cycle without it: "
          f"{per_cycle * 1e9:.0f} ns)")
    print("load average: {:.2f} {:.2f} {:.2f}".format(*os.getloadavg()))


if __name__ == "__main__":
    main()
