#!/usr/bin/python3
"""mindgraph results: a results section of docs/ regenerated from run folders.

Usage:
  mindgraph_results.py SECTION [--runs DIR] [--mindgraph PATH] [--seeds 42,11,...]
                       [--episodes N] [--max-steps N] [--test-episodes N]
                       [--test-max-steps N] [--page FILE] [--data FILE] [--jobs N]
                       [--check | --check-page]

Runs every (architecture, seed) of the section whose folder under --runs (default
results/SECTION) is not complete, computes the section's data from the folders and writes
docs/results/SECTION.json and the section's tables into its page (between the page's
`<!-- results ... -->` markers). --check computes and compares with the committed files
instead (exit 1 and the differences when they disagree); --check-page renders the page's
tables from the committed data alone (no runs). A shortened protocol (--episodes ...)
should go with --page and --data elsewhere: the committed numbers are the full protocol's.

Exit status: 0 success, 1 a check found differences, 2 bad input (an unknown section, a
run folder that is damaged or missing under --check, a failed run).
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from mgreport.common import ReportError  # noqa: E402
from mgreport import results  # noqa: E402


def main(argv):
    p = argparse.ArgumentParser(prog="mindgraph results", description=__doc__.split("\n")[1])
    p.add_argument("section")
    p.add_argument("--runs")
    p.add_argument("--mindgraph", default=os.path.join(results.SOURCE, "build", "bin",
                                                        "mindgraph"))
    p.add_argument("--seeds")
    for key in ("episodes", "max-steps", "test-episodes", "test-max-steps"):
        p.add_argument("--" + key, type=int)
    p.add_argument("--page")
    p.add_argument("--data")
    p.add_argument("--jobs", type=int, default=2)
    mode = p.add_mutually_exclusive_group()
    mode.add_argument("--check", action="store_true")
    mode.add_argument("--check-page", action="store_true")
    a = p.parse_args(argv)
    try:
        mod = results.section(a.section)
        page = a.page or results.page_path(mod)
        data_file = a.data or results.data_path(mod)
        if a.check_page:
            diff = results.check_page_against_data(mod, page, data_file)
            if diff:
                sys.stdout.write(diff)
                return 1
            print(f"{page}: the tables of '{mod.NAME}' are those of {data_file}")
            return 0
        try:
            seeds = [int(s) for s in a.seeds.split(",")] if a.seeds else list(mod.SEEDS)
        except ValueError:
            raise ReportError(f"--seeds '{a.seeds}': expected integers separated by commas")
        protocol = {k: v for k, v in (("episodes", a.episodes), ("max_steps", a.max_steps),
                                      ("test_episodes", a.test_episodes),
                                      ("test_max_steps", a.test_max_steps)) if v is not None}
        runs_root = a.runs or os.path.join(results.SOURCE, "results", mod.NAME)
        if not a.check:
            made = results.make_runs(mod, runs_root, seeds, protocol, a.mindgraph, a.jobs)
            print(f"{made} run(s) made under {runs_root}")
        data = results.compute(mod, runs_root, seeds, protocol)
        diff = results.write_or_check(mod, data, page, data_file, a.check)
        if diff:
            sys.stdout.write(diff)
            return 1
        print(f"{'checked' if a.check else 'wrote'} {data_file} and {page}")
        return 0
    except ReportError as e:
        print(f"mindgraph results: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
