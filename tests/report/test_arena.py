#!/usr/bin/python3
"""The report's arena picture (issue 28, item 5; cli/report/mgreport/fig_arena.py): for an
arena run the episodic section draws the arena (walls, obstacles, patches by kind) with the
robot's training trajectories (train_world.csv: the first, the middle and the last episode)
and test trajectories (test_world.csv); the page shows it; a run folder written before those
files gets the arena from world.config without trajectories, with a warning; a damaged
test_world.csv is exit 2 naming the file and the line, nothing written; the script
cli/report/arena_figures.py draws its panels with the same functions.

The runs are real: `mindgraph run architectures/arena/m1_scenario_ii.yaml` for a few short
episodes (under a second), with the program CTest names in $MINDGRAPH_BIN (else the source
tree's build/bin/mindgraph). CTest registers it as `report.arena`.
"""
import json
import os
import shutil
import subprocess
import unittest

import numpy

from helpers import (MINDGRAPH, PYTHON, REPORT_DIR, SOURCE_ROOT, TempRoot, assert_png_ok,
                     run_report)

import matplotlib.image as mpimg  # noqa: E402  (helpers chose the Agg backend)

EXP = "ARENA_M1_SCENARIO_II"


def arena_run(folder, seed):
    subprocess.run([MINDGRAPH, "run", os.path.join(SOURCE_ROOT, "architectures", "arena",
                                                   "m1_scenario_ii.yaml"),
                    "--episodes", "9", "--max-steps", "200", "--test-episodes", "3",
                    "--test-max-steps", "200", "--seed", str(seed), "--quiet",
                    "--checkpoint-every", "0", "--out", folder], check=True, capture_output=True)


def count_colour(png, rgb, tol=0.01):
    img = mpimg.imread(png)[..., :3]
    return int((numpy.abs(img - numpy.array(rgb)).max(axis=-1) < tol).sum())


class ArenaReport(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        if not MINDGRAPH:
            raise AssertionError("no mindgraph program: set MINDGRAPH_BIN or build build/bin/mindgraph")
        cls.root = TempRoot("mindgraph_report_arena_")
        t = cls.tmp = cls.root.path
        cls.runs = os.path.join(t, "runs")
        for seed in (1, 2):
            arena_run(os.path.join(cls.runs, f"seed{seed}"), seed)
        cls.out = os.path.join(t, "out")
        cls.proc = run_report(cls.runs, "--out", cls.out, "--formats", "png")

    @classmethod
    def tearDownClass(cls):
        cls.root.cleanup()

    def page(self, out):
        with open(os.path.join(out, "index.html"), encoding="utf-8") as f:
            return f.read()

    def test_arena_picture_written_and_on_the_page(self):
        self.assertEqual(self.proc.returncode, 0, self.proc.stderr)
        png = os.path.join(self.out, "episodic", EXP, "arena.png")
        self.assertTrue(os.path.isfile(png), os.listdir(os.path.dirname(png)))
        assert_png_ok(self, png)
        page = self.page(self.out)
        self.assertIn(f'episodic/{EXP}/arena.png', page)
        self.assertIn("The arena (walls, obstacles, patches by kind) with the robot", page)
        # The arena comes first among the group's figures.
        self.assertLess(page.index(f"episodic/{EXP}/arena.png"),
                        page.index(f"episodic/{EXP}/training.png"))

    def test_picture_draws_the_wall_and_both_kinds(self):
        png = os.path.join(self.out, "episodic", EXP, "arena.png")
        # Scenario II's wall (grey 0.45), food (orange) and water (blue) at alpha 0.45 on white.
        # (An arena without obstacles has ~150 such pixels, the walls' antialiased edges;
        # scenario II's wall ~20,000 in each of its four panels.)
        self.assertGreater(count_colour(png, (0.45, 0.45, 0.45)), 5000, "no obstacle drawn")
        orange = numpy.array([1.0, 0.498, 0.055]) * 0.45 + 0.55
        blue = numpy.array([0.122, 0.467, 0.706]) * 0.45 + 0.55
        self.assertGreater(count_colour(png, orange), 3000, "no food patch drawn")
        self.assertGreater(count_colour(png, blue), 3000, "no water patch drawn")

    def test_trajectories_read_from_the_world_traces(self):
        import sys
        sys.path.insert(0, REPORT_DIR)
        from mgreport import episodic
        r = episodic.load_run(os.path.join(self.runs, "seed1"), {})
        a = r["arena"]
        self.assertIsNotNone(a)
        self.assertEqual(sorted(a["train"]), [0, 4, 8])  # the first, the middle, the last
        self.assertEqual(sorted(a["test"]), [0, 1, 2])
        xs, ys = a["test"][0]
        self.assertTrue(((xs > 0) & (xs < 1) & (ys > 0) & (ys < 1)).all())
        with open(os.path.join(self.runs, "seed1", "test_world.csv")) as f:
            first = f.readlines()[1].split(",")
        self.assertEqual((xs[0], ys[0]), (float(first[2]), float(first[3])))

    def test_run_without_world_traces(self):
        old = os.path.join(self.tmp, "old", "seed1")
        shutil.copytree(os.path.join(self.runs, "seed1"), old)
        for f in ("train_world.csv", "test_world.csv"):
            os.remove(os.path.join(old, f))
        path = os.path.join(old, "run.json")
        with open(path, encoding="utf-8") as f:
            info = json.load(f)
        del info["world"]["picture"], info["world"]["trace_fields"]
        with open(path, "w", encoding="utf-8") as f:
            json.dump(info, f)
        out = os.path.join(self.tmp, "old-out")
        p = run_report(old, "--out", out, "--formats", "png")
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertIn("without train_world.csv or test_world.csv", p.stderr)
        png = os.path.join(out, "episodic", EXP, "arena.png")
        assert_png_ok(self, png)
        self.assertGreater(count_colour(png, (0.45, 0.45, 0.45)), 5000, "no obstacle drawn")

    def test_damaged_world_trace_is_an_input_error(self):
        bad = os.path.join(self.tmp, "bad", "seed1")
        shutil.copytree(os.path.join(self.runs, "seed1"), bad)
        path = os.path.join(bad, "test_world.csv")
        with open(path) as f:
            lines = f.readlines()
        cells = lines[3].rstrip("\n").split(",")
        cells[2] = "abc"
        lines[3] = ",".join(cells) + "\n"
        with open(path, "w") as f:
            f.writelines(lines)
        out = os.path.join(self.tmp, "bad-out")
        p = run_report(bad, "--out", out)
        self.assertEqual(p.returncode, 2, p.stderr)
        self.assertIn(f"{path}: line 4: column 3 (x): not a number: 'abc'", p.stderr)
        self.assertFalse(os.path.exists(out), "an input error must leave no output")

    def test_arena_figures_script(self):
        png = os.path.join(self.tmp, "script.png")
        p = subprocess.run([PYTHON, os.path.join(REPORT_DIR, "arena_figures.py"),
                            os.path.join(self.runs, "seed1"), os.path.join(self.runs, "seed2"),
                            "--out", png], capture_output=True, text=True)
        self.assertEqual(p.returncode, 0, p.stderr)
        assert_png_ok(self, png)


if __name__ == "__main__":
    unittest.main()
