"""Run folders of the protocol `episodic` (docs/outputs.md, "Any world: the episodic
protocol's run folder"): any world, described by run.json's world section (its needs, its
places, its own config), so every figure here is generic: nothing assumes a grid, a
station or the paper's energy.

Reading (load_run, read_all) checks everything before anything is drawn: a missing
column, a NaN or a fraction where a count is expected, a place index outside the world
are ReportErrors naming the file and the line, like the grid folders' (csvread.py).

Figures, per experiment (its seeds pooled), under OUT/episodic/<experiment>/:
  training     reward and steps per training episode (window means; several seeds: mean
               ± std across seeds, each seed thin)
  needs        each need's mean level per training episode, with its homeostasis line
  place_share  the share of steps spent inside each place: over training (window means)
               and, as bars, over all training and all test steps
  test         per test start: steps, survival, mean drive and each need's mean level
  test_trace   each need's level over one test episode (--trace-test), each seed
  train_record, test_record   the recorded memories, when the run recorded any
               (fig_records.py, as for the grid runs)
  arena        an arena world's picture with the robot's training and test trajectories
               (train_world.csv, test_world.csv; fig_arena.py)
"""
import json
import os

import numpy as np

from . import recorded
from .common import ReportError, mean_std, nat_key, open_regular, safe_name
from .csvread import read_csv
from .runs import _lookup as runs_lookup, _need, _records

PROTOCOL = "episodic"
FIG_DIR = "episodic"
TRAIN_FIXED = ["episode", "steps", "reward", "discounted_reward", "epsilon", "died",
               "truncated"]
TEST_FIXED = ["test", "start", "steps", "reward", "died", "truncated", "mean_drive"]
TRACE_FIXED = ["test", "step", "action", "reward"]
FIGURES = ("arena", "training", "needs", "place_share", "test", "test_trace", "train_record",
           "test_record")
CAPTIONS = {
    "arena": "The arena (walls, obstacles, patches by kind) with the robot's trajectories: "
             "training episodes (the first, the middle and the last) and the first test "
             "episodes, each seed",
    "training": "Training: reward and steps per episode",
    "needs": "Training: each need's mean level per episode, with its homeostasis level",
    "place_share": "Share of steps spent inside each place, over training and in the "
                   "training and test phases",
    "test": "Test phase per start: steps, survival, mean drive, mean need levels",
    "test_trace": "Each need's level over one test episode, each seed",
    "train_record": "Recorded values per training episode (train_record.csv)",
    "test_record": "Recorded values over test episodes (test_record.csv)",
}


def protocol_name(run_dir):
    """run.json's protocol.name, or None when it cannot be read (load_run says why)."""
    try:
        with open_regular(os.path.join(run_dir, "run.json"), encoding="utf-8") as f:
            meta = json.load(f)
    except (OSError, ValueError):
        return None
    proto = meta.get("protocol") if isinstance(meta, dict) else None
    return proto.get("name") if isinstance(proto, dict) else None


def is_episodic(run_dir):
    return protocol_name(run_dir) == PROTOCOL


# ---------------------------------------------------------------------------- reading

def _column_name(path, key, name):
    if not isinstance(name, str) or not name or "," in name or name != name.strip():
        raise ReportError(f"{path}: {key} '{name}' cannot be a CSV column name")
    return name


def load_run_json(run_dir):
    path = os.path.join(run_dir, "run.json")
    try:
        with open_regular(path, "r", encoding="utf-8") as f:
            raw = json.load(f)
    except FileNotFoundError:
        raise ReportError(f"{path}: file missing") from None
    except OSError as e:  # a FIFO, a device, a folder: never waited on
        raise ReportError(f"{path}: {e.strerror}") from None
    except json.JSONDecodeError as e:
        raise ReportError(f"{path}: line {e.lineno}, column {e.colno}: malformed JSON "
                          f"({e.msg})") from None
    if not isinstance(raw, dict):
        raise ReportError(f"{path}: the top level should be a JSON object")
    m = {"path": path, "raw": raw, "protocol": PROTOCOL}
    m["experiment"] = _need(raw, "experiment", path, "str")
    m["model"] = _need(raw, "model", path, "str", required=False) or "–"
    m["seed"] = _need(raw, "seed", path, "int")
    m["completed"] = _need(raw, "completed", path, "bool")
    m["command"] = _need(raw, "command", path, "str", required=False) or "run"
    for k in ("episodes", "max_steps", "test_episodes", "test_max_steps"):
        m[k] = _need(raw, "protocol." + k, path, "int")
    m["actions"] = _need(raw, "world.actions", path, "int")
    m["observation_size"] = _need(raw, "world.observation_size", path, "int", required=False)
    m["test_starts"] = _need(raw, "world.test_starts", path, "int", required=False)
    m["needs"] = []
    for i, nd in enumerate(_need(raw, "world.needs", path, "list")):
        key = f"world.needs[{i}]"
        if not isinstance(nd, dict):
            raise ReportError(f"{path}: {key} should be an object")
        need = {"name": _column_name(path, key + ".name",
                                     _need(nd, "name", f"{path}: {key}", "str"))}
        for k in ("max", "min", "homeostasis"):
            need[k] = _need(nd, k, f"{path}: {key}", "num", required=False)
        m["needs"].append(need)
    m["places"] = [_column_name(path, f"world.places[{i}]", p) for i, p in
                   enumerate(_need(raw, "world.places", path, "list"))]
    for what, names in (("needs", [n["name"] for n in m["needs"]]), ("places", m["places"])):
        if len(set(names)) != len(names):
            raise ReportError(f"{path}: world.{what}: duplicate names {names}")
    config = raw["world"].get("config")
    if config is not None and not isinstance(config, dict):
        raise ReportError(f"{path}: key 'world.config' should be an object")
    m["world_config"] = config or {}
    wtype = m["world_config"].get("type")
    if not (isinstance(wtype, str) and wtype):  # a world whose description omits its type:
        wtype, _ = runs_lookup(raw, "architecture.world.type")  # the file's world section
    m["world_type"] = wtype if isinstance(wtype, str) and wtype else "unnamed"
    m["diverged"] = raw.get("diverged")
    for k in ("wall_time_s", "train_wall_time_s", "steps_per_second"):
        m[k] = _need(raw, k, path, "num", required=False)
    m["train_steps"] = _need(raw, "train_steps", path, "int", required=False)
    for k in ("mindgraph_version", "architecture_file"):
        v = raw.get(k)
        m[k] = v if isinstance(v, str) else None
    return m


def _check_counts(path, arr, columns, names, low=0, high=None):
    """The named columns hold whole numbers in [low, high]: the first that does not is
    named with its line (the header is line 1) and column."""
    for name in names:
        j = columns.index(name)
        col = arr[:, j]
        hi = high(name) if callable(high) else high
        bad = ~np.isfinite(col) | (col != np.floor(col)) | (col < low)
        if hi is not None:
            bad |= col > hi
        idx = np.flatnonzero(bad)
        if idx.size:
            i = int(idx[0])
            rng = f"{low}..{hi:g}" if hi is not None else f">= {low}"
            raise ReportError(f"{path}: line {i + 2}: column {j + 1} ({name}): expected a "
                              f"whole number {rng}, got '{col[i]:g}'")


def _check_within(path, arr, columns, part, whole):
    """Column `part` <= column `whole` on every line (steps inside a place <= steps)."""
    jp, jw = columns.index(part), columns.index(whole)
    idx = np.flatnonzero(arr[:, jp] > arr[:, jw])
    if idx.size:
        i = int(idx[0])
        raise ReportError(f"{path}: line {i + 2}: column {jp + 1} ({part}) is "
                          f"{arr[i, jp]:g}, more than {whole} ({arr[i, jw]:g})")


def _columns(meta, fixed, per_need=("mean_", "final_"), places=True):
    cols = list(fixed)
    for prefix in per_need:
        cols += [prefix + n["name"] for n in meta["needs"]]
    if places:
        cols += ["in_" + p for p in meta["places"]]
    return cols


def load_run(run_dir, opts):
    """One episodic run folder, read and checked. opts: trace_test, record_tests."""
    meta = load_run_json(run_dir)
    r = {"dir": run_dir, "meta": meta, "warnings": [], "missing": [],
         "run_id": safe_name(f"{meta['experiment']}_seed{meta['seed']}"
                             + ("" if meta["command"] == "run" else "_" + meta["command"]))}
    warn = r["warnings"].append
    if meta["diverged"]:
        warn(f"the run diverged: {json.dumps(meta['diverged'])[:160]}")
    places = ["in_" + p for p in meta["places"]]

    def get(fname, cols):
        p = os.path.join(run_dir, fname)
        if not os.path.exists(p):
            needed = meta["completed"] and not (fname.startswith("train")
                                                and meta["command"] == "evaluate")
            if needed:
                raise ReportError(f"{p}: file missing (the run is marked completed)")
            r["missing"].append(fname)
            return None, p
        return read_csv(p, cols), p

    cols = _columns(meta, TRAIN_FIXED)
    tr, p = get("train.csv", cols)
    if tr is not None:
        _check_counts(p, tr, cols, ["episode", "steps"] + places)
        _check_counts(p, tr, cols, ["died", "truncated"], high=1)
        for c in places:
            _check_within(p, tr, cols, c, "steps")
        if len(tr) and not np.array_equal(tr[:, 0], np.arange(len(tr))):
            warn("train.csv: the episode column is not 0, 1, 2, ...")
        if meta["completed"] and len(tr) != meta["episodes"]:
            warn(f"train.csv: {len(tr)} episodes, run.json protocol.episodes is "
                 f"{meta['episodes']}")
        k = len(meta["needs"])
        tr = {"steps": tr[:, 1].copy(), "reward": tr[:, 2].copy(), "died": tr[:, 5].copy(),
              "mean": tr[:, 7:7 + k].copy(), "in": tr[:, 7 + 2 * k:].copy()}

    cols = _columns(meta, TEST_FIXED)
    te, p = get("test.csv", cols)
    if te is not None:
        starts_hi = meta["test_starts"] - 1 if meta["test_starts"] else None
        _check_counts(p, te, cols, ["test", "steps"] + places)
        _check_counts(p, te, cols, ["start"], high=starts_hi)
        _check_counts(p, te, cols, ["died", "truncated"], high=1)
        for c in places:
            _check_within(p, te, cols, c, "steps")
        if np.unique(te[:, 0]).size != len(te):
            raise ReportError(f"{p}: the test column must hold distinct indices")
        te = te[np.argsort(te[:, 0], kind="stable")]
        if meta["completed"] and len(te) != meta["test_episodes"]:
            warn(f"test.csv: {len(te)} tests, run.json protocol.test_episodes is "
                 f"{meta['test_episodes']}")
        k = len(meta["needs"])
        te = {"index": te[:, 0].astype(np.int64), "start": te[:, 1].astype(np.int64),
              "steps": te[:, 2].copy(), "died": te[:, 4].copy(),
              "mean_drive": te[:, 6].copy(), "mean": te[:, 7:7 + k].copy(),
              "in": te[:, 7 + 2 * k:].copy()}

    cols = TRACE_FIXED + [n["name"] for n in meta["needs"]] + ["place"]
    tt, p = get("test_trace.csv", cols)
    trace = None
    if tt is not None:
        _check_counts(p, tt, cols, ["test", "step"])
        _check_counts(p, tt, cols, ["action"], high=meta["actions"] - 1)
        _check_counts(p, tt, cols, ["place"], low=-1, high=len(meta["places"]) - 1)
        if len(tt):
            trace = _chosen_trace(tt, opts.get("trace_test", 0), warn, len(meta["needs"]))
    r["train"], r["test"], r["trace"] = tr, te, trace
    r["records"] = _records(run_dir, opts, warn)
    r["arena"] = _arena(run_dir, meta, warn)
    return r


def _arena(run_dir, meta, warn):
    """An arena run's picture and trajectories (fig_arena.py), None for another world."""
    from . import fig_arena
    world = meta["raw"].get("world")
    pic = fig_arena.picture_of(world, meta["path"])
    if pic is None:
        return None
    train = fig_arena.load_trajectories(run_dir, world, "episode")
    test = fig_arena.load_trajectories(run_dir, world, "test")
    if train is None and test is None:
        warn("an arena run without train_world.csv or test_world.csv (written by mindgraph "
             "since the arena's live page): the arena is drawn without trajectories")
    return {"picture": pic, "train": train, "test": test}


def _chosen_trace(tt, chosen, warn, k):
    ids = tt[:, 0].astype(np.int64)
    present = np.unique(ids)
    if chosen not in present:
        warn(f"test_trace.csv: no rows for test {chosen}; the trace shows test "
             f"{int(present[0])}")
        chosen = int(present[0])
    rows = tt[ids == chosen]
    rows = rows[np.argsort(rows[:, 1], kind="stable")]
    return {"test": chosen, "step": rows[:, 1], "levels": rows[:, 4:4 + k],
            "place": rows[:, 4 + k]}


def build_groups(runs):
    """Runs of one experiment (and command) pooled over their seeds. Runs whose world
    differs (other needs or places) from the group's first are left out, with a warning:
    their columns cannot be pooled."""
    by_key = {}
    for r in runs:
        m = r["meta"]
        key = m["experiment"] + ("" if m["command"] == "run" else f" ({m['command']})")
        by_key.setdefault(key, []).append(r)
    out = []
    for key in sorted(by_key, key=nat_key):
        rs = sorted(by_key[key], key=lambda r: (r["meta"]["seed"], r["dir"]))
        m0 = rs[0]["meta"]
        sig = ([n["name"] for n in m0["needs"]], m0["places"])
        warnings = []
        kept = []
        for r in rs:
            m = r["meta"]
            if ([n["name"] for n in m["needs"]], m["places"]) != sig:
                warnings.append(f"{key}: seed {m['seed']} ({r['dir']}) has other needs or "
                                "places than the first run; left out of the figures")
            else:
                kept.append(r)
        if len({r["meta"]["seed"] for r in kept}) != len(kept):
            warnings.append(f"{key}: the same seed appears in several run folders")
        for r in kept:
            warnings.extend(f"{r['run_id']}: {w}" for w in r["warnings"])
        out.append({"key": key, "id": safe_name(key), "runs": kept, "protocol": PROTOCOL,
                    "experiment": m0["experiment"], "model": m0["model"],
                    "command": m0["command"], "world_type": m0["world_type"],
                    "needs": m0["needs"], "places": m0["places"],
                    "seeds": [r["meta"]["seed"] for r in kept], "warnings": warnings,
                    "incomplete": [r["meta"]["seed"] for r in kept
                                   if not r["meta"]["completed"]]})
    return out


def read_all(run_dirs, opts):
    return build_groups([load_run(d, opts) for d in run_dirs])


# ---------------------------------------------------------------------------- numbers

def window_stats(values, w):
    """(x, mean, std) over consecutive windows of w values, NaN-aware (an episode of no
    steps has no mean level); the last window may be shorter."""
    n = len(values)
    x, mean, std = [], [], []
    with np.errstate(all="ignore"), recorded._quiet():
        for i in range(0, n, w):
            blk = values[i:i + w]
            x.append(i + (len(blk) - 1) / 2.0)
            mean.append(np.nanmean(blk))
            std.append(np.nanstd(blk))
    return np.array(x), np.array(mean), np.array(std)


def seed_series(rs, values_of, w):
    """Window means of each seed over the episodes all have: (x, M [seeds, windows], mean,
    band, band label). One seed: the band is the std within each window."""
    n = min(len(values_of(r)) for r in rs)
    x, means, stds = None, [], []
    for r in rs:
        x, m, s = window_stats(values_of(r)[:n], w)
        means.append(m)
        stds.append(s)
    M = np.array(means)
    if len(rs) == 1:
        return x, M, M[0], stds[0], f"±1 std within windows of {w} episodes"
    with np.errstate(all="ignore"), recorded._quiet():
        return (x, M, np.nanmean(M, axis=0), np.nanstd(M, axis=0, ddof=1),
                f"±1 std across {len(rs)} seeds")


def share_windows(r, j, w):
    """Steps inside place j over the steps of each window of training episodes."""
    t = r["train"]
    n = len(t["steps"])
    out = []
    for i in range(0, n, w):
        s = t["steps"][i:i + w].sum()
        out.append(t["in"][i:i + w, j].sum() / s if s else np.nan)
    return np.array(out)


def phase_shares(rs, phase):
    """[(mean, std or None)] per place: the share of the phase's steps inside it, over
    the seeds."""
    out = []
    have = [r for r in rs if r[phase] is not None and r[phase]["steps"].sum() > 0]
    if not have:
        return None
    nplaces = have[0][phase]["in"].shape[1]
    for j in range(nplaces):
        vals = [float(r[phase]["in"][:, j].sum() / r[phase]["steps"].sum()) for r in have]
        m, s, _ = mean_std(vals)
        out.append((m, s))
    return out


def test_by_start(rs):
    """{starts, steps, survived, drive, levels [need]}: per test start, the mean over the
    tests from it, then (mean, std) over the seeds."""
    have = [r for r in rs if r["test"] is not None and len(r["test"]["index"])]
    if not have:
        return None
    starts = sorted({int(s) for r in have for s in r["test"]["start"]})
    k = have[0]["test"]["mean"].shape[1]

    def per_start(get):
        rows = []
        for r in have:
            t = r["test"]
            v = get(t)
            with np.errstate(all="ignore"), recorded._quiet():
                rows.append([np.nanmean(v[t["start"] == s]) if (t["start"] == s).any()
                             else np.nan for s in starts])
        A = np.array(rows)
        with np.errstate(all="ignore"), recorded._quiet():
            return (np.nanmean(A, axis=0),
                    np.nanstd(A, axis=0, ddof=1) if len(A) > 1 else None)

    return {"starts": starts, "n_seeds": len(have),
            "steps": per_start(lambda t: t["steps"]),
            "survived": per_start(lambda t: 100.0 * (1.0 - t["died"])),
            "drive": per_start(lambda t: t["mean_drive"]),
            "levels": [per_start(lambda t, j=j: t["mean"][:, j]) for j in range(k)]}


def run_summary(r):
    """The numbers of one run on the page: tests, survived, mean test drive."""
    t = r["test"]
    if t is None or not len(t["index"]):
        return {"tests": None, "survived": None, "drive": None}
    return {"tests": len(t["index"]), "survived": int((t["died"] == 0).sum()),
            "drive": float(np.nanmean(t["mean_drive"])) if np.isfinite(
                t["mean_drive"]).any() else None}


# ---------------------------------------------------------------------------- figures

def _title(g, what):
    from .common import exp_title, seeds_text
    return f"{exp_title(g)}, {seeds_text(g)}\n{what}"


def _train_runs(g):
    return [r for r in g["runs"] if r["train"] is not None and len(r["train"]["steps"])]


def _band_plot(ax, x, M, mean, band, colour, label, lo=None, hi=None):
    a, b = mean - band, mean + band
    if lo is not None:
        a = np.maximum(a, lo)
    if hi is not None:
        b = np.minimum(b, hi)
    ax.fill_between(x, a, b, color=colour, alpha=0.22, lw=0, label=label)
    if len(M) > 1:
        for k, row in enumerate(M):
            ax.plot(x, row, color=colour, lw=0.5, alpha=0.45,
                    label="each seed" if k == 0 else None)
    ax.plot(x, mean, color=colour, lw=1.4,
            label="mean of the seeds" if len(M) > 1 else "window mean")


def fig_training(g, window):
    import matplotlib.pyplot as plt
    from .fig_training import effective_window
    from .style import C_REWARD, C_STEPS
    rs = _train_runs(g)
    n = min(len(r["train"]["steps"]) for r in rs)
    w = effective_window(n, window)
    max_steps = rs[0]["meta"]["max_steps"]
    fig, axes = plt.subplots(2, 1, figsize=(7.2, 5.2), sharex=True, layout="constrained")
    for ax, key, label, colour in ((axes[0], "reward", "reward per episode", C_REWARD),
                                   (axes[1], "steps", "steps per episode", C_STEPS)):
        x, M, mean, band, blabel = seed_series(rs, lambda r, k=key: r["train"][k], w)
        if key == "steps":
            _band_plot(ax, x, M, mean, band, colour, blabel, lo=0, hi=max_steps)
            ax.axhline(max_steps, color="0.4", lw=0.8, ls="--",
                       label=f"max_steps = {max_steps}")
            ax.set_ylim(0, max_steps * 1.05)
        else:
            _band_plot(ax, x, M, mean, band, colour, blabel)
            ax.axhline(0, color="0.55", lw=0.6)
        ax.set_ylabel(label)
        ax.set_xlim(0, max(float(x[-1]), 1.0))
        ax.legend(loc="best", fontsize=7)
    axes[-1].set_xlabel("episode")
    fig.suptitle(_title(g, f"training, means over windows of {w} episodes"))
    return fig


def fig_needs(g, window):
    import matplotlib.pyplot as plt
    from .fig_training import effective_window
    from .style import SERIES_COLOURS
    rs = _train_runs(g)
    needs = g["needs"]
    n = min(len(r["train"]["steps"]) for r in rs)
    w = effective_window(n, window)
    fig, axes = plt.subplots(len(needs), 1, figsize=(7.2, 1.2 + 2.2 * len(needs)),
                             sharex=True, squeeze=False, layout="constrained")
    for j, need in enumerate(needs):
        ax = axes[j, 0]
        colour = SERIES_COLOURS[j % len(SERIES_COLOURS)]
        x, M, mean, band, blabel = seed_series(rs, lambda r: r["train"]["mean"][:, j], w)
        _band_plot(ax, x, M, mean, band, colour, blabel, lo=need["min"], hi=need["max"])
        if need["homeostasis"] is not None:
            ax.axhline(need["homeostasis"], color="0.25", lw=0.9, ls="--",
                       label=f"homeostasis = {need['homeostasis']:g}")
        lims = [v for v in (need["min"], need["max"]) if v is not None]
        if len(lims) == 2 and lims[1] > lims[0]:
            pad = 0.04 * (lims[1] - lims[0])
            ax.set_ylim(lims[0] - pad, lims[1] + pad)
        ax.set_ylabel(f"{need['name']}\n(episode mean)")
        ax.set_xlim(0, max(float(x[-1]), 1.0))
        ax.legend(loc="best", fontsize=7)
    axes[-1, 0].set_xlabel("episode")
    fig.suptitle(_title(g, f"mean level of each need per training episode, means over "
                           f"windows of {w} episodes"))
    return fig


def fig_place_share(g, window):
    import matplotlib.pyplot as plt
    from .fig_training import effective_window
    from .style import C_TEST, C_TRAIN, STATION_COLOURS
    places = g["places"]
    rs = _train_runs(g)
    fig, (ax0, ax1) = plt.subplots(1, 2, figsize=(10.0, 3.6), layout="constrained",
                                   gridspec_kw={"width_ratios": [1.6, 1]})
    if rs:
        n = min(len(r["train"]["steps"]) for r in rs)
        w = effective_window(n, window)
        for j, p in enumerate(places):
            colour = STATION_COLOURS[j % len(STATION_COLOURS)]
            S = np.array([100.0 * share_windows(dict(r, train={
                k: v[:n] for k, v in r["train"].items()}), j, w) for r in rs])
            x = np.arange(S.shape[1]) * w + (w - 1) / 2.0
            with np.errstate(all="ignore"), recorded._quiet():
                mean = np.nanmean(S, axis=0)
            if len(S) > 1:
                with np.errstate(all="ignore"), recorded._quiet():
                    band = np.nanstd(S, axis=0, ddof=1)
                ax0.fill_between(x, np.maximum(mean - band, 0), np.minimum(mean + band, 100),
                                 color=colour, alpha=0.2, lw=0)
            ax0.plot(x, mean, color=colour, lw=1.4, label=p)
        ax0.set_xlabel("episode")
        ax0.set_ylabel("% of the steps inside")
        ax0.set_title(f"training, windows of {w} episodes"
                      + (f" (mean ± std across {len(rs)} seeds)" if len(rs) > 1 else ""),
                      loc="left", fontsize=8)
        ax0.set_ylim(0, None)
        ax0.legend(loc="best", fontsize=7)
    else:
        from .style import no_data
        no_data(ax0, "no training episodes")
    xs = np.arange(len(places))
    width = 0.38
    top = 0.0
    for off, phase, colour, label in ((-width / 2, "train", C_TRAIN, "training"),
                                      (width / 2, "test", C_TEST, "test")):
        sh = phase_shares(g["runs"], phase)
        if sh is None:
            continue
        means = [100 * m for m, _ in sh]
        errs = [0 if s is None else 100 * s for _, s in sh]
        ax1.bar(xs + off, means, width, color=colour, label=label,
                yerr=errs if any(errs) else None, capsize=3)
        top = max([top] + [m + s for m, s in zip(means, errs)])
    ax1.set_ylim(0, max(top, 1.0) * 1.3)  # room for the legend above the bars
    ax1.set_xticks(xs)
    ax1.set_xticklabels(places)
    ax1.set_ylabel("% of the phase's steps inside")
    ax1.set_title("all steps of each phase", loc="left", fontsize=8)
    ax1.legend(loc="upper center", ncol=2, fontsize=7)
    fig.suptitle(_title(g, "share of steps spent inside each place"))
    return fig


def fig_test(g):
    import matplotlib.pyplot as plt
    from .style import C_BAND, C_PER_STEP, C_STEPS, SERIES_COLOURS
    d = test_by_start(g["runs"])
    m0 = g["runs"][0]["meta"]
    panels = [("steps", "steps per test", C_STEPS), ("survived", "% of tests survived", C_BAND),
              ("drive", "mean drive", C_PER_STEP)]  # not the first need's colour
    panels += [(("levels", j), f"mean {need['name']}", SERIES_COLOURS[j % len(SERIES_COLOURS)])
               for j, need in enumerate(g["needs"])]
    ncol = 2
    nrow = (len(panels) + 1) // 2
    fig, axes = plt.subplots(nrow, ncol, figsize=(10.0, 1.0 + 2.3 * nrow), squeeze=False,
                             sharex=True, layout="constrained")
    for j in range(len(panels), nrow * ncol):
        axes[j // ncol, j % ncol].set_visible(False)
    x = np.arange(len(d["starts"]))
    for p, (key, label, colour) in enumerate(panels):
        ax = axes[p // ncol, p % ncol]
        mean, std = d[key[0]][key[1]] if isinstance(key, tuple) else d[key]
        ax.bar(x, mean, 0.8, color=colour, yerr=std, capsize=2 if std is not None else 0,
               error_kw={"lw": 0.7})
        if key == "steps":
            ax.axhline(m0["test_max_steps"], color="0.4", lw=0.8, ls="--",
                       label=f"test_max_steps = {m0['test_max_steps']}")
            ax.set_ylim(0, m0["test_max_steps"] * 1.18)  # the legend above the line
            ax.legend(loc="upper right", fontsize=7)
        if key == "survived":
            ax.set_ylim(0, 105)
        if isinstance(key, tuple):
            need = g["needs"][key[1]]
            if need["homeostasis"] is not None:
                ax.axhline(need["homeostasis"], color="0.25", lw=0.9, ls="--",
                           label=f"homeostasis = {need['homeostasis']:g}")
                ax.legend(loc="best", fontsize=7)
        ax.set_ylabel(label)
    step = max(1, len(x) // 20)
    for c in range(ncol):
        col_axes = [axes[rw, c] for rw in range(nrow) if axes[rw, c].get_visible()]
        if col_axes:
            col_axes[-1].set_xticks(x[::step])
            col_axes[-1].set_xticklabels([str(s) for s in d["starts"][::step]])
            col_axes[-1].set_xlabel("test start")
            col_axes[-1].tick_params(labelbottom=True)
    seeds = (f"mean over the tests from each start, then ± std across {d['n_seeds']} seeds"
             if d["n_seeds"] > 1 else "mean over the tests from each start")
    fig.suptitle(_title(g, f"test phase per start ({seeds})"))
    return fig


def fig_test_trace(g):
    import matplotlib.pyplot as plt
    from .style import SERIES_COLOURS
    rs = [r for r in g["runs"] if r["trace"] is not None]
    needs = g["needs"]
    fig, axes = plt.subplots(len(needs), 1, figsize=(7.2, 1.2 + 2.0 * len(needs)),
                             sharex=True, squeeze=False, layout="constrained")
    for j, need in enumerate(needs):
        ax = axes[j, 0]
        for k, r in enumerate(rs):
            t = r["trace"]
            ax.plot(t["step"], t["levels"][:, j], lw=1.0,
                    color=SERIES_COLOURS[k % len(SERIES_COLOURS)],
                    label=f"seed {r['meta']['seed']}, test {t['test']}")
        if need["homeostasis"] is not None:
            ax.axhline(need["homeostasis"], color="0.25", lw=0.9, ls="--",
                       label=f"homeostasis = {need['homeostasis']:g}")
        ax.set_ylabel(need["name"])
        ax.legend(loc="best", fontsize=7)
    axes[-1, 0].set_xlabel("step")
    fig.suptitle(_title(g, "each need's level over one test episode (test_trace.csv)"))
    return fig


def group_figures(g, out_dir, args):
    """{stem: None if written, else why not}."""
    from . import fig_records
    from .style import save_fig
    os.makedirs(out_dir, exist_ok=True)
    produced = {}

    def put(stem, make, why_not):
        if why_not:
            produced[stem] = why_not
            return
        save_fig(make(), out_dir, stem, args.formats)
        produced[stem] = None

    from . import fig_arena
    if fig_arena.has_arena(g):
        put("arena", lambda: fig_arena.fig_arena(g), None)
    has_train = bool(_train_runs(g))
    no_train = "no training episodes (train.csv missing or empty)"
    put("training", lambda: fig_training(g, args.window), None if has_train else no_train)
    put("needs", lambda: fig_needs(g, args.window),
        "the world has no needs" if not g["needs"] else None if has_train else no_train)
    has_steps = (phase_shares(g["runs"], "train") is not None
                 or phase_shares(g["runs"], "test") is not None)
    put("place_share", lambda: fig_place_share(g, args.window),
        "the world has no places" if not g["places"]
        else None if has_steps else "no steps (train.csv and test.csv missing or empty)")
    put("test", lambda: fig_test(g),
        None if test_by_start(g["runs"]) is not None
        else "no test episodes (test.csv missing or empty)")
    put("test_trace", lambda: fig_test_trace(g),
        "the world has no needs" if not g["needs"]
        else None if any(r["trace"] is not None for r in g["runs"])
        else "no test steps (test_trace.csv missing or empty)")
    if fig_records.has_train_record(g):
        put("train_record", lambda: fig_records.fig_train_record(g, args.window), None)
    if fig_records.has_test_record(g):
        put("test_record", lambda: fig_records.fig_test_record(g), None)
    return produced
