#!/usr/bin/env python3
"""Trajectory figures of arena runs (docs/arena.md): the arena (walls, obstacles, patches by
kind) with the robot's test trajectories, one panel per run, from each run's test_world.csv
(or, for a run folder written before it, the pose recorded as below). `mindgraph report`
draws the same picture per experiment (mgreport/fig_arena.py, whose functions this uses).
For an older run, the pose recorded:

    mindgraph run architectures/arena/m1_scenario_i.yaml --out OUT \\
        --set memories.pose=vector \\
        --set 'codelets.pose={type: sensing.arena_pose, inputs: {world: world}, outputs: {pose: pose}}' \\
        --record pose
    /usr/bin/python3 cli/report/arena_figures.py OUT [OUT ...] --out docs/arena/trajectories.png

Reads run.json (the world), test_world.csv (x, y per test step) or test_record.csv (pose_0,
pose_1); draws the first three test episodes of each run.
"""
import argparse
import csv
import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from mgreport import fig_arena  # noqa: E402  (the report's arena picture: one drawing)


def draw(ax, folder, episodes):
    info = json.loads((folder / "run.json").read_text())
    pic = fig_arena.picture_of(info["world"], str(folder / "run.json"))
    fig_arena.draw_arena(ax, pic)
    # test_world.csv (written by every arena run) or, for an older run, the recorded pose.
    paths = fig_arena.load_trajectories(str(folder), info["world"], "test")
    if paths is None:
        paths = {}
        with open(folder / "test_record.csv", newline="") as f:
            for row in csv.DictReader(f):
                t = int(row["test"])
                paths.setdefault(t, ([], []))
                paths[t][0].append(float(row["pose_0"]))
                paths[t][1].append(float(row["pose_1"]))
    fig_arena.draw_paths(ax, [paths[t] for t in sorted(paths)[:episodes]])
    ax.set_title(f'{info["experiment"]} seed {info["seed"]}', fontsize=8)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("runs", nargs="+", type=Path)
    p.add_argument("--out", type=Path, required=True)
    p.add_argument("--episodes", type=int, default=3)
    a = p.parse_args()
    fig, axes = plt.subplots(1, len(a.runs), figsize=(3 * len(a.runs), 3.2), squeeze=False)
    for ax, run in zip(axes[0], a.runs):
        draw(ax, run, a.episodes)
    fig.tight_layout()
    a.out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(a.out, dpi=110)


if __name__ == "__main__":
    main()
