#!/usr/bin/python3
"""Tests of the statement checks (cli/report/mgreport/findings.py, findings.yaml).

Levels:
  - each kind of check on hand-made measures whose answer is known, on both sides of
    its threshold; the phase and quantity each statement reads;
  - the statistics: Wilson intervals, Welch intervals, the verdict rule (4/5 is not 0/5),
    comparisons across experiments on seed means (no pairing);
  - the findings file: every claim has its words, its reason, its phase; malformed files;
  - end to end: fake run folders whose behaviour is fixed (make_fake_run.py
    --test-policy stay|nearest --prefer X), with grid variants kept apart, the shortened
    protocol's caveat on the page, findings.json and its Markdown page.

Run: /usr/bin/python3 tests/report/test_findings.py (CTest: report.findings).
"""
import json
import os
import re
import subprocess
import tempfile
import unittest

from helpers import PYTHON, REPORT_DIR, TempRoot, make_run, read_rows, run_report

import numpy as np  # noqa: E402 (after helpers: it exits 77 without numpy)
from mgreport import findings, groups as groups_mod, measures  # noqa: E402
from mgreport.common import ReportError  # noqa: E402

NAMES = ["A", "B", "C", "D"]
FULL = dict(findings.FULL_PROTOCOL)
SHORT = {"episodes": 60, "max_steps": 300, "test_episodes": 10, "test_max_steps": 250}


def fake_run(seed=1, protocol=FULL, **m):
    """A run as findings.evaluate sees it: names, measures (defaults: empty), meta."""
    base = {k: None for k in ("train_share", "test_share", "train_near", "test_near",
                              "train_near_any", "test_near_any", "mean_test_drive",
                              "in_nearest", "tests_at_nearest", "dominant",
                              "reward_deciles", "reward_per_step_deciles", "steps_deciles",
                              "test_drives", "reward_windows", "drive_distance",
                              "late_reward", "reward_spread", "final_reward")}
    base["drive_shares"] = {}
    base["drive_max"] = 20.0
    base["smoothing_window"] = 100
    base.update({k: (np.array(v, float) if isinstance(v, list) else v) for k, v in m.items()})
    return {"names": NAMES, "measures": base, "meta": {"seed": seed, **protocol}}


def check(kind, **params):
    c = dict(kind=kind, says="x", id="x", claim="x", quote_status="paraphrase",
             reason="r", **params)
    return findings._check_entry(c, "test")


def spec():
    s, note = findings.load()
    assert note is None, note
    return s


def group(exp, runs, variant=""):
    return {"experiment": exp, "command": "run", "runs": runs, "key": exp, "variant": variant}


class CheckKinds(unittest.TestCase):
    def test_share_threshold_both_sides(self):
        c = check("share", phase="train", stations=["B"], more_than=0.5)
        self.assertTrue(findings.evaluate(c, fake_run(train_share=[0.1, 0.51, 0.2, 0.19])).ok)
        # "more than half": exactly half is not enough
        self.assertFalse(findings.evaluate(c, fake_run(train_share=[0.1, 0.5, 0.2, 0.2])).ok)

    def test_share_sum_and_each(self):
        summed = check("share", phase="test", stations=["A", "D"], at_most=0.01)
        each = check("share", phase="test", stations=["A", "D"], at_most=0.01, each=True)
        r = fake_run(test_share=[0.008, 0.5, 0.49, 0.008])
        self.assertFalse(findings.evaluate(summed, r).ok)  # 1.6% together
        self.assertTrue(findings.evaluate(each, r).ok)  # under 1% each

    def test_phase_selects_training_or_test_shares(self):
        # EXP08's case: C > A > B in training, another order in the tests.
        c = check("top", phase="train", stations=["C", "A", "B"], ordered=True)
        r = fake_run(train_share=[0.13, 0.09, 0.31, 0.05], test_share=[0.1, 0.6, 0.2, 0.1])
        self.assertTrue(findings.evaluate(c, r).ok)
        on_test = check("top", phase="test", stations=["C", "A", "B"], ordered=True)
        self.assertFalse(findings.evaluate(on_test, r).ok)
        self.assertEqual(findings.phase_of(c), "training")
        self.assertIn("train_station_visits.csv", findings.quantity_of(c, spec()))

    def test_near_all_counts_a_step_once(self):
        c = check("near", phase="train", stations="all", more_than=0.5)
        r = fake_run(train_near=[0.4, 0.4, 0.0, 0.0], train_near_any=0.45)
        v = findings.evaluate(c, r)
        self.assertFalse(v.ok)
        self.assertAlmostEqual(v.value, 0.45)
        self.assertIn("train_visits.csv", findings.quantity_of(c, spec()))

    def test_top_tie_at_the_cut_does_not_agree(self):
        r = fake_run(train_share=[0.3, 0.2, 0.3, 0.2])
        self.assertFalse(findings.evaluate(check("top", phase="train", stations=["A"]), r).ok)
        self.assertTrue(findings.evaluate(check("top", phase="train", stations=["A", "C"]),
                                          r).ok)

    def test_top_one_of_by_near_and_tie(self):
        c = check("top_one_of", phase="train", by="near", stations=["D", "B"])
        r = fake_run(train_share=[0.6, 0, 0, 0], train_near=[0.1, 0.2, 0.0, 0.5])
        self.assertTrue(findings.evaluate(c, r).ok)
        tie = fake_run(train_share=[0.4, 0.4, 0.1, 0.1])
        self.assertFalse(findings.evaluate(check("top_one_of", phase="train", stations=["A"]),
                                           tie).ok)

    def test_test_drive_counts_tests_not_steps(self):
        c = check("test_drive", ranges=[[-3, 4]], more_than=0.5)
        self.assertEqual(findings.phase_of(c), "test")
        self.assertIn("test.csv mean_drive", findings.quantity_of(c, spec()))
        six_of_ten = fake_run(test_drives=[0, 1, 2, 3, -3, 3.99, 4, 10, -10, -3.01])
        v = findings.evaluate(c, six_of_ten)
        self.assertTrue(v.ok)
        self.assertAlmostEqual(v.value, 0.6)
        self.assertIn("6 of 10 tests", v.text)
        half = fake_run(test_drives=[0, 1, 2, 3, -3, 4, 10, -10, 5, -4])
        self.assertFalse(findings.evaluate(c, half).ok)  # 5 of 10 is not "most"

    def test_test_drive_max_is_included_and_ranges_add_up(self):
        c = check("test_drive", ranges=[[-3, 4], [16, "max"]], more_than=0.5)
        r = fake_run(test_drives=[20.0, 16.0, 0.5, 15.99])
        self.assertAlmostEqual(findings.evaluate(c, r).value, 0.75)
        self.assertIsNone(findings.evaluate(c, fake_run()).ok)  # no test.csv

    def test_in_nearest_and_same_stations(self):
        c = check("in_nearest", more_than=0.5)
        self.assertTrue(findings.evaluate(c, fake_run(in_nearest=0.7, tests_at_nearest=1)).ok)
        s = check("same_stations_as", experiment="EXP03", at_least=0.9)
        a = fake_run(dominant=np.array([0, 1, 2, 3, 0, 1, 2, 3, 0, 1]))
        b = fake_run(dominant=np.array([0, 1, 2, 3, 0, 1, 2, 3, 1, 0]))
        v = findings.evaluate(s, a, other=b)
        self.assertFalse(v.ok)
        self.assertAlmostEqual(v.value, 0.8)
        self.assertIsNone(findings.evaluate(s, a, other=None).ok)

    def test_trend_directions(self):
        rising = fake_run(reward_deciles=list(range(10)))
        falling = fake_run(reward_deciles=[0, 1, 2, 3, 9, 8, 7, 6, 5, 4])
        for direction, r, ok in (("up", rising, True), ("down", rising, False),
                                 ("down", falling, True), ("not_down", falling, False),
                                 ("not_down", rising, True)):
            with self.subTest(direction=direction):
                c = check("trend", series="reward", direction=direction)
                self.assertEqual(findings.evaluate(c, r).ok, ok)
        self.assertIsNone(findings.evaluate(check("trend", series="reward", direction="down"),
                                            fake_run()).ok)


def step_curve(n, at, low=-10.0, high=5.0):
    """A smoothed reward curve of n windows: low, then high from window `at`."""
    w = np.full(n, low)
    w[at:] = high
    return w


class Curves(unittest.TestCase):
    def test_onset_found_where_the_curve_rises(self):
        w = step_curve(250, 130)  # episode 13,000 of 25,000
        self.assertEqual(findings.onset_window(w, 0.2, 10), 130)
        self.assertIsNone(findings.onset_window(np.full(250, 3.0), 0.2, 10))
        # A blip of fewer than onset_run windows is not the onset.
        w[40:45] = 5.0
        self.assertEqual(findings.onset_window(w, 0.2, 10), 130)
        # A curve that first falls (episodes growing longer below homeostasis) does not
        # learn at episode 0: the rise is measured from its low point.
        dip = np.concatenate([np.linspace(0, -10, 50), np.full(50, -10.0),
                              np.linspace(-10, 5, 150)])
        self.assertEqual(findings.onset_window(dip, 0.2, 10), 128)
        self.assertIsNone(findings.onset_window(np.linspace(0, -10, 250), 0.2, 10))

    def test_onset_about_13000(self):
        c = check("onset", near=0.52, tolerance=0.10)
        s = spec()
        for at, ok in ((130, True), (106, True), (104, False), (160, False)):
            with self.subTest(at=at):
                v = findings.evaluate(c, fake_run(reward_windows=step_curve(250, at).tolist()),
                                      spec=s)
                self.assertEqual(v.ok, ok, v.text)
        self.assertIn("episode 13,000", findings.evaluate(
            c, fake_run(reward_windows=step_curve(250, 130).tolist()), spec=s).text)

    def test_onset_at_the_end(self):
        c = check("onset", at_least=0.8)
        s = spec()
        self.assertTrue(findings.evaluate(
            c, fake_run(reward_windows=step_curve(250, 215).tolist()), spec=s).ok)
        self.assertFalse(findings.evaluate(
            c, fake_run(reward_windows=step_curve(250, 150).tolist()), spec=s).ok)
        v = findings.evaluate(c, fake_run(reward_windows=[1.0] * 250), spec=s)
        self.assertFalse(v.ok)
        self.assertIn("does not rise", v.text)

    def test_converged(self):
        c = check("converged", tolerance=0.1)
        w = step_curve(250, 100).tolist()
        flat_end = fake_run(reward_windows=w, reward_deciles=[-10] * 4 + [5] * 6)
        self.assertTrue(findings.evaluate(c, flat_end).ok)
        still_rising = fake_run(reward_windows=w, reward_deciles=[-10] * 8 + [-2, 5])
        v = findings.evaluate(c, still_rising)
        self.assertFalse(v.ok)
        self.assertAlmostEqual(v.value, 7 / 15)

    def test_plateau(self):
        c = check("plateau", span=[0.2, 0.95], tolerance=0.2)
        w = step_curve(250, 20)  # up by episode 2,000, then flat
        self.assertTrue(findings.evaluate(c, fake_run(reward_windows=w.tolist())).ok)
        w[150:] = 0.0  # a drop inside the span
        self.assertFalse(findings.evaluate(c, fake_run(reward_windows=w.tolist())).ok)

    def test_smoothing_windows(self):
        means, stds = measures.windows(np.arange(25000, dtype=float), 100)
        self.assertEqual(len(means), 250)
        self.assertAlmostEqual(means[0], 49.5)
        self.assertEqual(measures.smoothing_window(25000, 100), 100)
        self.assertEqual(measures.smoothing_window(600, 100), 12)  # 50 windows
        self.assertEqual(measures.smoothing_window(30, 100), 1)


class Statistics(unittest.TestCase):
    def test_wilson_values(self):
        lo, hi = findings.wilson(4, 5)
        self.assertAlmostEqual(lo, 0.3755, places=3)
        self.assertAlmostEqual(hi, 0.9638, places=3)
        lo, hi = findings.wilson(0, 5)
        self.assertEqual(lo, 0.0)
        self.assertAlmostEqual(hi, 0.4345, places=3)
        lo, hi = findings.wilson(5, 5)
        self.assertAlmostEqual(lo, 0.5655, places=3)
        self.assertEqual(hi, 1.0)
        self.assertIsNone(findings.wilson(0, 0))

    def test_verdict_rule_boundaries(self):
        rule = spec()["verdict"]
        expected = {5: "agrees", 4: "agrees", 3: "mixed", 2: "mixed", 1: "disagrees",
                    0: "disagrees"}
        for k, mark in expected.items():
            with self.subTest(k=k):
                self.assertEqual(findings.verdict_of(k, 5, rule), mark)
        self.assertEqual(findings.verdict_of(0, 0, rule), "not checked")
        self.assertEqual(findings.verdict_of(1, 1, rule), "agrees")
        self.assertEqual(findings.verdict_of(1, 2, rule), "mixed")

    def test_group_4_of_5_agrees_0_of_5_disagrees(self):
        s = spec()
        ok, bad = [0.2, 0.4, 0.1, 0.3], [0.4, 0.3, 0.1, 0.2]  # B first / A first
        for shares, mark, k in (([ok] * 4 + [bad], "agrees", 4), ([bad] * 5, "disagrees", 0),
                                ([ok] * 3 + [bad] * 2, "mixed", 3)):
            with self.subTest(mark=mark):
                runs = [fake_run(seed=i, train_share=sh) for i, sh in enumerate(shares)]
                rows = findings.check_group(group("EXP12", runs), s, {})["rows"]
                row = next(r for r in rows if r["id"] == "train-B-most")
                self.assertEqual((row["mark"], row["agree"], row["n"]), (mark, k, 5))
                self.assertEqual(row["interval"], findings.wilson(k, 5))
                self.assertEqual(row["phase"], "training")

    def test_welch_interval(self):
        d, (lo, hi) = findings.welch([1.0, 2.0, 3.0], [4.0, 5.0, 6.0, 7.0, 8.0])
        self.assertAlmostEqual(d, -4.0)
        # se = sqrt(1/3 + 2.5/5) = 0.9129, Welch df = 5.29 -> t(5) = 2.571
        self.assertAlmostEqual(hi - d, 2.571 * np.sqrt(1 / 3 + 0.5), places=3)
        self.assertAlmostEqual(lo, d - (hi - d))
        self.assertIsNone(findings.welch([1.0], [2.0, 3.0])[1])
        self.assertEqual(findings.welch([2.0, 2.0], [1.0, 1.0]), (1.0, (1.0, 1.0)))


def comparison_spec(relation, experiments, quantity="mean_test_drive", **extra):
    s = spec()
    c = findings._comparison_entry(dict(id="c", experiments=experiments, says="s",
                                        claim="c", quote_status="paraphrase", reason="r",
                                        quantity=quantity, relation=relation, **extra), "t")
    return dict(s, comparisons=[c])


def drive_group(exp, values, seeds=None):
    seeds = seeds or list(range(len(values)))
    return group(exp, [fake_run(seed=s, mean_test_drive=v) for s, v in zip(seeds, values)])


class Comparisons(unittest.TestCase):
    def mark(self, relation, exps, data, **extra):
        gs = [drive_group(e, v) for e, v in zip(exps, data)]
        return findings.check_comparisons(gs, comparison_spec(relation, exps, **extra))[0]

    def test_less_resolved_either_way_or_open(self):
        self.assertEqual(self.mark("less", ["E1", "E2"], [[-5, -4, -6], [1, 2, 0]])["mark"],
                         "agrees")
        self.assertEqual(self.mark("less", ["E1", "E2"], [[1, 2, 0], [-5, -4, -6]])["mark"],
                         "disagrees")
        self.assertEqual(self.mark("less", ["E1", "E2"], [[-1, 2, 0], [1, -2, 0.5]])["mark"],
                         "mixed")

    def test_seeds_are_not_paired(self):
        # Different seeds on each side, and different counts: seed means are compared.
        gs = [drive_group("E1", [-5, -4, -6], seeds=[42, 11, 37]),
              drive_group("E2", [1, 2, 0, 1, 1], seeds=[1, 2, 3, 4, 5])]
        row = findings.check_comparisons(gs, comparison_spec("less", ["E1", "E2"]))[0]
        self.assertEqual(row["mark"], "agrees")
        self.assertAlmostEqual(row["differences"][0]["difference"], -5 - 1)

    def test_one_seed_is_not_checked(self):
        row = self.mark("less", ["E1", "E2"], [[-5], [1, 2]])
        self.assertEqual(row["mark"], "not checked")
        self.assertIn("two seeds", row["head"])

    def test_between_similar_increasing_highest(self):
        self.assertEqual(self.mark("between", ["X", "A", "B"],
                                   [[0, 0.5, -0.5], [-9, -8, -10], [9, 8, 10]])["mark"],
                         "agrees")
        self.assertEqual(self.mark("between", ["X", "A", "B"],
                                   [[20, 21, 19], [-9, -8, -10], [9, 8, 10]])["mark"],
                         "disagrees")
        self.assertEqual(self.mark("similar", ["X", "Y"], [[1, 1.5, 0.5], [0, 0.5, -0.5]],
                                   margin=3)["mark"], "agrees")
        self.assertEqual(self.mark("similar", ["X", "Y"], [[10, 11, 9], [0, 0.5, -0.5]],
                                   margin=3)["mark"], "disagrees")
        self.assertEqual(self.mark("increasing", ["S", "R", "F"],
                                   [[0, 0.1, 0.2], [3, 3.1, 3.2], [9, 9.5, 8.5]])["mark"],
                         "agrees")
        row = self.mark("increasing", ["S", "R", "F"],
                        [[0, 0.1, 0.2], [9, 9.5, 8.5], [3, 3.1, 3.2]])
        self.assertEqual(row["mark"], "disagrees")
        self.assertEqual([d["resolved"] for d in row["differences"]], ["yes", "no"])
        self.assertEqual(self.mark("highest", ["X", "A", "B"],
                                   [[9, 9.5, 8.5], [3, 3.1, 3.2], [0, 0.1, 0.2]])["mark"],
                         "agrees")

    def test_several_variants_are_not_compared_blindly(self):
        gs = [drive_group("E1", [1, 2]), drive_group("E2", [1, 2]), drive_group("E2", [5, 6])]
        gs[2]["variant"] = "alpha=0.1"
        row = findings.check_comparisons(gs, comparison_spec("less", ["E1", "E2"]))[0]
        self.assertEqual(row["mark"], "not checked")
        self.assertIn("several variants", row["head"])


class Protocol(unittest.TestCase):
    def test_full_and_shortened(self):
        full = findings.protocol_of([fake_run(), fake_run(seed=2)], FULL)
        self.assertTrue(full["full"])
        self.assertEqual(full["caveat"], "")
        short = findings.protocol_of([fake_run(protocol=SHORT)], FULL)
        self.assertFalse(short["full"])
        self.assertIn("shortened protocol: 60 of 25,000 episodes", short["caveat"])
        mixed = findings.protocol_of([fake_run(), fake_run(protocol=SHORT)], FULL)
        self.assertFalse(mixed["full"])


class FindingsFile(unittest.TestCase):
    def test_every_reference_experiment_has_statements(self):
        s = spec()
        self.assertEqual(sorted(s["experiments"]), [f"EXP{i:02d}" for i in range(1, 13)])
        for exp, entry in s["experiments"].items():
            self.assertTrue(entry["paper"], exp)
            self.assertTrue(entry["checks"], exp)
            self.assertIn("converged", [c["id"] for c in entry["checks"]], exp)

    def test_heat_map_claims_on_training_drive_claims_per_test(self):
        for exp, entry in spec()["experiments"].items():
            for c in entry["checks"]:
                with self.subTest(exp=exp, id=c["id"]):
                    if c["kind"] in ("share", "near", "top", "top_one_of"):
                        self.assertEqual(c["phase"], "train")
                    self.assertNotIn(c["kind"], ("drive", "mean_drive"))  # per-step, paired

    def test_words_are_quoted_or_marked_paraphrase(self):
        s = spec()
        every = [c for e in s["experiments"].values() for c in e["checks"]] + s["comparisons"]
        for c in every:
            with self.subTest(says=c["says"]):
                if c.get("quote"):
                    self.assertIn("fragment", c["quote_status"])
                else:
                    self.assertTrue(c.get("claim"))
                    self.assertIn("paraphrase (paper text not available here)",
                                  c["quote_status"])
                if c["kind"] != "not_scored":
                    self.assertTrue(c.get("reason"))
        quotes = {c["quote"] for c in every if c.get("quote")}
        self.assertIn("C, A and B, respectively", quotes)
        self.assertIn("the slower the metabolism, the easier to control the drive", quotes)

    def test_removed_and_fixed_statements(self):
        s = spec()["experiments"]
        self.assertFalse([c for c in s["EXP11"]["checks"] if "avoid" in c["says"]])
        a_bit = next(c for c in s["EXP02"]["checks"] if c["id"] == "drive-a-bit-above")
        self.assertEqual(a_bit["ranges"], [(1.0, 10.0)])  # not capped at +4
        exp04 = next(c for c in s["EXP04"]["checks"] if c["id"] == "drive-homeostasis-or-max")
        self.assertEqual(exp04["ranges"], [(-3.0, 4.0), (16.0, "max")])  # "or close enough"
        exp07 = next(c for c in s["EXP07"]["checks"] if c["id"] == "train-inside-C")
        self.assertEqual(exp07["phase"], "train")

    def test_not_scored_arithmetic_holds(self):
        """EXP03's arithmetic: the starts one move (or none) from a station."""
        import importlib.util
        path = os.path.join(REPORT_DIR, "make_fake_run.py")
        sp = importlib.util.spec_from_file_location("fake_run_mod", path)
        mod = importlib.util.module_from_spec(sp)
        sp.loader.exec_module(mod)
        moves = [(0, 0), (0, 1), (0, -1), (-1, 0), (1, 0)]
        near = [s for s in mod.TEST_STARTS if any(
            mod.station_of(min(19, max(0, s[0] + dx)), min(19, max(0, s[1] + dy))) >= 0
            for dx, dy in moves)]
        ns = {c["id"]: c for c in spec()["experiments"]["EXP03"]["checks"]}
        text = ns["drive-negative"]["arithmetic"]
        self.assertEqual(ns["drive-negative"]["kind"], "not_scored")
        self.assertIn(f"{len(near)} of the 50 fixed starts", text)
        for x, y in near:
            self.assertIn(f"({x},{y})", text)
        row = findings.check_group(group("EXP03", [fake_run()]), spec(), {})["rows"]
        ns_row = next(r for r in row if r["id"] == "drive-negative")
        self.assertEqual((ns_row["mark"], ns_row["per_seed"]), ("not scored", []))
        exp09 = {c["id"]: c for c in spec()["experiments"]["EXP09"]["checks"]}
        self.assertEqual(exp09["drive-above"]["kind"], "not_scored")

    def write(self, text):
        f = tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False)
        f.write(text)
        f.close()
        self.addCleanup(os.remove, f.name)
        return f.name

    def test_malformed_files_name_the_entry(self):
        w = "id: i, claim: c, quote_status: q, reason: r"
        bad = {
            "kind 'share_of'": f"experiments: {{E: {{paper: p, statements: [{{says: s, {w}, "
                               "kind: share_of}]}}",
            "'says'": f"experiments: {{E: {{paper: p, statements: [{{{w}, kind: test_drive, "
                      "ranges: [[0, 1]], at_least: 0.5}]}}",
            "ranges": f"experiments: {{E: {{paper: p, statements: [{{says: s, {w}, "
                      "kind: test_drive, ranges: [[0]], at_least: 0.5}]}}",
            "at_least, at_most or more_than": f"experiments: {{E: {{paper: p, statements: "
                                              f"[{{says: s, {w}, kind: share, phase: train, "
                                              "stations: [A]}]}}",
            "unknown key": f"experiments: {{E: {{paper: p, statements: [{{says: s, {w}, "
                           "kind: trend, series: reward, direction: down, window: 3}]}}",
            "'reason'": "experiments: {E: {paper: p, statements: [{says: s, id: i, claim: c, "
                        "quote_status: q, kind: converged, tolerance: 0.1}]}}",
            "'quote' (the paper's words) or 'claim'": "experiments: {E: {paper: p, statements: "
                                                      "[{says: s, id: i, quote_status: q, "
                                                      "reason: r, kind: converged, "
                                                      "tolerance: 0.1}]}}",
            "onset needs near and tolerance": f"experiments: {{E: {{paper: p, statements: "
                                              f"[{{says: s, {w}, kind: onset, near: 0.5}}]}}}}",
            "arithmetic": "experiments: {E: {paper: p, statements: [{says: s, id: i, claim: c, "
                          "quote_status: q, kind: not_scored}]}}",
        }
        for needle, text in bad.items():
            with self.subTest(needle=needle):
                path = self.write(text)
                with self.assertRaises(ReportError) as cm:
                    findings.load(path)
                self.assertIn(path, str(cm.exception))
                self.assertIn("experiments.E.statements[0]", str(cm.exception))
                self.assertIn(needle, str(cm.exception))

    def test_malformed_comparison(self):
        path = self.write("experiments: {}\ncomparisons: [{id: c, experiments: [A], says: s, "
                          "claim: c, quote_status: q, reason: r, quantity: mean_test_drive, "
                          "relation: less}]\n")
        with self.assertRaises(ReportError) as cm:
            findings.load(path)
        self.assertIn("comparisons[0]", str(cm.exception))
        self.assertIn("at least 2 distinct experiments", str(cm.exception))


class Variants(unittest.TestCase):
    def test_labels_name_the_differing_setting(self):
        def r(seed, alpha):
            return {"meta": {"seed": seed, "variant_of": {
                "architecture.learner.alpha": json.dumps(alpha),
                "architecture.name": json.dumps("EXP01")}}}
        labels = groups_mod.variant_labels([r(1, "0.1"), r(2, "0.1"), r(1, "0.2")])
        self.assertEqual(sorted(labels.values()), ["learner.alpha=0.1", "learner.alpha=0.2"])
        self.assertEqual(list(groups_mod.variant_labels([r(1, "0.1"), r(2, "0.1")]).values()),
                         [""])


class EndToEnd(unittest.TestCase):
    """Fake runs whose behaviour is fixed by construction, at a shortened protocol."""

    @classmethod
    def setUpClass(cls):
        cls.root = TempRoot("mindgraph_findings_test_")
        t = cls.root.path
        runs = [  # folder, experiment, model, metabolism, world, seed, extra arguments
            ("e12/s1", "EXP12", "M2", "regular", "different", 1, "--prefer", "C"),
            ("e12/s2", "EXP12", "M2", "regular", "different", 2, "--prefer", "C"),
            ("e11/s1", "EXP11", "M2", "regular", "different", 1, "--prefer", "B"),
            ("e11/s2", "EXP11", "M2", "regular", "different", 2, "--prefer", "A"),
            ("e03/s1", "EXP03", "M1", "regular", "same", 1, "--test-policy", "nearest"),
            ("e03/s2", "EXP03", "M1", "regular", "same", 2, "--test-policy", "nearest"),
            ("e09/s1", "EXP09", "M2", "regular", "same", 1, "--test-policy", "nearest"),
            ("e09/s2", "EXP09", "M2", "regular", "same", 2, "--test-policy", "nearest"),
            # EXP06 as two grid variants (two values of one setting), two seeds each
            ("e06/a/s1", "EXP06", "M1", "regular", "different", 1, "--prefer", "B",
             "--arch-set", "learner.alpha=0.1"),
            ("e06/a/s2", "EXP06", "M1", "regular", "different", 2, "--prefer", "B",
             "--arch-set", "learner.alpha=0.1"),
            ("e06/b/s1", "EXP06", "M1", "regular", "different", 1, "--prefer", "A",
             "--arch-set", "learner.alpha=0.2"),
            ("e06/b/s2", "EXP06", "M1", "regular", "different", 2, "--prefer", "A",
             "--arch-set", "learner.alpha=0.2"),
        ]
        for folder, exp, model, metab, world, seed, *extra in runs:
            policy = [] if "--test-policy" in extra else ["--test-policy", "stay"]
            make_run(os.path.join(t, folder), exp, model, metab, world, seed, *extra, *policy,
                     episodes=60, tests=10)
        cls.out = os.path.join(t, "out")
        cls.proc = run_report(t, "--out", cls.out, "--formats", "png", "--jobs", "2")
        ok = cls.proc.returncode == 0
        cls.rows = read_rows(os.path.join(cls.out, "findings.csv")) if ok else []
        cls.html = open(os.path.join(cls.out, "index.html"), encoding="utf-8").read() \
            if ok else ""
        cls.json_path = os.path.join(cls.out, "findings.json")
        cls.doc = json.load(open(cls.json_path, encoding="utf-8")) if ok else {}

    @classmethod
    def tearDownClass(cls):
        cls.root.cleanup()

    def verdicts(self, exp, sid):
        return sorted((r["seed"], r["agrees"]) for r in self.rows
                      if r["experiment"].startswith(exp) and r["id"] == sid)

    def statement(self, group, sid):
        return next(s for s in self.doc["statements"]
                    if s["group"] == group and s["id"].endswith("/" + sid))

    def test_report_ran(self):
        self.assertEqual(self.proc.returncode, 0, self.proc.stderr)

    def test_training_share_decides_the_station_claims(self):
        # Training concentrates on the preferred station (make_fake_run.py --prefer).
        self.assertEqual(self.verdicts("EXP12", "train-B-most"), [("1", "0"), ("2", "0")])
        self.assertEqual(self.verdicts("EXP11", "train-B-and-C"), [("1", "0"), ("2", "0")])
        row = self.statement("EXP12", "train-B-most")
        self.assertEqual((row["phase"], row["verdict"]), ("training", "disagrees"))
        self.assertIn("Where the runs disagree with the paper", self.html)

    def test_nearest_station_policy(self):
        self.assertEqual(self.verdicts("EXP03", "test-nearest-station"),
                         [("1", "1"), ("2", "1")])
        self.assertEqual(self.verdicts("EXP09", "same-stations-as-EXP03"),
                         [("1", "1"), ("2", "1")])

    def test_grid_variants_are_rows_of_their_own(self):
        groups = sorted({s["group"] for s in self.doc["statements"]
                         if s["experiment"] == "EXP06"})
        self.assertEqual(groups, ["EXP06 [learner.alpha=0.1]", "EXP06 [learner.alpha=0.2]"])
        for g in groups:
            row = self.statement(g, "train-inside-B")
            self.assertEqual(row["n"], 2)  # its own two seeds, not four
            self.assertEqual(sorted(p["seed"] for p in row["per_seed"]), [1, 2])
        # B preferred in one variant, A in the other: both seeds of each agree.
        self.assertEqual(self.statement(groups[1], "train-inside-B")["agree"], 0)
        # A comparison with EXP06 cannot pick a variant.
        cmp_ = next(c for c in self.doc["comparisons"] if c["id"] == "EXP12-similar-to-EXP06")
        self.assertEqual(cmp_["verdict"], "not checked")
        self.assertIn("several variants", cmp_["measured"])

    def test_shortened_protocol_caveat_on_every_verdict(self):
        scored = [s for s in self.doc["statements"]
                  if s["verdict"] in ("agrees", "mixed", "disagrees")]
        self.assertTrue(scored)
        for s in scored:
            self.assertFalse(s["protocol"]["full"])
            self.assertIn("shortened protocol: 60 of 25,000 episodes", s["protocol"]["caveat"])
        n_marks = len(re.findall(r'class="mark (agrees|mixed|disagrees)"', self.html))
        self.assertGreaterEqual(self.html.count('class="caveat">⚠ shortened protocol'), n_marks)
        self.assertIn("Not the paper's protocol", self.html)

    def test_findings_json_schema(self):
        self.assertEqual(self.doc["format"], "mindgraph findings 1")
        self.assertEqual(self.doc["verdict_rule"],
                         {"agrees_at_least": 0.8, "disagrees_at_most": 0.2})
        keys = {"experiment", "group", "variant", "id", "says", "quote", "claim",
                "quote_status", "phase", "quantity", "kind", "threshold", "reason",
                "arithmetic", "note", "per_seed", "agree", "n", "fraction", "interval", "verdict",
                "protocol"}
        for s in self.doc["statements"]:
            with self.subTest(id=s["id"], group=s["group"]):
                self.assertEqual(set(s), keys)
                self.assertIn(s["verdict"], findings.VERDICTS)
                self.assertIn(s["phase"], ("training", "test"))
                self.assertTrue(s["quote"] or s["claim"])
                if s["verdict"] in ("agrees", "mixed", "disagrees"):
                    self.assertEqual(len(s["per_seed"]), s["n"])
                    self.assertEqual(s["fraction"], s["agree"] / s["n"])
                    self.assertEqual(s["interval"], list(findings.wilson(s["agree"], s["n"])))
                    for p in s["per_seed"]:
                        self.assertEqual(set(p), {"seed", "value", "agrees", "measured"})
        ckeys = {"id", "experiments", "says", "quote", "claim", "quote_status", "phase",
                 "quantity", "kind", "relation", "threshold", "reason", "note", "per_seed",
                 "differences", "verdict", "measured", "protocol"}
        self.assertEqual(len(self.doc["comparisons"]), len(spec()["comparisons"]))
        for c in self.doc["comparisons"]:
            self.assertEqual(set(c), ckeys)
        exp03 = next(c for c in self.doc["comparisons"] if c["id"] == "slower-easier-M2-same")
        self.assertEqual(exp03["verdict"], "not checked")  # no EXP07, EXP08 runs

    def test_comparison_of_present_experiments(self):
        c = next(c for c in self.doc["comparisons"] if c["id"] == "EXP11-best-reward")
        self.assertEqual(c["verdict"], "not checked")  # EXP01 and others are absent

    def test_markdown_page_from_findings_json(self):
        script = os.path.join(REPORT_DIR, "findings_markdown.py")
        out = os.path.join(self.root.path, "reproduction.md")
        p = subprocess.run([PYTHON, script, self.json_path, "--out", out],
                           capture_output=True, text=True)
        self.assertEqual(p.returncode, 0, p.stderr)
        text = open(out, encoding="utf-8").read()
        self.assertEqual(text, open(os.path.join(self.out, "findings.md"),
                                    encoding="utf-8").read())
        self.assertIn("## Where the model disagrees with the paper", text)
        self.assertIn("| statement | phase | seed 1 | seed 2 | agreeing [95%] | verdict |", text)
        self.assertIn("EXP12/train-B-most", text)
        self.assertIn("⚠ shortened protocol", text)
        self.assertIn("## Claims not scored", text)
        self.assertIn("EXP03/drive-negative", text)
        bad = os.path.join(self.root.path, "bad.json")
        with open(bad, "w") as f:
            f.write('{"format": "other"}')
        p = subprocess.run([PYTHON, script, bad], capture_output=True, text=True)
        self.assertEqual(p.returncode, 2)
        self.assertIn(f"{bad}: malformed findings", p.stderr)
        self.assertIn("not a findings file", p.stderr)
        p = subprocess.run([PYTHON, script, os.path.join(self.root.path, "none.json")],
                           capture_output=True, text=True)
        self.assertEqual(p.returncode, 2)
        self.assertIn("none.json: cannot read", p.stderr)

    def test_identical_results_found_and_explained(self):
        pairs = re.findall(r"<b>(\w+) and (\w+)</b>: test.csv is byte-for-byte the same for "
                           r"seed\(s\) ([\d, ]+) \((\d+) of the (\d+)", self.html)
        self.assertIn(("EXP03", "EXP09", "1, 2", "2", "2"), pairs)
        self.assertIn("walk to the nearest station and stay", self.html)


if __name__ == "__main__":
    unittest.main(verbosity=2)
