#!/usr/bin/python3
"""Write a synthetic run folder of the protocol `episodic` (docs/outputs.md, "Any world:
the episodic protocol's run folder"), in a 1-D corridor world simulated here.

The world: cells 0..length-1; actions 0 left, 1 right, 2 stay (the agent consumes what
its place gives). Each need decays by --decay per step and is refilled (capped at its
max) by staying in its place: need i is refilled in place i mod len(places); the places
lie spread along the corridor. The agent dies when a need falls to its min. The policy is
epsilon-greedy around a hand-written homeostatic rule (go to the place of the lowest need
below its homeostasis, stay there until sated), epsilon falling over training, so the
curves rise. Reward per step: 1 when every need is at or above its homeostasis, minus the
drive otherwise (drive: the mean over the needs of the normalised shortfall below
homeostasis). Everything is drawn from numpy's seeded generator: the same arguments give
the same bytes.

Usage:
  make_fake_episodic_run.py OUT_DIR EXPERIMENT SEED EPISODES TEST_EPISODES
      [--max-steps 200] [--test-max-steps 200] [--length 8] [--needs energy,...]
      [--places food,...] [--model M1] [--incomplete]
      [--train-record NAME_AGG,...] [--test-record NAME,...] [--record-stride K]

  --incomplete writes run.json with "completed": false and the first half of train.csv,
  no test files (an interrupted run).
  --train-record / --test-record write train_record.csv / test_record.csv (the grid
  runs' format) with these columns; a test column named as a need holds its level.

Used by tests/report/test_episodic.py.
"""
import argparse
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from make_fake_run import num, write_atomic, write_csv  # noqa: E402

NEED_MAX, NEED_MIN, HOMEOSTASIS, REFILL, GAMMA = 10.0, 0.0, 6.0, 3.0, 0.9


class Corridor:
    def __init__(self, length, needs, places, decay):
        self.length, self.needs, self.places, self.decay = length, needs, places, decay
        P = len(places)
        self.cells = ([0] if P == 1 else
                      [round(j * (length - 1) / (P - 1)) for j in range(P)])
        self.place_at = {c: j for j, c in enumerate(self.cells)}

    def place(self, pos):
        return self.place_at.get(pos, -1)

    def drive(self, levels):
        short = np.maximum(0.0, HOMEOSTASIS - levels) / HOMEOSTASIS
        return float(short.mean()) if len(levels) else 0.0

    def policy(self, pos, levels, eps, rng):
        if rng.random() < eps:
            return int(rng.integers(0, 3))
        low = [i for i in range(len(levels)) if levels[i] < HOMEOSTASIS]
        here = self.place(pos)
        # Stay while a need refilled here is not yet sated.
        urgent = [i for i in low if levels[i] < HOMEOSTASIS / 2
                  and i % len(self.places) != here]
        if here >= 0 and not urgent and any(i % len(self.places) == here
                                            and levels[i] < NEED_MAX - 1
                                            for i in range(len(levels))):
            return 2
        if not low or not self.places:
            return 2 if rng.random() < 0.5 else int(rng.integers(0, 2))
        i = min(low, key=lambda k: levels[k])
        target = self.cells[i % len(self.places)]
        return 2 if target == pos else (1 if target > pos else 0)

    def step(self, pos, levels, action):
        if action == 0:
            pos = max(0, pos - 1)
        elif action == 1:
            pos = min(self.length - 1, pos + 1)
        levels = levels - self.decay
        here = self.place(pos)
        if action == 2 and here >= 0:
            for i in range(len(levels)):
                if i % len(self.places) == here:
                    levels[i] = min(NEED_MAX, levels[i] + REFILL)
        levels = np.maximum(levels, NEED_MIN)
        d = self.drive(levels)
        reward = 1.0 if d == 0.0 else -d
        died = bool(len(levels) and (levels <= NEED_MIN).any())
        return pos, levels, reward, died, here


def episode(world, rng, start, max_steps, eps, trace=None, test=0):
    """One episode: (steps, reward, discounted, died, truncated, mean levels, final
    levels, steps in each place, mean drive)."""
    k = len(world.needs)
    pos, levels = start, np.full(k, NEED_MAX * 0.8)
    total = disc = drive = 0.0
    sums = np.zeros(k)
    inside = np.zeros(len(world.places), dtype=np.int64)
    died, n = False, 0
    while n < max_steps:
        a = world.policy(pos, levels, eps, rng)
        pos, levels, reward, died, here = world.step(pos, levels, a)
        total += reward
        disc += reward * GAMMA ** n
        drive += world.drive(levels)
        sums += levels
        if here >= 0:
            inside[here] += 1
        if trace is not None:
            trace.append([test, n, a, reward, *levels, here])
        n += 1
        if died:
            break
    mean = sums / n if n else np.full(k, np.nan)
    return (n, total, disc, int(died), int(not died and n == max_steps), mean, levels,
            inside, drive / n if n else float("nan"))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out_dir")
    ap.add_argument("experiment")
    ap.add_argument("seed", type=int)
    ap.add_argument("episodes", type=int)
    ap.add_argument("test_episodes", type=int)
    ap.add_argument("--max-steps", type=int, default=200)
    ap.add_argument("--test-max-steps", type=int, default=200)
    ap.add_argument("--length", type=int, default=8)
    ap.add_argument("--needs", default="energy")
    ap.add_argument("--places", default="food")
    ap.add_argument("--decay", type=float, default=0.5)
    ap.add_argument("--model", default="M1")
    ap.add_argument("--incomplete", action="store_true")
    ap.add_argument("--train-record", default="")
    ap.add_argument("--test-record", default="")
    ap.add_argument("--record-stride", type=int, default=1)
    a = ap.parse_args(argv)
    needs = [n for n in a.needs.split(",") if n]
    places = [p for p in a.places.split(",") if p]
    rng = np.random.default_rng(a.seed)
    world = Corridor(a.length, needs, places, a.decay)
    os.makedirs(a.out_dir, exist_ok=True)

    n_train = a.episodes // 2 if a.incomplete else a.episodes
    train = []
    for ep in range(n_train):
        eps = max(0.05, 1.0 - ep / max(1.0, 0.6 * a.episodes))
        steps, rew, disc, died, trunc, mean, final, inside, _ = episode(
            world, rng, int(rng.integers(0, a.length)), a.max_steps, eps)
        train.append([ep, steps, rew, disc, eps, died, trunc, *mean, *final, *inside])
    header = (["episode", "steps", "reward", "discounted_reward", "epsilon", "died",
               "truncated"] + [f"mean_{n}" for n in needs] + [f"final_{n}" for n in needs]
              + [f"in_{p}" for p in places])
    write_csv(os.path.join(a.out_dir, "train.csv"), header, train)

    tests, trace = [], []
    if not a.incomplete:
        for t in range(a.test_episodes):
            start = t % a.length
            steps, rew, _, died, trunc, mean, final, inside, drive = episode(
                world, rng, start, a.test_max_steps, 0.05, trace, t)
            tests.append([t, start, steps, rew, died, trunc, drive, *mean, *final, *inside])
        header = (["test", "start", "steps", "reward", "died", "truncated", "mean_drive"]
                  + [f"mean_{n}" for n in needs] + [f"final_{n}" for n in needs]
                  + [f"in_{p}" for p in places])
        write_csv(os.path.join(a.out_dir, "test.csv"), header, tests)
        write_csv(os.path.join(a.out_dir, "test_trace.csv"),
                  ["test", "step", "action", "reward"] + needs + ["place"], trace)

    if a.train_record:
        cols = a.train_record.split(",")
        rows = []
        for row in train[::a.record_stride]:
            e = row[0]
            rows.append([e] + [float(np.sin(6.0 * e / max(1, n_train) + k) + k)
                               for k in range(len(cols))])
        write_csv(os.path.join(a.out_dir, "train_record.csv"), ["episode"] + cols, rows)
    if a.test_record and trace:
        cols = a.test_record.split(",")
        rows = [[r[0], r[1]] + [r[4 + needs.index(c)] if c in needs
                                else float(np.cos(r[1] / 20.0 + k)) for k, c in enumerate(cols)]
                for r in trace]
        write_csv(os.path.join(a.out_dir, "test_record.csv"), ["test", "step"] + cols, rows)

    train_steps = int(sum(r[1] for r in train))
    meta = {
        "mindgraph_version": "0.0.0-fake", "command": "run", "completed": not a.incomplete,
        "architecture_file": "fake_episodic.yaml", "experiment": a.experiment,
        "model": a.model, "seed": a.seed,
        "protocol": {"name": "episodic", "episodes": a.episodes, "max_steps": a.max_steps,
                     "test_episodes": a.test_episodes, "test_max_steps": a.test_max_steps},
        "world": {"actions": 3, "observation_size": 1 + len(needs),
                  "needs": [{"name": n, "max": NEED_MAX, "min": NEED_MIN,
                             "homeostasis": HOMEOSTASIS} for n in needs],
                  "places": places, "test_starts": a.length,
                  "config": {"type": "corridor", "length": a.length, "decay": a.decay}},
        "architecture": {"memories": [], "codelets": []},
        "config_hash": f"{a.seed:016x}", "config": {},
    }
    if not a.incomplete:
        meta.update(wall_time_s=1.5, train_wall_time_s=1.0, train_steps=train_steps,
                    steps_per_second=float(train_steps))
    write_atomic(os.path.join(a.out_dir, "run.json"), json.dumps(meta, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
