#!/usr/bin/python3
"""Tests of the report generator (cli/report/mindgraph_report.py): the files it writes,
the numbers of its tables, its page, and its errors.

Run with Debian's interpreter (it has numpy and matplotlib):
    /usr/bin/python3 tests/report/test_report.py [-v]
CTest registers it as `report.files` (tests/report/CMakeLists.txt). The expected numbers
are recomputed here with the csv and statistics modules only, not with the report's own
code.
"""
import json
import os
import shutil
import statistics
import subprocess
import unittest
import xml.etree.ElementTree as ET
import re
from urllib.parse import unquote

from helpers import (EPISODES, MINDGRAPH, PYTHON, REPORT, TESTS, LinkParser, TempRoot,
                     assert_png_ok, load_meta, make_run, read_rows, run_report, write_rows)

import numpy  # noqa: E402 (after helpers: it exits 77 without numpy)

PER_GROUP = ["training", "heatmap", "test_drive", "test_drive_trace", "station_share"]
SUMMARY = ["summary_training", "summary_heatmaps", "summary_heatmaps_log",
           "summary_test_drive", "summary_station_share"]

# (folder under the temp root, experiment, model, metabolism, world, seed)
RUNS = [
    ("sweep/exp01/seed42", "EXP01", "M1", "slow", "same", 42),
    ("sweep/exp01/seed11", "EXP01", "M1", "slow", "same", 11),
    ("sweep/exp10/seed42", "EXP10", "M2", "slow", "different", 42),
    ("sweep/exp10/seed11", "EXP10", "M2", "slow", "different", 11),
    ("single/exp06", "EXP06", "M1", "fast", "different", 7),  # some tests die
]


def expected_run(folder):
    """Numbers of one run, from its files, computed independently of the report."""
    meta = load_meta(folder)
    rows = read_rows(os.path.join(folder, "test.csv"))
    names = [s["name"] for s in meta["world"]["stations"]]
    drives = [float(r["mean_drive"]) for r in rows]
    survived = sum(1 for r in rows if int(r["steps"]) == meta["protocol"]["test_max_steps"])
    total = sum(int(r["steps"]) for r in rows)
    shares = {n: sum(int(r["visits_" + n]) for r in rows) / total for n in names}
    return {"meta": meta, "names": names, "mean_drive": statistics.fmean(drives),
            "survived": survived, "n": len(rows), "shares": shares}


def top_stations(names, shares):
    best = max(shares.values())
    if best == 0:
        return "none"
    return "/".join(n for n in names if shares[n] == best)


class ReportTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.root = TempRoot("mindgraph_report_test_")
        cls.tmp = cls.root.path
        for sub, exp, model, metab, world, seed in RUNS:
            make_run(os.path.join(cls.tmp, sub), exp, model, metab, world, seed)
        cls.out = os.path.join(cls.tmp, "out")
        cls.proc = run_report(os.path.join(cls.tmp, "sweep", "exp01"),
                              os.path.join(cls.tmp, "sweep", "exp10"),
                              os.path.join(cls.tmp, "single", "exp06"),
                              "--out", cls.out, "--window", "50", "--trace-test", "3")

    @classmethod
    def tearDownClass(cls):
        cls.root.cleanup()

    def copy_run(self, sub, name):
        dst = os.path.join(self.tmp, "cases", name)
        shutil.rmtree(dst, ignore_errors=True)
        shutil.copytree(os.path.join(self.tmp, sub), dst)
        return dst

    # --- the successful report -----------------------------------------------------------
    def test_exit_status_and_index_path(self):
        self.assertEqual(self.proc.returncode, 0, self.proc.stderr)
        printed = self.proc.stdout.strip().splitlines()[-1]
        self.assertTrue(os.path.samefile(printed, os.path.join(self.out, "index.html")))

    def expected_pngs(self):
        rel = [f"{s}.png" for s in SUMMARY]
        for exp in sorted({r[1] for r in RUNS}):
            rel += [f"{exp}/{f}.png" for f in PER_GROUP]
        if MINDGRAPH:
            rel += ["graphs/graph_1.png", "graphs/graph_2.png"]  # M1 and M2
        return rel

    def test_expected_files_exist(self):
        self.assertEqual(self.proc.returncode, 0, self.proc.stderr)
        expected = ["index.html", "summary.csv", "summary_runs.csv", "findings.csv"]
        for rel in self.expected_pngs():
            expected += [rel, rel[:-4] + ".svg"]
        for rel in expected:
            self.assertTrue(os.path.isfile(os.path.join(self.out, rel)), rel)
        leftovers = [f for _, _, files in os.walk(self.out) for f in files if ".tmp" in f]
        self.assertEqual(leftovers, [], "temporary files left behind")

    def test_no_record_figures_without_record_files(self):
        for d, _, files in os.walk(self.out):
            self.assertFalse([f for f in files if "_record" in f], d)
        with open(os.path.join(self.out, "index.html"), encoding="utf-8") as f:
            self.assertNotIn("record.csv", f.read())

    def test_pngs_valid_and_not_blank(self):
        pngs = [os.path.join(d, f) for d, _, files in os.walk(self.out)
                for f in files if f.endswith(".png")]
        self.assertEqual(sorted(os.path.relpath(p, self.out) for p in pngs),
                         sorted(self.expected_pngs()))
        for p in pngs:
            with self.subTest(png=os.path.relpath(p, self.out)):
                assert_png_ok(self, p)

    def test_svgs_parse(self):
        for d, _, files in os.walk(self.out):
            for f in files:
                if f.endswith(".svg"):
                    root = ET.parse(os.path.join(d, f)).getroot()
                    self.assertTrue(root.tag.endswith("svg"), f)

    def test_summary_numbers(self):
        rows = {r["experiment"]: r for r in read_rows(os.path.join(self.out, "summary.csv"))}
        self.assertEqual(sorted(rows), ["EXP01", "EXP06", "EXP10"])
        groups = {}
        for sub, exp, *_ in RUNS:
            groups.setdefault(exp, []).append(expected_run(os.path.join(self.tmp, sub)))
        for exp, runs in groups.items():
            with self.subTest(experiment=exp):
                row = rows[exp]
                drives = [r["mean_drive"] for r in runs]
                self.assertAlmostEqual(float(row["mean_test_drive"]), statistics.fmean(drives),
                                       places=9)
                k_text, n_text = row["test_survival"].split("/")
                ks = [r["survived"] for r in runs]
                self.assertAlmostEqual(float(k_text), statistics.fmean(ks), places=9)
                self.assertEqual(int(n_text), TESTS)
                names = runs[0]["names"]
                mean_share = {n: statistics.fmean(r["shares"][n] for r in runs) for n in names}
                self.assertEqual(row["most_visited_test"], top_stations(names, mean_share))
                self.assertAlmostEqual(float(row["most_visited_test_share"]),
                                       max(mean_share.values()), places=9)
                seeds = sorted(r["meta"]["seed"] for r in runs)
                self.assertEqual(row["seeds"], " ".join(map(str, seeds)))
                times = [r["meta"]["train_wall_time_s"] for r in runs]
                self.assertAlmostEqual(float(row["train_wall_time_s"]),
                                       statistics.fmean(times), places=9)
                sps = [r["meta"]["steps_per_second"] for r in runs]
                self.assertAlmostEqual(float(row["steps_per_second"]) / statistics.fmean(sps),
                                       1.0, places=9)
                if len(runs) > 1:
                    self.assertAlmostEqual(float(row["mean_test_drive_std"]),
                                           statistics.stdev(drives), places=9)
                    self.assertAlmostEqual(float(row["test_survival_std"] or 0),
                                           statistics.stdev(ks), places=9)
                else:
                    self.assertEqual(row["mean_test_drive_std"], "")
                    self.assertEqual(row["test_survival"], f"{ks[0]}/{TESTS}")
                self.assertEqual(row["model"], runs[0]["meta"]["model"])
                self.assertEqual(row["metabolism"], runs[0]["meta"]["world"]["metabolism_name"])
                self.assertEqual(row["world"], runs[0]["meta"]["world"]["world_name"])

    def test_summary_runs_numbers(self):
        rows = {r["run_id"]: r for r in read_rows(os.path.join(self.out, "summary_runs.csv"))}
        self.assertEqual(len(rows), len(RUNS))
        for sub, exp, _, _, _, seed in RUNS:
            e = expected_run(os.path.join(self.tmp, sub))
            row = rows[f"{exp}_seed{seed}"]
            self.assertAlmostEqual(float(row["mean_test_drive"]), e["mean_drive"], places=12)
            self.assertEqual(row["test_survival"], f"{e['survived']}/{e['n']}")
            self.assertEqual(row["most_visited_test"], top_stations(e["names"], e["shares"]))
            self.assertEqual(row["completed"], "1")
            self.assertEqual(int(row["train_episodes"]), EPISODES)

    def test_index_html_links(self):
        path = os.path.join(self.out, "index.html")
        with open(path, encoding="utf-8") as f:
            text = f.read()
        p = LinkParser()
        p.feed(text)
        local = [u for u in p.imgs + p.hrefs if not u.startswith("#")]
        for u in local:
            self.assertNotRegex(u, r"^[a-z]+:", f"non-relative link {u}")
            self.assertTrue(os.path.exists(os.path.join(self.out, unquote(u))), u)
        self.assertEqual(p.scripts, [], "index.html must not load scripts or stylesheets")
        self.assertNotIn("http://", text)
        self.assertNotIn("https://", text)
        referenced = {os.path.normpath(u) for u in p.imgs}
        pngs = {os.path.relpath(os.path.join(d, f), self.out)
                for d, _, files in os.walk(self.out) for f in files if f.endswith(".png")}
        self.assertEqual(pngs - referenced, set(), "PNGs not shown in index.html")
        for _, exp, _, _, _, seed in RUNS:
            self.assertIn(f"{exp} (", text)
            self.assertIn(f"seed {seed}", text)

    def test_trace_test_option(self):
        with open(os.path.join(self.out, "index.html"), encoding="utf-8") as f:
            self.assertIn("drive trace of test 3", f.read())

    def test_most_visited_never_without_its_share(self):
        with open(os.path.join(self.out, "index.html"), encoding="utf-8") as f:
            text = f.read()

        cells = re.findall(r'<td class="most">([^<]*)</td>', text)
        self.assertTrue(cells, "no most-visited cell found")
        for cell in cells:
            self.assertRegex(cell, r"^[A-D](/[A-D])* \([0-9.]+% of the test steps\)$")

    def test_survival_counts_include_deaths(self):
        e = expected_run(os.path.join(self.tmp, "single", "exp06"))
        self.assertLess(e["survived"], e["n"], "the fake fast run should lose some tests")
        rows = {r["experiment"]: r for r in read_rows(os.path.join(self.out, "summary.csv"))}
        self.assertEqual(rows["EXP06"]["test_survival"], f"{e['survived']}/{e['n']}")

    def test_tied_stations_joined_with_slash(self):
        d = self.copy_run("sweep/exp10/seed42", "tie")
        p = os.path.join(d, "test.csv")
        rows = read_rows(p)
        for r in rows:
            r["visits_A"], r["visits_B"], r["visits_C"], r["visits_D"] = "5", "0", "5", "1"
        write_rows(p, rows)
        out = os.path.join(self.tmp, "out_tie")
        proc = run_report(d, "--out", out, "--formats", "png", "--per-run")
        self.assertEqual(proc.returncode, 0, proc.stderr)
        row = read_rows(os.path.join(out, "summary_runs.csv"))[0]
        self.assertEqual(row["most_visited_test"], "A/C")
        # --per-run: the run's own figures too, in a folder named after the run.
        for f in PER_GROUP:
            assert_png_ok(self, os.path.join(out, "EXP10_seed42", f + ".png"))

    # --- module-level unit checks ------------------------------------------------------
    def test_window_stats(self):
        from mgreport.fig_training import window_stats
        v = numpy.arange(10, dtype=float)
        x, m, s = window_stats(v, 4)
        self.assertEqual(list(m), [1.5, 5.5, 8.5])
        self.assertAlmostEqual(s[0], statistics.pstdev([0, 1, 2, 3]))
        self.assertEqual(list(x), [1.5, 5.5, 8.5])

    # --- incomplete runs and options ---------------------------------------------------
    def test_incomplete_run_is_flagged(self):
        inc = os.path.join(self.tmp, "cases", "incomplete")
        shutil.rmtree(inc, ignore_errors=True)
        make_run(inc, "EXP03", "M1", "fast", "same", 5, "--incomplete")
        out = os.path.join(self.tmp, "out_incomplete")
        proc = run_report(inc, os.path.join(self.tmp, "single", "exp06"), "--out", out,
                          "--formats", "png")
        self.assertEqual(proc.returncode, 0, proc.stderr)
        rows = {r["experiment"]: r for r in read_rows(os.path.join(out, "summary.csv"))}
        self.assertEqual(rows["EXP03"]["completed"], "0/1")
        self.assertEqual(rows["EXP06"]["completed"], "1/1")
        with open(os.path.join(out, "index.html"), encoding="utf-8") as f:
            text = f.read()
        self.assertIn("incomplete", text)
        self.assertTrue(os.path.isfile(os.path.join(out, "EXP03", "training.png")))
        self.assertFalse(os.path.exists(os.path.join(out, "EXP03", "test_drive.png")))
        self.assertFalse(os.path.exists(os.path.join(out, "EXP06", "training.svg")))
        self.assertFalse(os.path.exists(os.path.join(out, "EXP06_seed7")), "no --per-run")

    # --- errors ------------------------------------------------------------------------
    def assert_fails(self, proc, *needles):
        self.assertEqual(proc.returncode, 2, proc.stdout + proc.stderr)
        for n in needles:
            self.assertIn(n, proc.stderr)

    def test_bad_header_names_file_and_line(self):
        d = self.copy_run("single/exp06", "bad_header")
        p = os.path.join(d, "train.csv")
        with open(p) as f:
            lines = f.readlines()
        lines[0] = lines[0].replace("reward,", "rewards,", 1)
        with open(p, "w") as f:
            f.writelines(lines)
        out = os.path.join(self.tmp, "out_bad_header")
        proc = run_report(d, "--out", out)
        self.assert_fails(proc, p, "line 1")
        self.assertFalse(os.path.exists(out), "output written despite the error")

    def test_bad_row_names_file_and_line(self):
        d = self.copy_run("single/exp06", "bad_row")
        p = os.path.join(d, "train.csv")
        with open(p) as f:
            lines = f.readlines()
        lines[4] = lines[4].rsplit(",", 1)[0] + "\n"  # line 5: one column short
        with open(p, "w") as f:
            f.writelines(lines)
        proc = run_report(d, "--out", os.path.join(self.tmp, "out_bad_row"))
        self.assert_fails(proc, p, "line 5", "columns")

    def test_non_numeric_value_names_line(self):
        d = self.copy_run("single/exp06", "bad_value")
        p = os.path.join(d, "test.csv")
        with open(p) as f:
            lines = f.readlines()
        fields = lines[6].split(",")
        fields[4] = "abc"
        lines[6] = ",".join(fields)
        with open(p, "w") as f:
            f.writelines(lines)
        proc = run_report(d, "--out", os.path.join(self.tmp, "out_bad_value"))
        self.assert_fails(proc, p, "line 7", "mean_drive")

    def test_nan_and_inf_are_refused_naming_line_and_column(self):
        # numpy reads 'nan' and 'inf' as numbers: a count (steps) or a measure holding one
        # was reported with exit 0 before.
        for name, column, value in (("steps_nan", 1, "nan"), ("drive_inf", 4, "inf"),
                                    ("drive_neg_inf", 4, "-Infinity")):
            with self.subTest(name):
                d = self.copy_run("single/exp06", name)
                p = os.path.join(d, "test.csv")
                with open(p) as f:
                    lines = f.readlines()
                header = lines[0].strip().split(",")
                fields = lines[3].rstrip("\n").split(",")
                fields[column] = value
                lines[3] = ",".join(fields) + "\n"
                with open(p, "w") as f:
                    f.writelines(lines)
                proc = run_report(d, "--out", os.path.join(self.tmp, "out_" + name))
                self.assert_fails(proc, f"{p}: line 4: column {column + 1} ({header[column]}): "
                                  f"not a finite number: '{value}'")

    def test_fifo_run_file_is_refused_not_waited_on(self):
        # A FIFO in place of a run file blocked the report for ever (open waits for a writer).
        for name in ("train.csv", "run.json"):
            with self.subTest(name):
                d = self.copy_run("single/exp06", "fifo_" + name.replace(".", "_"))
                p = os.path.join(d, name)
                os.remove(p)
                os.mkfifo(p)
                try:
                    proc = subprocess.run(
                        [PYTHON, REPORT, d, "--out",
                         os.path.join(self.tmp, "out_fifo_" + name)],
                        capture_output=True, text=True, timeout=60)
                except subprocess.TimeoutExpired:
                    self.fail(f"report waited on the FIFO {p}")
                self.assert_fails(proc, p, "not a regular file")

    def test_missing_run_json_names_path(self):
        d = self.copy_run("single/exp06", "no_run_json")
        os.remove(os.path.join(d, "run.json"))
        proc = run_report(d, "--out", os.path.join(self.tmp, "out_no_json"))
        self.assert_fails(proc, os.path.join(d, "run.json"))

    def test_missing_run_json_inside_sweep(self):
        sweep = os.path.join(self.tmp, "cases", "sweep_missing")
        shutil.rmtree(sweep, ignore_errors=True)
        shutil.copytree(os.path.join(self.tmp, "sweep", "exp01"), sweep)
        os.remove(os.path.join(sweep, "seed11", "run.json"))
        proc = run_report(sweep, "--out", os.path.join(self.tmp, "out_sweep_missing"))
        self.assert_fails(proc, os.path.join(sweep, "seed11", "run.json"))

    def test_malformed_run_json(self):
        d = self.copy_run("single/exp06", "bad_json")
        p = os.path.join(d, "run.json")
        with open(p, "a") as f:
            f.write("}\n")
        proc = run_report(d, "--out", os.path.join(self.tmp, "out_bad_json"))
        self.assert_fails(proc, p, "line")

    def test_run_json_missing_key(self):
        d = self.copy_run("single/exp06", "json_key")
        p = os.path.join(d, "run.json")
        with open(p) as f:
            meta = json.load(f)
        del meta["protocol"]["test_max_steps"]
        with open(p, "w") as f:
            json.dump(meta, f)
        proc = run_report(d, "--out", os.path.join(self.tmp, "out_json_key"))
        self.assert_fails(proc, p, "protocol.test_max_steps")

    def test_missing_csv_of_completed_run(self):
        d = self.copy_run("single/exp06", "no_test_csv")
        os.remove(os.path.join(d, "test.csv"))
        proc = run_report(d, "--out", os.path.join(self.tmp, "out_no_test"))
        self.assert_fails(proc, os.path.join(d, "test.csv"), "missing")

    def test_nonexistent_argument(self):
        p = os.path.join(self.tmp, "does", "not", "exist")
        proc = run_report(p, "--out", os.path.join(self.tmp, "out_none"))
        self.assert_fails(proc, p)


if __name__ == "__main__":
    unittest.main(verbosity=2)
