"""What a run shows, as a few numbers: the measurable forms the findings are checked on
(docs/figures.md, "The paper's findings, checked") and the tables' numbers.

Everything here is computed from one run's arrays and is small (no per-step arrays), so
that the worker processes can send it back cheaply.

Conventions:
  share of a station   steps that ended inside it / all steps of the phase
  near a station       inside it or within `near_cells` cells of it (Chebyshev distance:
                       the 2 x 2 block grown by near_cells on every side)
  nearest station      to a test's start cell, by Euclidean distance to the station's
                       centre; ties go to the first station in the world's order
  drive range [lo, hi) share of test steps whose drive D1 (after the step) is in it; an
                       upper end "max" means the largest drive, energy_max - homeostasis,
                       included
  deciles              means over ten consecutive equal parts of the training episodes
  smoothed reward      means (and stds) of the per-episode reward over consecutive windows
                       of smoothing_window episodes (the paper's 100), fewer when the run
                       has fewer than 50 such windows (a shortened protocol): then
                       max(1, episodes // 50)
  drive distance       per test, the distance of its mean drive from the homeostatic band
                       [0, 1) (0 inside it); a run's is the mean over its tests
"""
import numpy as np


def station_masks(meta, near_cells):
    """(inside, near): boolean arrays [station, y, x]."""
    W, H = meta["width"], meta["height"]
    ys, xs = np.mgrid[0:H, 0:W]
    inside, near = [], []
    for s in meta["stations"]:
        x0, y0, x1, y1 = s["x0"], s["y0"], s["x0"] + s["width"] - 1, s["y0"] + s["height"] - 1
        inside.append((xs >= x0) & (xs <= x1) & (ys >= y0) & (ys <= y1))
        near.append((xs >= x0 - near_cells) & (xs <= x1 + near_cells)
                    & (ys >= y0 - near_cells) & (ys <= y1 + near_cells))
    return np.array(inside, dtype=bool), np.array(near, dtype=bool)


def station_centres(meta):
    return np.array([(s["x0"] + (s["width"] - 1) / 2.0, s["y0"] + (s["height"] - 1) / 2.0)
                     for s in meta["stations"]])


def nearest_station(meta, x, y):
    """Index of the station nearest each (x, y) (arrays)."""
    c = station_centres(meta)
    if not len(c):
        return np.full(np.shape(x), -1)
    d = np.hypot(np.asarray(x, float)[..., None] - c[:, 0], np.asarray(y, float)[..., None] - c[:, 1])
    return np.argmin(d, axis=-1)  # argmin takes the first of equal distances


def grid_shares(grid, masks):
    """Share of the grid's total in each mask (None when the grid is empty)."""
    total = float(grid.sum())
    if total <= 0:
        return None, None
    per = np.array([float(grid[m].sum()) for m in masks]) / total
    return per, float(grid[np.any(masks, axis=0)].sum()) / total


def range_key(lo, hi):
    return f"{lo}:{hi}"


def drive_shares(drive, ranges, drive_max):
    """{range_key: share of the drive values in [lo, hi)} (hi 'max': drive_max included)."""
    out = {}
    n = len(drive)
    for lo, hi in ranges:
        if hi == "max":
            inside = (drive >= lo) & (drive <= drive_max + 1e-9)
        else:
            inside = (drive >= lo) & (drive < hi)
        out[range_key(lo, hi)] = float(inside.sum()) / n if n else None
    return out


def deciles(values):
    """Means of ten consecutive, as-equal-as-possible parts (fewer if fewer values)."""
    if values is None or not len(values):
        return None
    parts = np.array_split(np.asarray(values, float), min(10, len(values)))
    return np.array([p.mean() for p in parts])


def smoothing_window(n_episodes, paper_window):
    """The window of the smoothed reward: the paper's, or smaller so that a short run still
    has 50 windows."""
    return max(1, min(paper_window, n_episodes // 50))


def windows(values, window):
    """(means, stds) over consecutive windows of `window` values (the last one may be
    shorter: it is dropped when it holds less than half a window)."""
    v = np.asarray(values, float)
    n = len(v) // window
    means = [v[i * window:(i + 1) * window].mean() for i in range(n)]
    stds = [v[i * window:(i + 1) * window].std() for i in range(n)]
    rest = v[n * window:]
    if len(rest) and (n == 0 or 2 * len(rest) >= window):
        means.append(rest.mean())
        stds.append(rest.std())
    return np.array(means), np.array(stds)


def band_distance(drive):
    """Distance of each drive from the homeostatic band [0, 1) (0 inside it)."""
    d = np.asarray(drive, float)
    return np.maximum(0.0, -d) + np.maximum(0.0, d - 1.0)


def most_visited(names, shares):
    """(names of the station(s) with the largest share, that share); ties all named."""
    if shares is None or not len(shares) or not np.any(shares > 0):
        return [], 0.0
    top = float(np.max(shares))
    return [n for n, v in zip(names, shares) if v == top], top


def measure_run(meta, train, visits, station_sums, test, trace, opts):
    names = [s["name"] for s in meta["stations"]]
    inside, near = station_masks(meta, opts["near_cells"])
    m = {"names": names, "drive_max": meta["energy_max"] - meta["homeostasis"]}

    # Training.
    m["train_total"] = float(train["steps"].sum()) if train is not None else None
    m["train_share"] = (station_sums / m["train_total"]
                        if station_sums is not None and m["train_total"] else None)
    m["train_near"], m["train_near_any"] = (grid_shares(visits, near) if visits is not None
                                            else (None, None))
    if train is not None and len(train["steps"]):
        per_step = train["reward"] / np.maximum(train["steps"], 1)
        m["reward_deciles"] = deciles(train["reward"])
        m["reward_per_step_deciles"] = deciles(per_step)
        m["steps_deciles"] = deciles(train["steps"])
        n = len(train["reward"])
        w = smoothing_window(n, opts.get("smoothing_window", 100))
        m["smoothing_window"] = w
        m["reward_windows"], m["reward_window_std"] = windows(train["reward"], w)
        half = m["reward_windows"][len(m["reward_windows"]) // 2:]
        m["late_reward"] = float(np.mean(train["reward"][n // 2:])) if n >= 2 else None
        m["reward_spread"] = (float(np.mean(m["reward_window_std"][
            len(m["reward_window_std"]) // 2:])) if len(half) else None)
        m["final_reward"] = float(np.mean(train["reward"][n - max(1, n // 10):]))
    else:
        m["reward_deciles"] = m["reward_per_step_deciles"] = m["steps_deciles"] = None
        m["smoothing_window"] = m["reward_windows"] = m["reward_window_std"] = None
        m["late_reward"] = m["reward_spread"] = m["final_reward"] = None

    # Test: per episode (test.csv).
    m["test_total"] = m["test_share"] = m["mean_test_drive"] = None
    m["test_drives"] = m["drive_distance"] = None
    m["survival_k"] = m["survival_n"] = None
    m["in_nearest"] = m["tests_at_nearest"] = None
    m["dominant"] = m["nearest"] = None
    if test is not None and len(test["index"]):
        total = float(test["steps"].sum())
        m["test_total"] = total
        m["test_share"] = test["visits"].sum(axis=0) / total if total > 0 else None
        m["mean_test_drive"] = float(np.mean(test["mean_drive"]))
        m["test_drives"] = np.asarray(test["mean_drive"], float).copy()
        m["drive_distance"] = float(np.mean(band_distance(m["test_drives"])))
        m["survival_k"] = int(np.sum(test["steps"] == meta["test_max_steps"]))
        m["survival_n"] = int(len(test["index"]))
        nearest = nearest_station(meta, test["start_x"], test["start_y"])
        v = test["visits"]
        dominant = np.where(v.max(axis=1) > 0, np.argmax(v, axis=1), -1) if v.shape[1] else \
            np.full(len(v), -1)
        m["nearest"], m["dominant"] = nearest, dominant
        if v.shape[1] and total > 0:
            m["in_nearest"] = float(v[np.arange(len(v)), nearest].sum()) / total
            m["tests_at_nearest"] = float(np.mean(dominant == nearest))
    m["most_visited_test"] = most_visited(names, m["test_share"])
    m["most_visited_train"] = most_visited(names, m["train_share"])

    # Test: per step (test_trace.csv).
    m["test_grid"] = m["test_near"] = m["test_near_any"] = None
    m["drive_shares"] = {}
    if trace is not None and len(trace):
        W, H = meta["width"], meta["height"]
        x = np.clip(trace[:, 2].astype(np.int64), 0, W - 1)
        y = np.clip(trace[:, 3].astype(np.int64), 0, H - 1)
        grid = np.bincount(y * W + x, minlength=W * H).reshape(H, W).astype(float)
        m["test_grid"] = grid
        m["test_near"], m["test_near_any"] = grid_shares(grid, near)
        drive_max = meta["energy_max"] - meta["homeostasis"]
        m["drive_shares"] = drive_shares(trace[:, 6], [(0, 1)] + list(opts["drive_ranges"]),
                                         drive_max)
    m["band_share"] = m["drive_shares"].get(range_key(0, 1))
    return m
