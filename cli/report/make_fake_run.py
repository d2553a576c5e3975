#!/usr/bin/python3
"""Write a synthetic run folder that follows docs/outputs.md exactly.

The numbers are plausible, not learned: a learning curve that rises with the episode
index, visits concentrated on a preferred station, and a test phase simulated with a
simple hand-written policy in the real world dynamics (energy decay, recharge, drive,
R1/R2), so that test.csv and test_trace.csv agree with each other. Everything is drawn
from numpy's seeded generator: the same arguments give the same bytes (apart from
nothing: no clock is read).

Usage:
  make_fake_run.py OUT_DIR EXPERIMENT MODEL METABOLISM WORLD SEED EPISODES TEST_EPISODES
                   [--max-steps 5000] [--test-max-steps 8000] [--incomplete]
                   [--prefer STATION] [--test-policy mixed|stay|home|nearest]
                   [--reward-trend up|down]
                   [--train-record NAME_AGG,...] [--test-record NAME,...] [--record-stride K]

  METABOLISM: slow | regular | fast (or any name: decay 1)   WORLD: same | different | ...
  --incomplete writes run.json with "completed": false and the training files of the
  first half of the episodes, but no test files and no weights (an interrupted run).

Controls for tests whose answers must be known in advance:
  --prefer        the station training concentrates on and the test policy goes to
                  (default: drawn from the model, the world and the seed)
  --test-policy   mixed (default): a homeostatic policy with random slips, mostly to the
                  preferred station; stay: walk to the preferred station and stop there;
                  home: go to the preferred station when the drive is below 0.5, step out
                  when sated; nearest: walk to the station nearest the start and stop.
                  stay, home and nearest draw no random number: the same arguments give
                  the same test files whatever the experiment or seed.
  --reward-trend  up (default): reward per episode rises with training; down: it rises,
                  then falls over the second half.
  --train-record  write train_record.csv with these columns (after `episode`), one row
                  every --record-stride episodes
  --test-record   write test_record.csv with these columns (after `test,step`); a column
                  named drive or energy holds the trace's value, others a smooth series

Used by tests/report/test_report.py; also handy to try the report without a build.
"""
import argparse
import json
import os
import sys

import numpy as np

METABOLISM = {"slow": 0.1, "regular": 1.0, "fast": 3.0}
HOMEOSTASIS = 30.0
ENERGY_MAX = 50.0
GAMMA = 0.9
# Stations of the paper's world: lowest corner (x0, y0), 2 x 2 cells.
STATIONS = [("A", 4, 2), ("B", 13, 4), ("C", 2, 16), ("D", 15, 14)]
RECHARGE = {"same": [3, 3, 3, 3], "different": [1, 4, 3, 2]}
PLEASURE = [3, 2, 4, 1]
TEST_STARTS = [
    (0, 0), (4, 0), (6, 0), (19, 0), (8, 1), (12, 1), (15, 1), (3, 2), (10, 2), (1, 3),
    (6, 3), (12, 3), (16, 3), (18, 4), (2, 5), (5, 5), (7, 5), (4, 6), (10, 6), (13, 6),
    (0, 7), (15, 7), (19, 7), (7, 8), (14, 8), (5, 9), (12, 9), (16, 9), (2, 10), (10, 10),
    (19, 11), (1, 12), (13, 12), (5, 13), (8, 13), (16, 13), (0, 14), (3, 14), (10, 15),
    (1, 16), (4, 16), (17, 16), (9, 17), (13, 17), (7, 18), (0, 19), (3, 19), (11, 19),
    (16, 19), (19, 19)]
W = H = 20


def num(v):
    """Shortest round-trip text of a number; integers as integers."""
    if isinstance(v, (int, np.integer)):
        return str(int(v))
    v = float(v)
    if v.is_integer() and abs(v) < 1e15:
        return str(int(v))
    return repr(v)


def write_atomic(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8", newline="\n") as f:
        f.write(text)
    os.replace(tmp, path)


def write_csv(path, header, rows):
    lines = [",".join(header)]
    lines.extend(",".join(num(v) for v in r) for r in rows)
    write_atomic(path, "\n".join(lines) + "\n")


def station_of(x, y):
    for j, (_, x0, y0) in enumerate(STATIONS):
        if x0 <= x <= x0 + 1 and y0 <= y <= y0 + 1:
            return j
    return -1


def r1(d1):
    if 0.0 <= d1 < 1.0:
        return 1.0
    if d1 < 0.0:
        return d1
    return -0.5 * d1


def preferred_station(model, world, rng):
    recharge = RECHARGE.get(world, RECHARGE["same"])
    if model.upper().startswith("M2"):
        score = [PLEASURE[j] + 0.5 * recharge[j] for j in range(4)]
    else:
        score = [float(r) for r in recharge]
    score = np.asarray(score) + rng.uniform(0, 1.5, 4)  # seeds disagree sometimes
    return int(np.argmax(score))


def fake_training(rng, episodes, max_steps, decay, model, pref, quality, trend="up"):
    e = np.arange(episodes)
    progress = 1.0 - np.exp(-e / max(1.0, episodes / 5.0))
    if trend == "down":  # learns, then unlearns over the second half
        progress = progress * np.where(e < episodes / 2, 1.0,
                                       1.0 - 1.6 * (e - episodes / 2) / episodes)
    e0 = rng.integers(0, 51, episodes).astype(float)
    naive = np.maximum(1.0, np.ceil(e0 / decay * rng.uniform(0.9, 2.5, episodes)))
    survives = rng.random(episodes) < progress * quality
    late = np.where(survives, max_steps, rng.uniform(0.2, 1.0, episodes) * max_steps)
    steps = np.where(rng.random(episodes) < progress, late, naive)
    steps = np.clip(np.round(steps), 1, max_steps).astype(np.int64)
    died = (steps < max_steps).astype(np.int64)
    per_step_want = (-12.0 * (1 - progress) + 0.8 * progress
                     + rng.normal(0, 1.5, episodes) * (1.2 - progress))
    want = per_step_want * steps
    if model.upper().startswith("M2"):
        like = steps * progress * PLEASURE[pref] * rng.uniform(0.5, 0.8, episodes)
    else:
        like = np.zeros(episodes)
    reward = want + like
    discounted = (reward / np.maximum(steps, 1)) * (1 - GAMMA ** steps) / (1 - GAMMA)
    epsilon = np.maximum(0.01, 1.0 - e / episodes)

    # Station shares per episode: near the 16/400 of a random walk early, concentrated
    # on the preferred station once learned.
    share_random = np.full(4, 4.0 / (W * H))
    share_learned = np.full(4, 0.04)
    share_learned[pref] = 0.55
    shares = ((1 - progress)[:, None] * share_random[None, :]
              + progress[:, None] * share_learned[None, :])
    left = steps.copy()
    remaining_p = np.ones(episodes)
    station_cols = np.zeros((episodes, 4), dtype=np.int64)
    for j in range(4):
        p = np.clip(shares[:, j] / remaining_p, 0.0, 1.0)
        station_cols[:, j] = rng.binomial(left, p)
        left -= station_cols[:, j]
        remaining_p -= shares[:, j]
    outside_total = int(left.sum())

    # Cell visits: station totals spread over their four cells, the rest over the other
    # cells, denser around the preferred station.
    grid = np.zeros((W, H), dtype=np.int64)  # [x, y]
    in_station = np.zeros((W, H), dtype=bool)
    for j, (_, x0, y0) in enumerate(STATIONS):
        in_station[x0:x0 + 2, y0:y0 + 2] = True
        grid[x0:x0 + 2, y0:y0 + 2] = rng.multinomial(
            int(station_cols[:, j].sum()), [0.25] * 4).reshape(2, 2)
    xs, ys = np.meshgrid(np.arange(W), np.arange(H), indexing="ij")
    _, px, py = STATIONS[pref]
    dens = np.exp(-((xs - px - 0.5) ** 2 + (ys - py - 0.5) ** 2) / (2 * 4.0 ** 2)) + 0.15
    dens[in_station] = 0.0
    dens /= dens.sum()
    grid[~in_station] += rng.multinomial(outside_total, dens[~in_station])
    return dict(steps=steps, reward=reward, discounted=discounted, want=want, like=like,
                epsilon=epsilon, died=died, station_cols=station_cols, grid=grid)


def nearest_station(x, y):
    """The station whose centre is nearest (Euclidean); ties: the first."""
    d = [((x0 + 0.5 - x) ** 2 + (y0 + 0.5 - y) ** 2) for _, x0, y0 in STATIONS]
    return int(np.argmin(d))


def toward(x, y, target):
    """The first move (Right, Left, Up, Down) that brings (x, y) closer to the station."""
    _, tx0, ty0 = STATIONS[target]
    if x < tx0:
        return 4
    if x > tx0 + 1:
        return 3
    if y < ty0:
        return 1
    if y > ty0 + 1:
        return 2
    return 0


def fake_test(rng, test_episodes, test_max_steps, decay, recharge, model, pref,
              policy="mixed"):
    """Simulate the test phase with a simple policy in the real dynamics."""
    m2 = model.upper().startswith("M2")
    moves = [(0, 0), (0, 1), (0, -1), (-1, 0), (1, 0)]
    tests, trace = [], []
    for t in range(test_episodes):
        sx, sy = TEST_STARTS[t % len(TEST_STARTS)]
        x, y, energy = sx, sy, HOMEOSTASIS
        if policy == "mixed":
            target = pref if rng.random() < 0.8 else int(rng.integers(0, 4))
            threshold = rng.uniform(0.2, 0.9)
        else:
            target = nearest_station(sx, sy) if policy == "nearest" else pref
            threshold = 0.5
        _, tx0, ty0 = STATIONS[target]
        visits = [0, 0, 0, 0]
        drive_sum, n = 0.0, 0
        for step in range(1, test_max_steps + 1):
            here = station_of(x, y)
            d1 = energy - HOMEOSTASIS
            if policy in ("stay", "nearest"):
                a = toward(x, y, target)
            elif policy == "home":
                if d1 < threshold:
                    a = toward(x, y, target)
                elif here >= 0:  # sated: step out of the station, to the right or left
                    _, hx0, _ = STATIONS[here]
                    a = 4 if x > hx0 else 3
                else:
                    a = 0
            elif rng.random() < 0.03:
                a = int(rng.integers(0, 5))
            elif d1 < threshold:
                if here == target:
                    a = 0
                else:
                    opts = []
                    if x < tx0:
                        opts.append(4)
                    if x > tx0 + 1:
                        opts.append(3)
                    if y < ty0:
                        opts.append(1)
                    if y > ty0 + 1:
                        opts.append(2)
                    a = int(opts[int(rng.integers(0, len(opts)))]) if opts else 0
            elif here >= 0:  # sated: step out of the station, away from its centre
                _, hx0, hy0 = STATIONS[here]
                a = int(rng.choice([4 if x > hx0 else 3, 1 if y > hy0 else 2]))
            else:
                a = 0 if rng.random() < 0.8 else int(rng.integers(1, 5))
            dx, dy = moves[a]
            x = min(W - 1, max(0, x + dx))
            y = min(H - 1, max(0, y + dy))
            here = station_of(x, y)
            energy -= decay
            if here >= 0:
                energy = min(ENERGY_MAX, energy + recharge[here])
                visits[here] += 1
            d1 = energy - HOMEOSTASIS
            reward = r1(d1) + (PLEASURE[here] if (m2 and here >= 0) else 0.0)
            drive_sum += d1
            n += 1
            trace.append((t, step, x, y, a, energy, d1, reward))
            if energy <= 0:
                break
        tests.append((t, sx, sy, n, drive_sum / n, energy, *visits))
    return tests, trace


def write_train_record(out_dir, cols, tr, stride):
    """train_record.csv: `episode`, then the columns, one row every `stride` episodes.
    Each column is a smooth function of the episode plus a little noise, offset by its
    position, so that every column is distinguishable in a figure."""
    episodes = np.arange(0, len(tr["steps"]), stride)
    rows = []
    for e in episodes:
        phase = e / max(1.0, len(tr["steps"]))
        rows.append([int(e)] + [float(np.sin(6.0 * phase + k) + k + 0.05 * ((e * 7 + k) % 11))
                                for k in range(len(cols))])
    write_csv(os.path.join(out_dir, "train_record.csv"), ["episode"] + cols, rows)


def write_test_record(out_dir, cols, trace):
    """test_record.csv: `test,step`, then the columns, one row per test step. A column
    named drive or energy is that value of test_trace.csv; the others are smooth series."""
    src = {"energy": 5, "drive": 6}
    rows = []
    for row in trace:
        test, step = row[0], row[1]
        rows.append([test, step] + [row[src[c]] if c in src else
                                    float(np.cos(step / 50.0 + k) + test * 0.01)
                                    for k, c in enumerate(cols)])
    write_csv(os.path.join(out_dir, "test_record.csv"), ["test", "step"] + cols, rows)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out_dir")
    ap.add_argument("experiment")
    ap.add_argument("model")
    ap.add_argument("metabolism")
    ap.add_argument("world")
    ap.add_argument("seed", type=int)
    ap.add_argument("episodes", type=int)
    ap.add_argument("test_episodes", type=int)
    ap.add_argument("--max-steps", type=int, default=5000)
    ap.add_argument("--test-max-steps", type=int, default=8000)
    ap.add_argument("--incomplete", action="store_true")
    ap.add_argument("--prefer", choices=[s[0] for s in STATIONS])
    ap.add_argument("--test-policy", choices=("mixed", "stay", "home", "nearest"),
                    default="mixed")
    ap.add_argument("--reward-trend", choices=("up", "down"), default="up")
    ap.add_argument("--train-record", default="")
    ap.add_argument("--test-record", default="")
    ap.add_argument("--record-stride", type=int, default=1)
    ap.add_argument("--arch-set", action="append", default=[], metavar="KEY=VALUE",
                    help="a value in run.json's architecture (dotted key), as a sweep's grid "
                         "variant would differ")
    a = ap.parse_args(argv)
    if a.episodes < 1 or a.test_episodes < 1 or a.max_steps < 1 or a.test_max_steps < 1:
        ap.error("episodes, test episodes and step limits must be >= 1")

    rng = np.random.default_rng(a.seed)
    decay = METABOLISM.get(a.metabolism, 1.0)
    recharge = RECHARGE.get(a.world, RECHARGE["same"])
    os.makedirs(a.out_dir, exist_ok=True)
    pref = preferred_station(a.model, a.world, rng)
    if a.prefer:
        pref = [s[0] for s in STATIONS].index(a.prefer)
    quality = {"slow": 0.95, "regular": 0.8, "fast": 0.45}.get(a.metabolism, 0.7)

    episodes_written = a.episodes if not a.incomplete else max(1, a.episodes // 2)
    tr = fake_training(rng, episodes_written, a.max_steps, decay, a.model, pref, quality,
                       a.reward_trend)
    names = [s[0] for s in STATIONS]
    write_csv(os.path.join(a.out_dir, "train.csv"),
              ["episode", "steps", "reward", "discounted_reward", "reward_want",
               "reward_like", "epsilon", "died"],
              zip(range(episodes_written), tr["steps"].tolist(), tr["reward"].tolist(),
                  tr["discounted"].tolist(), tr["want"].tolist(), tr["like"].tolist(),
                  tr["epsilon"].tolist(), tr["died"].tolist()))
    write_csv(os.path.join(a.out_dir, "train_visits.csv"), ["x", "y", "visits"],
              ((x, y, int(tr["grid"][x, y])) for x in range(W) for y in range(H)))
    write_csv(os.path.join(a.out_dir, "train_station_visits.csv"), ["episode"] + names,
              ((e, *row) for e, row in enumerate(tr["station_cols"].tolist())))

    if not a.incomplete:
        tests, trace = fake_test(rng, a.test_episodes, a.test_max_steps, decay, recharge,
                                 a.model, pref, a.test_policy)
        write_csv(os.path.join(a.out_dir, "test.csv"),
                  ["test", "start_x", "start_y", "steps", "mean_drive", "final_energy"]
                  + ["visits_" + n for n in names], tests)
        write_csv(os.path.join(a.out_dir, "test_trace.csv"),
                  ["test", "step", "x", "y", "action", "energy", "drive", "reward"], trace)
        if a.test_record:
            write_test_record(a.out_dir, a.test_record.split(","), trace)
        nfeat = 46 if a.model.upper().startswith("M1") else 50
        for which in ("last", "best"):
            w = rng.uniform(0.0, 0.01, (5, nfeat))
            write_atomic(os.path.join(a.out_dir, f"weights_{which}.csv"),
                         "\n".join(",".join(repr(float(v)) for v in row) for row in w) + "\n")

    if a.train_record:
        write_train_record(a.out_dir, a.train_record.split(","), tr, max(1, a.record_stride))
    train_steps = int(tr["steps"].sum())
    sps = float(rng.uniform(6e6, 9e6))
    train_wall = train_steps / sps
    run = {
        "mindgraph_version": "0.1.0",
        "command": "run",
        "completed": not a.incomplete,
        "architecture_file": f"architectures/experiments/{a.experiment.lower()}.yaml",
        "experiment": a.experiment,
        "model": a.model,
        "seed": a.seed,
        "protocol": {"episodes": a.episodes, "max_steps": a.max_steps,
                     "test_episodes": a.test_episodes, "test_max_steps": a.test_max_steps},
        "world": {
            "width": W, "height": H,
            "metabolism": decay, "metabolism_name": a.metabolism,
            "world_name": a.world,
            "homeostasis": HOMEOSTASIS, "energy_max": ENERGY_MAX,
            "stations": [{"name": n, "x0": x0, "y0": y0, "width": 2, "height": 2,
                          "recharge": recharge[j], "pleasure": PLEASURE[j]}
                         for j, (n, x0, y0) in enumerate(STATIONS)],
        },
        "architecture": {"name": a.experiment, "model": a.model,
                         "note": "synthetic run written by make_fake_run.py"},
        "wall_time_s": train_wall + float(rng.uniform(0.05, 0.5)),
        "train_wall_time_s": train_wall,
        "train_steps": train_steps,
        "steps_per_second": train_steps / train_wall,
    }
    for item in a.arch_set:
        key, _, value = item.partition("=")
        node = run["architecture"]
        *path, last = key.split(".")
        for part in path:
            node = node.setdefault(part, {})
        node[last] = value
    write_atomic(os.path.join(a.out_dir, "run.json"), json.dumps(run, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
