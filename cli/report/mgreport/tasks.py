"""The work of the figure workers: one task per experiment, per run (--per-run), per
summary figure and per architecture graph. The workers are forked after the runs are
read and find them in GROUPS (set by main.draw_all), so the tasks carry indices, not
data."""
import os

from . import (episodic, fig_maps, fig_records, fig_summary, fig_test, fig_training, graphs,
               groups as groups_mod)
from .style import save_fig

GROUPS = []
EPISODIC = []  # the episodic experiments (episodic.py), set by main.draw_all too


def _group_figures(g, out_dir, args):
    """{stem: None if written, else why not} for one group (or one run as a group)."""
    os.makedirs(out_dir, exist_ok=True)
    produced = {}

    def put(stem, make, why_not):
        if why_not:
            produced[stem] = why_not
            return
        save_fig(make(), out_dir, stem, args.formats)
        produced[stem] = None

    has_train = fig_training.training_data(g, 1) is not None
    has_test = fig_test.test_drive_data(g) is not None
    put("training", lambda: fig_training.fig_training(g, args.window),
        None if has_train else "no training episodes (train.csv missing or empty)")
    put("heatmap", lambda: fig_maps.fig_heatmaps(g, args.heatmap_scale),
        None if (fig_maps.mean_grid(g, "train")[0] is not None
                 or fig_maps.mean_grid(g, "test")[0] is not None)
        else "no visits (train_visits.csv and test_trace.csv missing)")
    put("test_drive", lambda: fig_test.fig_test_drive(g),
        None if has_test else "no test episodes (test.csv missing or empty)")
    put("test_drive_trace", lambda: fig_test.fig_trace(g),
        None if any(r["traces"] for r in g["runs"])
        else "no test steps (test_trace.csv missing or empty)")
    put("station_share", lambda: fig_test.fig_station_share(g),
        None if fig_test.share_data(g) else "no station visits")
    if fig_records.has_train_record(g):
        put("train_record", lambda: fig_records.fig_train_record(g, args.window), None)
    if fig_records.has_test_record(g):
        put("test_record", lambda: fig_records.fig_test_record(g), None)
    return produced


def group(gi, out_root, args):
    g = GROUPS[gi]
    return g["id"], _group_figures(g, os.path.join(out_root, g["id"]), args)


def run(gi, ri, out_root, args):
    g = GROUPS[gi]
    r = g["runs"][ri]
    single = dict(g, runs=[r], seeds=[r["meta"]["seed"]],
                  incomplete=[] if r["meta"]["completed"] else [r["meta"]["seed"]])
    single["stats"] = groups_mod.group_stats(single)
    return r["out_id"], _group_figures(single, os.path.join(out_root, r["out_id"]), args)


def episodic_group(gi, out_root, args):
    g = EPISODIC[gi]
    return g["id"], episodic.group_figures(
        g, os.path.join(out_root, episodic.FIG_DIR, g["id"]), args)


def summary(stem, out_root, args):
    fig = fig_summary.SUMMARY_FIGURES[stem](GROUPS, args)
    save_fig(fig, out_root, stem, args.formats)
    return stem


def graph(p, out_root, mindgraph):
    return p["stem"], graphs.draw(p, out_root, mindgraph)
