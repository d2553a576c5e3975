"""Multi-agent run folders (docs/multi-agent.md, docs/outputs.md "Several agents"): the
per-agent figures and the interaction figures.

A multi-agent folder holds run.json (protocol.name "multi_agent", an "agents" list),
interactions.csv and agents/<name>/ with the single-agent files. Figures, per run folder,
under OUT/multi_agent/<experiment>_seed<seed>/:
  stations_training  who holds which station over training (steps held per episode,
                     windowed), one panel per station, one line per agent
  test_shares        each agent's share of test steps in each station
  conflicts          per training episode (windowed): contested steps (summed over the
                     stations), denied steps per agent, encounters
  training           per agent: steps per episode and reward per step (windowed)
Everything is read and checked before anything is drawn; a bad file is a ReportError
naming it.
"""
import csv
import json
import math
import os

from .common import ReportError, open_regular, write_text_atomic

FIGURES = ("stations_training", "test_shares", "conflicts", "training")


def is_multi_agent(run_dir):
    try:
        with open_regular(os.path.join(run_dir, "run.json"), encoding="utf-8") as f:
            meta = json.load(f)
    except (OSError, ValueError):
        return False
    return isinstance(meta, dict) and isinstance(meta.get("protocol"), dict) and \
        meta["protocol"].get("name") == "multi_agent"


def _rows(path):
    try:
        with open_regular(path, newline="", encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        raise ReportError(f"{path}: cannot read ({e.strerror})") from None
    return rows


def _num(path, row, key):
    try:
        v = float(row[key])
    except (KeyError, TypeError, ValueError):
        raise ReportError(f"{path}: column '{key}' missing or not a number") from None
    if not math.isfinite(v):
        raise ReportError(f"{path}: column '{key}': not a finite number: '{row[key]}', "
                          f"expected a number (NaN and infinity are not values of a run "
                          f"file)")
    return v


def load(run_dir):
    """The run's agents, stations and interaction rows, checked."""
    path = os.path.join(run_dir, "run.json")
    try:
        with open_regular(path, encoding="utf-8") as f:
            meta = json.load(f)
    except OSError as e:
        raise ReportError(f"{path}: cannot read ({e.strerror})") from None
    if not meta.get("completed"):
        raise ReportError(f"{path}: the run is not complete")
    agents = [a["name"] for a in meta.get("agents", [])]
    stations = [s["name"] for s in meta.get("world", {}).get("stations", [])]
    if not agents:
        raise ReportError(f"{path}: no agents listed")
    ipath = os.path.join(run_dir, "interactions.csv")
    inter = _rows(ipath)
    train_rows = [r for r in inter if r.get("phase") == "train"]
    n_train = int(meta["protocol"]["episodes"])
    if len(train_rows) != n_train * len(stations):
        raise ReportError(f"{ipath}: {len(train_rows)} training rows, expected "
                          f"{n_train} episodes x {len(stations)} stations")
    run = {"dir": run_dir, "meta": meta, "agents": agents, "stations": stations,
           "episodes": n_train, "held": {}, "denied": {}, "contested": [0.0] * n_train,
           "encounters": [0.0] * n_train, "train": {}, "test": {}}
    for a in agents:
        run["held"][a] = {s: [0.0] * n_train for s in stations}
        run["denied"][a] = [0.0] * n_train
    for r in train_rows:
        e = int(_num(ipath, r, "episode"))
        s = r["station"]
        if s not in stations or not 0 <= e < n_train:
            raise ReportError(f"{ipath}: row of episode {e}, station {s} outside the run")
        run["contested"][e] += _num(ipath, r, "contested_steps")
        run["encounters"][e] = _num(ipath, r, "encounters")
        for a in agents:
            run["held"][a][s][e] = _num(ipath, r, f"held_{a}")
            run["denied"][a][e] += _num(ipath, r, f"denied_{a}")
    for a in agents:
        folder = os.path.join(run_dir, "agents", a)
        tpath = os.path.join(folder, "train.csv")
        rows = _rows(tpath)
        if len(rows) != n_train:
            raise ReportError(f"{tpath}: {len(rows)} episodes, run.json says {n_train}")
        run["train"][a] = [(_num(tpath, r, "steps"), _num(tpath, r, "reward")) for r in rows]
        spath = os.path.join(folder, "test.csv")
        rows = _rows(spath)
        totals = {s: sum(_num(spath, r, f"visits_{s}") for r in rows) for s in stations}
        steps = sum(_num(spath, r, "steps") for r in rows)
        run["test"][a] = {s: (totals[s] / steps if steps else 0.0) for s in stations}
        run["test"][a]["_survived"] = sum(
            1 for r in rows if _num(spath, r, "steps") == meta["protocol"]["test_max_steps"])
        run["test"][a]["_tests"] = len(rows)
    return run


def _windowed(values, window):
    w = max(1, min(window, len(values)))
    xs, ys = [], []
    for i in range(0, len(values) - w + 1, w):
        xs.append(i + w / 2)
        ys.append(sum(values[i:i + w]) / w)
    return xs, ys


def _title(run):
    m = run["meta"]
    return f"{m['experiment']} (seed {m['seed']}): {', '.join(run['agents'])}"


def draw(run, out_dir, window, formats):
    from .style import SERIES_COLOURS, STATION_COLOURS, plt, save_fig
    os.makedirs(out_dir, exist_ok=True)
    agents, stations = run["agents"], run["stations"]
    colour = {a: SERIES_COLOURS[i % len(SERIES_COLOURS)] for i, a in enumerate(agents)}

    fig, axes = plt.subplots(1, len(stations), figsize=(3.0 * len(stations), 2.8),
                             sharey=True, squeeze=False)
    for ax, s in zip(axes[0], stations):
        for a in agents:
            xs, ys = _windowed(run["held"][a][s], window)
            ax.plot(xs, ys, color=colour[a], label=a, lw=1.2)
        ax.set_title(f"station {s}")
        ax.set_xlabel("training episode")
    axes[0][0].set_ylabel(f"steps held per episode\n(mean of {window})")
    axes[0][-1].legend()
    fig.suptitle("Who holds which station over training: " + _title(run))
    fig.tight_layout()
    save_fig(fig, out_dir, "stations_training", formats)

    fig, ax = plt.subplots(figsize=(1.8 + 1.4 * len(stations), 3.0))
    width = 0.8 / len(agents)
    for i, a in enumerate(agents):
        xs = [j + (i - (len(agents) - 1) / 2) * width for j in range(len(stations))]
        ys = [100 * run["test"][a][s] for s in stations]
        t = run["test"][a]
        ax.bar(xs, ys, width, color=colour[a],
               label=f"{a} ({t['_survived']}/{t['_tests']} tests survived)")
    ax.set_xticks(range(len(stations)))
    ax.set_xticklabels(stations)
    ax.set_ylabel("% of test steps in the station")
    ax.legend()
    ax.set_title("Test: station shares per agent\n" + _title(run))
    fig.tight_layout()
    save_fig(fig, out_dir, "test_shares", formats)

    fig, axes = plt.subplots(1, 3, figsize=(10, 2.8), squeeze=False)
    xs, ys = _windowed(run["contested"], window)
    axes[0][0].plot(xs, ys, color=STATION_COLOURS[0])
    axes[0][0].set_title("contested steps (all stations)")
    for a in agents:
        xs, ys = _windowed(run["denied"][a], window)
        axes[0][1].plot(xs, ys, color=colour[a], label=a)
    axes[0][1].set_title("steps denied a recharge")
    axes[0][1].legend()
    xs, ys = _windowed(run["encounters"], window)
    axes[0][2].plot(xs, ys, color=STATION_COLOURS[2])
    axes[0][2].set_title("encounters (steps on a shared cell)")
    for ax in axes[0]:
        ax.set_xlabel("training episode")
    axes[0][0].set_ylabel(f"per episode (mean of {window})")
    fig.suptitle("Conflicts per episode: " + _title(run))
    fig.tight_layout()
    save_fig(fig, out_dir, "conflicts", formats)

    fig, axes = plt.subplots(1, 2, figsize=(8, 2.8), squeeze=False)
    for a in agents:
        steps = [s for s, _ in run["train"][a]]
        per_step = [r / s if s else 0.0 for s, r in run["train"][a]]
        xs, ys = _windowed(steps, window)
        axes[0][0].plot(xs, ys, color=colour[a], label=a)
        xs, ys = _windowed(per_step, window)
        axes[0][1].plot(xs, ys, color=colour[a], label=a)
    axes[0][0].set_title("steps per episode")
    axes[0][1].set_title("reward per step")
    axes[0][0].legend()
    for ax in axes[0]:
        ax.set_xlabel("training episode")
    fig.suptitle("Training per agent: " + _title(run))
    fig.tight_layout()
    save_fig(fig, out_dir, "training", formats)


def report(run_dirs, out_root, window, formats):
    """Reads every multi-agent folder, then draws; returns the page's path."""
    runs = [load(d) for d in run_dirs]
    root = os.path.join(out_root, "multi_agent")
    items = []
    for run in runs:
        m = run["meta"]
        name = f"{m['experiment']}_seed{m['seed']}"
        draw(run, os.path.join(root, name), window, formats)
        items.append((name, _title(run)))
    fmt = "png" if "png" in formats else formats[0]
    html = ["<!doctype html><meta charset='utf-8'><title>mindgraph: several agents</title>",
            "<h1>Several agents in one world</h1>"]
    for name, title in items:
        html.append(f"<h2>{title}</h2>")
        for stem in FIGURES:
            html.append(f"<p><img src='{name}/{stem}.{fmt}' alt='{stem}'></p>")
    page = os.path.join(root, "index.html")
    write_text_atomic(page, "\n".join(html) + "\n")
    return page
