#!/usr/bin/env python3
"""Trains architectures/generic/m1_vector.yaml (M1 over a vector observation) on a pure-
Python corridor (corridor_env.py) through mg.GymWorld, with the CLI's run machinery: the
run folder (train.csv, test.csv, test_trace.csv, run.json), checkpoints and --resume.

    PYTHONPATH=build/python python3 examples/python_world/train_corridor.py [--episodes 300]
"""
import argparse
import csv
import pathlib
import sys

import mindgraph as mg

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from corridor_env import CorridorEnv  # noqa: E402

REPO = HERE.parents[1]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--episodes", type=int, default=300)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--out", default="results/python_corridor")
    a = ap.parse_args()

    env = CorridorEnv(length=10)
    world = mg.GymWorld(env, needs=CorridorEnv.NEEDS, places=CorridorEnv.PLACES,
                        test_seeds=list(range(10)))
    arch = mg.load(REPO / "architectures" / "generic" / "m1_vector.yaml")
    exp = mg.Experiment(arch, seed=a.seed, world=world)
    summary = exp.run(episodes=a.episodes, max_steps=200, test_episodes=10, test_max_steps=200,
                      out=a.out, force=True)
    print(summary["summary"])
    with open(pathlib.Path(a.out) / "test.csv") as f:
        rows = list(csv.DictReader(f))
    print(f"{len(rows)} test episodes (test seeds 0 .. 9):")
    for r in rows:
        print("  " + ", ".join(f"{k}={v}" for k, v in r.items()))


if __name__ == "__main__":
    main()
