#!/usr/bin/python3
"""mindgraph report: the paper's figures, its findings checked against the runs, and an
offline HTML page, from run folders.

Usage:
  mindgraph_report.py RUN_DIR_OR_SWEEP_DIR... [--out DIR] [--window 100]
                      [--trace-test N] [--record-tests LIST] [--formats png,svg]
                      [--heatmap-scale linear|log] [--per-run] [--mindgraph PATH] [--jobs N]

Each argument is a run folder (it holds run.json) or a folder searched recursively for
run folders (a sweep folder such as out/exp01/). The files read are those of the output
contract, docs/outputs.md; docs/figures.md says which figure is which and how each of the
paper's findings (findings.yaml, next to this file) is checked.

Exit status: 0 success (prints the path of index.html), 2 a missing or malformed input
file or a bad argument (the message names the file and, for CSVs, the line), 1 anything
else (for instance matplotlib missing: run with Debian's /usr/bin/python3).

Needs numpy and matplotlib (Debian's python3-numpy, python3-matplotlib) and, for the
findings, python3-yaml. The code is the package mgreport/ next to this file.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

try:
    import numpy  # noqa: F401
    import matplotlib  # noqa: F401
except ImportError as exc:  # pragma: no cover - depends on the interpreter
    sys.stderr.write(
        f"mindgraph report: {exc}. This program needs numpy and matplotlib; run it with "
        "Debian's interpreter /usr/bin/python3 (packages python3-numpy, "
        "python3-matplotlib).\n")
    sys.exit(1)

from mgreport.main import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
