"""Summary grids in the paper's layout (columns: metabolism; rows: model-world).

Within one summary figure every panel of a kind shares its y range (and the heat maps
one colour scale), so panels can be compared at a glance; y labels are drawn on the
first column only and the colour bar once, so nothing collides.
"""
import math

import numpy as np
import matplotlib.pyplot as plt

from . import fig_maps, fig_test, fig_training
from .groups import grid_layout
from .common import exp_title, seeds_text
from .style import no_data, wrap_title as _title

GRID_NOTE = "columns: metabolism; rows: model-world"


def _panel_title(g):
    return f"{exp_title(g)}\n{seeds_text(g)}"


def fig_summary_training(groups, window):
    cols, rows, grid = grid_layout(groups)
    nr, nc = len(rows), len(cols)
    datas = {k: fig_training.training_data(g, window) for k, g in grid.items()}
    ylims = fig_training.training_limits(list(datas.values()))
    fig = plt.figure(figsize=(4.3 * nc, 4.6 * nr + 0.9), layout="constrained")
    # Stacked panels: room between them for the half of a tick label that sticks out.
    fig.get_layout_engine().set(h_pad=0.09)
    sub = fig.subfigures(nr, nc, squeeze=False)
    for ri in range(nr):
        for ci in range(nc):
            axes = sub[ri, ci].subplots(3, 1, sharex=True)
            g, d = grid.get((ri, ci)), datas.get((ri, ci))
            if g is None or d is None:
                no_data(axes[0], f"no run\n{rows[ri]}, {cols[ci]}" if g is None
                        else "no training data")
                for ax in axes[1:]:
                    no_data(ax, "")
                continue
            sub[ri, ci].suptitle(_panel_title(g), fontsize=8.5)
            fig_training.draw_training(axes, d, ylims=ylims, legend=False, ylabels=ci == 0)
            note = d["band_label"]
            if d["window"] != window:  # a short run: smaller windows
                note += f"; windows of {d['window']}"
            axes[0].text(0.99, 0.03, note, transform=axes[0].transAxes,
                         ha="right", va="bottom", fontsize=6.5, color="0.3")
    fig.suptitle(_title(fig, "Training: reward per episode, reward per step and steps per "
                             f"episode, means over windows of {window} episodes\nthin lines: "
                             "each seed; band: ±1 std\n" + GRID_NOTE + "; y ranges shared"))
    return fig


def fig_summary_heatmaps(groups, scale):
    cols, rows, grid = grid_layout(groups)
    nr, nc = len(rows), len(cols)
    grids = {k: fig_maps.mean_grid(g, "train") for k, g in grid.items()}
    norm = fig_maps.make_norm([v[0] for v in grids.values()], scale)
    fig, axes = plt.subplots(nr, nc, figsize=(3.7 * nc + 1.0, 3.7 * nr + 0.8), squeeze=False,
                             layout="constrained")
    mesh = None
    for ri in range(nr):
        for ci in range(nc):
            ax = axes[ri, ci]
            g = grid.get((ri, ci))
            if g is None or grids[(ri, ci)][0] is None:
                no_data(ax, f"no run\n{rows[ri]}, {cols[ci]}" if g is None else "no visit data")
                continue
            gr, meta, _ = grids[(ri, ci)]
            mesh = fig_maps.draw_heatmap(ax, gr, meta, norm, fig_maps.share_labels(g, "train"),
                                         label_size=6.5, axis_labels=(ri == nr - 1, ci == 0))
            ax.set_title(_panel_title(g), fontsize=8)
    if mesh is not None:
        fig_maps.colourbar(fig, mesh, axes, "training visits per cell, mean of the seeds",
                           norm, shrink=0.6, aspect=40)
    how = "log colour scale" if scale == "log" else "linear colour scale"
    fig.suptitle(_title(fig, "Visits per cell over all training steps; labels: share of the "
                             f"training steps inside each station\n{GRID_NOTE}; one {how} "
                             "for all panels"))
    return fig


def fig_summary_test_drive(groups):
    cols, rows, grid = grid_layout(groups)
    nr, nc = len(rows), len(cols)
    datas = {k: fig_test.test_drive_data(g) for k, g in grid.items()}
    ylim = fig_test.drive_limits(list(datas.values()))
    several = any(d is not None and len(d[1]) > 1 for d in datas.values())
    handles = fig_test.test_drive_legend(several)
    ncol = min(len(handles), 2 * nc)
    legend_h = 0.25 * math.ceil(len(handles) / ncol) + 0.2  # inches: one line per row
    fig = plt.figure(figsize=(4.4 * nc, 3.0 * nr + legend_h + 0.9), layout="constrained")
    gs = fig.add_gridspec(nr + 1, nc, height_ratios=[3.0] * nr + [legend_h])
    for ri in range(nr):
        for ci in range(nc):
            ax = fig.add_subplot(gs[ri, ci])
            g, d = grid.get((ri, ci)), datas.get((ri, ci))
            if g is None or d is None:
                no_data(ax, f"no run\n{rows[ri]}, {cols[ci]}" if g is None else "no test data")
                continue
            fig_test.draw_test_drive(ax, d, ylim=ylim)
            if ci == 0:
                ax.set_ylabel("mean drive D1")
            ax.set_title(_panel_title(g), fontsize=8)
    fig_test.legend_row(fig.add_subplot(gs[nr, :]), handles, ncol=ncol)
    fig.suptitle(_title(fig, "Test: average drive of each test episode\n" + GRID_NOTE
                        + "; y range shared"))
    return fig


def fig_summary_station_share(groups):
    cols, rows, grid = grid_layout(groups)
    nr, nc = len(rows), len(cols)
    fig, axes = plt.subplots(nr, nc, figsize=(3.8 * nc, 2.7 * nr + 0.9), squeeze=False,
                             layout="constrained", sharey=True)
    datas = {k: fig_test.share_data(g) for k, g in grid.items()}
    top = max([float(np.max(v[2])) for d in datas.values() for v in d.values()]
              + [float(np.max(v[0] + (v[1] if v[1] is not None else 0)))
                 for d in datas.values() for v in d.values()] + [1.0])
    ymax = min(100.0, top) * 1.12 + 2  # room for the value labels
    for ri in range(nr):
        for ci in range(nc):
            ax = axes[ri, ci]
            g = grid.get((ri, ci))
            if g is None or not datas[(ri, ci)]:
                no_data(ax, f"no run\n{rows[ri]}, {cols[ci]}" if g is None else "no data")
                continue
            fig_test.draw_station_share(ax, g, datas[(ri, ci)], ymax=ymax,
                                        legend=(ri, ci) == (0, 0))
            if ci == 0:
                ax.set_ylabel("steps inside (%)")
            ax.set_title(_panel_title(g), fontsize=8)
    fig.suptitle(_title(fig, "Share of the steps spent inside each station, training and "
                             "test\nbars: mean of the seeds, error bars ±1 std, dots: each "
                             "seed\n" + GRID_NOTE + "; y range shared"))
    return fig


SUMMARY_FIGURES = {
    "summary_training": lambda groups, a: fig_summary_training(groups, a.window),
    "summary_heatmaps": lambda groups, a: fig_summary_heatmaps(groups, "linear"),
    "summary_heatmaps_log": lambda groups, a: fig_summary_heatmaps(groups, "log"),
    "summary_test_drive": lambda groups, a: fig_summary_test_drive(groups),
    "summary_station_share": lambda groups, a: fig_summary_station_share(groups),
}
