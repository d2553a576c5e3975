"""Figures of the recorded series (the `record:` section, --record; docs/outputs.md):
train_record.csv over the training episodes, test_record.csv over the steps of a few
test episodes. One panel per recorded value; the elements of a vector share a panel
(recorded.py)."""
import numpy as np
import matplotlib.pyplot as plt

from . import recorded
from .common import exp_title, seeds_text
from .fig_training import effective_window
from .style import SERIES_COLOURS, wrap_title


def has_train_record(g):
    return any("train" in r["records"] for r in g["runs"])


def has_test_record(g):
    return any("test" in r["records"] for r in g["runs"])


def _grid(n, row_height):
    ncol = 2 if n > 1 else 1
    nrow = (n + ncol - 1) // ncol
    fig, axes = plt.subplots(nrow, ncol, figsize=(max(7.2, 4.2 * ncol), row_height * nrow + 1.0),
                             squeeze=False, sharex=True, layout="constrained")
    for j in range(n, nrow * ncol):
        axes[j // ncol, j % ncol].set_visible(False)
    return fig, axes, ncol


def _train_windows(rec, window):
    """(x, window means [W, columns], stride, episodes per window). The file may skip
    episodes (a stride): a window covers `window` episodes, i.e. window / stride rows
    (fewer for a short run); its x is the mean episode number of its rows."""
    ep = rec["episode"]
    stride = float(np.median(np.diff(ep))) if len(ep) > 1 else 1.0
    w_rows = max(1, int(round(window / max(stride, 1.0))))
    w_rows = effective_window(len(ep), w_rows)
    cols = [recorded.window_means(rec["values"][:, j], w_rows)
            for j in range(rec["values"].shape[1])]
    return (recorded.window_means(ep, w_rows),
            np.array(cols).T if cols else np.empty((0, 0)), stride, w_rows * stride)


def fig_train_record(g, window):
    recs = [(r["meta"]["seed"], r["records"]["train"]) for r in g["runs"]
            if "train" in r["records"]]
    names = recs[0][1]["names"]
    recs = [(s, rec) for s, rec in recs if rec["names"] == names]
    windows = [(s,) + _train_windows(rec, window) for s, rec in recs]
    groups = recorded.panels(names, training=True)
    fig, axes, ncol = _grid(len(groups), 2.3)
    same_x = len({len(w[1]) for w in windows}) == 1
    for p, (title, cols) in enumerate(groups):
        ax = axes[p // ncol, p % ncol]
        if len(cols) == 1:  # one value: each seed, and their mean
            j = cols[0]
            for k, (seed, xw, vals, _, _) in enumerate(windows):
                ax.plot(xw, vals[:, j], lw=0.7 if len(windows) > 1 else 1.2, alpha=0.8,
                        color=SERIES_COLOURS[k % len(SERIES_COLOURS)], label=f"seed {seed}")
            if len(windows) > 1 and same_x:
                ax.plot(windows[0][1], np.nanmean([w[2][:, j] for w in windows], axis=0),
                        color="black", lw=1.5, label="mean of the seeds")
        else:  # a vector: each element, the mean of the seeds
            for k, j in enumerate(cols):
                vals = (np.nanmean([w[2][:, j] for w in windows], axis=0) if same_x
                        else windows[0][2][:, j])
                ax.plot(windows[0][1], vals, lw=1.0,
                        color=SERIES_COLOURS[k % len(SERIES_COLOURS)],
                        label=names[j] if len(cols) <= 8 else None)
            ax.set_title(f"{len(cols)} elements"
                         + (", mean of the seeds" if len(windows) > 1 and same_x else ""),
                         loc="left", fontsize=7.5)
        ax.set_ylabel(title)
        if len(cols) > 1 and len(cols) <= 8 or (len(cols) == 1 and p == 0):
            ax.legend(loc="best", fontsize=7)
    for c in range(ncol):
        axes[-1, c].set_xlabel("episode")
    stride, per_window = windows[0][3], windows[0][4]
    note = f", recorded every {stride:g} episodes" if stride > 1 else ""
    fig.suptitle(wrap_title(fig, f"{exp_title(g)}, {seeds_text(g)}\nrecorded values per "
                            f"training episode (train_record.csv{note}), means over windows "
                            f"of {per_window:g} episodes"))
    return fig


def fig_test_record(g):
    """Each recorded value over the steps of a few test episodes of the first seed that
    has test_record.csv (selectable with --record-tests)."""
    r = next(r for r in g["runs"] if "test" in r["records"])
    rec = r["records"]["test"]
    names = rec["names"]
    groups = recorded.panels(names, training=False)
    fig, axes, ncol = _grid(len(groups), 1.9)
    tests = list(rec["tests"].items())
    styles = ["-", "--", ":", "-."]
    for p, (title, cols) in enumerate(groups):
        ax = axes[p // ncol, p % ncol]
        for t, (test, tr) in enumerate(tests):
            for k, j in enumerate(cols):
                # One value: a colour per test. A vector: a colour per element, a line
                # style per test.
                colour = SERIES_COLOURS[(t if len(cols) == 1 else k) % len(SERIES_COLOURS)]
                style = "-" if len(cols) == 1 else styles[t % len(styles)]
                label = (f"test {test}" if len(cols) == 1
                         else (f"{names[j]}, test {test}" if len(cols) * len(tests) <= 8
                               else None))
                ax.plot(tr["step"], tr["values"][:, j], lw=0.9, color=colour, ls=style,
                        label=label)
        ax.set_ylabel(title)
        if ax.get_legend_handles_labels()[0] and (p == 0 or len(cols) > 1):
            ax.legend(loc="best", fontsize=7, ncol=min(4, len(tests)))
    for c in range(ncol):
        axes[-1, c].set_xlabel("step")
    fig.suptitle(wrap_title(fig, f"{exp_title(g)}, seed {r['meta']['seed']}\nrecorded values "
                            f"over test episodes {', '.join(str(t) for t, _ in tests)} "
                            "(test_record.csv)"))
    return fig
