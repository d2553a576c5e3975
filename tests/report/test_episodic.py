#!/usr/bin/python3
"""The report on run folders of the protocol `episodic` (any world; cli/report/mgreport/
episodic.py, docs/figures.md "Any world (protocol episodic)"): the generic figures are
written and valid, the page lists them under a section naming the experiment, the world's
type and the protocol, no grid figure is made for them, a folder of grid and episodic runs
gets both sections, and damaged input is exit 2 naming the file and the line, with
nothing written.

The run folders come from make_fake_episodic_run.py (a corridor world simulated in
Python), so the test needs no C++ build. CTest registers it as `report.episodic`.
"""
import csv
import filecmp
import json
import os
import shutil
import unittest
import xml.etree.ElementTree as ET
from urllib.parse import unquote

from helpers import (LinkParser, TempRoot, assert_png_ok, make_episodic_run, make_run,
                     read_rows, run_report)

GENERIC = ["training", "needs", "place_share", "test", "test_trace"]
RECORDS = ["train_record", "test_record"]
# What the grid folders get and an episodic one must not.
GRID_STEMS = ("heatmap", "test_drive", "test_drive_trace", "station_share")
GRID_FILES = ("summary.csv", "summary_runs.csv", "findings.csv")


def page_of(out):
    with open(os.path.join(out, "index.html"), encoding="utf-8") as f:
        return f.read()


def all_files(out):
    return sorted(os.path.relpath(os.path.join(d, f), out)
                  for d, _, fs in os.walk(out) for f in fs)


class EpisodicReport(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.root = TempRoot("mindgraph_report_episodic_")
        cls.tmp = t = cls.root.path
        rec = ["--train-record", "q_mean,loss_mean", "--test-record", "energy,q"]
        make_episodic_run(os.path.join(t, "ep", "corridor", "seed1"), "CORRIDOR", 1, *rec)
        make_episodic_run(os.path.join(t, "ep", "corridor", "seed2"), "CORRIDOR", 2, *rec)
        make_episodic_run(os.path.join(t, "ep", "two", "seed3"), "TWO_NEEDS", 3,
                          "--needs", "energy,water", "--places", "food,well", "--length", "6",
                          "--decay", "0.25")
        make_run(os.path.join(t, "grid", "exp01"), "EXP01", "M1", "slow", "same", 42,
                 episodes=100, tests=5)
        cls.out = os.path.join(t, "out")
        cls.proc = run_report(os.path.join(t, "ep"), "--out", cls.out, "--window", "20",
                              "--formats", "png,svg")
        cls.mixed = os.path.join(t, "mixed")
        cls.mixed_proc = run_report(os.path.join(t, "ep", "corridor"), os.path.join(t, "grid"),
                                    "--out", cls.mixed, "--window", "20", "--formats", "png")

    @classmethod
    def tearDownClass(cls):
        cls.root.cleanup()

    def copy_run(self, name, src=("ep", "corridor", "seed1")):
        dst = os.path.join(self.tmp, "cases", name)
        shutil.rmtree(dst, ignore_errors=True)
        shutil.copytree(os.path.join(self.tmp, *src), dst)
        return dst

    def assert_input_error(self, run_dir, *needles):
        out = os.path.join(self.tmp, "cases", os.path.basename(run_dir) + "-out")
        p = run_report(run_dir, os.path.join(self.tmp, "grid"), "--out", out)
        self.assertEqual(p.returncode, 2, p.stderr)
        for n in needles:
            self.assertIn(n, p.stderr)
        self.assertFalse(os.path.exists(out), "an input error must leave no output")
        return p.stderr

    # ------------------------------------------------------------------ the figures

    def test_exit_status(self):
        self.assertEqual(self.proc.returncode, 0, self.proc.stderr)
        self.assertTrue(self.proc.stdout.strip().endswith("index.html"))
        self.assertEqual(self.mixed_proc.returncode, 0, self.mixed_proc.stderr)

    def test_figures_exist_and_are_valid(self):
        expected = {"CORRIDOR": GENERIC + RECORDS, "TWO_NEEDS": GENERIC}
        for gid, stems in expected.items():
            folder = os.path.join(self.out, "episodic", gid)
            made = sorted(f for f in os.listdir(folder))
            self.assertEqual(made, sorted(f"{s}.{x}" for s in stems for x in ("png", "svg")),
                             gid)
            for stem in stems:
                assert_png_ok(self, os.path.join(folder, stem + ".png"))
                root = ET.parse(os.path.join(folder, stem + ".svg")).getroot()
                self.assertTrue(root.tag.endswith("svg"), f"{gid}/{stem}.svg")

    def test_page_lists_the_figures(self):
        page = page_of(self.out)
        links = LinkParser()
        links.feed(page)
        for gid, stems in (("CORRIDOR", GENERIC + RECORDS), ("TWO_NEEDS", GENERIC)):
            for stem in stems:
                self.assertIn(f"episodic/{gid}/{stem}.png", links.imgs)
                self.assertIn(f"episodic/{gid}/{stem}.svg", links.hrefs)
        for src in links.imgs + [h for h in links.hrefs if not h.startswith("#")]:
            self.assertTrue(os.path.exists(os.path.join(self.out, unquote(src))), src)
        self.assertEqual(links.scripts, [])
        self.assertIn('<h2 id="episodic">Any world (protocol episodic)</h2>', page)
        # Each section: the experiment, the world's type (world.config.type), the protocol.
        self.assertIn("CORRIDOR: corridor world, 2 seeds", page)
        self.assertIn("TWO_NEEDS: corridor world, seed 3", page)
        self.assertIn("protocol <b>episodic</b>", page)
        self.assertIn("corridor (length 8, decay 0.5)", page)
        self.assertIn("needs energy (min 0, max 10, homeostasis 6); water", page)
        self.assertIn("places food, well", page)

    def test_survival_on_the_page(self):
        page = page_of(self.out)
        for seed in (1, 2):
            rows = read_rows(os.path.join(self.tmp, "ep", "corridor", f"seed{seed}", "test.csv"))
            survived = sum(1 for r in rows if r["died"] == "0")
            self.assertIn(f'<td class="n">{seed}</td><td>yes</td><td class="n">'
                          f"{survived}/{len(rows)}</td>", page)

    def test_no_grid_figure_for_episodic_folders(self):
        files = all_files(self.out)
        for f in files:
            stem = os.path.splitext(os.path.basename(f))[0]
            self.assertFalse(stem.startswith("summary_"), f)
            self.assertNotIn(stem, GRID_STEMS, f)
        for f in GRID_FILES:
            self.assertNotIn(f, files)
        page = page_of(self.out)
        self.assertNotIn('id="findings"', page)
        self.assertNotIn('id="summary"', page)
        self.assertNotIn("heat map", page.lower())

    def test_mixed_folder_makes_both_sections(self):
        page = page_of(self.mixed)
        for anchor in ("findings", "summary", "experiments", "episodic", "graphs"):
            self.assertIn(f'id="{anchor}"', page)
        self.assertLess(page.index('id="experiments"'), page.index('id="episodic"'))
        self.assertTrue(os.path.exists(os.path.join(self.mixed, "EXP01", "heatmap.png")))
        self.assertTrue(os.path.exists(os.path.join(self.mixed, "summary_training.png")))
        for stem in GENERIC + RECORDS:
            self.assertTrue(os.path.exists(
                os.path.join(self.mixed, "episodic", "CORRIDOR", stem + ".png")), stem)
        self.assertFalse(os.path.exists(os.path.join(self.mixed, "CORRIDOR")))
        self.assertEqual(os.listdir(os.path.join(self.mixed, "episodic")), ["CORRIDOR"])
        rows = read_rows(os.path.join(self.mixed, "summary.csv"))
        self.assertEqual([r["experiment"] for r in rows], ["EXP01"])

    def test_incomplete_run(self):
        run = os.path.join(self.tmp, "cases", "incomplete")
        make_episodic_run(run, "HALF", 5, "--incomplete")
        out = run + "-out"
        p = run_report(run, "--out", out, "--formats", "png")
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertTrue(os.path.exists(os.path.join(out, "episodic", "HALF", "training.png")))
        self.assertFalse(os.path.exists(os.path.join(out, "episodic", "HALF", "test.png")))
        page = page_of(out)
        self.assertIn("incomplete", page)
        self.assertIn("not produced (no test episodes (test.csv missing or empty))", page)

    def test_world_type_from_the_architecture(self):
        """A world whose description (world.config) omits its type: the architecture's
        world section names it."""
        run = self.copy_run("no-type")
        path = os.path.join(run, "run.json")
        with open(path, encoding="utf-8") as f:
            meta = json.load(f)
        del meta["world"]["config"]["type"]
        meta["architecture"] = {"world": {"type": "tube", "length": 8}}
        with open(path, "w", encoding="utf-8") as f:
            json.dump(meta, f)
        out = run + "-out"
        p = run_report(run, "--out", out, "--formats", "png")
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertIn("CORRIDOR: tube world, seed 1", page_of(out))

    def test_generator_is_deterministic(self):
        a = os.path.join(self.tmp, "cases", "det-a")
        b = os.path.join(self.tmp, "cases", "det-b")
        for d in (a, b):
            make_episodic_run(d, "DET", 9, "--train-record", "x_mean", "--test-record", "energy")
        names = sorted(os.listdir(a))
        self.assertIn("train_record.csv", names)
        self.assertEqual(names, sorted(os.listdir(b)))
        _, mismatch, errors = filecmp.cmpfiles(a, b, names, shallow=False)
        self.assertEqual((mismatch, errors), ([], []))
        with open(os.path.join(a, "train.csv"), encoding="utf-8") as f:
            row = next(csv.DictReader(f))
        self.assertNotIn(".", row["steps"])  # integers without a decimal point

    # ------------------------------------------------------------------ damaged input

    def rewrite(self, path, edit):
        with open(path, encoding="utf-8") as f:
            lines = f.read().split("\n")
        edit(lines)
        with open(path, "w", encoding="utf-8") as f:
            f.write("\n".join(lines))

    def test_nan_where_a_count_is_expected(self):
        run = self.copy_run("nan-steps")
        path = os.path.join(run, "train.csv")

        def edit(lines):  # line 5 of the file: episode 3
            f = lines[4].split(",")
            f[1] = "nan"
            lines[4] = ",".join(f)
        self.rewrite(path, edit)
        # Every run CSV refuses NaN first, with the file, line and column (csvread.py).
        self.assert_input_error(run, f"{path}: line 5: column 2 (steps): not a finite "
                                "number: 'nan'")

    def test_fraction_in_place_count(self):
        run = self.copy_run("fraction")
        path = os.path.join(run, "test.csv")

        def edit(lines):
            f = lines[3].split(",")
            f[-1] = "2.5"
            lines[3] = ",".join(f)
        self.rewrite(path, edit)
        self.assert_input_error(run, f"{path}: line 4: column 10 (in_food)")

    def test_missing_column(self):
        run = self.copy_run("no-column")
        path = os.path.join(run, "train.csv")
        self.rewrite(path, lambda lines: lines.__setitem__(
            slice(None), [",".join(ln.split(",")[:-1]) for ln in lines]))
        self.assert_input_error(run, f"{path}: line 1: header", "column 10 'in_food' missing")

    def test_short_row(self):
        run = self.copy_run("short-row")
        path = os.path.join(run, "train.csv")
        self.rewrite(path, lambda lines: lines.__setitem__(7, lines[7].rsplit(",", 1)[0]))
        self.assert_input_error(run, f"{path}: line 8: 9 columns, expected 10")

    def test_place_outside_the_world(self):
        run = self.copy_run("bad-place")
        path = os.path.join(run, "test_trace.csv")

        def edit(lines):
            f = lines[2].split(",")
            f[-1] = "1"  # the corridor has one place: index 0 (or -1, none)
            lines[2] = ",".join(f)
        self.rewrite(path, edit)
        self.assert_input_error(run, f"{path}: line 3: column 6 (place): expected a whole "
                                "number -1..0, got '1'")

    def test_missing_file_of_a_completed_run(self):
        run = self.copy_run("no-test")
        os.remove(os.path.join(run, "test.csv"))
        self.assert_input_error(run, os.path.join(run, "test.csv") + ": file missing")

    def test_run_json_without_needs(self):
        run = self.copy_run("no-needs")
        path = os.path.join(run, "run.json")
        with open(path, encoding="utf-8") as f:
            text = f.read()
        with open(path, "w", encoding="utf-8") as f:
            f.write(text.replace('"needs"', '"needz"', 1))
        self.assert_input_error(run, f"{path}: key 'world.needs' missing")


if __name__ == "__main__":
    unittest.main()
