"""mindgraph report on a multi-agent run folder (cli/report/mgreport/multi_agent.py): the
interaction figures are drawn from a real short run, and a damaged interactions.csv is an
input error naming the file, with nothing drawn."""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.abspath(os.path.join(HERE, "..", ".."))
SCRIPT = os.environ.get("MINDGRAPH_REPORT_SCRIPT",
                        os.path.join(SOURCE, "cli", "report", "mindgraph_report.py"))
BIN = os.environ.get("MINDGRAPH_BIN", os.path.join(SOURCE, "build", "bin", "mindgraph"))
FIGURES = ("stations_training", "test_shares", "conflicts", "training")


@unittest.skipUnless(os.path.exists(BIN), "the mindgraph program is not built")
class MultiAgentReport(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="mg-ma-report-")
        cls.run_dir = os.path.join(cls.tmp, "run")
        subprocess.run([BIN, "run", os.path.join(SOURCE, "architectures", "multi_agent",
                                                 "fast_m1_vs_slow_m2.yaml"),
                        "--episodes", "40", "--max-steps", "300", "--test-episodes", "4",
                        "--test-max-steps", "300", "--out", cls.run_dir],
                       check=True, capture_output=True)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def report(self, run, out):
        return subprocess.run([sys.executable, SCRIPT, run, "--out", out, "--formats", "png",
                               "--window", "10"], capture_output=True, text=True)

    def test_figures(self):
        out = os.path.join(self.tmp, "report")
        r = self.report(self.run_dir, out)
        self.assertEqual(r.returncode, 0, r.stderr)
        folder = os.path.join(out, "multi_agent", "MA_FAST_M1_SLOW_M2_seed42")
        for stem in FIGURES:
            self.assertTrue(os.path.getsize(os.path.join(folder, stem + ".png")) > 1000, stem)
        with open(os.path.join(out, "multi_agent", "index.html"), encoding="utf-8") as f:
            page = f.read()
        self.assertIn("fast_m1, slow_m2", page)

    def test_damaged_interactions(self):
        bad = os.path.join(self.tmp, "bad")
        shutil.copytree(self.run_dir, bad)
        path = os.path.join(bad, "interactions.csv")
        with open(path, encoding="utf-8") as f:
            lines = f.readlines()
        with open(path, "w", encoding="utf-8") as f:
            f.writelines(lines[:5] + lines[6:])  # one training row gone
        out = os.path.join(self.tmp, "bad-report")
        r = self.report(bad, out)
        self.assertEqual(r.returncode, 2)
        self.assertIn("interactions.csv", r.stderr)
        self.assertIn("training rows", r.stderr)
        self.assertFalse(os.path.exists(os.path.join(out, "multi_agent")))


if __name__ == "__main__":
    unittest.main()
