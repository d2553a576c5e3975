#!/usr/bin/python3
"""Tests of the figure set: what a reviewer checks by eye, checked on the figure objects.

  - summary grids share their scales (one colour scale and one colour bar for the heat
    maps, one y range per kind of panel) and no two texts of different panels overlap;
  - heat-map cells lie on [x, x+1], stations are outlined at their corner and labelled
    with their share;
  - the training figure has reward per step beside reward per episode;
  - recorded series (train_record.csv, test_record.csv) are drawn, one panel per column,
    with the episode numbers of a strided record; absent files change nothing;
  - `mindgraph graph` draws clusters, run order, port names, dashed previous-cycle reads,
    flagged unread outputs, top to bottom, in dot, svg and png (when $MINDGRAPH_BIN).

Run: /usr/bin/python3 tests/report/test_figures.py (CTest: report.figures).
"""
import os
import subprocess
import unittest

from helpers import (MINDGRAPH, PNG_SIGNATURE, SOURCE_ROOT, TempRoot, assert_png_ok,
                     load_groups, make_run, run_report)

import matplotlib.pyplot as plt  # noqa: E402 (after helpers: it exits 77 without it)
import numpy as np  # noqa: E402
from matplotlib.collections import QuadMesh  # noqa: E402
from matplotlib.colors import LogNorm  # noqa: E402
from matplotlib.patches import Rectangle  # noqa: E402
from mgreport import fig_maps, fig_records, fig_summary, fig_test, fig_training  # noqa: E402
from mgreport import recorded  # noqa: E402

RUNS = [("exp01/s1", "EXP01", "M1", "slow", "same", 1),
        ("exp01/s2", "EXP01", "M1", "slow", "same", 2),
        ("exp06/s1", "EXP06", "M1", "fast", "different", 1),
        ("exp10/s1", "EXP10", "M2", "slow", "different", 1),
        ("exp11/s1", "EXP11", "M2", "regular", "different", 1)]


def texts_of(fig):
    """(owner, text, bounding box) of every visible, non-empty text: owner is the axes it
    belongs to (tick labels, axis labels, titles, annotations) or the (sub)figure for a
    figure title."""
    from matplotlib.text import Text
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    out = []

    def add(owner, artists):
        for t in artists:
            if t.get_visible() and t.get_text().strip():
                bb = t.get_window_extent(renderer)
                if bb.width > 0 and bb.height > 0:
                    out.append((owner, t.get_text(), bb))

    for ax in fig.axes:
        if not ax.get_visible():
            continue
        ticks = set()
        for axis in (ax.xaxis, ax.yaxis):
            lo, hi = sorted(axis.get_view_interval())
            eps = 1e-9 * max(1.0, abs(hi - lo))
            for tick in axis.get_major_ticks() + axis.get_minor_ticks():
                labels = (tick.label1, tick.label2)
                ticks.update(labels)
                if lo - eps <= tick.get_loc() <= hi + eps:  # matplotlib draws only these
                    add(ax, labels)
        add(ax, [t for t in ax.findobj(Text) if t not in ticks])
    for f in [fig] + list(getattr(fig, "subfigs", [])):
        add(f, [t for t in (getattr(f, "_suptitle", None),) if t is not None])
    return out


def overlaps_across_panels(fig):
    """Pairs of texts of different owners whose boxes overlap by more than a pixel."""
    items = texts_of(fig)
    bad = []
    for i in range(len(items)):
        for j in range(i + 1, len(items)):
            a, b = items[i], items[j]
            if a[0] is b[0]:
                continue
            w = min(a[2].x1, b[2].x1) - max(a[2].x0, b[2].x0)
            h = min(a[2].y1, b[2].y1) - max(a[2].y0, b[2].y0)
            if w > 1 and h > 1:
                bad.append((a[1], b[1]))
    return bad


class Figures(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.root = TempRoot("mindgraph_figures_test_")
        for folder, *spec in RUNS:
            make_run(os.path.join(cls.root.path, folder), *spec, episodes=300, tests=8)
        cls.groups = load_groups([cls.root.path])

    @classmethod
    def tearDownClass(cls):
        cls.root.cleanup()

    def tearDown(self):
        plt.close("all")

    def data_axes(self, fig):
        return [ax for ax in fig.axes if ax.get_visible() and ax.has_data()]

    def test_summary_heatmaps_share_one_scale_and_one_colour_bar(self):
        for scale in ("linear", "log"):
            with self.subTest(scale=scale):
                fig = fig_summary.fig_summary_heatmaps(self.groups, scale)
                meshes = [c for ax in fig.axes if ax.get_label() != "<colorbar>"
                          for c in ax.collections if isinstance(c, QuadMesh)]
                self.assertEqual(len(meshes), len(self.groups))
                limits = {(m.norm.vmin, m.norm.vmax) for m in meshes}
                self.assertEqual(len(limits), 1, limits)
                self.assertEqual(all(isinstance(m.norm, LogNorm) for m in meshes),
                                 scale == "log")
                vmax = max(float(np.max(fig_maps.mean_grid(g, "train")[0]))
                           for g in self.groups)
                self.assertAlmostEqual(meshes[0].norm.vmax, vmax)
                colourbars = [ax for ax in fig.axes if ax.get_label() == "<colorbar>"]
                self.assertEqual(len(colourbars), 1)
                self.assertEqual(overlaps_across_panels(fig), [])

    def test_the_overlap_check_sees_a_collision(self):
        fig, (a, b) = plt.subplots(1, 2, figsize=(8, 3))
        a.set_xlabel("x label of the left panel")
        b.set_xlabel("x label of the right panel")
        a.xaxis.set_label_coords(0.5, -0.15)
        b.xaxis.set_label_coords(0.5, -0.15)
        self.assertFalse(overlaps_across_panels(fig))
        b.xaxis.set_label_coords(-0.6, -0.15)  # pushed under the left panel
        self.assertTrue(overlaps_across_panels(fig))

    def test_heatmap_cells_on_integer_edges_and_stations_labelled(self):
        g = self.groups[0]
        fig = fig_maps.fig_heatmaps(g, "linear")
        ax = fig.axes[0]
        mesh = next(c for c in ax.collections if isinstance(c, QuadMesh))
        coords = mesh.get_coordinates()  # (H+1, W+1, 2) cell corners
        meta = g["runs"][0]["meta"]
        self.assertEqual(coords.shape[:2], (meta["height"] + 1, meta["width"] + 1))
        self.assertEqual(list(coords[0, :, 0]), list(range(meta["width"] + 1)))
        self.assertEqual(list(coords[:, 0, 1]), list(range(meta["height"] + 1)))
        self.assertTrue(all(float(t).is_integer() for t in ax.get_xticks()))
        rects = [p for p in ax.patches if isinstance(p, Rectangle)]
        self.assertEqual(sorted((r.get_x(), r.get_y()) for r in rects),
                         sorted((s["x0"], s["y0"]) for s in meta["stations"]))
        labels = [t.get_text() for t in ax.texts]
        shares = g["stats"]["train_share"][0]
        for s, share in zip(meta["stations"], shares):
            self.assertIn(f"{s['name']} {100 * share:.1f}%", labels)

    def test_summary_test_drive_shares_its_y_range(self):
        fig = fig_summary.fig_summary_test_drive(self.groups)
        ylims = {ax.get_ylim() for ax in self.data_axes(fig) if ax.get_ylabel() != "" or
                 ax.get_xlabel() == "test episode"}
        self.assertEqual(len(ylims), 1, ylims)
        self.assertEqual(overlaps_across_panels(fig), [])

    def test_summary_training_shares_y_ranges_per_kind(self):
        fig = fig_summary.fig_summary_training(self.groups, 20)
        by_row = {}
        for sf in fig.subfigs:
            for k, ax in enumerate(sf.axes):
                if ax.has_data():
                    by_row.setdefault(k, set()).add(ax.get_ylim())
        self.assertEqual(sorted(by_row), [0, 1, 2])
        for k, lims in by_row.items():
            self.assertEqual(len(lims), 1, (k, lims))
        self.assertEqual(overlaps_across_panels(fig), [])

    def test_summary_station_share_shares_its_y_range(self):
        fig = fig_summary.fig_summary_station_share(self.groups)
        self.assertEqual(len({ax.get_ylim() for ax in self.data_axes(fig)}), 1)
        self.assertEqual(overlaps_across_panels(fig), [])

    def test_training_has_reward_per_step_beside_reward_per_episode(self):
        g = self.groups[0]
        fig = fig_training.fig_training(g, 20)
        labels = [ax.get_ylabel() for ax in fig.axes]
        self.assertEqual(labels[0], "reward per episode")
        self.assertTrue(labels[1].startswith("reward per step"))
        self.assertEqual(labels[2], "steps per episode")
        self.assertEqual(overlaps_across_panels(fig), [])
        # The per-step curve is the mean of reward / steps, not reward per episode again.
        d = fig_training.training_data(g, 20)
        r = g["runs"][0]["train"]
        x, m, _ = fig_training.window_stats(r["reward"] / np.maximum(r["steps"], 1), 20)
        np.testing.assert_allclose(d["series"]["per_step"][0][0][:len(m)], m)

    def test_per_experiment_figures_have_no_colliding_labels(self):
        g = next(g for g in self.groups if len(g["runs"]) == 2)
        for make in (lambda: fig_maps.fig_heatmaps(g, "linear"),
                     lambda: fig_maps.fig_heatmaps(g, "log"),
                     lambda: fig_test.fig_test_drive(g), lambda: fig_test.fig_trace(g),
                     lambda: fig_test.fig_station_share(g)):
            fig = make()
            with self.subTest(figure=fig._suptitle.get_text() if fig._suptitle else ""):
                self.assertEqual(overlaps_across_panels(fig), [])
            plt.close(fig)

    def test_two_seeds_drawn_thin_with_their_mean(self):
        g = next(g for g in self.groups if len(g["runs"]) == 2)
        fig = fig_training.fig_training(g, 20)
        widths = sorted(line.get_linewidth() for line in fig.axes[0].get_lines()
                        if len(line.get_xdata()) > 2)
        self.assertEqual(len(widths), 3)  # two seeds and their mean
        self.assertLess(widths[0], widths[-1])

    def test_station_share_error_bars_stay_in_0_100(self):
        for g in self.groups:
            data = fig_test.share_data(g)
            fig, ax = plt.subplots()
            fig_test.draw_station_share(ax, g, data)
            for coll in ax.collections:
                segs = getattr(coll, "get_segments", lambda: [])()
                for seg in segs:
                    self.assertGreaterEqual(float(np.min(seg[:, 1])), -1e-9)
                    self.assertLessEqual(float(np.max(seg[:, 1])), 100 + 1e-9)


class RecordedSeries(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.root = TempRoot("mindgraph_records_test_")
        t = cls.root.path
        for seed in (1, 2):
            make_run(os.path.join(t, "rec", f"s{seed}"), "EXP07", "M2", "slow", "same", seed,
                     "--train-record", "mood_mean,drive_max", "--record-stride", "5",
                     "--test-record", "mood,drive", episodes=300, tests=6)
        # A vector recorded whole (docs/outputs.md: NAME_0, NAME_1, ...).
        make_run(os.path.join(t, "vec", "s1"), "TWO_DRIVES", "M1", "slow", "same", 1,
                 "--train-record", "needs_0_mean,needs_1_mean,needs_0_max,mood_mean",
                 "--test-record", "needs_0,needs_1,drive", episodes=100, tests=3)
        cls.out = os.path.join(t, "out")
        cls.proc = run_report(os.path.join(t, "rec"), "--out", cls.out, "--formats", "png",
                              "--record-tests", "1,4")
        cls.groups = load_groups([os.path.join(t, "rec")])

    @classmethod
    def tearDownClass(cls):
        cls.root.cleanup()

    def test_record_figures_written_and_shown(self):
        self.assertEqual(self.proc.returncode, 0, self.proc.stderr)
        for stem in ("train_record", "test_record"):
            p = os.path.join(self.out, "EXP07", f"{stem}.png")
            assert_png_ok(self, p)
        with open(os.path.join(self.out, "index.html"), encoding="utf-8") as f:
            text = f.read()
        self.assertIn("EXP07/train_record.png", text)
        self.assertIn("EXP07/test_record.png", text)

    def test_train_record_one_panel_per_column_on_episode_numbers(self):
        fig = fig_records.fig_train_record(self.groups[0], 25)
        panels = [ax for ax in fig.axes if ax.get_visible()]
        self.assertEqual([ax.get_ylabel() for ax in panels], ["mood_mean", "drive_max"])
        self.assertEqual(overlaps_across_panels(fig), [])
        line = panels[0].get_lines()[0]
        # Windows of 25 episodes over rows every 5 episodes: 5 rows a window, whose
        # episodes 0, 5, ..., 20 have the mean 10.
        self.assertAlmostEqual(float(line.get_xdata()[0]), 10.0)
        title = fig._suptitle.get_text().replace("\n", " ")
        self.assertIn("recorded every 5 episodes", title)
        self.assertIn("windows of 25 episodes", title)

    def test_short_runs_get_smaller_windows_not_one_point(self):
        # 300 episodes with the paper's window of 100 would be three points; 60 recorded
        # rows with a window of 20 rows, three: both get about ten.
        g = self.groups[0]
        d = fig_training.training_data(g, 100)
        self.assertEqual(d["window"], 30)
        self.assertEqual(len(d["x"]), 10)
        fig = fig_records.fig_train_record(g, 100)
        self.assertEqual(len(fig.axes[0].get_lines()[0].get_xdata()), 10)
        self.assertIn("windows of 30 episodes", fig._suptitle.get_text().replace("\n", " "))

    def test_vector_elements_share_a_panel(self):
        self.assertEqual(recorded.panels(["needs_0_mean", "needs_1_mean", "needs_0_max",
                                          "mood_mean", "x_2"], training=True),
                         [("needs_*_mean", [0, 1]), ("needs_0_max", [2]), ("mood_mean", [3]),
                          ("x_2", [4])])
        self.assertEqual(recorded.panels(["needs_0", "needs_1", "drive"], training=False),
                         [("needs_*", [0, 1]), ("drive", [2])])
        g = load_groups([os.path.join(self.root.path, "vec")])[0]
        fig = fig_records.fig_train_record(g, 20)
        panels = [ax for ax in fig.axes if ax.get_visible()]
        self.assertEqual([ax.get_ylabel() for ax in panels],
                         ["needs_*_mean", "needs_0_max", "mood_mean"])
        self.assertEqual(len(panels[0].get_lines()), 2)
        fig = fig_records.fig_test_record(g)
        panels = [ax for ax in fig.axes if ax.get_visible()]
        self.assertEqual([ax.get_ylabel() for ax in panels], ["needs_*", "drive"])
        self.assertEqual(len(panels[0].get_lines()), 2 * 3)  # two elements, three tests
        self.assertEqual(overlaps_across_panels(fig), [])

    def test_nan_episodes_do_not_blank_a_window(self):
        v = np.array([1.0, np.nan, 3.0, np.nan, np.nan, np.nan, 5.0])
        np.testing.assert_allclose(recorded.window_means(v, 3)[[0, 2]], [2.0, 5.0])
        self.assertTrue(np.isnan(recorded.window_means(v, 3)[1]))

    def test_test_record_selected_tests_and_drive_matches_trace(self):
        from mgreport import runs as runs_mod
        r = self.groups[0]["runs"][0]
        self.assertEqual(sorted(r["records"]["test"]["tests"]), [0, 1, 2])  # default: 3
        opts = {"trace_test": 1, "record_tests": [1, 4], "near_cells": 2, "drive_ranges": []}
        again = runs_mod.load_run(r["dir"], opts)
        tests = again["records"]["test"]["tests"]
        self.assertEqual(sorted(tests), [1, 4])
        j = again["records"]["test"]["names"].index("drive")
        np.testing.assert_allclose(tests[1]["values"][:, j], again["traces"][1]["drive"])
        self.groups[0]["runs"][0] = again
        fig = fig_records.fig_test_record(self.groups[0])
        self.assertEqual([ax.get_ylabel() for ax in fig.axes], ["mood", "drive"])
        self.assertEqual(overlaps_across_panels(fig), [])
        self.assertEqual([line.get_label() for line in fig.axes[0].get_lines()],
                         ["test 1", "test 4"])


@unittest.skipUnless(MINDGRAPH, "set MINDGRAPH_BIN to the built mindgraph program")
class ArchitectureGraph(unittest.TestCase):
    def graph(self, *args):
        return subprocess.run([MINDGRAPH, "graph", *args], capture_output=True)

    def test_dot_has_groups_run_order_ports_and_flags(self):
        m1 = os.path.join(SOURCE_ROOT, "architectures", "m1.yaml")
        proc = self.graph(m1, "--format", "dot")
        self.assertEqual(proc.returncode, 0, proc.stderr)
        dot = proc.stdout.decode()
        self.assertIn("rankdir=TB", dot)
        for group in ("action", "motor", "sensing", "perception", "drive", "reward",
                      "learning"):
            self.assertIn(f'subgraph "cluster_{group}"', dot)
        self.assertIn('label="1. select\\naction.epsilon_greedy"', dot)  # runs first
        self.assertIn('"m:features" -> "c:select" [label="features (previous)", style=dashed',
                      dot)
        self.assertIn('"c:reward" -> "m:reward_want" [label="want"]', dot)  # a port name
        self.assertIn("(read by the run protocol only)", dot)
        self.assertNotIn("(unread output)", dot)
        proc = self.graph(m1, "--format", "dot", "--set", "run.bindings={}")
        self.assertIn("(unread output)", proc.stdout.decode())

    def test_rendered_formats_and_page_shape(self):
        m2 = os.path.join(SOURCE_ROOT, "architectures", "m2.yaml")
        svg = self.graph(m2, "--format", "svg")
        self.assertEqual(svg.returncode, 0, svg.stderr)
        self.assertIn(b"<svg", svg.stdout)
        png = self.graph(m2, "--format", "png")
        self.assertTrue(png.stdout.startswith(PNG_SIGNATURE))
        # Fits a page: not a long strip (the left-to-right drawing was 8:1).
        w = int.from_bytes(png.stdout[16:20], "big")
        h = int.from_bytes(png.stdout[20:24], "big")
        self.assertLess(max(w, h) / min(w, h), 2.0, (w, h))


if __name__ == "__main__":
    unittest.main(verbosity=2)
