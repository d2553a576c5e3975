#!/usr/bin/python3
"""Tests of the statement checks (cli/report/mgreport/findings.py, findings.yaml).

Two levels:
  - each kind of check on hand-made measures whose answer is known, on both sides of
    its threshold, and the marks over seeds;
  - end to end: fake run folders whose test policy is fixed (make_fake_run.py
    --test-policy stay|nearest --prefer X), so that the paper's statements must come out
    as agreeing, disagreeing or mixed, and identical test results must be found.

Run: /usr/bin/python3 tests/report/test_findings.py (CTest: report.findings).
"""
import os
import re
import tempfile
import unittest

from helpers import TempRoot, make_run, read_rows, run_report

import numpy as np  # noqa: E402 (after helpers: it exits 77 without numpy)
from mgreport import findings, measures  # noqa: E402
from mgreport.common import ReportError  # noqa: E402

NAMES = ["A", "B", "C", "D"]


def fake_run(seed=1, **m):
    """A run as findings.evaluate sees it: names and measures (defaults: empty)."""
    base = {k: None for k in ("train_share", "test_share", "train_near", "test_near",
                              "train_near_any", "test_near_any", "mean_test_drive",
                              "in_nearest", "tests_at_nearest", "dominant",
                              "reward_deciles", "reward_per_step_deciles", "steps_deciles")}
    base["drive_shares"] = {}
    base.update({k: (np.array(v, float) if isinstance(v, list) else v) for k, v in m.items()})
    return {"names": NAMES, "measures": base, "meta": {"seed": seed}}


def check(kind, **params):
    c = dict(kind=kind, says="x", **params)
    return findings._check_entry(c, "test")


class CheckKinds(unittest.TestCase):
    def test_share_threshold_both_sides(self):
        c = check("share", phase="test", stations=["B"], at_least=0.5)
        self.assertTrue(findings.evaluate(c, fake_run(test_share=[0.1, 0.5, 0.2, 0.2])).ok)
        self.assertFalse(findings.evaluate(c, fake_run(test_share=[0.1, 0.49, 0.2, 0.21])).ok)

    def test_share_sum_and_each(self):
        summed = check("share", phase="test", stations=["A", "D"], at_most=0.01)
        each = check("share", phase="test", stations=["A", "D"], at_most=0.01, each=True)
        r = fake_run(test_share=[0.008, 0.5, 0.49, 0.008])
        self.assertFalse(findings.evaluate(summed, r).ok)  # 1.6% together
        self.assertTrue(findings.evaluate(each, r).ok)  # under 1% each

    def test_share_phase(self):
        c = check("share", phase="train", stations=["C"], at_least=0.3)
        r = fake_run(train_share=[0, 0, 0.4, 0], test_share=[0, 0, 0.1, 0])
        self.assertTrue(findings.evaluate(c, r).ok)

    def test_near_all_counts_a_step_once(self):
        c = check("near", phase="test", stations="all", at_least=0.5)
        # Per station the near shares add to more than 1 (overlaps), near_any is the truth.
        r = fake_run(test_near=[0.4, 0.4, 0.0, 0.0], test_near_any=0.45)
        v = findings.evaluate(c, r)
        self.assertFalse(v.ok)
        self.assertAlmostEqual(v.value, 0.45)

    def test_top_unordered_and_ordered(self):
        r = fake_run(test_share=[0.2, 0.1, 0.5, 0.05])
        self.assertTrue(findings.evaluate(check("top", phase="test", stations=["A", "C"]), r).ok)
        self.assertFalse(findings.evaluate(check("top", phase="test", stations=["A", "B"]),
                                           r).ok)
        self.assertTrue(findings.evaluate(
            check("top", phase="test", stations=["C", "A", "B"], ordered=True), r).ok)
        self.assertFalse(findings.evaluate(
            check("top", phase="test", stations=["A", "C", "B"], ordered=True), r).ok)

    def test_top_tie_at_the_cut_does_not_agree(self):
        r = fake_run(test_share=[0.3, 0.2, 0.3, 0.2])
        self.assertFalse(findings.evaluate(check("top", phase="test", stations=["A"]), r).ok)
        self.assertTrue(findings.evaluate(check("top", phase="test", stations=["A", "C"]),
                                          r).ok)

    def test_top_by_near(self):
        c = check("top_one_of", phase="test", by="near", stations=["D", "B"])
        r = fake_run(test_share=[0.6, 0, 0, 0], test_near=[0.1, 0.2, 0.0, 0.5])
        self.assertTrue(findings.evaluate(c, r).ok)
        self.assertFalse(findings.evaluate(check("top_one_of", phase="test", stations=["D"]),
                                           r).ok)

    def test_top_one_of_tie(self):
        r = fake_run(test_share=[0.4, 0.4, 0.1, 0.1])
        self.assertFalse(findings.evaluate(check("top_one_of", phase="test", stations=["A"]),
                                           r).ok)

    def test_drive_ranges_add_up(self):
        c = check("drive", ranges=[[0, 1], [19, "max"]], at_least=0.5)
        shares = {measures.range_key(0.0, 1.0): 0.3, measures.range_key(19.0, "max"): 0.25}
        self.assertTrue(findings.evaluate(c, fake_run(drive_shares=shares)).ok)
        shares[measures.range_key(19.0, "max")] = 0.19
        self.assertFalse(findings.evaluate(c, fake_run(drive_shares=shares)).ok)

    def test_drive_shares_measure(self):
        drive = np.array([-3.0, -0.1, 0.0, 0.5, 0.999, 1.0, 19.0, 20.0])
        s = measures.drive_shares(drive, [(0.0, 1.0), (-3.0, 4.0), (19.0, "max")], 20.0)
        self.assertAlmostEqual(s[measures.range_key(0.0, 1.0)], 3 / 8)  # 1.0 is outside
        self.assertAlmostEqual(s[measures.range_key(-3.0, 4.0)], 6 / 8)
        self.assertAlmostEqual(s[measures.range_key(19.0, "max")], 2 / 8)  # max included

    def test_mean_drive_lower_than_other_experiment(self):
        c = check("mean_drive", lower_than="EXP02")
        a, b = fake_run(mean_test_drive=-3.0), fake_run(mean_test_drive=-1.0)
        self.assertTrue(findings.evaluate(c, a, other=b).ok)
        self.assertFalse(findings.evaluate(c, b, other=a).ok)
        self.assertIsNone(findings.evaluate(c, a, other=None).ok)

    def test_same_stations_as(self):
        c = check("same_stations_as", experiment="EXP03", at_least=0.9)
        a = fake_run(dominant=np.array([0, 1, 2, 3, 0, 1, 2, 3, 0, 1]))
        b = fake_run(dominant=np.array([0, 1, 2, 3, 0, 1, 2, 3, 0, 1]))
        self.assertTrue(findings.evaluate(c, a, other=b).ok)
        b["measures"]["dominant"] = np.array([0, 1, 2, 3, 0, 1, 2, 3, 1, 0])
        v = findings.evaluate(c, a, other=b)
        self.assertFalse(v.ok)
        self.assertAlmostEqual(v.value, 0.8)

    def test_trend(self):
        down = check("trend", series="reward", direction="down")
        up = check("trend", series="reward", direction="up")
        rising = fake_run(reward_deciles=list(range(10)))
        falling = fake_run(reward_deciles=[0, 1, 2, 3, 9, 8, 7, 6, 5, 4])
        self.assertTrue(findings.evaluate(up, rising).ok)
        self.assertFalse(findings.evaluate(down, rising).ok)
        self.assertTrue(findings.evaluate(down, falling).ok)
        self.assertIsNone(findings.evaluate(down, fake_run()).ok)

    def test_unknown_station_is_not_measurable(self):
        c = check("share", phase="test", stations=["E"], at_least=0.5)
        self.assertIsNone(findings.evaluate(c, fake_run(test_share=[1, 0, 0, 0])).ok)

    def test_nearest_station_ties_go_to_the_first(self):
        meta = {"stations": [{"x0": 0, "y0": 0, "width": 2, "height": 2},
                             {"x0": 4, "y0": 0, "width": 2, "height": 2}]}
        # x = 2.5 is 2 from both centres (0.5 and 4.5).
        self.assertEqual(list(measures.nearest_station(meta, np.array([2.5, 4.0]),
                                                       np.array([0.5, 0.0]))), [0, 1])


class Marks(unittest.TestCase):
    def group(self, shares):
        runs = [fake_run(seed=i, test_share=s) for i, s in enumerate(shares)]
        return {"experiment": "EXP06", "command": "run", "runs": runs}

    def test_marks_and_fraction(self):
        spec, _ = findings.load()
        cases = {"agrees": [[0, 0.9, 0, 0]] * 3,
                 "disagrees": [[0.9, 0, 0, 0]] * 3,
                 "mixed": [[0, 0.9, 0, 0], [0.9, 0, 0, 0], [0, 0.6, 0, 0]]}
        for mark, shares in cases.items():
            with self.subTest(mark=mark):
                row = findings.check_group(self.group(shares), spec, {})["rows"][0]
                self.assertEqual(row["mark"], mark)
                self.assertEqual(row["n"], 3)
                self.assertEqual(row["agree"], {"agrees": 3, "disagrees": 0, "mixed": 2}[mark])

    def test_not_checked_without_data(self):
        spec, _ = findings.load()
        row = findings.check_group(self.group([None, None]), spec, {})["rows"][0]
        self.assertEqual((row["mark"], row["n"]), ("not checked", 0))

    def test_experiment_without_findings(self):
        spec, _ = findings.load()
        g = {"experiment": "MY_VARIANT", "command": "run", "runs": [fake_run()]}
        self.assertIsNone(findings.check_group(g, spec, {}))


class FindingsFile(unittest.TestCase):
    def test_every_reference_experiment_has_checks(self):
        spec, note = findings.load()
        self.assertIsNone(note)
        self.assertEqual(sorted(spec["experiments"]), [f"EXP{i:02d}" for i in range(1, 13)])
        for exp, entry in spec["experiments"].items():
            self.assertTrue(entry["paper"], exp)
            self.assertTrue(entry["checks"], exp)

    def write(self, text):
        f = tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False)
        f.write(text)
        f.close()
        self.addCleanup(os.remove, f.name)
        return f.name

    def test_malformed_files_name_the_entry(self):
        bad = {
            "kind 'share_of'": "experiments: {E: {paper: p, checks: [{says: s, kind: share_of}]}}",
            "'says'": "experiments: {E: {paper: p, checks: [{kind: drive, ranges: [[0, 1]], "
                      "at_least: 0.5}]}}",
            "ranges": "experiments: {E: {paper: p, checks: [{says: s, kind: drive, "
                      "ranges: [[0]], at_least: 0.5}]}}",
            "at_least or at_most": "experiments: {E: {paper: p, checks: [{says: s, "
                                   "kind: share, phase: test, stations: [A]}]}}",
            "unknown key": "experiments: {E: {paper: p, checks: [{says: s, kind: trend, "
                           "series: reward, direction: down, window: 3}]}}",
        }
        for needle, text in bad.items():
            with self.subTest(needle=needle):
                path = self.write(text)
                with self.assertRaises(ReportError) as cm:
                    findings.load(path)
                self.assertIn(path, str(cm.exception))
                self.assertIn("experiments.E.checks[0]", str(cm.exception))
                self.assertIn(needle, str(cm.exception))


class EndToEnd(unittest.TestCase):
    """Fake runs whose test behaviour is fixed by construction."""

    @classmethod
    def setUpClass(cls):
        cls.root = TempRoot("mindgraph_findings_test_")
        t = cls.root.path
        runs = [  # folder, experiment, model, metabolism, world, seed, extra arguments
            ("e06/s1", "EXP06", "M1", "regular", "different", 1, "--prefer", "B"),
            ("e06/s2", "EXP06", "M1", "regular", "different", 2, "--prefer", "B"),
            ("e12/s1", "EXP12", "M2", "regular", "different", 1, "--prefer", "C"),
            ("e12/s2", "EXP12", "M2", "regular", "different", 2, "--prefer", "C"),
            ("e11/s1", "EXP11", "M2", "regular", "different", 1, "--prefer", "B"),
            ("e11/s2", "EXP11", "M2", "regular", "different", 2, "--prefer", "A"),
            ("e03/s1", "EXP03", "M1", "regular", "same", 1, "--test-policy", "nearest"),
            ("e03/s2", "EXP03", "M1", "regular", "same", 2, "--test-policy", "nearest"),
            ("e09/s1", "EXP09", "M2", "regular", "same", 1, "--test-policy", "nearest"),
            ("e09/s2", "EXP09", "M2", "regular", "same", 2, "--test-policy", "nearest"),
        ]
        for folder, exp, model, metab, world, seed, *extra in runs:
            policy = [] if "--test-policy" in extra else ["--test-policy", "stay"]
            make_run(os.path.join(t, folder), exp, model, metab, world, seed, *extra, *policy,
                     episodes=60, tests=10)
        cls.out = os.path.join(t, "out")
        cls.proc = run_report(t, "--out", cls.out, "--formats", "png")
        cls.rows = read_rows(os.path.join(cls.out, "findings.csv")) if cls.proc.returncode == 0 \
            else []
        with open(os.path.join(cls.out, "index.html"), encoding="utf-8") as f:
            cls.html = f.read()

    @classmethod
    def tearDownClass(cls):
        cls.root.cleanup()

    def verdicts(self, exp, statement_start):
        return sorted((r["seed"], r["agrees"]) for r in self.rows
                      if r["experiment"] == exp and r["statement"].startswith(statement_start))

    def test_report_ran(self):
        self.assertEqual(self.proc.returncode, 0, self.proc.stderr)

    def test_agrees_when_the_policy_stays_in_B(self):
        self.assertEqual(self.verdicts("EXP06", "inside B"), [("1", "1"), ("2", "1")])

    def test_disagrees_when_the_policy_goes_elsewhere(self):
        self.assertEqual(self.verdicts("EXP12", "B is the most visited"),
                         [("1", "0"), ("2", "0")])
        self.assertIn("Where the runs disagree with the paper", self.html)

    def test_mixed_when_seeds_differ(self):
        # Seed 1 stays in B, seed 2 in A: "avoids A and D" holds for seed 1 only.
        self.assertEqual(self.verdicts("EXP11", "avoids A and D"), [("1", "1"), ("2", "0")])
        self.assertIn(("mixed", "1", "2"),
                      re.findall(r'class="mark ([a-z-]+)">mixed (\d+)/(\d+)', self.html))

    def test_nearest_station_policy(self):
        self.assertEqual(self.verdicts("EXP03", "most of the time inside the station nearest"),
                         [("1", "1"), ("2", "1")])
        self.assertEqual(self.verdicts("EXP09", "in at least 90%"), [("1", "1"), ("2", "1")])

    def test_identical_results_found_and_explained(self):
        # The stay and nearest policies draw no random number: EXP03 and EXP09 give the
        # same test.csv for each seed, and so do EXP06 and EXP11 for seed 1 (both stay in
        # B in the same world). Only EXP03/EXP09 has an explanation on file.
        pairs = re.findall(r"<b>(\w+) and (\w+)</b>: test.csv is byte-for-byte the same for "
                           r"seed\(s\) ([\d, ]+) \((\d+) of the (\d+)", self.html)
        self.assertEqual(sorted(pairs), [("EXP03", "EXP09", "1, 2", "2", "2"),
                                         ("EXP06", "EXP11", "1", "1", "2")])
        self.assertIn("walk to the nearest station and stay", self.html)
        self.assertIn("no explanation on file for this pair", self.html)
        self.assertEqual(self.html.count("no explanation on file"), 1)

    def test_every_statement_has_a_row_with_a_mark(self):
        spec, _ = findings.load()
        for exp in ("EXP03", "EXP06", "EXP09", "EXP11", "EXP12"):
            for c in spec["experiments"][exp]["checks"]:
                with self.subTest(exp=exp, says=c["says"]):
                    self.assertIn(c["says"], self.html)
                    rows = [r for r in self.rows if r["experiment"] == exp
                            and r["statement"] == c["says"]]
                    self.assertEqual(len(rows), 2)  # one per seed


if __name__ == "__main__":
    unittest.main(verbosity=2)
