#!/usr/bin/env python3
"""Trajectory figures of arena runs (docs/arena.md): the arena (walls, obstacles, patches by
kind) with the robot's test trajectories, from run folders trained with the pose recorded:

    mindgraph run architectures/arena/m1_scenario_i.yaml --out OUT \\
        --set memories.pose=vector \\
        --set 'codelets.pose={type: sensing.arena_pose, inputs: {world: world}, outputs: {pose: pose}}' \\
        --record pose
    /usr/bin/python3 cli/report/arena_figures.py OUT [OUT ...] --out docs/arena/trajectories.png

Reads run.json (the world) and test_record.csv (pose_0, pose_1: x, y per test step); draws
the first three test episodes of each run, one panel per run.
"""
import argparse
import csv
import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.patches as mpatches  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

COLOURS = {"food": "tab:orange", "water": "tab:blue"}


def draw(ax, folder, episodes):
    info = json.loads((folder / "run.json").read_text())
    world = info["world"]["config"]
    w, h = world["size"]
    ax.add_patch(mpatches.Rectangle((0, 0), w, h, fill=False, lw=2))
    for o in world.get("obstacles", []):
        if o["shape"] == "circle":
            ax.add_patch(mpatches.Circle(o["center"], o["radius"], color="0.4"))
        else:
            (x0, y0), (x1, y1) = o["min"], o["max"]
            ax.add_patch(mpatches.Rectangle((x0, y0), x1 - x0, y1 - y0, color="0.4"))
    for r in world["resources"]:
        ax.add_patch(mpatches.Circle(r["at"], r["radius"], alpha=0.5,
                                     color=COLOURS.get(r["kind"], "tab:green")))
    paths = {}
    with open(folder / "test_record.csv", newline="") as f:
        for row in csv.DictReader(f):
            t = int(row["test"])
            if t < episodes:
                paths.setdefault(t, ([], []))
                paths[t][0].append(float(row["pose_0"]))
                paths[t][1].append(float(row["pose_1"]))
    for t, (xs, ys) in sorted(paths.items()):
        ax.plot(xs, ys, lw=0.8)
        ax.plot(xs[:1], ys[:1], "k^", ms=4)
    ax.set_xlim(0, w)
    ax.set_ylim(0, h)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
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
