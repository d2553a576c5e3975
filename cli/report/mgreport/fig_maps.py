"""Heat maps of visits per cell: training (the paper's figure) and test.

Cell (x, y) is the square [x, x+1] x [y, y+1]: the ticks sit on the cell edges, so a
station with lowest corner (4, 2) and size 2 x 2 covers [4, 6] x [2, 4]. Each station is
outlined and labelled with its name and the share of the phase's steps spent inside it.
The colour bar states its unit in words (e.g. "visits, millions") instead of a small
exponent. In a summary grid all panels share one colour scale (one colour bar), so equal
colours mean equal counts; a log scale (zero visits drawn in the lowest colour) shows
the cells outside the stations better.
"""
import numpy as np
import matplotlib.pyplot as plt
from matplotlib import patheffects
from matplotlib.colors import LogNorm, Normalize
from matplotlib.patches import Rectangle

from .common import exp_title, fmt, seeds_text
from .style import count_unit


def make_norm(grids, scale):
    """One colour scale for all these grids."""
    vmax = max([float(np.max(gr)) for gr in grids if gr is not None] + [1.0])
    if scale == "log":
        pos = [float(np.min(gr[gr > 0])) for gr in grids if gr is not None and np.any(gr > 0)]
        vmin = max(1.0, min(pos)) if pos else 1.0
        return LogNorm(vmin=vmin, vmax=max(vmax, vmin * 10))
    return Normalize(vmin=0.0, vmax=vmax)


def colourbar(fig, mesh, ax_or_axes, what, norm, **kw):
    """A colour bar whose label says the unit in words."""
    cb = fig.colorbar(mesh, ax=ax_or_axes, **kw)
    if isinstance(norm, LogNorm):
        cb.set_label(f"{what}, log scale")
    else:
        div, words = count_unit(norm.vmax)
        if div > 1:
            cb.ax.yaxis.set_major_formatter(plt.FuncFormatter(lambda v, _: f"{v / div:g}"))
        cb.set_label(f"{what}" + (f", {words}" if words else ""))
    return cb


def draw_heatmap(ax, grid, meta, norm, shares=None, label_size=7.5, axis_labels=(True, True)):
    """The grid [y, x] with stations outlined; shares: {name: share} for the labels."""
    H, W = grid.shape
    cmap = plt.get_cmap("viridis").copy()
    data = grid
    if isinstance(norm, LogNorm):
        data = np.ma.masked_less_equal(grid, 0)
        cmap.set_bad(cmap(0.0))
    mesh = ax.pcolormesh(np.arange(W + 1), np.arange(H + 1), data, cmap=cmap, norm=norm,
                         shading="flat", antialiased=False, linewidth=0, rasterized=True)
    ax.set_xlim(0, W)
    ax.set_ylim(0, H)
    ax.set_aspect("equal")
    ax.grid(False)
    for sp in ax.spines.values():
        sp.set_visible(True)
    step = 5 if max(W, H) > 10 else 1
    ax.set_xticks(np.arange(0, W + 1, step))
    ax.set_yticks(np.arange(0, H + 1, step))
    ax.set_xticks(np.arange(W + 1), minor=True)
    ax.set_yticks(np.arange(H + 1), minor=True)
    ax.tick_params(which="minor", length=1.5)
    if axis_labels[0]:
        ax.set_xlabel("x (cell x spans [x, x+1])")
    if axis_labels[1]:
        ax.set_ylabel("y")
    stroke = [patheffects.withStroke(linewidth=2.2, foreground="black")]
    for s in meta["stations"]:
        rect = Rectangle((s["x0"], s["y0"]), s["width"], s["height"], fill=False,
                         edgecolor="white", lw=1.4, zorder=3)
        rect.set_path_effects([patheffects.Stroke(linewidth=2.8, foreground="black"),
                               patheffects.Normal()])
        ax.add_patch(rect)
        text = s["name"]
        if shares is not None and s["name"] in shares:
            text += f" {fmt(shares[s['name']], 'pct')}"
        cx = s["x0"] + s["width"] / 2.0
        top = s["y0"] + s["height"]
        if top + 1.2 <= H:
            ty, va = top + 0.2, "bottom"
        else:
            ty, va = s["y0"] - 0.2, "top"
        ax.text(cx, ty, text, ha="center", va=va, color="white", fontsize=label_size,
                fontweight="bold", path_effects=stroke, zorder=4, clip_on=True)
    return mesh


def mean_grid(g, which):
    """Mean over the seeds of the visits per cell ('train' or 'test'), with the meta of
    the first run and the number of seeds averaged."""
    key = "visits" if which == "train" else None
    grids = []
    for r in g["runs"]:
        gr = r[key] if key else r["measures"]["test_grid"]
        if gr is not None and (not grids or gr.shape == grids[0].shape):
            grids.append(gr)
    if not grids:
        return None, None, 0
    return np.mean(grids, axis=0), g["runs"][0]["meta"], len(grids)


def share_labels(g, phase):
    mean = g["stats"][f"{phase}_share"][0]
    if mean is None:
        return None
    return dict(zip(g["runs"][0]["names"], mean))


def fig_heatmaps(g, scale):
    """Training and test visits side by side, each with its own colour bar (their totals
    differ by orders of magnitude)."""
    panels = [("train", "training: visits per cell over all training steps"),
              ("test", "test: visits per cell over all test steps")]
    panels = [(w, t) for w, t in panels if mean_grid(g, w)[0] is not None]
    fig, axes = plt.subplots(1, len(panels), figsize=(5.0 * len(panels), 4.6), squeeze=False,
                             layout="constrained")
    for ax, (which, title) in zip(axes[0], panels):
        grid, meta, n = mean_grid(g, which)
        norm = make_norm([grid], scale)
        mesh = draw_heatmap(ax, grid, meta, norm, share_labels(g, which))
        what = "visits" if n == 1 else f"visits, mean of {n} seeds"
        colourbar(fig, mesh, ax, what, norm, fraction=0.046, pad=0.03, shrink=0.9)
        ax.set_title(title + "\nlabels: share of the phase's steps inside the station",
                     fontsize=8)
    fig.suptitle(f"{exp_title(g)}, {seeds_text(g)}")
    return fig
