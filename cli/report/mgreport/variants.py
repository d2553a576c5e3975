"""Grid variants of a sweep, for the report (docs/sweeps.md, docs/figures.md).

A sweep folder written by `mindgraph sweep --grid ...` holds sweep.json, its index: every
run with its experiment, variant (the grid values), seed, folder and config_hash. This
module groups the complete runs by (experiment, variant), takes each run's test survival
(the share of test episodes lasting protocol.test_max_steps) and mean test drive (the mean
of test.csv's mean_drive), and gives per group the mean +- sample std across seeds. It
draws, per grid key, one figure comparing the variants against that key's values
(test survival and mean test drive, one line per experiment and values of the other keys)
and returns an HTML fragment with the figures and the table.

    rows = variant_rows("out/sweep")                    # list of dicts, one per group
    html = variants_section("out/sweep", "out/report")  # writes out/report/variants/...

Files: OUT_DIR/variants/variants_<alias>.<fmt> and OUT_DIR/variants/variants.csv
(variants-2/, ... for further sweeps on one page).

`add_to_page(page, paths, out_dir, formats)` is the report's hook: for each given path
that holds a sweep.json, the section goes before the page's </body>. Problems with the
index itself raise VariantError (the report's exit status 2); runs that are missing or
incomplete are listed in the section, not fatal.
"""
import csv
import html
import json
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from .common import open_regular  # noqa: E402

INDEX = "sweep.json"
INDEX_FORMAT = "mindgraph sweep 1"
FIG_DIR = "variants"
COLOURS = ["#0072B2", "#D55E00", "#009E73", "#E69F00", "#56B4E9", "#CC79A7", "#F0E442",
           "#000000"]


class VariantError(Exception):
    """sweep.json is missing or malformed: one line, naming the file."""


def load_index(sweep_dir):
    path = os.path.join(sweep_dir, INDEX)
    try:
        with open_regular(path, encoding="utf-8") as f:
            index = json.load(f)
    except OSError as e:
        raise VariantError(f"{path}: cannot read: {e.strerror}") from None
    except json.JSONDecodeError as e:
        raise VariantError(f"{path}: not JSON ({e.msg}, line {e.lineno})") from None
    if not isinstance(index, dict) or index.get("format") != INDEX_FORMAT:
        raise VariantError(f"{path}: not a sweep index (format is not '{INDEX_FORMAT}')")
    for key in ("grid", "runs"):
        if not isinstance(index.get(key), list):
            raise VariantError(f"{path}: '{key}' is missing or not a list")
    for i, run in enumerate(index["runs"]):
        for key in ("experiment", "variant", "values", "seed", "folder", "config_hash"):
            if key not in run:
                raise VariantError(f"{path}: runs[{i}] has no '{key}'")
    return index


def _run_measures(run_dir, config_hash):
    """(survival share, mean test drive) of a complete run of this config; else (None, why)."""
    try:
        with open_regular(os.path.join(run_dir, "run.json"), encoding="utf-8") as f:
            meta = json.load(f)
    except (OSError, json.JSONDecodeError):
        return None, "no readable run.json"
    if meta.get("config_hash") != config_hash:
        return None, "another configuration in the folder"
    if not meta.get("completed"):
        return None, "not complete"
    max_steps = (meta.get("protocol") or {}).get("test_max_steps")
    try:
        with open_regular(os.path.join(run_dir, "test.csv"), newline="", encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
        steps = [int(r["steps"]) for r in rows]
        drives = [float(r["mean_drive"]) for r in rows]
    except (OSError, KeyError, ValueError):
        return None, "no readable test.csv"
    if not all(math.isfinite(d) for d in drives):
        return None, "test.csv holds a mean_drive that is not a finite number"
    if not rows:
        return None, "no test episodes"
    survival = sum(1 for s in steps if s == max_steps) / len(steps)
    return (survival, sum(drives) / len(drives)), None


def _mean_std(values):
    n = len(values)
    if n == 0:
        return math.nan, math.nan
    mean = sum(values) / n
    if n == 1:
        return mean, math.nan
    return mean, math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1))


def variant_rows(sweep_dir, index=None):
    """One dict per (experiment, variant), in the plan's order: experiment, variant, values
    {key: value}, seeds (of complete runs), survival_mean/std (shares 0..1),
    drive_mean/std, missing [(folder, why)]."""
    index = index or load_index(sweep_dir)
    groups = {}
    for run in index["runs"]:
        key = (run["experiment"], run["variant"])
        g = groups.setdefault(key, {"experiment": run["experiment"], "variant": run["variant"],
                                    "values": dict(run["values"]), "seeds": [],
                                    "survival": [], "drive": [], "missing": []})
        measures, why = _run_measures(os.path.join(sweep_dir, run["folder"]),
                                      run["config_hash"])
        if measures is None:
            g["missing"].append((run["folder"], why))
            continue
        g["seeds"].append(run["seed"])
        g["survival"].append(measures[0])
        g["drive"].append(measures[1])
    rows = []
    for g in groups.values():
        g["survival_mean"], g["survival_std"] = _mean_std(g.pop("survival"))
        g["drive_mean"], g["drive_std"] = _mean_std(g.pop("drive"))
        rows.append(g)
    return rows


def _numeric(values):
    try:
        return [float(v) for v in values]
    except ValueError:
        return None


def _figure(rows, axis, others, out_dir, formats, subdir):
    """Test survival and mean test drive against the values of `axis`; a line per
    experiment x values of the other keys. Returns the file stem (under out_dir)."""
    key, values = axis["key"], axis["values"]
    xs = _numeric(values)
    positions = xs if xs is not None else list(range(len(values)))
    lines = {}
    for r in rows:
        label = r["experiment"] + "".join(
            f", {o['alias']}={r['values'].get(o['key'], '?')}" for o in others)
        lines.setdefault(label, {})[r["values"].get(key)] = r
    fig, (ax_s, ax_d) = plt.subplots(1, 2, figsize=(9, 3.6), constrained_layout=True)
    for n, (label, by_value) in enumerate(lines.items()):
        colour = COLOURS[n % len(COLOURS)]
        pts = [(positions[i], by_value[v]) for i, v in enumerate(values) if v in by_value]
        x = [p for p, _ in pts]
        for ax, stat, scale in ((ax_s, "survival", 100.0), (ax_d, "drive", 1.0)):
            y = [r[f"{stat}_mean"] * scale for _, r in pts]
            e = [0.0 if math.isnan(r[f"{stat}_std"]) else r[f"{stat}_std"] * scale
                 for _, r in pts]
            ax.errorbar(x, y, yerr=e, marker="o", ms=4, capsize=3, color=colour, label=label)
    for ax, title in ((ax_s, "test survival (%)"), (ax_d, "mean test drive")):
        ax.set_title(title)
        ax.set_xlabel(axis["alias"] if axis["alias"] == key else f"{axis['alias']} ({key})")
        if xs is None:
            ax.set_xticks(positions)
            ax.set_xticklabels(values)
        elif min(xs) > 0 and max(xs) / min(xs) >= 100:
            ax.set_xscale("log")
        ax.grid(True, alpha=0.3)
    ax_s.set_ylim(-5, 105)
    ax_d.legend(fontsize=7, frameon=False, loc="best")
    fig.suptitle(f"variants by {axis['alias']}: mean ± std across seeds")
    stem = os.path.join(subdir, "variants_" + "".join(
        c if c.isalnum() or c in "._-" else "_" for c in axis["alias"]))
    os.makedirs(os.path.join(out_dir, subdir), exist_ok=True)
    for fmt in formats:
        fig.savefig(os.path.join(out_dir, f"{stem}.{fmt}"), format=fmt,
                    metadata={"Date": None} if fmt in ("svg", "pdf") else None)
    plt.close(fig)
    return stem


def write_figures(rows, grid, out_dir, formats=("png",), subdir=FIG_DIR):
    """One figure per grid key, under out_dir/subdir; their stems (relative to out_dir)."""
    if not rows or not grid:
        return []
    with plt.rc_context({"svg.hashsalt": "mindgraph-variants", "font.size": 9}):
        return [_figure(rows, axis, [o for o in grid if o is not axis], out_dir, formats,
                        subdir) for axis in grid]


def _pm(mean, std, scale=1.0, digits=3):
    if math.isnan(mean):
        return "–"
    text = f"{mean * scale:.{digits}g}"
    return text if math.isnan(std) else f"{text} ± {std * scale:.{digits}g}"


def table_html(rows):
    e = html.escape
    out = ["<table><tr><th>experiment</th><th>variant</th><th>seeds</th>"
           "<th>test survival (%)</th><th>mean test drive</th></tr>"]
    for r in rows:
        seeds = ", ".join(str(s) for s in r["seeds"]) or "–"
        flag = (f' <span class="flag">{len(r["missing"])} run(s) missing</span>'
                if r["missing"] else "")
        out.append(f"<tr><td>{e(r['experiment'])}</td><td>{e(r['variant'] or '–')}</td>"
                   f"<td>{e(seeds)}{flag}</td>"
                   f"<td class=n>{_pm(r['survival_mean'], r['survival_std'], 100.0)}</td>"
                   f"<td class=n>{_pm(r['drive_mean'], r['drive_std'])}</td></tr>")
    out.append("</table>")
    return "".join(out)


def write_csv(rows, grid, path):
    keys = [a["key"] for a in grid]
    tmp = path + ".tmp"
    with open(tmp, "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["experiment", "variant", *keys, "seeds", "survival_mean", "survival_std",
                    "drive_mean", "drive_std", "missing"])
        for r in rows:
            w.writerow([r["experiment"], r["variant"], *[r["values"].get(k, "") for k in keys],
                        len(r["seeds"]), *(repr(r[c]) for c in (
                            "survival_mean", "survival_std", "drive_mean", "drive_std")),
                        len(r["missing"])])
    os.replace(tmp, path)


def variants_section(sweep_dir, out_dir, formats=("png",), subdir=FIG_DIR):
    """Writes the figures and variants.csv into out_dir/subdir; returns the HTML fragment
    (its links relative to out_dir)."""
    index = load_index(sweep_dir)
    rows = variant_rows(sweep_dir, index)
    grid = index["grid"]
    stems = write_figures(rows, grid, out_dir, formats, subdir)
    os.makedirs(os.path.join(out_dir, subdir), exist_ok=True)
    csv_rel = os.path.join(subdir, "variants.csv")
    write_csv(rows, grid, os.path.join(out_dir, csv_rel))
    e = html.escape
    parts = [f'<h2 id="variants">Variants of the sweep {e(sweep_dir)}</h2>',
             '<p class="muted">Runs grouped by experiment and grid variant (sweep.json); mean '
             '± sample std across seeds. Test survival: the share of test episodes lasting '
             'protocol.test_max_steps. '
             f'<a href="{e(csv_rel)}">variants.csv</a></p>']
    if not grid:
        parts.append('<p class="muted">This sweep has no --grid: one variant per '
                     "experiment.</p>")
    fig_format = "svg" if "svg" in formats else formats[0]
    for stem in stems:
        parts.append(f'<figure><img src="{e(stem)}.{fig_format}" alt="{e(stem)}" '
                     'style="max-width:100%"></figure>')
    parts.append(table_html(rows))
    missing = [(r["experiment"], f, why) for r in rows for f, why in r["missing"]]
    if missing:
        parts.append('<div class="warn"><b>Runs not counted</b><ul>' + "".join(
            f"<li>{e(f)}: {e(why)}</li>" for _, f, why in missing) + "</ul></div>")
    return "\n".join(parts)


def add_to_page(page, paths, out_dir, formats=("png",)):
    """The report's hook: the section of every path holding a sweep.json, before </body>."""
    sweeps = [p for p in paths if os.path.isfile(os.path.join(p, INDEX))]
    sections = [variants_section(p, out_dir, formats,
                                 FIG_DIR if n == 0 else f"{FIG_DIR}-{n + 1}")
                for n, p in enumerate(sweeps)]
    if not sections:
        return page
    at = page.rfind("</body>")
    at = len(page) if at < 0 else at
    return page[:at] + "\n".join(sections) + "\n" + page[at:]
