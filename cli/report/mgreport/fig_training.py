"""Training figures: reward per episode, reward per step and steps per episode over
windows of episodes (the paper's training figure, plus the per-step reward).

Reward per episode is a sum over the episode's steps, so it moves with the episode's
length: an agent that learns to survive longer can collect a lower (more negative) sum
while each step gets better. Reward per step (the episode's mean) is drawn beside it so
that the two are not confused.

Several seeds: each seed's window means as a thin line, their mean as a thick line and a
band of ±1 std across seeds. One seed: the band is the std within each window (as in
the paper).
"""
import numpy as np
import matplotlib.pyplot as plt

from .common import exp_title, seeds_text
from .style import C_PER_STEP, C_REWARD, C_STEPS

SERIES = [("reward", "reward per episode", C_REWARD),
          ("per_step", "reward per step\n(episode mean)", C_PER_STEP),
          ("steps", "steps per episode", C_STEPS)]


MIN_WINDOWS = 10


def effective_window(n, window):
    """The window actually used over n values: `window`, or smaller for a short run, so
    that a curve has about MIN_WINDOWS points instead of one invisible point (a 60-episode
    run with the paper's window of 100). The figures say which window they used."""
    return max(1, min(window, n // MIN_WINDOWS))


def window_stats(values, w):
    """Mean and std (ddof 0) over consecutive windows of w values; the last window may be
    shorter. Returns (x = mean index of the window, mean, std)."""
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


def training_data(g, window):
    """{x, n_seeds, band_label, series: {name: (per-seed means [S, W], mean, band)}} over
    the episodes every seed has, or None."""
    rs = [r for r in g["runs"] if r["train"] is not None and len(r["train"]["steps"])]
    if not rs:
        return None
    n = min(len(r["train"]["steps"]) for r in rs)
    window = effective_window(n, window)
    series = {}
    x = None
    for name, _, _ in SERIES:
        means, stds = [], []
        for r in rs:
            t = r["train"]
            v = {"reward": t["reward"], "steps": t["steps"],
                 "per_step": t["reward"] / np.maximum(t["steps"], 1)}[name][:n]
            x, m, s = window_stats(v, window)
            means.append(m)
            stds.append(s)
        M = np.array(means)
        if len(rs) == 1:
            series[name] = (M, M[0], stds[0])
        else:
            series[name] = (M, M.mean(axis=0), M.std(axis=0, ddof=1))
    label = (f"±1 std within windows of {window} episodes" if len(rs) == 1
             else f"±1 std across {len(rs)} seeds")
    return {"x": x, "n_seeds": len(rs), "band_label": label, "series": series,
            "max_steps": rs[0]["meta"]["max_steps"], "window": window}


def training_limits(datas):
    """Shared y limits per series over several groups' data (summary figures)."""
    lims = {}
    for name, _, _ in SERIES:
        lo, hi = np.inf, -np.inf
        for d in datas:
            if d is None:
                continue
            M, mean, band = d["series"][name]
            lo = min(lo, float(np.min(M)), float(np.min(mean - band)))
            hi = max(hi, float(np.max(M)), float(np.max(mean + band)))
        if np.isfinite(lo):
            if name == "steps":
                lo, hi = 0.0, max(hi, max(d["max_steps"] for d in datas if d is not None))
            pad = 0.04 * (hi - lo or 1.0)
            lims[name] = (lo - pad if name != "steps" else 0.0, hi + pad)
    return lims


def draw_training(axes, d, ylims=None, legend=True, ylabels=True):
    x = d["x"]
    for ax, (name, label, colour) in zip(axes, SERIES):
        M, mean, band = d["series"][name]
        lo, hi = mean - band, mean + band
        if name == "steps":  # steps lie in [0, max_steps]: so does the band
            lo, hi = np.maximum(lo, 0), np.minimum(hi, d["max_steps"])
        ax.fill_between(x, lo, hi, color=colour, alpha=0.22, lw=0, label=d["band_label"])
        if len(M) > 1:
            for k, row in enumerate(M):
                ax.plot(x, row, color=colour, lw=0.5, alpha=0.45,
                        label="each seed" if k == 0 else None)
        ax.plot(x, mean, color=colour, lw=1.4,
                label="mean of the seeds" if len(M) > 1 else "window mean")
        if name == "steps" and d["max_steps"]:
            ax.axhline(d["max_steps"], color="0.4", lw=0.8, ls="--",
                       label=f"max_steps = {d['max_steps']}")
        if name != "steps":
            ax.axhline(0, color="0.55", lw=0.6)
        if ylabels:
            ax.set_ylabel(label)
        if ylims and name in ylims:
            ax.set_ylim(*ylims[name])
        elif name == "steps":
            ax.set_ylim(0, d["max_steps"] * 1.05 if d["max_steps"] else None)
        if len(x):
            ax.set_xlim(0, max(float(x[-1]), 1.0))
        if legend:
            ax.legend(loc="best", fontsize=7)
    axes[-1].set_xlabel("episode")


def fig_training(g, window):
    d = training_data(g, window)
    fig, axes = plt.subplots(3, 1, figsize=(7.2, 7.0), sharex=True, layout="constrained")
    fig.get_layout_engine().set(h_pad=0.09)  # room for the tick labels at the panel edges
    draw_training(axes, d)
    axes[0].set_title("reward per episode: the sum over the episode (R1 for M1, R2 for M2); "
                      "longer episodes sum more steps", loc="left", fontsize=8)
    axes[1].set_title("reward per step: the episode's sum divided by its steps",
                      loc="left", fontsize=8)
    axes[2].set_title("steps (actions) per episode", loc="left", fontsize=8)
    fig.suptitle(f"{exp_title(g)}, {seeds_text(g)}\ntraining, means over windows of "
                 f"{d['window']} episodes")
    return fig
