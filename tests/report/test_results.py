"""mindgraph results (cli/report/mindgraph_results.py, mgreport/results*.py): a results
section of docs/ is the command's output. The committed page's tables are those of the
committed data; one committed run is re-run at its full protocol and must give the committed
numbers exactly; a small regeneration writes and then checks a page; bad input is exit 2."""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.abspath(os.path.join(HERE, "..", ".."))
SCRIPT = os.path.join(SOURCE, "cli", "report", "mindgraph_results.py")
BIN = os.environ.get("MINDGRAPH_BIN", os.path.join(SOURCE, "build", "bin", "mindgraph"))
sys.path.insert(0, os.path.join(SOURCE, "cli", "report"))

from mgreport import results, results_addiction_cost, results_multi_agent  # noqa: E402

SECTIONS = tuple(results.sections().values())


def script(*args):
    return subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True)


class CommittedSection(unittest.TestCase):
    def test_page_tables_are_the_data(self):
        for mod in SECTIONS:
            r = script(mod.NAME, "--check-page")
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)

    def test_every_run_has_every_seed(self):
        for mod in SECTIONS:
            with open(results.data_path(mod), encoding="utf-8") as f:
                data = json.load(f)
            self.assertEqual(data["seeds"], list(mod.SEEDS))
            self.assertEqual(data["protocol"], "the architecture files' own")
            self.assertEqual(list(data["runs"]), [n for n, _, _ in mod.RUNS])
            for run in data["runs"].values():
                self.assertEqual(sorted(run["seeds"]), sorted(str(s) for s in data["seeds"]))

    def test_unknown_section(self):
        r = script("multi_agnet", "--check-page")
        self.assertEqual(r.returncode, 2)
        self.assertIn("unknown results section 'multi_agnet' (did you mean 'multi_agent'?)",
                      r.stderr)


@unittest.skipUnless(os.path.exists(BIN), "the mindgraph program is not built")
class Regeneration(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="mg-results-")

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_one_committed_run_per_section_gives_its_numbers(self):
        # The full protocol of one file and seed each (seconds): the committed entry is its
        # output, to the last digit.
        for mod, name, seed in ((results_multi_agent, "two_m1_different", 42),
                                (results_addiction_cost, "sensitised", 1),
                                (results.section("two_drives"), "two_drives", 11),
                                (results.section("arena"), "m1_one_need", 42)):
            _, file, extra = next(r for r in mod.RUNS if r[0] == name)
            folder = os.path.join(self.tmp, "full", mod.NAME, f"{name}_seed{seed}")
            subprocess.run([BIN, "run", os.path.join(SOURCE, file), "--seed", str(seed),
                            "--out", folder, "--quiet", *extra], check=True)
            with open(results.data_path(mod), encoding="utf-8") as f:
                data = json.load(f)
            self.assertEqual(mod.measure(folder), data["runs"][name]["seeds"][str(seed)],
                             mod.NAME)

    def small(self, *extra):
        return script("multi_agent", "--runs", os.path.join(self.tmp, "small"), "--seeds",
                      "42,11", "--episodes", "30", "--max-steps", "200", "--test-episodes",
                      "3", "--test-max-steps", "200", "--page", self.page, "--data",
                      self.data, "--mindgraph", BIN, *extra)

    def test_small_regeneration_then_check(self):
        self.page = os.path.join(self.tmp, "page.md")
        self.data = os.path.join(self.tmp, "data.json")
        shutil.copy(results.page_path(results_multi_agent), self.page)
        r = self.small()
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(self.page, encoding="utf-8") as f:
            page = f.read()
        self.assertIn("survived / 3 (seeds 42/11)", page)
        self.assertIn("mean of the last 30 episodes", page)
        with open(self.data, encoding="utf-8") as f:
            data = json.load(f)
        self.assertEqual(data["protocol"], {"episodes": 30, "max_steps": 200,
                                            "test_episodes": 3, "test_max_steps": 200})
        self.assertEqual(self.small("--check").returncode, 0)
        # A committed number that is not the command's output fails the check, with a diff.
        data["runs"]["best_station_b"]["seeds"]["11"]["contested"] += 1
        with open(self.data, "w", encoding="utf-8") as f:
            f.write(results.dumps(data))
        r = self.small("--check")
        self.assertEqual(r.returncode, 1)
        self.assertIn('"contested"', r.stdout)
        # A page without the section's markers is refused, naming the block.
        with open(self.page, "w", encoding="utf-8") as f:
            f.write("# no tables here\n")
        r = self.small()
        self.assertEqual(r.returncode, 2)
        self.assertIn("no markers for block 'multi_agent.test'", r.stderr)

    def test_check_without_runs_names_the_folder(self):
        r = script("multi_agent", "--runs", os.path.join(self.tmp, "none"), "--check")
        self.assertEqual(r.returncode, 2)
        self.assertIn("two_m1_different_seed42: no complete run", r.stderr)


if __name__ == "__main__":
    unittest.main()
