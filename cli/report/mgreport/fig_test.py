"""Test figures: the average drive of each test episode (the paper's test figure), the
drive over one test episode, and the share of steps spent in each station."""
import numpy as np
import matplotlib.pyplot as plt
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from .common import exp_title, seeds_text
from .style import C_BAND, C_DIED, C_DRIVE, C_TEST, C_TRAIN, STATION_COLOURS

BAND_LABEL = "homeostasis (0 ≤ D1 < 1)"


def test_drive_data(g):
    """(test indices, per-seed mean drive [S, T] with NaN where absent, died [T], the
    drive's range (lo, hi)) or None."""
    rs = [r for r in g["runs"] if r["test"] is not None and len(r["test"]["index"])]
    if not rs:
        return None
    nt = max(int(r["test"]["index"].max()) for r in rs) + 1
    D = np.full((len(rs), nt), np.nan)
    died = np.zeros(nt, dtype=bool)
    for i, r in enumerate(rs):
        t = r["test"]
        D[i, t["index"]] = t["mean_drive"]
        died[t["index"][t["steps"] < r["meta"]["test_max_steps"]]] = True
    idx = np.flatnonzero(~np.all(np.isnan(D), axis=0))
    meta = rs[0]["meta"]
    drive_range = (-meta["homeostasis"], meta["energy_max"] - meta["homeostasis"])
    return idx, D[:, idx], died[idx], drive_range


def drive_limits(datas, homeostasis_band=True):
    vals = [d[1] for d in datas if d is not None]
    lo = min([float(np.nanmin(v)) for v in vals] + [-1.0])
    hi = max([float(np.nanmax(v)) for v in vals] + [2.0])
    pad = 0.06 * (hi - lo)
    return lo - pad, hi + pad


def draw_test_drive(ax, data, ylim=None):
    idx, D, died, drive_range = data
    ax.axhspan(0, 1, color=C_BAND, alpha=0.2, lw=0)
    ax.axhline(0, color="0.5", lw=0.6)
    mean = np.nanmean(D, axis=0)
    several = len(D) > 1
    if several:
        for row in D:
            ax.scatter(idx, row, s=4, color="0.55", alpha=0.6, lw=0, zorder=2)
        sd = np.array([np.std(c[~np.isnan(c)], ddof=1) if np.sum(~np.isnan(c)) > 1 else 0.0
                       for c in D.T])
        # A drive lies in [-homeostasis, energy_max - homeostasis]: so does its error bar.
        lo_d, hi_d = drive_range
        err = np.array([np.minimum(sd, mean - lo_d), np.minimum(sd, hi_d - mean)])
        ax.errorbar(idx, mean, yerr=np.maximum(err, 0), fmt="none", ecolor="0.3",
                    elinewidth=0.8, capsize=1.5, zorder=3)
    ok = ~died
    ax.scatter(idx[ok], mean[ok], s=16, color=C_DRIVE, zorder=4)
    if died.any():
        ax.scatter(idx[died], mean[died], s=22, color=C_DIED, marker="x", zorder=4)
    overall = float(np.mean(mean))
    ax.axhline(overall, color="0.25", lw=0.9, ls="--")
    ax.text(0.99, 0.02, f"mean over the tests {overall:.2f}", transform=ax.transAxes,
            ha="right", va="bottom", fontsize=7, color="0.25")
    ax.set_xlabel("test episode")
    ax.set_xlim(-1, idx.max() + 1 if len(idx) else 1)
    if ylim:
        ax.set_ylim(*ylim)


def test_drive_legend(several):
    h = [Patch(color=C_BAND, alpha=0.2, label=BAND_LABEL),
         Line2D([], [], ls="none", marker="o", ms=5, color=C_DRIVE,
                label="survived" + (" in every seed (mean of the seeds)" if several else "")),
         Line2D([], [], ls="none", marker="x", ms=6, mew=1.5, color=C_DIED,
                label="died" + (" in at least one seed" if several else "")),
         Line2D([], [], ls="--", color="0.25", label="mean over the tests")]
    if several:
        h += [Line2D([], [], ls="-", marker="_", ms=8, color="0.3", label="±1 std across seeds"),
              Line2D([], [], ls="none", marker="o", ms=3, color="0.55", label="each seed")]
    return h


def legend_row(ax, handles, ncol):
    """A legend in an axis of its own, so it never covers data."""
    ax.axis("off")
    ax.legend(handles=handles, loc="center", ncol=ncol, fontsize=7.5)


def fig_test_drive(g):
    data = test_drive_data(g)
    fig = plt.figure(figsize=(7.2, 4.4), layout="constrained")
    gs = fig.add_gridspec(2, 1, height_ratios=[5, 1])
    ax = fig.add_subplot(gs[0])
    draw_test_drive(ax, data)
    ax.set_ylabel("mean drive D1 of the test episode")
    legend_row(fig.add_subplot(gs[1]), test_drive_legend(len(data[1]) > 1), ncol=3)
    fig.suptitle(f"{exp_title(g)}, {seeds_text(g)}\naverage drive of each test episode")
    return fig


def _runs_of(mask):
    """(start, length) of the runs of True in a boolean array."""
    if not mask.any():
        return []
    d = np.diff(np.concatenate(([0], mask.astype(np.int8), [0])))
    starts = np.flatnonzero(d == 1)
    return list(zip(starts, np.flatnonzero(d == -1) - starts))


def station_per_step(meta, x, y):
    out = np.full(len(x), -1, dtype=np.int64)
    for j, s in enumerate(meta["stations"]):
        inside = ((x >= s["x0"]) & (x < s["x0"] + s["width"])
                  & (y >= s["y0"]) & (y < s["y0"] + s["height"]))
        out[(out < 0) & inside] = j
    return out


def fig_trace(g):
    """The drive over the chosen test episode, one pair of panels per seed (drive, then
    the steps spent in each station), with shared axes."""
    rs = [r for r in g["runs"] if r["traces"]]
    n = len(rs)
    fig = plt.figure(figsize=(8, 1.0 + 2.1 * n), layout="constrained")
    fig.get_layout_engine().set(h_pad=0.06)  # room for the tick labels at the panel edges
    gs = fig.add_gridspec(2 * n, 1, height_ratios=[4, 1.3] * n)
    drives = np.concatenate([next(iter(r["traces"].values()))["drive"] for r in rs])
    lo, hi = min(float(drives.min()), -1.0), max(float(drives.max()), 2.0)
    pad = 0.06 * (hi - lo)
    xmax = max(float(next(iter(r["traces"].values()))["step"][-1]) for r in rs)
    first_ax = None
    tests = set()
    for k, r in enumerate(rs):
        (test, tr), = r["traces"].items()
        tests.add(test)
        meta = r["meta"]
        ax = fig.add_subplot(gs[2 * k], sharex=first_ax)
        axs = fig.add_subplot(gs[2 * k + 1], sharex=ax)
        first_ax = first_ax or ax
        ax.axhspan(0, 1, color=C_BAND, alpha=0.2, lw=0)
        ax.axhline(0, color="0.5", lw=0.6)
        ax.plot(tr["step"], tr["drive"], color=C_DRIVE, lw=0.8)
        ax.set_ylim(lo - pad, hi + pad)
        ax.set_ylabel("drive D1")
        fate = "survived" if tr["survived"] else f"died at step {int(tr['step'][-1])}"
        ax.set_title(f"seed {meta['seed']}, test {test}: {fate}", loc="left", fontsize=8)
        if not tr["survived"] and len(tr["step"]):
            ax.axvline(tr["step"][-1], color=C_DIED, lw=1, ls=":")
        st = station_per_step(meta, tr["x"], tr["y"])
        for j, s in enumerate(meta["stations"]):
            runs = _runs_of(st == j)
            if runs:
                axs.broken_barh([(tr["step"][a] - 0.5, m) for a, m in runs], (j - 0.4, 0.8),
                                color=STATION_COLOURS[j % len(STATION_COLOURS)], lw=0)
        axs.set_yticks(range(len(meta["stations"])), [s["name"] for s in meta["stations"]],
                       fontsize=6)
        axs.set_ylim(-0.6, len(meta["stations"]) - 0.4)
        axs.invert_yaxis()
        axs.grid(False)
        axs.set_ylabel("in", fontsize=7)
        plt.setp(ax.get_xticklabels(), visible=False)
        if k < n - 1:
            plt.setp(axs.get_xticklabels(), visible=False)
    axs.set_xlabel("step")
    first_ax.set_xlim(0, max(xmax, 1.0))
    which = ", ".join(str(t) for t in sorted(tests))
    fig.suptitle(f"{exp_title(g)}\ndrive over test episode {which} (green: homeostasis "
                 f"0 ≤ D1 < 1; strips: steps inside each station)")
    return fig


def share_data(g):
    """{phase: (mean share [S], std or None, per-seed [R, S])} for the phases present."""
    out = {}
    names = g["runs"][0]["names"]
    for phase in ("train", "test"):
        vals = [r["measures"][f"{phase}_share"] for r in g["runs"]
                if r["measures"][f"{phase}_share"] is not None and r["names"] == names]
        if vals:
            arr = 100.0 * np.array(vals)
            out[phase] = (arr.mean(axis=0), arr.std(axis=0, ddof=1) if len(arr) > 1 else None,
                          arr)
    return out


def draw_station_share(ax, g, data, ymax=None, legend=True, bar_labels=True):
    names = g["runs"][0]["names"]
    xs = np.arange(len(names))
    series = [(p, lab, c) for p, lab, c in (("train", "training", C_TRAIN),
                                           ("test", "test", C_TEST)) if p in data]
    bw = 0.38
    for k, (phase, label, colour) in enumerate(series):
        mean, std, per = data[phase]
        off = (k - (len(series) - 1) / 2.0) * bw
        # A share lies in [0, 100]: so does its error bar.
        err = None if std is None else np.array([np.minimum(std, mean),
                                                 np.minimum(std, 100.0 - mean)])
        ax.bar(xs + off, mean, bw, color=colour, label=label, yerr=err,
               error_kw={"elinewidth": 0.8, "capsize": 2, "ecolor": "0.2"})
        if len(per) > 1:
            for row in per:
                ax.scatter(xs + off, row, s=5, color="black", zorder=3, lw=0)
        if bar_labels:
            # Above the highest of bar, error bar and seed dots, so nothing crosses it.
            top = np.max(np.vstack([mean + (err[1] if err is not None else 0), per]), axis=0)
            for x, t, v in zip(xs + off, top, mean):
                ax.annotate(f"{v:.1f}", (x, t), xytext=(0, 2), textcoords="offset points",
                            ha="center", va="bottom", fontsize=6.5)
    ax.set_xticks(xs, names)
    ax.set_ylim(0, ymax or 110)
    ax.set_yticks(np.arange(0, 101, 20))
    ax.grid(axis="x", visible=False)
    if legend:
        ax.legend(loc="upper right")


def fig_station_share(g):
    data = share_data(g)
    fig, ax = plt.subplots(figsize=(6.2, 3.9), layout="constrained")
    draw_station_share(ax, g, data)
    ax.set_xlabel("station")
    ax.set_ylabel("share of the phase's steps inside (%)")
    several = len(g["runs"]) > 1
    ax.set_title(f"{exp_title(g)}, {seeds_text(g)}\nsteps spent inside each station"
                 + ("\nbars: mean of the seeds, error bars ±1 std, dots: each seed"
                    if several else ""), fontsize=8.5)
    return fig
