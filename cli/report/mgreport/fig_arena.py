"""The arena's picture (docs/arena.md): walls, obstacles and resource patches by kind, with
the robot's trajectories over it: training (the sampled episodes of train_world.csv: the
first, the middle and the last) and test (the first test episodes of test_world.csv).

The geometry comes from run.json's world.picture (what the arena world shows the live page,
the same as `mindgraph run --live` draws) or, for a run folder written before it, from the
world's own keys (world.config). cli/report/arena_figures.py draws its panels with the same
functions.
"""
import os

import numpy as np

from .common import ReportError
from .csvread import read_csv

KIND_COLOURS = {"food": "tab:orange", "water": "tab:blue"}
OTHER_COLOURS = ["tab:green", "tab:purple", "tab:brown", "tab:pink", "tab:olive"]
TRAIN_FILE, TEST_FILE = "train_world.csv", "test_world.csv"
TEST_EPISODES = 3  # the test episodes drawn per run


def picture_of(raw_world, path="run.json"):
    """The arena's geometry: {width, height, obstacles, patches, kinds}, from world.picture
    or world.config; None when the world is not an arena."""
    pic = raw_world.get("picture") if isinstance(raw_world, dict) else None
    if isinstance(pic, dict) and pic.get("kind") == "arena":
        return pic
    cfg = raw_world.get("config") if isinstance(raw_world, dict) else None
    if not (isinstance(cfg, dict) and cfg.get("type") == "arena"):
        return None
    try:
        w, h = cfg.get("size", [1, 1])
        obstacles = []
        for o in cfg.get("obstacles", []):
            if o.get("shape") == "circle":
                obstacles.append({"shape": "circle", "center": o["center"], "radius": o["radius"]})
            else:
                obstacles.append({"shape": "rect", "min": o["min"], "max": o["max"]})
        patches = [{"name": r.get("name", f"patch{i}"), "kind": r["kind"], "at": r["at"],
                    "radius": r.get("radius", 0.05), "capacity": r.get("capacity")}
                   for i, r in enumerate(cfg.get("resources", []))]
    except (KeyError, TypeError, ValueError) as e:
        raise ReportError(f"{path}: world.config: not an arena's keys ({e!r})") from None
    kinds = []
    for p in patches:
        if p["kind"] not in kinds:
            kinds.append(p["kind"])
    return {"kind": "arena", "width": w, "height": h, "obstacles": obstacles,
            "patches": patches, "kinds": kinds}


def kind_colours(pic):
    out, k = {}, 0
    for kind in pic.get("kinds", []):
        if kind in KIND_COLOURS:
            out[kind] = KIND_COLOURS[kind]
        else:
            out[kind] = OTHER_COLOURS[k % len(OTHER_COLOURS)]
            k += 1
    return out


def draw_arena(ax, pic):
    """Walls, obstacles (grey) and patches (discs of their kind's colour) on `ax`."""
    import matplotlib.patches as mpatches
    w, h = pic["width"], pic["height"]
    colours = kind_colours(pic)
    for r in pic["patches"]:
        ax.add_patch(mpatches.Circle(r["at"], r["radius"], alpha=0.45, lw=0,
                                     color=colours.get(r["kind"], "tab:green")))
    for o in pic["obstacles"]:
        if o["shape"] == "circle":
            ax.add_patch(mpatches.Circle(o["center"], o["radius"], color="0.45"))
        else:
            (x0, y0), (x1, y1) = o["min"], o["max"]
            ax.add_patch(mpatches.Rectangle((x0, y0), x1 - x0, y1 - y0, color="0.45"))
    ax.add_patch(mpatches.Rectangle((0, 0), w, h, fill=False, lw=2))
    ax.set_xlim(-0.01 * w, 1.01 * w)
    ax.set_ylim(-0.01 * h, 1.01 * h)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    for side in ax.spines.values():
        side.set_visible(False)


def draw_paths(ax, paths, colours=None, labels=None):
    """Each path (xs, ys) a line, its start a triangle."""
    for k, (xs, ys) in enumerate(paths):
        c = colours[k] if colours else None
        line, = ax.plot(xs, ys, lw=0.8, color=c, label=labels[k] if labels else None)
        ax.plot(xs[:1], ys[:1], "^", ms=4, color=line.get_color(), mec="k", mew=0.4)


def world_columns(raw_world):
    """The columns of test_world.csv / train_world.csv after the first two (run.json's
    world.trace_fields), None when the run declares none."""
    fields = raw_world.get("trace_fields") if isinstance(raw_world, dict) else None
    if not isinstance(fields, list) or not fields:
        return None
    cols = []
    for f in fields:
        if not (isinstance(f, dict) and isinstance(f.get("name"), str)):
            raise ReportError("run.json: world.trace_fields: each should be {name, size, vector}")
        if f.get("vector"):
            cols += [f"{f['name']}_{i}" for i in range(int(f.get("size", 0)))]
        else:
            cols.append(f["name"])
    return cols


def load_trajectories(run_dir, raw_world, first):
    """{episode: (xs, ys)} of `first` ('episode': train_world.csv, 'test': test_world.csv),
    read and checked; None when the file is absent (a run written before the files, or one
    whose world has no x and y)."""
    cols = world_columns(raw_world)
    if cols is None or "x" not in cols or "y" not in cols:
        return None
    path = os.path.join(run_dir, TRAIN_FILE if first == "episode" else TEST_FILE)
    if not os.path.exists(path):
        return None
    arr = read_csv(path, [first, "step"] + cols)
    jx, jy = 2 + cols.index("x"), 2 + cols.index("y")
    out = {}
    if len(arr):
        ep = arr[:, 0]
        if not np.all(ep == np.floor(ep)) or np.any(ep < 0):
            i = int(np.flatnonzero((ep != np.floor(ep)) | (ep < 0))[0])
            raise ReportError(f"{path}: line {i + 2}: column 1 ({first}): expected a whole "
                              f"number >= 0, got '{ep[i]:g}'")
        for e in np.unique(ep).astype(np.int64):
            rows = arr[ep == e]
            rows = rows[np.argsort(rows[:, 1], kind="stable")]
            out[int(e)] = (rows[:, jx].copy(), rows[:, jy].copy())
    return out


def has_arena(g):
    return any(r.get("arena") is not None for r in g["runs"])


def fig_arena(g):
    """One column per seed (at most five): training trajectories above, test below."""
    import matplotlib.pyplot as plt
    from .common import exp_title, seeds_text
    from .style import wrap_title
    runs = [r for r in g["runs"] if r.get("arena") is not None][:5]
    n = len(runs)
    fig, axes = plt.subplots(2, n, figsize=(max(4.6, 2.9 * n + 0.6), 7.4), squeeze=False,
                             layout="constrained")
    train_colours = ["tab:red", "tab:purple", "tab:green"]
    for j, r in enumerate(runs):
        a = r["arena"]
        for i, (phase, paths) in enumerate((("training", a["train"]), ("test", a["test"]))):
            ax = axes[i, j]
            draw_arena(ax, a["picture"])
            seed = r["meta"]["seed"]
            if not paths:
                ax.set_title(f"seed {seed}, {phase}: no trajectories "
                             f"({TRAIN_FILE if phase == 'training' else TEST_FILE} absent)",
                             fontsize=7)
                continue
            eps = sorted(paths)
            if phase == "training":
                draw_paths(ax, [paths[e] for e in eps],
                           [train_colours[k % 3] for k in range(len(eps))],
                           [f"episode {e}" for e in eps])
                ax.set_title(f"seed {seed}, training episodes", fontsize=8)
            else:
                eps = eps[:TEST_EPISODES]
                draw_paths(ax, [paths[e] for e in eps], labels=[f"test {e}" for e in eps])
                ax.set_title(f"seed {seed}, test episodes {', '.join(map(str, eps))}",
                             fontsize=8)
            ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.01), ncol=3, fontsize=6,
                      frameon=False, handlelength=1.2)
    title = (f"{exp_title(g)}, {seeds_text(g)}: the arena with the robot's "
             "trajectories (triangles: starts; patches by kind: "
             + ", ".join(f"{k} {c.replace('tab:', '')}" for k, c in
                         kind_colours(runs[0]["arena"]["picture"]).items()) + ")")
    fig.suptitle(wrap_title(fig, title, fontsize=9), fontsize=9)
    return fig
