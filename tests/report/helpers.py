"""Shared by the report's tests: where the scripts are, making fake runs, running the
report, checking PNGs and links.

The scripts under test are found from, in order: $MINDGRAPH_REPORT_SCRIPT, the source
tree (../../cli/report/mindgraph_report.py); make_fake_run.py next to it unless
$MINDGRAPH_FAKE_RUN_SCRIPT says otherwise, make_fake_episodic_run.py unless
$MINDGRAPH_FAKE_EPISODIC_SCRIPT does. $MINDGRAPH_BIN (CTest sets it to the built
program; else the source tree's build/bin/mindgraph, if any) draws architecture graphs. Exit status 77 (CTest: skipped)
when numpy or matplotlib is missing: run with Debian's /usr/bin/python3.
"""
import csv
import html.parser
import json
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
REPORT = os.path.abspath(os.environ.get("MINDGRAPH_REPORT_SCRIPT")
                         or os.path.join(HERE, "..", "..", "cli", "report",
                                         "mindgraph_report.py"))
REPORT_DIR = os.path.dirname(REPORT)
FAKE = os.path.abspath(os.environ.get("MINDGRAPH_FAKE_RUN_SCRIPT")
                       or os.path.join(REPORT_DIR, "make_fake_run.py"))
FAKE_EPISODIC = os.path.abspath(os.environ.get("MINDGRAPH_FAKE_EPISODIC_SCRIPT")
                                or os.path.join(REPORT_DIR, "make_fake_episodic_run.py"))
PYTHON = sys.executable or "/usr/bin/python3"
SOURCE_ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
# The program that draws the architecture graphs: as the report would find it.
MINDGRAPH = os.environ.get("MINDGRAPH_BIN") or next(
    (p for p in [os.path.join(SOURCE_ROOT, "build", "bin", "mindgraph")]
     if os.access(p, os.X_OK)), None)

try:
    import numpy  # noqa: F401
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.image as mpimg
except ImportError as exc:  # pragma: no cover
    print(f"skipping the report tests: {exc} (run with /usr/bin/python3)")
    sys.exit(77)

sys.path.insert(0, REPORT_DIR)  # the tests also call the package's functions directly

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
# Small runs: seconds, not minutes.
EPISODES, TESTS, MAX_STEPS, TEST_MAX_STEPS = 400, 12, 300, 250


def make_run(folder, exp, model, metab, world, seed, *extra, episodes=EPISODES, tests=TESTS):
    subprocess.run([PYTHON, FAKE, folder, exp, model, metab, world, str(seed), str(episodes),
                    str(tests), "--max-steps", str(MAX_STEPS), "--test-max-steps",
                    str(TEST_MAX_STEPS), *extra], check=True, capture_output=True, text=True)


def make_episodic_run(folder, exp, seed, *extra, episodes=120, tests=10):
    """A fake run folder of the protocol episodic (make_fake_episodic_run.py)."""
    subprocess.run([PYTHON, FAKE_EPISODIC, folder, exp, str(seed), str(episodes), str(tests),
                    *extra], check=True, capture_output=True, text=True)


def run_report(*args):
    extra = ["--mindgraph", MINDGRAPH] if MINDGRAPH and "--mindgraph" not in args else []
    return subprocess.run([PYTHON, REPORT, *args, *extra], capture_output=True, text=True)


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def write_rows(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]), lineterminator="\n")
        w.writeheader()
        w.writerows(rows)


def load_meta(folder):
    with open(os.path.join(folder, "run.json")) as f:
        return json.load(f)


class TempRoot:
    """A temporary folder, kept when MINDGRAPH_KEEP_TEST_OUTPUT is set."""

    def __init__(self, prefix):
        self.path = tempfile.mkdtemp(prefix=prefix)

    def cleanup(self):
        if os.environ.get("MINDGRAPH_KEEP_TEST_OUTPUT"):
            print(f"\ntest output kept in {self.path}")
        else:
            shutil.rmtree(self.path, ignore_errors=True)


class LinkParser(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.imgs, self.hrefs, self.scripts = [], [], []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "img":
            self.imgs.append(a.get("src", ""))
        elif tag == "a" and "href" in a:
            self.hrefs.append(a["href"])
        elif tag in ("script", "link"):
            self.scripts.append(a)


def assert_png_ok(tc, path):
    with open(path, "rb") as f:
        tc.assertEqual(f.read(8), PNG_SIGNATURE, f"{path}: not a PNG")
    img = mpimg.imread(path)
    tc.assertGreaterEqual(img.ndim, 2, path)
    tc.assertGreater(img.shape[0], 200, f"{path}: too small")
    tc.assertGreater(img.shape[1], 200, f"{path}: too small")
    rgb = img[..., :3] if img.ndim == 3 else img
    tc.assertGreater(float(rgb.std()), 0.02, f"{path}: blank")
    flat = rgb.reshape(-1, rgb.shape[-1]) if rgb.ndim == 3 else rgb.reshape(-1, 1)
    tc.assertGreater(len(numpy.unique(flat[::7], axis=0)), 8, f"{path}: nearly one colour")


def load_groups(paths, trace_test=0):
    """The report's own reading of run folders, as groups (for figure-level tests)."""
    from mgreport import findings, groups, main, runs
    spec, _ = findings.load()
    opts = {"trace_test": trace_test, "record_tests": [], "near_cells": spec["near_cells"],
            "drive_ranges": findings.drive_ranges(spec)}
    loaded = [runs.load_run(d, opts) for d in main.discover(paths)]
    gs = groups.build_groups(loaded)
    main._assign_out_ids(gs)
    return gs
