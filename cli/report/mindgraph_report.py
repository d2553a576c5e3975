#!/usr/bin/python3
"""mindgraph report: the paper's figures and an offline HTML page from run folders.

Usage:
  mindgraph_report.py RUN_DIR_OR_SWEEP_DIR... [--out DIR] [--window 100]
                      [--trace-test N] [--formats png,svg] [--jobs N]

Each argument is a run folder (it holds run.json) or a folder searched recursively for
run folders (a sweep folder such as out/exp01/). The files read are those of the output
contract, docs/outputs.md; docs/figures.md says which figure is which.

Output (in --out, default ./report):
  <run-id>/training, heatmap, test_drive, test_drive_trace, station_share  (per run)
  summary_training, summary_heatmaps, summary_test_drive                    (grids)
  summary.csv (one row per experiment, seeds pooled), summary_runs.csv (one row per run)
  index.html (self-contained, opens offline)

Exit status: 0 success (prints the path of index.html), 2 a missing or malformed input
file or a bad argument (the message names the file and, for CSVs, the line), 1 anything
else (for instance matplotlib missing: run with Debian's /usr/bin/python3).

Needs numpy and matplotlib only (Debian's python3-numpy and python3-matplotlib).
"""
import argparse
import csv
import datetime
import html
import io
import json
import math
import os
import re
import sys
import time
import traceback
import urllib.parse

try:
    import numpy as np
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib import patheffects
    from matplotlib.colors import LogNorm
    from matplotlib.patches import Rectangle
    from cycler import cycler
except ImportError as exc:  # pragma: no cover - depends on the interpreter
    sys.stderr.write(
        f"mindgraph report: {exc}. This program needs numpy and matplotlib; run it with "
        "Debian's interpreter /usr/bin/python3 (packages python3-numpy, "
        "python3-matplotlib).\n")
    sys.exit(1)

REPORT_VERSION = "1"
EXIT_INPUT = 2

# ----------------------------------------------------------------------------------------
# Style: Okabe-Ito palette (colour-blind safe), viridis for heat maps, 150 dpi.
OKABE_ITO = {
    "black": "#000000", "orange": "#E69F00", "skyblue": "#56B4E9", "green": "#009E73",
    "yellow": "#F0E442", "blue": "#0072B2", "vermillion": "#D55E00", "purple": "#CC79A7",
}
C_REWARD = OKABE_ITO["blue"]
C_STEPS = OKABE_ITO["vermillion"]
C_TRAIN = OKABE_ITO["blue"]
C_TEST = OKABE_ITO["orange"]
C_DRIVE = OKABE_ITO["blue"]
C_DIED = OKABE_ITO["vermillion"]
C_BAND = OKABE_ITO["green"]
STATION_COLOURS = [OKABE_ITO[k] for k in
                   ("orange", "skyblue", "green", "purple", "vermillion", "blue", "yellow")]
DPI = 150

plt.rcParams.update({
    "figure.dpi": DPI, "savefig.dpi": DPI,
    "font.size": 9, "axes.titlesize": 10, "axes.labelsize": 9, "legend.fontsize": 8,
    "xtick.labelsize": 8, "ytick.labelsize": 8, "figure.titlesize": 11,
    "axes.prop_cycle": cycler(color=[OKABE_ITO[k] for k in (
        "blue", "vermillion", "green", "orange", "skyblue", "purple", "yellow", "black")]),
    "axes.spines.top": False, "axes.spines.right": False,
    "axes.grid": True, "grid.alpha": 0.3, "grid.linewidth": 0.6,
    "image.cmap": "viridis", "legend.frameon": False,
    "svg.hashsalt": "mindgraph-report",  # stable ids: same input, same SVG
})

METABOLISM_ORDER = ["slow", "regular", "fast"]
WORLD_ORDER = ["same", "different"]
FIGURES = ["training", "heatmap", "test_drive", "test_drive_trace", "station_share"]
SUMMARY_FIGURES = ["summary_training", "summary_heatmaps", "summary_test_drive"]

# Columns of the contract (docs/outputs.md).
TRAIN_COLS = ["episode", "steps", "reward", "discounted_reward", "reward_want",
              "reward_like", "epsilon", "died"]
VISITS_COLS = ["x", "y", "visits"]
TRACE_COLS = ["test", "step", "x", "y", "action", "energy", "drive", "reward"]
TEST_FIXED = ["test", "start_x", "start_y", "steps", "mean_drive", "final_energy"]
CONTRACT_FILES = ("train.csv", "train_visits.csv", "train_station_visits.csv", "test.csv",
                  "test_trace.csv", "weights_last.csv", "weights_best.csv")


class ReportError(Exception):
    """An input problem: reported as one line, exit status 2."""


# ----------------------------------------------------------------------------------------
# Reading and validating the inputs.

def read_csv(path, expected):
    """Read a CSV of the contract into a float64 array (rows x len(expected)).

    The header must equal `expected`; every row must have len(expected) fields, all
    numeric. Errors name the file and the 1-based line."""
    try:
        with open(path, "rb") as f:
            data = f.read()
    except FileNotFoundError:
        raise ReportError(f"{path}: file missing") from None
    except OSError as e:
        raise ReportError(f"{path}: cannot read ({e.strerror})") from None
    if data.startswith(b"\xef\xbb\xbf"):
        data = data[3:]
    if b"\r" in data:
        data = data.replace(b"\r\n", b"\n").replace(b"\r", b"\n")
    want = ",".join(expected)
    if not data.strip():
        raise ReportError(f"{path}: line 1: empty file, expected the header '{want}'")
    nl = data.find(b"\n")
    head = (data if nl < 0 else data[:nl]).decode("utf-8", "replace")
    got = [h.strip() for h in head.split(",")]
    if got != expected:
        diff = ""
        for i in range(max(len(got), len(expected))):
            g = got[i] if i < len(got) else None
            e = expected[i] if i < len(expected) else None
            if g != e:
                if e is None:
                    diff = f" (extra column {i + 1} '{g}')"
                elif g is None:
                    diff = f" (column {i + 1} '{e}' missing)"
                else:
                    diff = f" (column {i + 1} is '{g}', expected '{e}')"
                break
        raise ReportError(f"{path}: line 1: header '{head.strip()}' does not match the "
                          f"contract '{want}'{diff}")
    ncols = len(expected)
    body = b"" if nl < 0 else data[nl + 1:].rstrip(b"\n")
    if not body:
        return np.empty((0, ncols))
    buf = np.frombuffer(body, dtype=np.uint8)
    ends = np.append(np.flatnonzero(buf == 10), len(body))
    starts = np.concatenate(([0], ends[:-1] + 1))
    commas = np.flatnonzero(buf == 44)
    counts = np.searchsorted(commas, ends) - np.searchsorted(commas, starts)
    bad = np.flatnonzero((counts != ncols - 1) | (ends == starts))
    if bad.size:
        i = int(bad[0])
        text = body[starts[i]:ends[i]].decode("utf-8", "replace")
        what = ("empty line" if ends[i] == starts[i]
                else f"{int(counts[i]) + 1} columns, expected {ncols}")
        raise ReportError(f"{path}: line {i + 2}: {what}: '{text[:120]}'")
    try:
        arr = np.loadtxt(io.BytesIO(body), delimiter=",", dtype=np.float64, ndmin=2,
                         comments=None)
    except ValueError:
        for i, line in enumerate(body.split(b"\n")):
            for j, field in enumerate(line.split(b",")):
                try:
                    float(field)
                except ValueError:
                    raise ReportError(
                        f"{path}: line {i + 2}: column {j + 1} ({expected[j]}): not a "
                        f"number: '{field.decode('utf-8', 'replace')[:60]}'") from None
        raise ReportError(f"{path}: not a numeric CSV") from None
    return arr


def _lookup(obj, dotted):
    cur = obj
    for part in dotted.split("."):
        if not isinstance(cur, dict) or part not in cur:
            return None, False
        cur = cur[part]
    return cur, True


def _need(obj, dotted, path, kind, required=True):
    v, found = _lookup(obj, dotted)
    if not found or v is None:
        if required:
            raise ReportError(f"{path}: key '{dotted}' missing")
        return None
    ok = {
        "str": isinstance(v, str),
        "bool": isinstance(v, bool),
        "int": (isinstance(v, int) and not isinstance(v, bool))
        or (isinstance(v, float) and v.is_integer()),
        "num": isinstance(v, (int, float)) and not isinstance(v, bool),
        "list": isinstance(v, list),
        "dict": isinstance(v, dict),
    }[kind]
    if not ok:
        raise ReportError(f"{path}: key '{dotted}' should be {kind}, got {json.dumps(v)[:60]}")
    if kind == "int":
        return int(v)
    if kind == "num":
        return float(v)
    return v


def load_run_json(run_dir):
    path = os.path.join(run_dir, "run.json")
    try:
        with open(path, "r", encoding="utf-8") as f:
            meta = json.load(f)
    except FileNotFoundError:
        raise ReportError(f"{path}: file missing") from None
    except json.JSONDecodeError as e:
        raise ReportError(f"{path}: line {e.lineno}, column {e.colno}: malformed JSON "
                          f"({e.msg})") from None
    except (OSError, UnicodeDecodeError) as e:
        raise ReportError(f"{path}: cannot read ({e})") from None
    if not isinstance(meta, dict):
        raise ReportError(f"{path}: the top level should be a JSON object")
    m = {"path": path, "raw": meta}
    m["experiment"] = _need(meta, "experiment", path, "str")
    m["model"] = _need(meta, "model", path, "str")
    m["seed"] = _need(meta, "seed", path, "int")
    m["completed"] = _need(meta, "completed", path, "bool")
    m["command"] = _need(meta, "command", path, "str", required=False) or "run"
    for k in ("episodes", "max_steps", "test_episodes", "test_max_steps"):
        m[k] = _need(meta, "protocol." + k, path, "int")
    m["width"] = _need(meta, "world.width", path, "int")
    m["height"] = _need(meta, "world.height", path, "int")
    if m["width"] < 1 or m["height"] < 1:
        raise ReportError(f"{path}: world.width and world.height must be >= 1")
    m["metabolism"] = _need(meta, "world.metabolism", path, "num")
    m["metabolism_name"] = _need(meta, "world.metabolism_name", path, "str")
    m["world_name"] = _need(meta, "world.world_name", path, "str")
    m["homeostasis"] = _need(meta, "world.homeostasis", path, "num")
    m["energy_max"] = _need(meta, "world.energy_max", path, "num")
    stations = _need(meta, "world.stations", path, "list")
    m["stations"] = []
    for i, st in enumerate(stations):
        key = f"world.stations[{i}]"
        if not isinstance(st, dict):
            raise ReportError(f"{path}: {key} should be an object")
        s = {"name": _need(st, "name", f"{path}: {key}", "str")}
        for k in ("x0", "y0", "width", "height"):
            s[k] = _need(st, k, f"{path}: {key}", "int")
        for k in ("recharge", "pleasure"):
            s[k] = _need(st, k, f"{path}: {key}", "num", required=False)
        if not s["name"] or "," in s["name"]:
            raise ReportError(f"{path}: {key}.name '{s['name']}' cannot be a CSV column name")
        m["stations"].append(s)
    names = [s["name"] for s in m["stations"]]
    if len(set(names)) != len(names):
        raise ReportError(f"{path}: world.stations: duplicate station names {names}")
    for k in ("wall_time_s", "train_wall_time_s", "steps_per_second"):
        m[k] = _need(meta, k, path, "num", required=False)
    m["train_steps"] = _need(meta, "train_steps", path, "int", required=False)
    if m["steps_per_second"] is None and m["train_steps"] and m["train_wall_time_s"]:
        m["steps_per_second"] = m["train_steps"] / m["train_wall_time_s"]
    for k in ("mindgraph_version", "architecture_file"):
        v = meta.get(k)
        m[k] = v if isinstance(v, str) else None
    return m


def run_id_of(meta):
    rid = f"{meta['experiment']}_seed{meta['seed']}"
    if meta["command"] != "run":
        rid += "_" + meta["command"]
    return re.sub(r"[^A-Za-z0-9._+-]", "_", rid)


def window_stats(values, w):
    """Mean and std (ddof 0) over consecutive windows of w episodes; the last window may
    be shorter. Returns (x = mean episode index of the window, mean, std)."""
    n = len(values)
    if n == 0:
        return np.empty(0), np.empty(0), np.empty(0)
    nfull = n // w
    x, mean, std = [], [], []
    if nfull:
        blk = values[:nfull * w].reshape(nfull, w)
        mean.append(blk.mean(axis=1))
        std.append(blk.std(axis=1))
        x.append(np.arange(nfull) * w + (w - 1) / 2.0)
    if n > nfull * w:
        tail = values[nfull * w:]
        mean.append(np.array([tail.mean()]))
        std.append(np.array([tail.std()]))
        x.append(np.array([nfull * w + (len(tail) - 1) / 2.0]))
    return np.concatenate(x), np.concatenate(mean), np.concatenate(std)


def load_run(run_dir, trace_test):
    """Read and check one run folder; keep only what the figures and tables need."""
    meta = load_run_json(run_dir)
    names = [s["name"] for s in meta["stations"]]
    W, H = meta["width"], meta["height"]
    r = {"dir": run_dir, "meta": meta, "warnings": [], "missing": [], "names": names}
    r["run_id"] = run_id_of(meta)

    def warn(msg):
        r["warnings"].append(msg)

    def required(fname):
        train_file = fname.startswith("train")
        if not meta["completed"]:
            return False
        return not (train_file and meta["command"] == "evaluate")

    def get(fname, cols):
        p = os.path.join(run_dir, fname)
        if not os.path.exists(p):
            if required(fname):
                raise ReportError(f"{p}: file missing (the run is marked completed)")
            r["missing"].append(fname)
            return None
        return read_csv(p, cols)

    # train.csv
    tr = get("train.csv", TRAIN_COLS)
    if tr is not None:
        r["train_steps"] = tr[:, 1].copy()
        r["train_reward"] = tr[:, 2].copy()
        r["train_died"] = int(tr[:, 7].sum())
        r["train_total_steps"] = float(tr[:, 1].sum())
        n = len(tr)
        if n and not np.array_equal(tr[:, 0], np.arange(n)):
            warn("train.csv: the episode column is not 0, 1, 2, ...")
        if meta["completed"] and n != meta["episodes"]:
            warn(f"train.csv: {n} episodes, run.json protocol.episodes is {meta['episodes']}")
    else:
        r["train_steps"] = None

    # train_visits.csv
    tv = get("train_visits.csv", VISITS_COLS)
    if tv is not None:
        p = os.path.join(run_dir, "train_visits.csv")
        if len(tv) != W * H:
            raise ReportError(f"{p}: {len(tv)} rows, expected width x height = {W * H} "
                              "(one per cell)")
        x, y = tv[:, 0], tv[:, 1]
        badxy = np.flatnonzero((x < 0) | (x >= W) | (y < 0) | (y >= H)
                               | (x != np.floor(x)) | (y != np.floor(y)))
        if badxy.size:
            i = int(badxy[0])
            raise ReportError(f"{p}: line {i + 2}: cell ({x[i]:g}, {y[i]:g}) outside the "
                              f"{W} x {H} grid")
        xi, yi = x.astype(np.int64), y.astype(np.int64)
        flat = xi * H + yi
        if np.unique(flat).size != W * H:
            dup = np.flatnonzero(np.bincount(flat, minlength=W * H) > 1)[0]
            raise ReportError(f"{p}: cell ({dup // H}, {dup % H}) appears more than once")
        grid = np.zeros((H, W))
        grid[yi, xi] = tv[:, 2]
        r["visits"] = grid
    else:
        r["visits"] = None

    # train_station_visits.csv
    sv = get("train_station_visits.csv", ["episode"] + names)
    if sv is not None:
        r["train_station_sums"] = sv[:, 1:].sum(axis=0)
        if r["train_steps"] is not None and len(sv) != len(r["train_steps"]):
            warn(f"train_station_visits.csv: {len(sv)} rows, train.csv has "
                 f"{len(r['train_steps'])}")
    else:
        r["train_station_sums"] = None

    # test.csv
    te = get("test.csv", TEST_FIXED + ["visits_" + n for n in names])
    if te is not None:
        r["test_index"] = te[:, 0].astype(np.int64)
        r["test_steps"] = te[:, 3].copy()
        r["test_mean_drive"] = te[:, 4].copy()
        r["test_station_visits"] = te[:, 6:].copy()
        if len(te) and (r["test_index"].min() < 0 or
                        np.unique(r["test_index"]).size != len(te)):
            raise ReportError(f"{os.path.join(run_dir, 'test.csv')}: the test column "
                              "must hold distinct indices >= 0")
        if meta["completed"] and len(te) != meta["test_episodes"]:
            warn(f"test.csv: {len(te)} tests, run.json protocol.test_episodes is "
                 f"{meta['test_episodes']}")
        if len(te) and te[:, 3].max() > meta["test_max_steps"]:
            warn("test.csv: some tests last longer than protocol.test_max_steps")
    else:
        r["test_index"] = None

    # test_trace.csv: keep the chosen test only.
    r["trace"] = None
    tt = get("test_trace.csv", TRACE_COLS)
    if tt is not None and len(tt):
        ids = tt[:, 0]
        if (ids < 0).any() or (ids != np.floor(ids)).any():
            i = int(np.flatnonzero((ids < 0) | (ids != np.floor(ids)))[0])
            raise ReportError(f"{os.path.join(run_dir, 'test_trace.csv')}: line {i + 2}: "
                              f"bad test index {ids[i]:g}")
        counts = np.bincount(ids.astype(np.int64))
        if r["test_index"] is not None:
            mism = [int(t) for t, s in zip(r["test_index"], r["test_steps"])
                    if (counts[t] if t < len(counts) else 0) != s]
            if mism:
                warn(f"test_trace.csv: the number of rows of test(s) {mism[:5]} differs "
                     "from their steps in test.csv")
        chosen = trace_test
        if chosen >= len(counts) or counts[chosen] == 0:
            chosen = int(np.flatnonzero(counts)[0])
            warn(f"test_trace.csv: no rows for test {trace_test}; "
                 f"test_drive_trace shows test {chosen}")
        rows = tt[ids == chosen]
        rows = rows[np.argsort(rows[:, 1], kind="stable")]
        r["trace"] = {"test": chosen, "step": rows[:, 1], "x": rows[:, 2],
                      "y": rows[:, 3], "energy": rows[:, 5], "drive": rows[:, 6]}
        if r["test_index"] is not None:
            hit = np.flatnonzero(r["test_index"] == chosen)
            r["trace"]["survived"] = bool(hit.size and
                                          r["test_steps"][hit[0]] == meta["test_max_steps"])
        else:
            r["trace"]["survived"] = len(rows) == meta["test_max_steps"]

    r["metrics"] = run_metrics(r)
    return r


def most_visited(names, sums):
    if sums is None or len(sums) == 0 or not np.any(sums > 0):
        return "none"
    top = sums.max()
    return "/".join(n for n, v in zip(names, sums) if v == top)


def run_metrics(r):
    meta = r["meta"]
    m = {"train_wall_time_s": meta["train_wall_time_s"],
         "steps_per_second": meta["steps_per_second"],
         "mean_test_drive": None, "survival_k": None, "survival_n": None,
         "most_visited_test": None, "test_visit_sums": None}
    if meta["command"] == "evaluate":
        m["train_wall_time_s"] = m["steps_per_second"] = None
    if r["test_index"] is not None and len(r["test_index"]):
        m["mean_test_drive"] = float(np.mean(r["test_mean_drive"]))
        m["survival_k"] = int(np.sum(r["test_steps"] == meta["test_max_steps"]))
        m["survival_n"] = int(len(r["test_index"]))
        m["test_visit_sums"] = r["test_station_visits"].sum(axis=0)
        m["most_visited_test"] = most_visited(r["names"], m["test_visit_sums"])
    return m


def discover(paths):
    """Run folders under the arguments, in order, without duplicates."""
    found = []
    for p in paths:
        if not os.path.exists(p):
            raise ReportError(f"{p}: no such file or directory")
        if os.path.isfile(p):
            if os.path.basename(p) == "run.json":
                p = os.path.dirname(p) or "."
            else:
                raise ReportError(f"{p}: not a folder (give a run folder, which holds "
                                  "run.json, or a folder of run folders)")
        here = []
        for root, dirs, files in os.walk(p):
            dirs[:] = sorted(d for d in dirs if not d.startswith("."))
            if "run.json" in files:
                here.append(root)
                dirs[:] = []
            else:
                present = [f for f in CONTRACT_FILES if f in files]
                if present:
                    raise ReportError(f"{os.path.join(root, 'run.json')}: file missing "
                                      f"(the folder holds {', '.join(present)})")
        if not here:
            raise ReportError(f"{p}: no run folder (a folder holding run.json) found")
        found.extend(here)
    seen, out = set(), []
    for d in found:
        k = os.path.realpath(d)
        if k not in seen:
            seen.add(k)
            out.append(d)
    return out


# ----------------------------------------------------------------------------------------
# Grouping runs (same experiment, different seeds).

def _nat_key(s):
    return [int(t) if t.isdigit() else t.lower() for t in re.split(r"(\d+)", s)]


def _mean_std(values):
    v = [x for x in values if x is not None]
    if not v:
        return None, None, 0
    mean = float(np.mean(v))
    std = float(np.std(v, ddof=1)) if len(v) > 1 else None
    return mean, std, len(v)


def build_groups(runs):
    groups = {}
    for r in runs:
        meta = r["meta"]
        key = meta["experiment"] + ("" if meta["command"] == "run"
                                    else f" ({meta['command']})")
        groups.setdefault(key, []).append(r)
    out = []
    for key in sorted(groups, key=_nat_key):
        rs = sorted(groups[key], key=lambda r: (r["meta"]["seed"], r["dir"]))
        m0 = rs[0]["meta"]
        g = {"key": key, "runs": rs, "experiment": m0["experiment"], "model": m0["model"],
             "metabolism_name": m0["metabolism_name"], "world_name": m0["world_name"],
             "command": m0["command"], "seeds": [r["meta"]["seed"] for r in rs],
             "warnings": []}
        for field in ("model", "metabolism_name", "world_name"):
            vals = sorted({r["meta"][field] for r in rs})
            if len(vals) > 1:
                g["warnings"].append(f"{key}: runs disagree on {field} ({', '.join(vals)}); "
                                     f"using '{m0[field]}'")
        if len(set(g["seeds"])) != len(g["seeds"]):
            g["warnings"].append(f"{key}: the same seed appears in several run folders")
        g["incomplete"] = [r["meta"]["seed"] for r in rs if not r["meta"]["completed"]]
        g["stats"] = group_stats(g)
        out.append(g)
    return out


def group_stats(g):
    rs = g["runs"]
    s = {}
    for k in ("mean_test_drive", "train_wall_time_s", "steps_per_second", "survival_k"):
        s[k] = _mean_std([r["metrics"][k] for r in rs])
    ns = sorted({r["metrics"]["survival_n"] for r in rs
                 if r["metrics"]["survival_n"] is not None})
    s["survival_n"] = ns
    sums = [r["metrics"]["test_visit_sums"] for r in rs
            if r["metrics"]["test_visit_sums"] is not None]
    names = rs[0]["names"]
    same_names = all(r["names"] == names for r in rs)
    if sums and same_names:
        s["most_visited_test"] = most_visited(names, np.sum(sums, axis=0))
    elif sums:
        s["most_visited_test"] = " | ".join(r["metrics"]["most_visited_test"] or "-"
                                            for r in rs)
    else:
        s["most_visited_test"] = None
    return s


def group_training(g, window):
    """(x, reward mean, reward band, steps mean, steps band, band label) or None."""
    rs = [r for r in g["runs"] if r.get("train_steps") is not None and len(r["train_steps"])]
    if not rs:
        return None
    n = min(len(r["train_steps"]) for r in rs)
    per = []
    for r in rs:
        x, rm, rsd = window_stats(r["train_reward"][:n], window)
        _, sm, ssd = window_stats(r["train_steps"][:n], window)
        per.append((rm, rsd, sm, ssd))
    if len(rs) == 1:
        rm, rsd, sm, ssd = per[0]
        label = f"±1 std within windows of {window} episodes"
    else:
        R = np.array([p[0] for p in per])
        S = np.array([p[2] for p in per])
        rm, rsd = R.mean(axis=0), R.std(axis=0, ddof=1)
        sm, ssd = S.mean(axis=0), S.std(axis=0, ddof=1)
        label = f"±1 std across {len(rs)} seeds"
    return x, rm, rsd, sm, ssd, label, len(rs)


def group_test_drive(g):
    rs = [r for r in g["runs"] if r["test_index"] is not None and len(r["test_index"])]
    if not rs:
        return None
    nt = max(int(r["test_index"].max()) for r in rs) + 1
    D = np.full((len(rs), nt), np.nan)
    died = np.zeros(nt, dtype=bool)
    for i, r in enumerate(rs):
        D[i, r["test_index"]] = r["test_mean_drive"]
        died[r["test_index"][r["test_steps"] < r["meta"]["test_max_steps"]]] = True
    present = ~np.all(np.isnan(D), axis=0)
    idx = np.flatnonzero(present)
    mean = np.nanmean(D[:, idx], axis=0)
    sd = _safe_nanstd(D[:, idx]) if len(rs) > 1 else None
    return idx, mean, sd, died[idx], len(rs)


def _safe_nanstd(M):
    out = np.full(M.shape[1], np.nan)
    for j in range(M.shape[1]):
        v = M[:, j][~np.isnan(M[:, j])]
        if len(v) > 1:
            out[j] = np.std(v, ddof=1)
    return out


def group_heatmap(g):
    rs = [r for r in g["runs"] if r["visits"] is not None]
    if not rs:
        return None
    shape = rs[0]["visits"].shape
    same = [r for r in rs if r["visits"].shape == shape]
    return np.mean([r["visits"] for r in same], axis=0), rs[0]["meta"], len(same)


# ----------------------------------------------------------------------------------------
# Writing files atomically.

def write_text_atomic(path, text):
    tmp = os.path.join(os.path.dirname(path) or ".",
                       f".{os.path.basename(path)}.tmp{os.getpid()}")
    try:
        with open(tmp, "w", encoding="utf-8", newline="\n") as f:
            f.write(text)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise


def save_fig(fig, out_dir, stem, formats):
    try:
        for fmt in formats:
            final = os.path.join(out_dir, f"{stem}.{fmt}")
            tmp = os.path.join(out_dir, f".{stem}.{fmt}.tmp{os.getpid()}")
            meta = {"svg": {"Date": None}, "pdf": {"CreationDate": None}}.get(fmt, {})
            try:
                fig.savefig(tmp, format=fmt, dpi=DPI, metadata=meta)
                os.replace(tmp, final)
            except BaseException:
                if os.path.exists(tmp):
                    os.remove(tmp)
                raise
    finally:
        plt.close(fig)


# ----------------------------------------------------------------------------------------
# Figures.

def exp_title(meta_or_group, seed=None):
    d = meta_or_group
    name = d.get("key", d["experiment"])  # a group's key names evaluate groups apart
    t = f"{name} ({d['model']}, {d['metabolism_name']}, {d['world_name']})"
    if seed is not None:
        t += f", seed {seed}"
        if d.get("command", "run") != "run":
            t += f" [{d['command']}]"
    return t


def _no_data(ax, text):
    ax.text(0.5, 0.5, text, ha="center", va="center", transform=ax.transAxes,
            fontsize=9, color="0.35", wrap=True)
    ax.set_xticks([])
    ax.set_yticks([])
    ax.grid(False)
    for sp in ax.spines.values():
        sp.set_visible(False)


def draw_training(ax_r, ax_s, x, rm, rsd, sm, ssd, band_label, max_steps, legend=True):
    ax_r.fill_between(x, rm - rsd, rm + rsd, color=C_REWARD, alpha=0.25, lw=0,
                      label=band_label)
    ax_r.plot(x, rm, color=C_REWARD, lw=1.2, label="mean")
    ax_r.set_ylabel("reward per episode")
    # Steps lie in [0, max_steps]: the band is clipped there (a std band of a bounded
    # quantity would otherwise claim impossible values).
    hi = sm + ssd if not max_steps else np.minimum(sm + ssd, max_steps)
    ax_s.fill_between(x, np.maximum(sm - ssd, 0), hi, color=C_STEPS, alpha=0.25, lw=0,
                      label=band_label)
    ax_s.plot(x, sm, color=C_STEPS, lw=1.2, label="mean")
    if max_steps:
        ax_s.axhline(max_steps, color="0.4", lw=0.8, ls="--", label=f"max_steps = {max_steps}")
    ax_s.set_ylabel("steps per episode")
    ax_s.set_xlabel("episode")
    ax_s.set_ylim(bottom=0)
    if len(x):
        ax_s.set_xlim(0, max(x[-1], 1))
    if legend:
        ax_r.legend(loc="lower right")
        ax_s.legend(loc="lower right")


def draw_heatmap(fig, ax, grid, meta, cbar_label, label_fontsize=8, scale="linear"):
    H, W = grid.shape
    ax.grid(False)
    cmap = plt.get_cmap("viridis").copy()
    if scale == "log" and np.any(grid > 0):
        pos = grid[grid > 0]
        norm = LogNorm(vmin=max(1.0, float(pos.min())), vmax=max(float(pos.max()), 1.0 + 1e-9))
        data = np.ma.masked_less_equal(grid, 0)
        cmap.set_bad(cmap(0.0))
        cbar_label += ", log scale"
    else:
        norm, data = plt.Normalize(vmin=0, vmax=max(float(grid.max()), 1.0)), grid
    mesh = ax.pcolormesh(np.arange(W + 1), np.arange(H + 1), data, cmap=cmap, norm=norm,
                         shading="flat", antialiased=False, linewidth=0)
    ax.set_xlim(0, W)
    ax.set_ylim(0, H)
    ax.set_aspect("equal")
    ax.grid(False)
    for sp in ax.spines.values():
        sp.set_visible(True)
    step = 5 if max(W, H) > 10 else 1
    ax.set_xticks(np.arange(0, W, step) + 0.5, [str(v) for v in range(0, W, step)])
    ax.set_yticks(np.arange(0, H, step) + 0.5, [str(v) for v in range(0, H, step)])
    ax.set_xticks(np.arange(W) + 0.5, minor=True)
    ax.set_yticks(np.arange(H) + 0.5, minor=True)
    ax.tick_params(which="minor", length=2)
    ax.set_xlabel("x (cell)")
    ax.set_ylabel("y (cell)")
    stroke = [patheffects.withStroke(linewidth=2.5, foreground="black")]
    for s in meta["stations"]:
        rect = Rectangle((s["x0"], s["y0"]), s["width"], s["height"], fill=False,
                         edgecolor="white", lw=1.6, zorder=3)
        rect.set_path_effects([patheffects.Stroke(linewidth=3, foreground="black"),
                               patheffects.Normal()])
        ax.add_patch(rect)
        cx = s["x0"] + s["width"] / 2.0
        top = s["y0"] + s["height"]
        if top + 1.0 <= H:
            ty, va = top + 0.15, "bottom"
        else:
            ty, va = s["y0"] - 0.15, "top"
        ax.text(cx, ty, s["name"], ha="center", va=va, color="white", fontsize=label_fontsize,
                fontweight="bold", path_effects=stroke, zorder=4)
    cb = fig.colorbar(mesh, ax=ax, fraction=0.046, pad=0.03)
    cb.set_label(cbar_label)
    if not isinstance(mesh.norm, LogNorm):
        cb.formatter.set_powerlimits((-3, 4))
        cb.formatter.set_useMathText(True)
    cb.update_ticks()
    return mesh


def draw_test_drive(ax, idx, mean, sd, died, legend=True, band=True):
    if band:
        ax.axhspan(0, 1, color=C_BAND, alpha=0.18, lw=0, label="homeostasis (0 ≤ D1 < 1)")
    ax.axhline(0, color="0.5", lw=0.6)
    if sd is not None:
        ax.errorbar(idx, mean, yerr=np.nan_to_num(sd), fmt="none", ecolor="0.45",
                    elinewidth=0.8, capsize=1.5, label="±1 std across seeds")
    ok = ~died
    ax.scatter(idx[ok], mean[ok], s=16, color=C_DRIVE, zorder=3,
               label="survived" if sd is None else "survived (all seeds)")
    if died.any():
        ax.scatter(idx[died], mean[died], s=22, color=C_DIED, marker="x", zorder=3,
                   label="died" if sd is None else "died (≥1 seed)")
    if len(mean):
        ax.axhline(float(np.mean(mean)), color="0.25", lw=0.9, ls="--",
                   label=f"mean {np.mean(mean):.2f}")
    ax.set_xlabel("test episode")
    ax.set_ylabel("mean drive D1 of the episode")
    if len(idx):
        ax.set_xlim(-1, idx.max() + 1)
    if legend:
        ax.legend(loc="best", fontsize=7, ncol=2)


def station_per_step(meta, x, y):
    out = np.full(len(x), -1, dtype=np.int64)
    for j, s in enumerate(meta["stations"]):
        inside = ((x >= s["x0"]) & (x < s["x0"] + s["width"])
                  & (y >= s["y0"]) & (y < s["y0"] + s["height"]))
        out[(out < 0) & inside] = j
    return out


def _runs_of(mask):
    """(start, length) of the runs of True in a boolean array."""
    if not mask.any():
        return []
    d = np.diff(np.concatenate(([0], mask.astype(np.int8), [0])))
    starts = np.flatnonzero(d == 1)
    ends = np.flatnonzero(d == -1)
    return list(zip(starts, ends - starts))


def fig_training(r, window, title):
    fig, (ax_r, ax_s) = plt.subplots(2, 1, figsize=(7, 5.4), sharex=True,
                                     layout="constrained")
    x, rm, rsd = window_stats(r["train_reward"], window)
    _, sm, ssd = window_stats(r["train_steps"], window)
    draw_training(ax_r, ax_s, x, rm, rsd, sm, ssd,
                  f"±1 std within windows of {window} episodes", r["meta"]["max_steps"])
    ax_r.set_title("reward per episode (R1 for M1, R2 for M2)", fontsize=9, loc="left")
    ax_s.set_title("steps (actions) per episode", fontsize=9, loc="left")
    fig.suptitle(f"{title}\ntraining, mean over windows of {window} episodes")
    return fig


def fig_heatmap(r, title, scale="linear"):
    fig, ax = plt.subplots(figsize=(5.6, 4.8), layout="constrained")
    draw_heatmap(fig, ax, r["visits"], r["meta"], "visits (training steps ending in the cell)",
                 scale=scale)
    ax.set_title(f"{title}\nvisits per cell over all training steps")
    return fig


def fig_test_drive(r, title):
    fig, ax = plt.subplots(figsize=(7, 3.8), layout="constrained")
    died = r["test_steps"] < r["meta"]["test_max_steps"]
    order = np.argsort(r["test_index"])
    draw_test_drive(ax, r["test_index"][order], r["test_mean_drive"][order], None,
                    died[order])
    ax.set_title(f"{title}\naverage drive of each test episode "
                 f"({int((~died).sum())}/{len(died)} survived "
                 f"{r['meta']['test_max_steps']} steps)")
    return fig


def fig_trace(r, title):
    meta, tr = r["meta"], r["trace"]
    fig, (ax, axs) = plt.subplots(2, 1, figsize=(8, 4.6), sharex=True, layout="constrained",
                                  gridspec_kw={"height_ratios": [5, 1]})
    step, drive = tr["step"], tr["drive"]
    ax.axhspan(0, 1, color=C_BAND, alpha=0.2, lw=0, label="homeostasis (0 ≤ D1 < 1)")
    ax.axhline(0, color="0.5", lw=0.6)
    ax.plot(step, drive, color=C_DRIVE, lw=0.9, label="drive D1")
    lo = min(float(drive.min()) if len(drive) else 0.0, -1.0)
    hi = max(float(drive.max()) if len(drive) else 1.0, 2.0)
    pad = 0.06 * (hi - lo)
    ax.set_ylim(lo - pad, hi + pad)
    ax.set_ylabel("drive D1 (energy − homeostasis)")
    h = meta["homeostasis"]
    sec = ax.secondary_yaxis("right", functions=(lambda d: d + h, lambda e: e - h))
    sec.set_ylabel("energy")
    if not tr["survived"] and len(step):
        ax.axvline(step[-1], color=C_DIED, lw=1, ls=":")
        ax.annotate("died", (step[-1], drive[-1]), xytext=(-24, 10),
                    textcoords="offset points", color=C_DIED, fontsize=8)
    ax.legend(loc="upper right", ncol=2)
    st = station_per_step(meta, tr["x"], tr["y"])
    for j, s in enumerate(meta["stations"]):
        runs = _runs_of(st == j)
        if runs:
            axs.broken_barh([(step[a] - 0.5, n) for a, n in runs], (j - 0.4, 0.8),
                            color=STATION_COLOURS[j % len(STATION_COLOURS)], lw=0)
    axs.set_yticks(range(len(meta["stations"])), [s["name"] for s in meta["stations"]])
    axs.set_ylim(-0.6, len(meta["stations"]) - 0.4)
    axs.invert_yaxis()
    axs.set_ylabel("in\nstation", fontsize=8)
    axs.grid(False)
    axs.set_xlabel("step")
    if len(step):
        axs.set_xlim(0, max(float(step[-1]), 1.0))
    surv = "survived" if tr["survived"] else f"died at step {int(step[-1])}"
    fig.suptitle(f"{title}\ndrive over time in test episode {tr['test']} ({surv})")
    return fig


def fig_station_share(r, title):
    names = r["names"]
    fig, ax = plt.subplots(figsize=(6, 3.8), layout="constrained")
    xs = np.arange(len(names))
    bw = 0.38
    series = []
    if (r.get("train_station_sums") is not None and r.get("train_steps") is not None
            and r["train_total_steps"] > 0):
        share = 100.0 * r["train_station_sums"] / r["train_total_steps"]
        series.append(("training", share, C_TRAIN))
    if r["test_index"] is not None and len(r["test_index"]):
        total = float(r["test_steps"].sum())
        share = (100.0 * r["test_station_visits"].sum(axis=0) / total if total > 0
                 else np.zeros(len(names)))
        series.append(("test", share, C_TEST))
    for k, (label, share, colour) in enumerate(series):
        off = (k - (len(series) - 1) / 2.0) * bw
        bars = ax.bar(xs + off, share, bw, color=colour, label=label)
        ax.bar_label(bars, fmt="%.1f", fontsize=7, padding=1.5)
    ax.set_xticks(xs, [f"station {n}" for n in names])
    ax.set_ylabel("share of steps in the station (%)")
    ax.set_ylim(0, max([s.max() for _, s, _ in series] + [1.0]) * 1.15)
    ax.grid(axis="x", visible=False)
    ax.legend(loc="upper right")
    ax.set_title(f"{title}\nsteps spent in each station (share of all steps of the phase)")
    return fig


def plot_run(r, out_root, window, formats, heatmap_scale="linear"):
    """All figures of one run; returns {figure stem: reason} for those not produced."""
    meta = r["meta"]
    out_dir = os.path.join(out_root, r["run_id"])
    os.makedirs(out_dir, exist_ok=True)
    title = exp_title(meta, meta["seed"])
    if not meta["completed"]:
        title += " [incomplete]"
    skipped = {}
    have_train = r.get("train_steps") is not None and len(r["train_steps"]) > 0
    if have_train:
        save_fig(fig_training(r, window, title), out_dir, "training", formats)
    else:
        skipped["training"] = "no training episodes (train.csv missing or empty)"
    if r["visits"] is not None:
        save_fig(fig_heatmap(r, title, heatmap_scale), out_dir, "heatmap", formats)
    else:
        skipped["heatmap"] = "train_visits.csv missing"
    if r["test_index"] is not None and len(r["test_index"]):
        save_fig(fig_test_drive(r, title), out_dir, "test_drive", formats)
    else:
        skipped["test_drive"] = "no test episodes (test.csv missing or empty)"
    if r["trace"] is not None:
        save_fig(fig_trace(r, title), out_dir, "test_drive_trace", formats)
    else:
        skipped["test_drive_trace"] = "no test steps (test_trace.csv missing or empty)"
    if (r.get("train_station_sums") is not None and have_train) or (
            r["test_index"] is not None and len(r["test_index"])):
        save_fig(fig_station_share(r, title), out_dir, "station_share", formats)
    else:
        skipped["station_share"] = "no station visits (train_station_visits.csv and test.csv)"
    return skipped


# Summary grids --------------------------------------------------------------------------

GRID_NOTE = "(columns: metabolism; rows: model-world)"


def _fit_title(fig, text, fontsize=12):
    """Wraps each line of a figure title to the figure's width, so a one-column summary
    (one experiment) does not cut its title at both edges."""
    import textwrap
    chars = max(20, int(fig.get_figwidth() * 72 / (0.6 * fontsize)))
    return "\n".join(textwrap.fill(line, chars) for line in text.split("\n"))


def grid_layout(groups):
    cols = [m for m in METABOLISM_ORDER if any(g["metabolism_name"] == m for g in groups)]
    cols += sorted({g["metabolism_name"] for g in groups} - set(METABOLISM_ORDER),
                   key=_nat_key)

    def world_key(w):
        return (WORLD_ORDER.index(w) if w in WORLD_ORDER else len(WORLD_ORDER), _nat_key(w))

    row_keys = sorted({(g["model"], g["world_name"]) for g in groups},
                      key=lambda k: (_nat_key(k[0]), world_key(k[1])))
    cells = {}
    for g in groups:
        cells.setdefault(((g["model"], g["world_name"]), g["metabolism_name"]), []).append(g)
    rows, grid = [], {}
    for rk in row_keys:
        depth = max(len(cells.get((rk, c), [])) for c in cols)
        for k in range(depth):
            label = f"{rk[0]}-{rk[1]}" + (f" #{k + 1}" if k else "")
            for ci, c in enumerate(cols):
                lst = cells.get((rk, c), [])
                if k < len(lst):
                    grid[(len(rows), ci)] = lst[k]
            rows.append(label)
    return cols, rows, grid


def _group_title(g):
    n = len(g["runs"])
    t = exp_title(g)
    t += f"\n{n} seeds" if n > 1 else f"\nseed {g['seeds'][0]}"
    if g["incomplete"]:
        t += " [incomplete]"
    return t


def fig_summary_training(groups, window):
    cols, rows, grid = grid_layout(groups)
    nr, nc = len(rows), len(cols)
    fig = plt.figure(figsize=(4.3 * nc, 3.9 * nr + 0.6), layout="constrained")
    sub = np.atleast_2d(fig.subfigures(nr, nc, squeeze=False))
    for ri in range(nr):
        for ci in range(nc):
            sf = sub[ri, ci]
            g = grid.get((ri, ci))
            ax_r, ax_s = sf.subplots(2, 1, sharex=True)
            if g is None:
                _no_data(ax_r, f"no run\n{rows[ri]}, {cols[ci]}")
                _no_data(ax_s, "")
                continue
            data = group_training(g, window)
            sf.suptitle(_group_title(g), fontsize=9)
            if data is None:
                _no_data(ax_r, "no training data")
                _no_data(ax_s, "")
                continue
            x, rm, rsd, sm, ssd, label, _ = data
            draw_training(ax_r, ax_s, x, rm, rsd, sm, ssd, label,
                          g["runs"][0]["meta"]["max_steps"], legend=False)
            ax_r.text(0.99, 0.03, label, transform=ax_r.transAxes, ha="right",
                      va="bottom", fontsize=7, color="0.3")
    fig.suptitle(_fit_title(fig, "Training: reward and steps per episode, mean over windows "
                                 f"of {window} episodes\n" + GRID_NOTE))
    return fig


def fig_summary_heatmaps(groups, scale="linear"):
    cols, rows, grid = grid_layout(groups)
    nr, nc = len(rows), len(cols)
    fig, axes = plt.subplots(nr, nc, figsize=(4.4 * nc, 3.9 * nr + 0.5), squeeze=False,
                             layout="constrained")
    for ri in range(nr):
        for ci in range(nc):
            ax = axes[ri, ci]
            g = grid.get((ri, ci))
            if g is None:
                _no_data(ax, f"no run\n{rows[ri]}, {cols[ci]}")
                continue
            data = group_heatmap(g)
            if data is None:
                _no_data(ax, f"{exp_title(g)}\nno visit data")
                continue
            grid_v, meta, n = data
            draw_heatmap(fig, ax, grid_v, meta,
                         "visits" if n == 1 else f"visits (mean of {n} seeds)",
                         label_fontsize=7, scale=scale)
            ax.set_title(_group_title(g), fontsize=9)
    fig.suptitle(_fit_title(fig, "Visits per cell over all training steps\n" + GRID_NOTE))
    return fig


def fig_summary_test_drive(groups):
    cols, rows, grid = grid_layout(groups)
    nr, nc = len(rows), len(cols)
    ncol_leg = min(5, 2 * nc)
    leg_h = 0.3 * math.ceil(5 / ncol_leg) + 0.1
    fig = plt.figure(figsize=(4.4 * nc, 3.1 * nr + leg_h + 0.5), layout="constrained")
    gs = fig.add_gridspec(nr + 1, nc, height_ratios=[3.1] * nr + [leg_h])
    axes = np.empty((nr, nc), dtype=object)
    for ri in range(nr):
        for ci in range(nc):
            axes[ri, ci] = fig.add_subplot(gs[ri, ci])
    any_sd = False
    for ri in range(nr):
        for ci in range(nc):
            ax = axes[ri, ci]
            g = grid.get((ri, ci))
            if g is None:
                _no_data(ax, f"no run\n{rows[ri]}, {cols[ci]}")
                continue
            data = group_test_drive(g)
            if data is None:
                _no_data(ax, f"{exp_title(g)}\nno test data")
                continue
            idx, mean, sd, died, n = data
            draw_test_drive(ax, idx, mean, sd, died, legend=False)
            any_sd = any_sd or sd is not None
            hs, ls = ax.get_legend_handles_labels()
            keep = [i for i, lab in enumerate(ls) if lab.startswith("mean ")]
            ax.legend([hs[i] for i in keep], [ls[i] for i in keep], loc="best",
                      fontsize=7, handlelength=1.5)
            ax.set_ylabel("mean drive D1")
            ax.set_title(_group_title(g), fontsize=9)
    lax = fig.add_subplot(gs[nr, :])
    lax.axis("off")
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch
    proxies = [Patch(color=C_BAND, alpha=0.18, label="homeostasis (0 ≤ D1 < 1)"),
               Line2D([], [], ls="none", marker="o", ms=5, color=C_DRIVE,
                      label="survived test_max_steps" + (" (all seeds)" if any_sd else "")),
               Line2D([], [], ls="none", marker="x", ms=6, mew=1.5, color=C_DIED,
                      label="died" + (" (in ≥1 seed)" if any_sd else "")),
               Line2D([], [], ls="--", color="0.25", label="mean over the test episodes")]
    if any_sd:
        proxies.append(Line2D([], [], ls="-", marker="_", ms=8, color="0.45",
                              label="±1 std across seeds"))
    lax.legend(handles=proxies, loc="center", ncol=min(ncol_leg, len(proxies)), fontsize=8)
    fig.suptitle(_fit_title(fig, "Test: average drive of each test episode\n" + GRID_NOTE))
    return fig


def plot_summary(kind, groups, out_root, window, formats, heatmap_scale="linear"):
    if kind == "summary_training":
        fig = fig_summary_training(groups, window)
    elif kind == "summary_heatmaps":
        fig = fig_summary_heatmaps(groups, heatmap_scale)
    else:
        fig = fig_summary_test_drive(groups)
    save_fig(fig, out_root, kind, formats)
    return kind


# ----------------------------------------------------------------------------------------
# Tables.

def _num(v):
    """Machine-readable number for the CSVs (shortest round-trip)."""
    if v is None:
        return ""
    if isinstance(v, (int, np.integer)):
        return str(int(v))
    v = float(v)
    if math.isfinite(v) and v.is_integer() and abs(v) < 1e15:
        return str(int(v))
    return repr(v)


def _fmt(v, kind):
    if v is None:
        return "–"
    if kind == "drive":
        return f"{v:.3f}"
    if kind == "time":
        return f"{v:.2f}" if abs(v) < 10 else f"{v:.1f}" if abs(v) < 1000 else f"{v:,.0f}"
    if kind == "rate":
        if abs(v) >= 1e6:
            return f"{v / 1e6:.2f} M"
        if abs(v) >= 1e3:
            return f"{v / 1e3:.1f} k"
        return f"{v:.0f}"
    if kind == "count":
        return f"{v:.1f}" if not float(v).is_integer() else f"{int(v)}"
    return str(v)


def _pm(stat, kind, of=None):
    """'mean ± std' (plain number for one value); notes when only n of `of` runs had it."""
    mean, std, n = stat
    if mean is None:
        return "–"
    text = _fmt(mean, kind) if std is None else f"{_fmt(mean, kind)} ± {_fmt(std, kind)}"
    if of is not None and n < of:
        text += f" <span class=muted>({n} of {of} seeds)</span>"
    return text


def survival_text(k, ns):
    """'k/N' with k possibly a mean across seeds."""
    if k is None:
        return ""
    n = "/".join(str(x) for x in ns) if ns else "?"
    return f"{_num(k)}/{n}"


SUMMARY_COLS = ["experiment", "model", "metabolism", "world", "seeds", "n_seeds",
                "completed", "most_visited_test", "mean_test_drive", "mean_test_drive_std",
                "test_survival", "test_survival_std", "train_wall_time_s",
                "train_wall_time_s_std", "steps_per_second", "steps_per_second_std"]
RUN_COLS = ["run_id", "experiment", "model", "metabolism", "world", "seed", "command",
            "completed", "most_visited_test", "mean_test_drive", "test_survival",
            "train_wall_time_s", "steps_per_second", "train_episodes", "test_episodes",
            "run_dir"]


def summary_rows(groups):
    rows = []
    for g in groups:
        s = g["stats"]
        rows.append({
            "experiment": g["key"], "model": g["model"], "metabolism": g["metabolism_name"],
            "world": g["world_name"], "seeds": " ".join(str(x) for x in g["seeds"]),
            "n_seeds": str(len(g["runs"])),
            "completed": f"{len(g['runs']) - len(g['incomplete'])}/{len(g['runs'])}",
            "most_visited_test": s["most_visited_test"] or "",
            "mean_test_drive": _num(s["mean_test_drive"][0]),
            "mean_test_drive_std": _num(s["mean_test_drive"][1]),
            "test_survival": survival_text(s["survival_k"][0], s["survival_n"]),
            "test_survival_std": _num(s["survival_k"][1]),
            "train_wall_time_s": _num(s["train_wall_time_s"][0]),
            "train_wall_time_s_std": _num(s["train_wall_time_s"][1]),
            "steps_per_second": _num(s["steps_per_second"][0]),
            "steps_per_second_std": _num(s["steps_per_second"][1]),
        })
    return rows


def run_rows(groups, out_root):
    rows = []
    for g in groups:
        for r in g["runs"]:
            m, meta = r["metrics"], r["meta"]
            rows.append({
                "run_id": r["out_id"], "experiment": meta["experiment"], "model": meta["model"],
                "metabolism": meta["metabolism_name"], "world": meta["world_name"],
                "seed": str(meta["seed"]), "command": meta["command"],
                "completed": "1" if meta["completed"] else "0",
                "most_visited_test": m["most_visited_test"] or "",
                "mean_test_drive": _num(m["mean_test_drive"]),
                "test_survival": ("" if m["survival_k"] is None
                                  else f"{m['survival_k']}/{m['survival_n']}"),
                "train_wall_time_s": _num(m["train_wall_time_s"]),
                "steps_per_second": _num(m["steps_per_second"]),
                "train_episodes": ("" if r.get("train_steps") is None
                                   else str(len(r["train_steps"]))),
                "test_episodes": "" if r["test_index"] is None else str(len(r["test_index"])),
                "run_dir": os.path.abspath(r["dir"]),
            })
    return rows


def csv_text(cols, rows):
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=cols, lineterminator="\n")
    w.writeheader()
    w.writerows(rows)
    return buf.getvalue()


# ----------------------------------------------------------------------------------------
# HTML.

CSS = """
body{font-family:system-ui,-apple-system,"Segoe UI",Roboto,"DejaVu Sans",sans-serif;
margin:0 auto;max-width:1400px;padding:1em 2em;color:#222;background:#fff;line-height:1.4}
h1{font-size:1.6em;margin-bottom:.2em}h2{border-bottom:2px solid #0072B2;padding-bottom:.2em;
margin-top:2em}h3{margin-top:1.6em}
table{border-collapse:collapse;margin:.6em 0;font-size:.9em}
th,td{border:1px solid #ccc;padding:.25em .55em;text-align:left;vertical-align:top}
th{background:#eef4fa}td.n{text-align:right;font-variant-numeric:tabular-nums;white-space:nowrap}
tr.incomplete td{background:#fff4e0}
.flag{display:inline-block;background:#D55E00;color:#fff;border-radius:3px;padding:0 .4em;
font-size:.8em;font-weight:bold;margin-left:.4em}
.warn{background:#fff4e0;border-left:4px solid #E69F00;padding:.4em .8em;margin:.6em 0}
.muted{color:#666;font-size:.9em}
figure{margin:.5em 0;display:inline-block;vertical-align:top;max-width:100%}
figure img{max-width:100%;height:auto;border:1px solid #ddd}
figcaption{font-size:.85em;color:#444}
.figs{display:grid;grid-template-columns:repeat(auto-fill,minmax(520px,1fr));gap:1em}
.wide img{max-width:100%}
.params{display:flex;flex-wrap:wrap;gap:1.5em}
nav a{margin-right:.8em}
details pre{background:#f6f6f6;padding:.6em;overflow:auto;max-height:30em;font-size:.8em}
code{background:#f2f2f2;padding:0 .2em}
"""


def _href(path, out_root):
    rel = os.path.relpath(path, out_root).replace(os.sep, "/")
    return urllib.parse.quote(rel)


def _fig_html(out_root, rel_stem, caption, formats):
    img_fmt = "png" if "png" in formats else formats[0]
    src = _href(os.path.join(out_root, f"{rel_stem}.{img_fmt}"), out_root)
    links = " ".join(f'<a href="{_href(os.path.join(out_root, f"{rel_stem}.{f}"), out_root)}">'
                     f'{f.upper()}</a>' for f in formats)
    img = (f'<img src="{src}" alt="{html.escape(caption)}" loading="lazy">'
           if img_fmt in ("png", "svg") else "")
    return (f'<figure>{img}<figcaption>{html.escape(caption)} '
            f'<span class="muted">[{links}]</span></figcaption></figure>')


def _kv_table(pairs):
    rows = "".join(f"<tr><th>{html.escape(k)}</th><td>{v}</td></tr>" for k, v in pairs)
    return f"<table>{rows}</table>"


def build_html(groups, out_root, args, formats, skipped, warnings, elapsed):
    e = html.escape
    parts = ["<!DOCTYPE html>", '<html lang="en"><head><meta charset="utf-8">',
             '<meta name="viewport" content="width=device-width,initial-scale=1">',
             "<title>mindgraph report</title>", f"<style>{CSS}</style></head><body>"]
    nruns = sum(len(g["runs"]) for g in groups)
    nincomplete = sum(len(g["incomplete"]) for g in groups)
    parts.append("<h1>mindgraph report</h1>")
    parts.append(f'<p class="muted">{nruns} run(s) in {len(groups)} experiment group(s); '
                 f"generated {e(datetime.datetime.now().strftime('%Y-%m-%d %H:%M'))} by "
                 f"mindgraph_report.py (training windows of {args.window} episodes; trace of "
                 f"test {args.trace_test}).</p>")
    parts.append('<nav><a href="#summary">summary table</a><a href="#figures">summary '
                 'figures</a><a href="#runs">runs</a><a href="summary.csv">summary.csv</a>'
                 '<a href="summary_runs.csv">summary_runs.csv</a></nav>')
    if nincomplete:
        parts.append(f'<div class="warn"><b>{nincomplete} run(s) are incomplete</b> '
                     '(run.json "completed": false): their numbers cover what was written '
                     'so far.</div>')
    if warnings:
        parts.append('<div class="warn"><b>Warnings</b><ul>' +
                     "".join(f"<li>{e(w)}</li>" for w in warnings) + "</ul></div>")

    # Summary table.
    parts.append('<h2 id="summary">Summary</h2>')
    parts.append('<p class="muted">One row per experiment. With several seeds: mean ± std '
                 'across seeds (sample std). Most-visited station: the station with the most '
                 'test steps (all test episodes and seeds pooled; ties joined by "/"). Test '
                 'survival: test episodes lasting protocol.test_max_steps.</p>')
    head = ["experiment", "model", "metabolism", "world", "seeds", "most-visited station "
            "(test)", "mean test drive D1", "test survival", "training time (s)",
            "steps per second"]
    parts.append("<table><tr>" + "".join(f"<th>{e(h)}</th>" for h in head) + "</tr>")
    for g in groups:
        s = g["stats"]
        nr = len(g["runs"])
        flag = (f'<span class="flag">incomplete: seed {", ".join(map(str, g["incomplete"]))}'
                "</span>" if g["incomplete"] else "")
        k = s["survival_k"]
        if k[0] is None:
            surv = "–"
        else:
            n = "/".join(map(str, s["survival_n"]))
            surv = (f"{_fmt(k[0], 'count')}/{n}" if k[1] is None
                    else f"{k[0]:.1f} ± {k[1]:.1f} / {n}")
            if k[2] < nr:
                surv += f" <span class=muted>({k[2]} of {nr} seeds)</span>"
        anchor = f"run-{g['runs'][0]['out_id']}"
        cls = ' class="incomplete"' if g["incomplete"] else ""
        parts.append(
            f"<tr{cls}><td><a href=\"#{e(anchor)}\">{e(g['key'])}</a>{flag}</td>"
            f"<td>{e(g['model'])}</td><td>{e(g['metabolism_name'])}</td>"
            f"<td>{e(g['world_name'])}</td><td>{e(', '.join(map(str, g['seeds'])))}</td>"
            f"<td>{e(s['most_visited_test'] or '–')}</td>"
            f'<td class="n">{_pm(s["mean_test_drive"], "drive", nr)}</td>'
            f'<td class="n">{surv}</td>'
            f'<td class="n">{_pm(s["train_wall_time_s"], "time", nr)}</td>'
            f'<td class="n">{_pm(s["steps_per_second"], "rate", nr)}</td></tr>')
    parts.append("</table>")

    # Per-run table.
    parts.append("<h3>Per-run numbers</h3><table><tr>" + "".join(
        f"<th>{e(h)}</th>" for h in ["run", "seed", "completed", "most-visited station (test)",
                                     "mean test drive D1", "test survival",
                                     "training time (s)", "steps per second", "folder"])
        + "</tr>")
    for g in groups:
        for r in g["runs"]:
            m, meta = r["metrics"], r["meta"]
            cls = "" if meta["completed"] else ' class="incomplete"'
            surv = "–" if m["survival_k"] is None else f"{m['survival_k']}/{m['survival_n']}"
            parts.append(
                f"<tr{cls}><td><a href=\"#run-{e(r['out_id'])}\">{e(r['out_id'])}</a></td>"
                f'<td class="n">{meta["seed"]}</td>'
                f"<td>{'yes' if meta['completed'] else 'no'}</td>"
                f"<td>{e(m['most_visited_test'] or '–')}</td>"
                f'<td class="n">{_fmt(m["mean_test_drive"], "drive")}</td>'
                f'<td class="n">{surv}</td>'
                f'<td class="n">{_fmt(m["train_wall_time_s"], "time")}</td>'
                f'<td class="n">{_fmt(m["steps_per_second"], "rate")}</td>'
                f"<td><code>{e(os.path.abspath(r['dir']))}</code></td></tr>")
    parts.append("</table>")

    # Summary figures.
    parts.append('<h2 id="figures">Summary figures</h2>')
    parts.append('<p class="muted">Columns: metabolism (slow, regular, fast); rows: model and '
                 'world. Several seeds: mean across seeds, band or error bar ±1 std across '
                 'seeds; one seed: band ±1 std within each window.</p>')
    captions = {
        "summary_training": "Training: reward and steps per episode (paper: training "
                            "figures, one panel per experiment)",
        "summary_heatmaps": "Visits per cell over all training steps (paper: heat maps)",
        "summary_test_drive": "Average drive of each of the test episodes (paper: test "
                              "drive figures)",
    }
    for stem in SUMMARY_FIGURES:
        parts.append('<div class="wide">' + _fig_html(out_root, stem, captions[stem], formats)
                     + "</div>")

    # Runs.
    parts.append('<h2 id="runs">Runs</h2>')
    cap = {"training": "Training: reward and steps per episode",
           "heatmap": "Visits per cell (training)",
           "test_drive": "Average drive of each test episode",
           "test_drive_trace": "Drive over time in one test episode",
           "station_share": "Share of steps spent in each station"}
    for g in groups:
        for r in g["runs"]:
            meta = r["meta"]
            rid = r["out_id"]
            flag = "" if meta["completed"] else '<span class="flag">incomplete</span>'
            parts.append(f'<h3 id="run-{e(rid)}">{e(exp_title(meta, meta["seed"]))}{flag}</h3>')
            parts.append(f'<p class="muted">run id <code>{e(rid)}</code>, folder '
                         f"<code>{e(os.path.abspath(r['dir']))}</code></p>")
            if r["warnings"] or r["missing"]:
                items = [e(w) for w in r["warnings"]]
                if r["missing"]:
                    items.append("not written: " + e(", ".join(r["missing"])))
                parts.append('<div class="warn"><ul>' + "".join(f"<li>{i}</li>" for i in items)
                             + "</ul></div>")
            proto = (f"{meta['episodes']} episodes × ≤ {meta['max_steps']} steps; test "
                     f"{meta['test_episodes']} episodes × ≤ {meta['test_max_steps']} steps")
            world = (f"{meta['width']} × {meta['height']}, metabolism {meta['metabolism']:g} "
                     f"({e(meta['metabolism_name'])}), world {e(meta['world_name'])}, "
                     f"homeostasis {meta['homeostasis']:g}, energy max {meta['energy_max']:g}")
            pairs = [
                ("experiment", e(meta["experiment"])), ("model", e(meta["model"])),
                ("seed", str(meta["seed"])), ("command", e(meta["command"])),
                ("completed", "yes" if meta["completed"] else "no"),
                ("protocol", proto), ("world", world),
                ("wall time", _fmt(meta["wall_time_s"], "time") + " s"),
                ("training wall time", _fmt(meta["train_wall_time_s"], "time") + " s"),
                ("training steps", "–" if meta["train_steps"] is None
                 else f"{meta['train_steps']:,}"),
                ("steps per second", _fmt(meta["steps_per_second"], "rate")),
                ("architecture file", e(meta["architecture_file"] or "–")),
                ("mindgraph version", e(meta["mindgraph_version"] or "–")),
            ]
            st_rows = "".join(
                f"<tr><td>{e(s['name'])}</td><td class=n>{s['x0']}</td><td class=n>{s['y0']}"
                f"</td><td class=n>{s['width']}</td><td class=n>{s['height']}</td>"
                f"<td class=n>{'–' if s['recharge'] is None else format(s['recharge'], 'g')}"
                f"</td><td class=n>"
                f"{'–' if s['pleasure'] is None else format(s['pleasure'], 'g')}</td></tr>"
                for s in meta["stations"])
            stations = ("<table><tr><th>station</th><th>x0</th><th>y0</th><th>width</th>"
                        "<th>height</th><th>recharge</th><th>pleasure</th></tr>"
                        f"{st_rows}</table>")
            parts.append(f'<div class="params">{_kv_table(pairs)}{stations}</div>')
            arch = meta["raw"].get("architecture")
            if arch is not None:
                parts.append("<details><summary>resolved architecture (run.json)</summary>"
                             f"<pre>{e(json.dumps(arch, indent=2))}</pre></details>")
            parts.append('<div class="figs">')
            for stem in FIGURES:
                if stem in skipped.get(rid, {}):
                    parts.append(f'<p class="muted">{e(cap[stem])}: not produced '
                                 f"({e(skipped[rid][stem])}).</p>")
                else:
                    c = cap[stem]
                    if stem == "test_drive_trace" and r["trace"] is not None:
                        c += f" (test {r['trace']['test']})"
                    parts.append(_fig_html(out_root, f"{rid}/{stem}", c, formats))
            parts.append("</div>")
    parts.append(f'<p class="muted">Report written in {elapsed:.1f} s. Figures: '
                 "Okabe-Ito colours, viridis heat maps, 150 dpi.</p>")
    parts.append("</body></html>")
    return "\n".join(parts) + "\n"


# ----------------------------------------------------------------------------------------
# Driver.

def _pool(jobs):
    if jobs <= 1:
        return None
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor
    try:
        ctx = multiprocessing.get_context("fork")
    except ValueError:
        return None
    return ProcessPoolExecutor(max_workers=jobs, mp_context=ctx)


def _map(pool, fn, items):
    if pool is None:
        return [fn(*it) for it in items]
    futs = [pool.submit(fn, *it) for it in items]
    return [f.result() for f in futs]


def parse_args(argv):
    ap = argparse.ArgumentParser(
        prog="mindgraph_report.py",
        description="Figures and an offline HTML page from mindgraph run folders "
                    "(docs/figures.md).")
    ap.add_argument("paths", nargs="+", metavar="RUN_DIR_OR_SWEEP_DIR",
                    help="a run folder (holds run.json) or a folder searched recursively")
    ap.add_argument("--out", default="report", help="output folder (default: ./report)")
    ap.add_argument("--window", type=int, default=100,
                    help="episodes per training window (default: 100)")
    ap.add_argument("--trace-test", type=int, default=0, metavar="N",
                    help="test episode shown in test_drive_trace (default: 0)")
    ap.add_argument("--formats", default="png,svg",
                    help="comma-separated figure formats: png, svg, pdf (default: png,svg)")
    ap.add_argument("--heatmap-scale", choices=("linear", "log"), default="linear",
                    help="colour scale of the heat maps (default: linear, as the paper)")
    ap.add_argument("--jobs", type=int, default=min(4, os.cpu_count() or 1),
                    help="worker processes (default: min(4, CPUs))")
    a = ap.parse_args(argv)
    if a.window < 1:
        ap.error("--window must be >= 1")
    if a.trace_test < 0:
        ap.error("--trace-test must be >= 0")
    fmts = [f.strip().lower() for f in a.formats.split(",") if f.strip()]
    bad = [f for f in fmts if f not in ("png", "svg", "pdf")]
    if not fmts or bad:
        ap.error(f"--formats: unsupported {', '.join(bad) or '(empty)'}; use png, svg, pdf")
    a.formats = list(dict.fromkeys(fmts))
    return a


def main(argv=None):
    t0 = time.time()
    args = parse_args(sys.argv[1:] if argv is None else argv)
    try:
        run_dirs = discover(args.paths)
        out_root = args.out
        if os.path.exists(out_root) and not os.path.isdir(out_root):
            raise ReportError(f"{out_root}: exists and is not a folder")
        pool = _pool(min(args.jobs, len(run_dirs)) if len(run_dirs) > 1 else 1)
        try:
            # 1. Read and check everything before writing anything.
            runs = _map(pool, load_run, [(d, args.trace_test) for d in run_dirs])
            groups = build_groups(runs)
            used = {}
            for g in groups:
                for r in g["runs"]:
                    base = r["run_id"]
                    n = used.get(base, 0) + 1
                    used[base] = n
                    r["out_id"] = base if n == 1 else f"{base}-{n}"
            warnings = []
            for g in groups:
                warnings.extend(g["warnings"])
                for r in g["runs"]:
                    warnings.extend(f"{r['out_id']}: {w}" for w in r["warnings"])
                    if r["out_id"] != r["run_id"]:
                        warnings.append(f"{r['out_id']}: run id {r['run_id']} already used "
                                        f"(folder {r['dir']})")
            for w in warnings:
                sys.stderr.write(f"warning: {w}\n")
            # 2. Figures.
            os.makedirs(out_root, exist_ok=True)
            tasks = []
            for g in groups:
                for r in g["runs"]:
                    rr = dict(r)
                    rr["run_id"] = r["out_id"]
                    tasks.append((rr, out_root, args.window, args.formats,
                                  args.heatmap_scale))
            skipped_list = _map(pool, plot_run, tasks)
            skipped = {t[0]["run_id"]: s for t, s in zip(tasks, skipped_list)}
            _map(pool, plot_summary, [(k, groups, out_root, args.window, args.formats,
                                       args.heatmap_scale) for k in SUMMARY_FIGURES])
        finally:
            if pool is not None:
                pool.shutdown()
        # 3. Tables and the page.
        write_text_atomic(os.path.join(out_root, "summary.csv"),
                          csv_text(SUMMARY_COLS, summary_rows(groups)))
        write_text_atomic(os.path.join(out_root, "summary_runs.csv"),
                          csv_text(RUN_COLS, run_rows(groups, out_root)))
        index = os.path.join(out_root, "index.html")
        page = build_html(groups, out_root, args, args.formats, skipped, warnings,
                          time.time() - t0)
        sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
        import variants  # a sweep folder's grid variants (variants.py, next to this file)
        try:
            page = variants.add_to_page(page, args.paths, out_root, args.formats)
        except variants.VariantError as e:
            raise ReportError(str(e)) from None
        write_text_atomic(index, page)
    except ReportError as e:
        sys.stderr.write(f"mindgraph report: error: {e}\n")
        return EXIT_INPUT
    except KeyboardInterrupt:
        sys.stderr.write("mindgraph report: interrupted\n")
        return 130
    except Exception:  # a bug: say so plainly
        sys.stderr.write("mindgraph report: internal error\n" + traceback.format_exc())
        return 1
    print(os.path.abspath(index))
    return 0


if __name__ == "__main__":
    sys.exit(main())
