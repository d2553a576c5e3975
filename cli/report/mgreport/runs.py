"""One run folder (docs/outputs.md): run.json and the CSVs, read and checked, reduced to
what the figures, tables and findings need.

load_run runs in a worker process; what it returns is pickled back, so the big arrays
(test_trace.csv: 400,000 rows) are reduced here (measures.py) and only the chosen test
episodes' rows are kept.
"""
import json
import os
import zlib

import numpy as np

from . import measures
from .common import ReportError, open_regular, safe_name
from .csvread import read_csv, read_csv_prefixed

TRAIN_COLS = ["episode", "steps", "reward", "discounted_reward", "reward_want",
              "reward_like", "epsilon", "died"]
VISITS_COLS = ["x", "y", "visits"]
TRACE_COLS = ["test", "step", "x", "y", "action", "energy", "drive", "reward"]
TEST_FIXED = ["test", "start_x", "start_y", "steps", "mean_drive", "final_energy"]
CONTRACT_FILES = ("train.csv", "train_visits.csv", "train_station_visits.csv", "test.csv",
                  "test_trace.csv", "weights_last.csv", "weights_best.csv")
# Recorded series (the `record:` section / --record): optional, any number of columns.
TRAIN_RECORD = ("train_record.csv", ["episode"])
TEST_RECORD = ("test_record.csv", ["test", "step"])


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
        with open_regular(path, "r", encoding="utf-8") as f:
            raw = json.load(f)
    except FileNotFoundError:
        raise ReportError(f"{path}: file missing") from None
    except json.JSONDecodeError as e:
        raise ReportError(f"{path}: line {e.lineno}, column {e.colno}: malformed JSON "
                          f"({e.msg})") from None
    except OSError as e:
        raise ReportError(f"{path}: cannot read ({e.strerror or e})") from None
    except UnicodeDecodeError as e:
        raise ReportError(f"{path}: cannot read ({e})") from None
    if not isinstance(raw, dict):
        raise ReportError(f"{path}: the top level should be a JSON object")
    m = {"path": path, "raw": raw}
    m["experiment"] = _need(raw, "experiment", path, "str")
    m["model"] = _need(raw, "model", path, "str")
    m["seed"] = _need(raw, "seed", path, "int")
    m["completed"] = _need(raw, "completed", path, "bool")
    m["command"] = _need(raw, "command", path, "str", required=False) or "run"
    for k in ("episodes", "max_steps", "test_episodes", "test_max_steps"):
        m[k] = _need(raw, "protocol." + k, path, "int")
    m["width"] = _need(raw, "world.width", path, "int")
    m["height"] = _need(raw, "world.height", path, "int")
    if m["width"] < 1 or m["height"] < 1:
        raise ReportError(f"{path}: world.width and world.height must be >= 1")
    m["metabolism"] = _need(raw, "world.metabolism", path, "num")
    m["metabolism_name"] = _need(raw, "world.metabolism_name", path, "str")
    m["world_name"] = _need(raw, "world.world_name", path, "str")
    m["homeostasis"] = _need(raw, "world.homeostasis", path, "num")
    m["energy_max"] = _need(raw, "world.energy_max", path, "num")
    m["stations"] = []
    for i, st in enumerate(_need(raw, "world.stations", path, "list")):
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
        m[k] = _need(raw, k, path, "num", required=False)
    m["train_steps"] = _need(raw, "train_steps", path, "int", required=False)
    if m["steps_per_second"] is None and m["train_steps"] and m["train_wall_time_s"]:
        m["steps_per_second"] = m["train_steps"] / m["train_wall_time_s"]
    m["variant_of"] = variant_identity(raw)
    for k in ("mindgraph_version", "architecture_file"):
        v = raw.get(k)
        m[k] = v if isinstance(v, str) else None
    return m


def _flatten(obj, prefix=""):
    if isinstance(obj, dict):
        out = {}
        for k, v in obj.items():
            out.update(_flatten(v, f"{prefix}{k}."))
        return out
    return {prefix[:-1]: json.dumps(obj, sort_keys=True)}


def variant_identity(raw):
    """What makes two runs of one experiment the same variant, seeds apart: the resolved
    architecture and the protocol (run.json), flattened to {dotted key: JSON text}. Runs of
    one experiment that differ here (a sweep's grid values, another protocol) are grouped
    apart, never pooled as seeds."""
    ident = {"architecture": raw.get("architecture"), "protocol": raw.get("protocol")}
    cfg = raw.get("config") if isinstance(raw.get("config"), dict) else {}
    run = dict(cfg.get("run") or {})
    run.pop("seed", None)
    ident["run"] = run
    ident["record"] = cfg.get("record")
    return _flatten(ident)


def run_id_of(meta):
    rid = f"{meta['experiment']}_seed{meta['seed']}"
    if meta["command"] != "run":
        rid += "_" + meta["command"]
    return safe_name(rid)


def _visits_grid(path, tv, W, H):
    if len(tv) != W * H:
        raise ReportError(f"{path}: {len(tv)} rows, expected width x height = {W * H} "
                          "(one per cell)")
    x, y = tv[:, 0], tv[:, 1]
    badxy = np.flatnonzero((x < 0) | (x >= W) | (y < 0) | (y >= H)
                           | (x != np.floor(x)) | (y != np.floor(y)))
    if badxy.size:
        i = int(badxy[0])
        raise ReportError(f"{path}: line {i + 2}: cell ({x[i]:g}, {y[i]:g}) outside the "
                          f"{W} x {H} grid")
    xi, yi = x.astype(np.int64), y.astype(np.int64)
    flat = xi * H + yi
    if np.unique(flat).size != W * H:
        dup = np.flatnonzero(np.bincount(flat, minlength=W * H) > 1)[0]
        raise ReportError(f"{path}: cell ({dup // H}, {dup % H}) appears more than once")
    grid = np.zeros((H, W))
    grid[yi, xi] = tv[:, 2]
    return grid


def _digest(arr):
    return zlib.crc32(np.ascontiguousarray(arr).tobytes()) if arr is not None else None


def load_run(run_dir, opts):
    """Read and check one run folder. opts: trace_test, record_tests (list or None),
    near_cells, drive_ranges (measures.py)."""
    meta = load_run_json(run_dir)
    names = [s["name"] for s in meta["stations"]]
    W, H = meta["width"], meta["height"]
    r = {"dir": run_dir, "meta": meta, "warnings": [], "missing": [], "names": names,
         "run_id": run_id_of(meta)}
    warn = r["warnings"].append

    def required(fname):
        if not meta["completed"]:
            return False
        return not (fname.startswith("train") and meta["command"] == "evaluate")

    def get(fname, cols):
        p = os.path.join(run_dir, fname)
        if not os.path.exists(p):
            if required(fname):
                raise ReportError(f"{p}: file missing (the run is marked completed)")
            r["missing"].append(fname)
            return None
        return read_csv(p, cols)

    tr = get("train.csv", TRAIN_COLS)
    if tr is not None:
        n = len(tr)
        if n and not np.array_equal(tr[:, 0], np.arange(n)):
            warn("train.csv: the episode column is not 0, 1, 2, ...")
        if meta["completed"] and n != meta["episodes"]:
            warn(f"train.csv: {n} episodes, run.json protocol.episodes is {meta['episodes']}")
        tr = {"steps": tr[:, 1].copy(), "reward": tr[:, 2].copy(), "died": tr[:, 7].copy()}

    tv = get("train_visits.csv", VISITS_COLS)
    visits = None if tv is None else _visits_grid(os.path.join(run_dir, "train_visits.csv"),
                                                  tv, W, H)

    sv = get("train_station_visits.csv", ["episode"] + names)
    station_sums = None
    if sv is not None:
        station_sums = sv[:, 1:].sum(axis=0)
        if tr is not None and len(sv) != len(tr["steps"]):
            warn(f"train_station_visits.csv: {len(sv)} rows, train.csv has {len(tr['steps'])}")

    te = get("test.csv", TEST_FIXED + ["visits_" + n for n in names])
    if te is not None:
        idx = te[:, 0]
        if len(te) and ((idx < 0).any() or (idx != np.floor(idx)).any()
                        or np.unique(idx).size != len(te)):
            raise ReportError(f"{os.path.join(run_dir, 'test.csv')}: the test column must "
                              "hold distinct integer indices >= 0")
        te = te[np.argsort(idx, kind="stable")]
        if meta["completed"] and len(te) != meta["test_episodes"]:
            warn(f"test.csv: {len(te)} tests, run.json protocol.test_episodes is "
                 f"{meta['test_episodes']}")
        if len(te) and te[:, 3].max() > meta["test_max_steps"]:
            warn("test.csv: some tests last longer than protocol.test_max_steps")
        test = {"index": te[:, 0].astype(np.int64), "start_x": te[:, 1], "start_y": te[:, 2],
                "steps": te[:, 3].copy(), "mean_drive": te[:, 4].copy(),
                "visits": te[:, 6:].copy()}
    else:
        test = None

    tt = get("test_trace.csv", TRACE_COLS)
    trace = None
    if tt is not None and len(tt):
        trace = _check_trace(run_dir, tt, test, warn)

    r["train"] = tr
    r["visits"] = visits
    r["train_station_sums"] = station_sums
    r["test"] = test
    r["measures"] = measures.measure_run(meta, tr, visits, station_sums, test, trace, opts)
    # Identity of the test phase, for "these two experiments gave the same results":
    # test.csv whole, and the trace without its reward column (M2's reward includes the
    # liking, so two runs with one trajectory differ there).
    r["test_digest"] = _digest(None if test is None else te)
    r["trace_digest"] = _digest(None if trace is None else trace[:, :7])
    r["behaviour_digest"] = _digest(None if trace is None else _behaviour(meta, trace))
    r["traces"] = _chosen_traces(trace, test, opts, warn, meta)
    r["records"] = _records(run_dir, opts, warn)
    return r


def _behaviour(meta, trace):
    """(test, step, station the agent is in, energy) per step: what two policies that
    differ only in their moves inside a station have in common."""
    W, H = meta["width"], meta["height"]
    table = np.full(W * H, -1.0)
    for j, s in enumerate(meta["stations"]):
        for x in range(max(0, s["x0"]), min(W, s["x0"] + s["width"])):
            for y in range(max(0, s["y0"]), min(H, s["y0"] + s["height"])):
                table[y * W + x] = j
    cell = (np.clip(trace[:, 3], 0, H - 1).astype(np.int64) * W
            + np.clip(trace[:, 2], 0, W - 1).astype(np.int64))
    return np.column_stack([trace[:, 0], trace[:, 1], table[cell], trace[:, 5]])


def _check_trace(run_dir, tt, test, warn):
    ids = tt[:, 0]
    bad = np.flatnonzero((ids < 0) | (ids != np.floor(ids)))
    if bad.size:
        i = int(bad[0])
        raise ReportError(f"{os.path.join(run_dir, 'test_trace.csv')}: line {i + 2}: "
                          f"bad test index {ids[i]:g}")
    if test is not None:
        counts = np.bincount(ids.astype(np.int64))
        mism = [int(t) for t, s in zip(test["index"], test["steps"])
                if (counts[t] if t < len(counts) else 0) != s]
        if mism:
            warn(f"test_trace.csv: the number of rows of test(s) {mism[:5]} differs from "
                 "their steps in test.csv")
    return tt


def _chosen_traces(trace, test, opts, warn, meta):
    """{test index: rows (step, x, y, energy, drive)} of the test drawn in the trace figure."""
    if trace is None:
        return {}
    ids = trace[:, 0].astype(np.int64)
    present = np.unique(ids)
    chosen = opts["trace_test"]
    if chosen not in present:
        warn(f"test_trace.csv: no rows for test {chosen}; the drive trace shows test "
             f"{int(present[0])}")
        chosen = int(present[0])
    rows = trace[ids == chosen]
    rows = rows[np.argsort(rows[:, 1], kind="stable")]
    if test is not None and chosen in test["index"]:
        survived = bool(test["steps"][np.flatnonzero(test["index"] == chosen)[0]]
                        == meta["test_max_steps"])
    else:
        survived = len(rows) == meta["test_max_steps"]
    return {chosen: {"step": rows[:, 1], "x": rows[:, 2], "y": rows[:, 3],
                     "energy": rows[:, 5], "drive": rows[:, 6], "survived": survived}}


def _records(run_dir, opts, warn):
    """The recorded series, when the run wrote them: train_record.csv (per training
    episode, maybe with a stride) and test_record.csv (per test step; only the tests
    opts['record_tests'] names, or the first three, are kept)."""
    out = {}
    fname, prefix = TRAIN_RECORD
    p = os.path.join(run_dir, fname)
    if os.path.exists(p):
        names, arr = read_csv_prefixed(p, prefix)
        ep = arr[:, 0]
        if len(ep) > 1 and np.any(np.diff(ep) <= 0):
            warn(f"{fname}: episodes are not increasing")
        out["train"] = {"names": names, "episode": ep, "values": arr[:, 1:]}
    fname, prefix = TEST_RECORD
    p = os.path.join(run_dir, fname)
    if os.path.exists(p):
        names, arr = read_csv_prefixed(p, prefix)
        ids = arr[:, 0].astype(np.int64)
        present = list(dict.fromkeys(ids.tolist()))  # file order
        want = opts.get("record_tests")
        keep = [t for t in want if t in present] if want else present[:3]
        if want and not keep:
            warn(f"{fname}: none of the tests {want} recorded; showing the first")
            keep = present[:1]
        tests = {}
        for t in keep:
            rows = arr[ids == t]
            rows = rows[np.argsort(rows[:, 1], kind="stable")]
            tests[t] = {"step": rows[:, 1], "values": rows[:, 2:]}
        out["test"] = {"names": names, "tests": tests}
    return out
