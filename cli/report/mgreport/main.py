"""The driver: arguments, reading every run (in worker processes), then the figures (in
worker processes), then the tables and the page.

Every input is read and checked before anything is written, so a bad input leaves no
output at all. The figure workers (tasks.py) are forked after the runs are read: they find
the groups in memory (tasks.GROUPS) instead of receiving them pickled. tasks.py imports
matplotlib (a second or more), so it is imported only then: a bad input is reported at
once.
"""
import argparse
import json
import os
import sys
import time
import traceback

from . import (episodic, findings, findings_md, graphs, groups as groups_mod, multi_agent, page,
               tables, variants)
from .common import (EXIT_INPUT, EXIT_OUTPUT, OutputFault, ReportError, make_output_folder,
                     output_fault, write_text_atomic)
from .runs import CONTRACT_FILES, load_run

def discover(paths):
    """Run folders under the arguments, in order, without duplicates."""
    found = []
    for p in paths:
        if not os.path.exists(p):
            raise ReportError(f"{p}: no such file or directory")
        if os.path.isfile(p):
            if os.path.basename(p) != "run.json":
                raise ReportError(f"{p}: not a folder (give a run folder, which holds "
                                  "run.json, or a folder of run folders)")
            p = os.path.dirname(p) or "."
        here = []
        for root, dirs, files in os.walk(p):
            dirs[:] = sorted(d for d in dirs if not d.startswith("."))
            if "run.json" in files:
                here.append(root)
                dirs[:] = []
            else:
                present = [f for f in CONTRACT_FILES if f in files]
                if present:
                    raise ReportError(f"{os.path.join(root, 'run.json')}: file missing "
                                      f"(the folder holds {', '.join(present)})")
        if not here:
            raise ReportError(f"{p}: no run folder (a folder holding run.json) found")
        found.extend(here)
    seen, out = set(), []
    for d in found:
        k = os.path.realpath(d)
        if k not in seen:
            seen.add(k)
            out.append(d)
    return out


def parse_args(argv):
    ap = argparse.ArgumentParser(
        prog="mindgraph_report.py",
        description="Figures, the paper's findings checked, and an offline HTML page from "
                    "mindgraph run folders (docs/figures.md).")
    ap.add_argument("paths", nargs="+", metavar="RUN_DIR_OR_SWEEP_DIR",
                    help="a run folder (holds run.json) or a folder searched recursively")
    ap.add_argument("--out", default="report", help="output folder (default: ./report)")
    ap.add_argument("--window", type=int, default=100,
                    help="episodes per training window (default: 100)")
    ap.add_argument("--trace-test", type=int, default=0, metavar="N",
                    help="test episode shown in the drive trace (default: 0)")
    ap.add_argument("--record-tests", default="", metavar="LIST",
                    help="test episodes drawn from test_record.csv, comma-separated "
                         "(default: the first three)")
    ap.add_argument("--formats", default="png,svg",
                    help="comma-separated figure formats: png, svg, pdf (default: png,svg)")
    ap.add_argument("--heatmap-scale", choices=("linear", "log"), default="linear",
                    help="colour scale of each experiment's heat maps (the summary shows "
                         "both; default: linear, as the paper)")
    ap.add_argument("--per-run", action="store_true",
                    help="also draw each run's own figures (one folder per seed)")
    ap.add_argument("--mindgraph", default=None, metavar="PATH",
                    help="the mindgraph program, to draw the architecture graphs (default: "
                         "$MINDGRAPH_BIN, the source tree's build/bin, then PATH)")
    ap.add_argument("--jobs", type=int, default=min(4, os.cpu_count() or 1),
                    help="worker processes (default: min(4, CPUs))")
    a = ap.parse_args(argv)
    if a.window < 1:
        ap.error("--window must be >= 1")
    if a.trace_test < 0:
        ap.error("--trace-test must be >= 0")
    try:
        a.record_tests = [int(t) for t in a.record_tests.split(",") if t.strip()]
    except ValueError:
        ap.error("--record-tests: comma-separated test numbers, e.g. 0,5,9")
    fmts = [f.strip().lower() for f in a.formats.split(",") if f.strip()]
    bad = [f for f in fmts if f not in ("png", "svg", "pdf")]
    if not fmts or bad:
        ap.error(f"--formats: unsupported {', '.join(bad) or '(empty)'}; use png, svg, pdf")
    a.formats = list(dict.fromkeys(fmts))
    return a


def _pool(jobs):
    if jobs <= 1:
        return None
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor
    try:
        ctx = multiprocessing.get_context("fork")
    except ValueError:
        return None
    return ProcessPoolExecutor(max_workers=jobs, mp_context=ctx)


def _run_all(pool, calls):
    """calls: [(fn, args...)]; results in order."""
    if pool is None:
        return [fn(*a) for fn, *a in calls]
    futs = [pool.submit(fn, *a) for fn, *a in calls]
    return [f.result() for f in futs]


# ----------------------------------------------------------------------------------------

def _assign_out_ids(groups):
    used, warnings = {}, []
    for g in groups:
        warnings.extend(g["warnings"])
        for r in g["runs"]:
            base = r["run_id"]
            used[base] = used.get(base, 0) + 1
            r["out_id"] = base if used[base] == 1 else f"{base}-{used[base]}"
            warnings.extend(f"{r['out_id']}: {w}" for w in r["warnings"])
            if r["out_id"] != base:
                warnings.append(f"{r['out_id']}: run id {base} already used (folder {r['dir']})")
    return warnings


def read_all(args, run_dirs):
    """Steps 1 and 2: every grid run read and checked, grouped, the findings checked.
    Nothing is written yet."""
    spec, findings_note = findings.load()
    opts = {"trace_test": args.trace_test, "record_tests": args.record_tests,
            "near_cells": spec["near_cells"] if spec else 2,
            "smoothing_window": spec["smoothing_window"] if spec else 100,
            "drive_ranges": findings.drive_ranges(spec)}
    if os.path.exists(args.out) and not os.path.isdir(args.out):
        raise ReportError(f"{args.out}: exists and is not a folder")
    pool = _pool(max(1, min(args.jobs, len(run_dirs))))
    try:
        runs = _run_all(pool, [(load_run, d, opts) for d in run_dirs])
    finally:
        if pool is not None:
            pool.shutdown()
    groups = groups_mod.build_groups(runs)
    warnings = _assign_out_ids(groups)
    if findings_note:
        warnings.append(findings_note)
    by_key = {(r["meta"]["experiment"], r["meta"]["command"], g["variant"], r["meta"]["seed"]): r
              for g in groups for r in g["runs"]}
    for g in groups:
        g["findings"] = findings.check_group(g, spec, by_key)
    comparisons = findings.check_comparisons(groups, spec)
    return {"groups": groups, "warnings": warnings, "findings_note": findings_note,
            "comparisons": comparisons, "spec": spec,
            "identical": groups_mod.identical_results(groups),
            "identical_notes": spec["identical"] if spec else []}


def draw_all(args, st, tmp):
    """Step 3: the figures and graphs, in workers forked now (they inherit GROUPS). The
    big summaries go first, so that the pool does not end waiting on one of them."""
    from . import tasks
    from .fig_summary import SUMMARY_FIGURES
    out_root, groups = args.out, st["groups"]
    mindgraph = graphs.find_mindgraph(args.mindgraph)
    if mindgraph:
        graph_plan, graph_errors = graphs.plan(groups + st["episodic"], mindgraph, tmp)
    else:
        graph_plan, graph_errors = [], ["architecture graphs not drawn: the mindgraph "
                                        "program was not found (pass --mindgraph PATH or "
                                        "set MINDGRAPH_BIN)"]
    tasks.GROUPS[:] = groups
    os.makedirs(out_root, exist_ok=True)
    # The summaries lay out the grid experiments: none when every run is episodic.
    calls = [(tasks.summary, stem, out_root, args) for stem in SUMMARY_FIGURES] if groups else []
    calls += [(tasks.group, gi, out_root, args) for gi in range(len(groups))]
    if args.per_run:
        calls += [(tasks.run, gi, ri, out_root, args) for gi, g in enumerate(groups)
                  for ri in range(len(g["runs"]))]
    tasks.EPISODIC[:] = st["episodic"]
    calls += [(tasks.episodic_group, gi, out_root, args)
              for gi in range(len(st["episodic"]))]
    calls += [(tasks.graph, p, out_root, mindgraph) for p in graph_plan]
    pool = _pool(max(1, min(args.jobs, len(calls))))
    try:
        results = _run_all(pool, calls)
    finally:
        if pool is not None:
            pool.shutdown()
    st.update(produced={}, per_run_produced={}, summary_produced={}, graph_plan=graph_plan,
              graph_errors=graph_errors, episodic_produced={})
    for call, res in zip(calls, results):
        fn = call[0]
        if fn is tasks.summary:
            st["summary_produced"][res] = None
        elif fn is tasks.group:
            st["produced"][res[0]] = res[1]
        elif fn is tasks.run:
            st["per_run_produced"][res[0]] = res[1]
        elif fn is tasks.episodic_group:
            st["episodic_produced"][res[0]] = res[1]
        else:
            stem, err = res
            p = next(p for p in graph_plan if p["stem"] == stem)
            p["drawn"] = err is None
            if err:
                graph_errors.append(f"{p['label']}: {err}")


def write_all(args, st, t0):
    """Step 4: the tables and the page. The tables are the grid experiments': none
    when every run is episodic."""
    out_root, groups = args.out, st["groups"]
    if groups:
        write_text_atomic(os.path.join(out_root, "summary.csv"),
                          tables.csv_text(tables.SUMMARY_COLS, tables.summary_rows(groups)))
        write_text_atomic(os.path.join(out_root, "summary_runs.csv"),
                          tables.csv_text(tables.RUN_COLS, tables.run_rows(groups)))
        write_text_atomic(os.path.join(out_root, "findings.csv"),
                          tables.csv_text(tables.FINDING_COLS, tables.finding_rows(groups)))
        if st.get("spec"):
            doc = findings.to_json(groups, st["comparisons"], st["spec"])
            write_text_atomic(os.path.join(out_root, "findings.json"),
                              json.dumps(doc, indent=1, ensure_ascii=False) + "\n")
            write_text_atomic(os.path.join(out_root, "findings.md"),
                              findings_md.markdown(doc))
    index = os.path.join(out_root, "index.html")
    ctx = dict(st, out_root=out_root, args=args, formats=args.formats,
               elapsed=time.time() - t0)
    html = page.build_html(ctx)
    try:  # a sweep's grid variants (sweep.json), compared in a section of their own
        html = variants.add_to_page(html, args.paths, out_root, args.formats)
    except variants.VariantError as e:
        raise ReportError(str(e)) from None
    write_text_atomic(index, html)
    return index


def report(args, t0):
    """Run folders by protocol: multi_agent (multi_agent.py, a page of its own), episodic
    (episodic.py, a section of the page) and the grid's (the rest). The episodic and grid
    runs are all read and checked before anything is written."""
    dirs = discover(args.paths)
    protocol = {d: episodic.protocol_name(d) for d in dirs}
    several = [d for d in dirs if protocol[d] == "multi_agent"]
    ep_dirs = [d for d in dirs if protocol[d] == episodic.PROTOCOL]
    grid_dirs = [d for d in dirs if d not in several and d not in ep_dirs]
    ep_groups = []
    if ep_dirs:
        if os.path.exists(args.out) and not os.path.isdir(args.out):
            raise ReportError(f"{args.out}: exists and is not a folder")
        ep_groups = episodic.read_all(ep_dirs, {"trace_test": args.trace_test,
                                                "record_tests": args.record_tests})
    st = (read_all(args, grid_dirs) if grid_dirs else
          {"groups": [], "warnings": [], "findings_note": None, "identical": [],
           "identical_notes": [], "comparisons": [], "spec": None})
    make_output_folder(args.out)  # every input read: an output fault before any figure
    if several:
        ma_page = multi_agent.report(several, args.out, args.window, args.formats)
        if not ep_dirs and not grid_dirs:
            return ma_page
    st["episodic"] = ep_groups
    st["warnings"] += [w for g in ep_groups for w in g["warnings"]]
    for w in st["warnings"]:
        sys.stderr.write(f"warning: {w}\n")
    with graphs.temp_folder() as tmp:
        draw_all(args, st, tmp)
    for err in st["graph_errors"]:
        sys.stderr.write(f"warning: {err}\n")
    return write_all(args, st, t0)


def main(argv=None):
    t0 = time.time()
    args = parse_args(sys.argv[1:] if argv is None else argv)
    try:
        index = report(args, t0)
    except ReportError as e:
        sys.stderr.write(f"mindgraph report: error: {e}\n")
        return EXIT_INPUT
    except OutputFault as e:
        sys.stderr.write(f"mindgraph report: error: {e}\n")
        return EXIT_OUTPUT
    except OSError as e:  # the inputs' faults are ReportErrors: this one is writing's
        fault = output_fault(e.filename or args.out, e, written_nothing=False)
        sys.stderr.write(f"mindgraph report: error: {fault}\n")
        return EXIT_OUTPUT
    except KeyboardInterrupt:
        sys.stderr.write("mindgraph report: interrupted\n")
        return 130
    except Exception:  # a bug: say so plainly
        sys.stderr.write("mindgraph report: internal error\n" + traceback.format_exc())
        return 1
    print(os.path.abspath(index))
    return 0
