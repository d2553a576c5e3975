"""index.html: a self-contained page (no scripts, no remote links) that reads as a
results section: the findings first, then the summary, then each experiment."""
import datetime
import html
import json
import os
import urllib.parse

from .common import exp_title, fmt, seeds_text
from .graphs import GRAPH_DIR

e = html.escape

CSS = """
body{font-family:system-ui,-apple-system,"Segoe UI",Roboto,"DejaVu Sans",sans-serif;
margin:0 auto;max-width:1400px;padding:1em 2em;color:#222;background:#fff;line-height:1.4}
h1{font-size:1.6em;margin-bottom:.2em}h2{border-bottom:2px solid #0072B2;padding-bottom:.2em;
margin-top:2em}h3{margin-top:1.6em}h4{margin:1.2em 0 .3em}
table{border-collapse:collapse;margin:.6em 0;font-size:.9em}
th,td{border:1px solid #ccc;padding:.25em .55em;text-align:left;vertical-align:top}
th{background:#eef4fa}td.n{text-align:right;font-variant-numeric:tabular-nums;white-space:nowrap}
tr.incomplete td{background:#fff4e0}
.flag{display:inline-block;background:#D55E00;color:#fff;border-radius:3px;padding:0 .4em;
font-size:.8em;font-weight:bold;margin-left:.4em}
.mark{display:inline-block;border-radius:3px;padding:0 .45em;font-weight:bold;white-space:nowrap}
.agrees{background:#d7f0e5;color:#00603f}.disagrees{background:#fbdccc;color:#8a3300}
.mixed{background:#fff0c2;color:#6b5200}.not-checked{background:#eee;color:#555}
.not-scored{background:#e8e8f4;color:#334}.caveat{color:#8a3300;font-size:.85em}
.quote{font-style:italic}.qs{display:block;color:#777;font-size:.8em}
.warn{background:#fff4e0;border-left:4px solid #E69F00;padding:.4em .8em;margin:.6em 0}
.note{background:#eef4fa;border-left:4px solid #0072B2;padding:.4em .8em;margin:.6em 0}
.muted{color:#666;font-size:.9em}
.seeds{font-size:.85em;color:#333}
figure{margin:.5em 0;display:inline-block;vertical-align:top;max-width:100%}
figure img{max-width:100%;height:auto;border:1px solid #ddd}
figcaption{font-size:.85em;color:#444}
.figs{display:grid;grid-template-columns:repeat(auto-fill,minmax(520px,1fr));gap:1em;
align-items:start}
.params{display:flex;flex-wrap:wrap;gap:1.5em;align-items:flex-start}
nav a{margin-right:.8em}
details pre{background:#f6f6f6;padding:.6em;overflow:auto;max-height:30em;font-size:.8em}
code{background:#f2f2f2;padding:0 .2em}
"""

MARK_TEXT = {"agrees": "agrees", "mixed": "mixed", "disagrees": "disagrees",
             "not scored": "not scored", "not checked": "not checked"}


def _href(path, out_root):
    return urllib.parse.quote(os.path.relpath(path, out_root).replace(os.sep, "/"))


def fig_html(out_root, rel_stem, caption, formats, img_fmt=None):
    img_fmt = img_fmt or ("png" if "png" in formats else formats[0])
    src = _href(os.path.join(out_root, f"{rel_stem}.{img_fmt}"), out_root)
    links = " ".join(f'<a href="{_href(os.path.join(out_root, f"{rel_stem}.{f}"), out_root)}">'
                     f"{f.upper()}</a>" for f in formats)
    img = (f'<img src="{src}" alt="{e(caption)}" loading="lazy">'
           if img_fmt in ("png", "svg") else "")
    return (f"<figure>{img}<figcaption>{e(caption)} "
            f'<span class="muted">[{links}]</span></figcaption></figure>')


def mark_html(mark, k=None, n=None):
    cls = mark.replace(" ", "-")
    frac = f" {k}/{n}" if n else ""
    return f'<span class="mark {cls}">{e(MARK_TEXT[mark])}{frac}</span>'


def _pm(stat, kind):
    mean, std, _ = stat
    if mean is None:
        return "–"
    return fmt(mean, kind) if std is None else f"{fmt(mean, kind)} ± {fmt(std, kind)}"


def _pm_pct(stat):
    mean, std, _ = stat
    if mean is None:
        return "–"
    return fmt(mean, "pct") + ("" if std is None else f" ± {100 * std:.1f}")


def most_visited_html(pair):
    """'C (61.2%)': the station never without its share."""
    if pair is None:
        return "–"
    names, share = pair
    if not names:
        return "none (no test step in a station)"
    return f"{e('/'.join(names))} ({fmt(share, 'pct')} of the test steps)"


def _survival(s, nr):
    k = s["survival_k"]
    if k[0] is None:
        return "–"
    n = "/".join(map(str, s["survival_n"]))
    return f"{fmt(k[0], 'count')}/{n}" if k[1] is None else f"{k[0]:.1f} ± {k[1]:.1f} / {n}"


# ----------------------------------------------------------------------------------------

def _words_html(row):
    """The paper's words (a quoted fragment) or the paraphrase, and which it is."""
    if row.get("quote"):
        return (f'<span class="quote">“{e(row["quote"])}”</span> '
                f'<span class="qs">quoted: {e(row["quote_status"])}</span>')
    return (f'<span class="claim">{e(row.get("claim") or "")}</span> '
            f'<span class="qs">{e(row["quote_status"])}</span>')


def _verdict_html(row):
    """The verdict, its fraction of seeds with the Wilson 95% interval, and the caveat of a
    protocol that is not the paper's."""
    out = mark_html(row["mark"], row.get("agree"), row.get("n"))
    iv = row.get("interval")
    if iv is not None:
        out += f'<br><span class="muted">95% [{100 * iv[0]:.0f}%, {100 * iv[1]:.0f}%]</span>'
    cav = (row.get("protocol") or {}).get("caveat")
    if cav and row["mark"] not in ("not scored", "not checked"):
        out += f'<br><span class="caveat">⚠ {e(cav)}</span>'
    return out


VERDICT_RULE_HTML = (
    "Each statement names the phase and the quantity the paper's evidence uses (training "
    "station shares for the heat-map claims, the per-test mean drive for the drive claims, "
    "the per-episode reward in 100-episode windows for the curves) and is checked on every "
    "seed. Verdict over the measured seeds: <b>agrees</b> when at least {a} of them agree, "
    "<b>disagrees</b> when at most {d} do, <b>mixed</b> in between; beside it the seeds that "
    "agree and the Wilson 95% interval of that fraction. Comparisons across experiments use "
    "the seed means with a Welch 95% interval of the difference. Claims any policy "
    "satisfies, or none can, are <b>not scored</b> (the arithmetic is given). A verdict from "
    "runs shorter than the paper's protocol carries a ⚠ caveat. The thresholds were fixed "
    "from the paper's wording (docs/figures.md; <code>cli/report/findings.yaml</code>); the "
    "model is not tuned to agree. Machine-readable: <a href=\"findings.json\">findings.json"
    "</a>, <a href=\"findings.md\">findings.md</a>.")


def _findings_overview(groups, findings_note, comparisons=(), spec=None):
    parts = ['<h2 id="findings">The paper\'s findings, checked</h2>']
    rule = (spec or {}).get("verdict", {"agrees_at_least": 0.8, "disagrees_at_most": 0.2})
    parts.append('<p class="muted">' + VERDICT_RULE_HTML.format(
        a=f"{100 * rule['agrees_at_least']:g}%", d=f"{100 * rule['disagrees_at_most']:g}%")
        + "</p>")
    if findings_note:
        parts.append(f'<div class="warn">{e(findings_note)}</div>')
        return parts
    checked = [g for g in groups if g.get("findings")]
    if not checked:
        parts.append('<p class="muted">No run of a reference experiment (EXP01..EXP12) in '
                     "the input: nothing to check.</p>")
        return parts
    total = sum(len(g["findings"]["rows"]) for g in checked)
    counts = {m: sum(1 for g in checked for r in g["findings"]["rows"] if r["mark"] == m)
              for m in MARK_TEXT}
    parts.append(f"<p>{total} statements over {len(checked)} experiments: "
                 + ", ".join(f"{counts[m]} {m}" for m in MARK_TEXT if counts[m]) + ".</p>")
    short = [g["key"] for g in checked if not g["findings"]["protocol"].get("full")]
    if short:
        parts.append('<div class="warn caveat">⚠ Not the paper\'s protocol: '
                     + e(", ".join(short)) + " ran a shortened protocol ("
                     + e(checked[[g["key"] for g in checked].index(short[0])]["findings"][
                         "protocol"]["caveat"]) + "). Their verdicts say what these short "
                     "runs show, not whether mindgraph reproduces the paper.</div>")
    parts.append("<table><tr><th>experiment</th><th>the paper (quote or paraphrase)</th>"
                 "<th>statement</th><th>phase: quantity</th>"
                 "<th>what the runs show (over the seeds)</th><th>verdict</th></tr>")
    for g in checked:
        rows = g["findings"]["rows"]
        for i, row in enumerate(rows):
            lead = ""
            if i == 0:
                lead = (f'<td rowspan="{len(rows)}"><a href="#exp-{e(g["id"])}">{e(g["key"])}'
                        f"</a><br><span class=muted>{e(seeds_text(g))}</span></td>")
            parts.append(f"<tr>{lead}<td>{_words_html(row)}</td><td>{e(row['says'])}</td>"
                         f"<td class=muted>{e(row['phase'])}: {e(row['quantity'])}</td>"
                         f"<td>{e(row['head'])}</td><td>{_verdict_html(row)}</td></tr>")
    parts.append("</table>")
    parts += _comparisons_html(comparisons)
    return parts


def _comparisons_html(comparisons):
    if not comparisons:
        return []
    counts = {m: sum(1 for r in comparisons if r["mark"] == m) for m in MARK_TEXT}
    parts = ['<h3 id="comparisons">Comparisons across experiments</h3>',
             f"<p>{len(comparisons)} comparisons: "
             + ", ".join(f"{counts[m]} {m}" for m in MARK_TEXT if counts[m]) + ".</p>",
             "<table><tr><th>comparison</th><th>the paper (quote or paraphrase)</th>"
             "<th>quantity</th><th>threshold (reason)</th><th>seed means; differences "
             "[Welch 95%]</th><th>each seed</th><th>verdict</th></tr>"]
    for r in comparisons:
        seeds = "<br>".join(f"{e(ex)}: " + ", ".join(f"{s}: {fmt(v, 'reward')}" for s, v in vals)
                            for ex, vals in r["values"].items())
        parts.append(f"<tr><td>{e(r['says'])}</td><td>{_words_html(r)}</td>"
                     f"<td class=muted>{e(r['quantity'])}</td><td>{e(r['threshold'])} "
                     f"<span class=muted>({e(r['reason'])})</span></td><td>{e(r['head'])}</td>"
                     f"<td class=seeds>{seeds}</td><td>{_verdict_html(r)}</td></tr>")
    parts.append("</table>")
    return parts


def _findings_detail(g):
    f = g.get("findings")
    if not f:
        return []
    parts = [f"<h4>The paper's finding</h4><p>{e(f['paper'])}</p>",
             "<table><tr><th>statement</th><th>phase: quantity</th><th>threshold (reason)</th>"
             "<th>over the seeds</th><th>each seed</th><th>verdict</th></tr>"]
    for row in f["rows"]:
        seeds = "<br>".join(
            f"seed {s}: {e(v.text)} "
            + ("" if v.ok is None else ("✓" if v.ok else "✗")) for s, v in row["per_seed"])
        reason = row.get("reason") or row.get("arithmetic") or ""
        if row.get("note"):
            reason += " — known cause of a disagreement: " + row["note"]
        parts.append(f"<tr><td>{e(row['says'])}<br>{_words_html(row)}</td>"
                     f"<td class=muted>{e(row['phase'])}: {e(row['quantity'])}</td>"
                     f"<td>{e(row['threshold'])} <span class=muted>({e(reason)})</span></td>"
                     f"<td>{e(row['head'])}</td><td class=seeds>{seeds}</td>"
                     f"<td>{_verdict_html(row)}</td></tr>")
    parts.append("</table>")
    disagree = [row for row in f["rows"] if row["mark"] in ("disagrees", "mixed")]
    if disagree:
        parts.append('<div class="warn"><b>Where the runs disagree with the paper:</b><ul>'
                     + "".join(f"<li>{e(row['says'])}: {row['agree']} of {row['n']} seeds "
                               f"agree ({e(row['head'])})</li>" for row in disagree)
                     + "</ul></div>")
    return parts


def _identical_html(identical, notes, groups):
    if not identical:
        return []
    by_key = {g["key"]: g for g in groups}
    parts = ['<h3 id="identical">Identical results across experiments</h3>']
    for it in identical:
        a, b = by_key[it["a"]], by_key[it["b"]]
        seeds = ", ".join(map(str, it["seeds"]))
        if it["trace_same"]:
            trace = "test_trace.csv is identical too, apart from its reward column"
        elif it["behaviour_same"]:
            trace = ("in test_trace.csv the agent is in the same station with the same energy "
                     "at every step; only some moves inside a station differ")
        else:
            trace = "test_trace.csv differs (other positions or energies)"
        nearest = []
        for g in (a, b):
            v = g["stats"]["in_nearest"]
            if v[0] is not None:
                nearest.append(f"{g['key']} spends {fmt(v[0], 'pct')} of its test steps inside "
                               "the station nearest the start")
        why = next((n["why"] for n in notes if sorted(n["experiments"]) ==
                    sorted([a["experiment"], b["experiment"]])), None)
        parts.append(
            f'<div class="note"><b>{e(it["a"])} and {e(it["b"])}</b>: test.csv is '
            f"byte-for-byte the same for seed(s) {e(seeds)} "
            f"({len(it['seeds'])} of the {len(it['common'])} seeds both have); {e(trace)}. "
            + (e("; ".join(nearest)) + ". " if nearest else "")
            + (e(why) if why else "The report has no explanation on file for this pair: "
               "check that the two experiments really differ.")
            + "</div>")
    return parts


def _summary_table(groups):
    head = ["experiment", "model", "metabolism", "world", "seeds",
            "most visited station (test)", "mean test drive D1",
            "test steps in homeostasis", "test survival", "findings agree",
            "training time (s)", "steps per second"]
    parts = ["<table><tr>" + "".join(f"<th>{e(h)}</th>" for h in head) + "</tr>"]
    for g in groups:
        s, nr = g["stats"], len(g["runs"])
        flag = (f'<span class="flag">incomplete: seed {", ".join(map(str, g["incomplete"]))}'
                "</span>" if g["incomplete"] else "")
        f = g.get("findings")
        agree = "–" if not f else (f"{sum(1 for r in f['rows'] if r['mark'] == 'agrees')} of "
                                   f"{sum(1 for r in f['rows'] if r['mark'] != 'not scored')}")
        cls = ' class="incomplete"' if g["incomplete"] else ""
        parts.append(
            f"<tr{cls}><td><a href=\"#exp-{e(g['id'])}\">{e(g['key'])}</a>{flag}</td>"
            f"<td>{e(g['model'])}</td><td>{e(g['metabolism_name'])}</td>"
            f"<td>{e(g['world_name'])}</td><td>{e(', '.join(map(str, g['seeds'])))}</td>"
            f'<td class="most">{most_visited_html(s["most_visited_test"])}</td>'
            f'<td class="n">{_pm(s["mean_test_drive"], "drive")}</td>'
            f'<td class="n">{_pm_pct(s["band_share"])}</td>'
            f'<td class="n">{_survival(s, nr)}</td><td class="n">{agree}</td>'
            f'<td class="n">{_pm(s["train_wall_time_s"], "time")}</td>'
            f'<td class="n">{_pm(s["steps_per_second"], "rate")}</td></tr>')
    parts.append("</table>")
    return parts


def _kv_table(pairs):
    return "<table>" + "".join(f"<tr><th>{e(k)}</th><td>{v}</td></tr>" for k, v in pairs) + \
        "</table>"


def _params_html(meta):
    proto = (f"{meta['episodes']} episodes × ≤ {meta['max_steps']} steps; test "
             f"{meta['test_episodes']} episodes × ≤ {meta['test_max_steps']} steps")
    world = (f"{meta['width']} × {meta['height']}, metabolism {meta['metabolism']:g} "
             f"({e(meta['metabolism_name'])}), world {e(meta['world_name'])}, "
             f"homeostasis {meta['homeostasis']:g}, energy max {meta['energy_max']:g}")
    pairs = [("experiment", e(meta["experiment"])), ("model", e(meta["model"])),
             ("command", e(meta["command"])), ("protocol", proto), ("world", world),
             ("architecture file", e(meta["architecture_file"] or "–")),
             ("mindgraph version", e(meta["mindgraph_version"] or "–"))]

    def val(v):
        return "–" if v is None else format(v, "g")

    st_rows = "".join(
        f"<tr><td>{e(s['name'])}</td><td class=n>{s['x0']}</td><td class=n>{s['y0']}</td>"
        f"<td class=n>{s['width']}</td><td class=n>{s['height']}</td>"
        f"<td class=n>{val(s['recharge'])}</td><td class=n>{val(s['pleasure'])}</td></tr>"
        for s in meta["stations"])
    stations = ("<table><tr><th>station</th><th>x0</th><th>y0</th><th>width</th><th>height</th>"
                f"<th>recharge</th><th>pleasure</th></tr>{st_rows}</table>")
    return f'<div class="params">{_kv_table(pairs)}{stations}</div>'


def _runs_table(g):
    head = ["seed", "completed", "most visited station (test)", "mean test drive D1",
            "test steps in homeostasis", "test survival", "training time (s)",
            "steps per second", "folder"]
    parts = ["<table><tr>" + "".join(f"<th>{e(h)}</th>" for h in head) + "</tr>"]
    for r in g["runs"]:
        m, meta = r["measures"], r["meta"]
        cls = "" if meta["completed"] else ' class="incomplete"'
        surv = "–" if m["survival_k"] is None else f"{m['survival_k']}/{m['survival_n']}"
        ev = meta["command"] == "evaluate"
        most = m["most_visited_test"] if m["test_share"] is not None else None
        parts.append(
            f'<tr{cls} id="run-{e(r["out_id"])}"><td class="n">{meta["seed"]}</td>'
            f"<td>{'yes' if meta['completed'] else 'no'}</td>"
            f'<td class="most">{most_visited_html(most)}</td>'
            f'<td class="n">{fmt(m["mean_test_drive"], "drive")}</td>'
            f'<td class="n">{fmt(m["band_share"], "pct")}</td><td class="n">{surv}</td>'
            f'<td class="n">{"–" if ev else fmt(meta["train_wall_time_s"], "time")}</td>'
            f'<td class="n">{"–" if ev else fmt(meta["steps_per_second"], "rate")}</td>'
            f"<td><code>{e(os.path.abspath(r['dir']))}</code></td></tr>")
    parts.append("</table>")
    return parts


GROUP_CAPTIONS = {
    "training": "Training: reward per episode, reward per step, steps per episode",
    "heatmap": "Visits per cell, training and test (labels: share inside each station)",
    "test_drive": "Average drive of each test episode",
    "test_drive_trace": "Drive over one test episode, each seed",
    "station_share": "Share of steps spent inside each station, training and test",
    "train_record": "Recorded values per training episode (train_record.csv)",
    "test_record": "Recorded values over test episodes (test_record.csv)",
}
SUMMARY_CAPTIONS = {
    "summary_training": "Training: reward per episode, reward per step and steps per "
                        "episode (paper: training figures; y ranges shared)",
    "summary_heatmaps": "Visits per cell over all training steps (paper: heat maps; one "
                        "linear colour scale)",
    "summary_heatmaps_log": "The same heat maps on one log colour scale (the cells outside "
                            "the stations)",
    "summary_test_drive": "Average drive of each test episode (paper: test drive figures; "
                          "y range shared)",
    "summary_station_share": "Share of steps inside each station, training and test",
}


def _figs(out_root, folder, produced, formats, captions):
    parts = ['<div class="figs">']
    for stem, reason in produced.items():
        if reason:
            parts.append(f'<p class="muted">{e(captions[stem])}: not produced ({e(reason)}).</p>')
        else:
            parts.append(fig_html(out_root, f"{folder}/{stem}" if folder else stem,
                                  captions[stem], formats))
    parts.append("</div>")
    return parts


def _graph_for(g, graph_plan):
    for p in graph_plan:
        if g["key"] in p["groups"]:
            return p
    return None


def build_html(ctx):
    """ctx: groups, out_root, args, formats, produced ({group id: {stem: reason}}),
    summary_produced, per_run_produced, warnings, identical, identical_notes,
    findings_note, graph_plan, graph_errors, elapsed; episodic (the episodic experiments'
    groups, episodic.py) and episodic_produced ({group id: {stem: reason}})."""
    groups, args = ctx["groups"], ctx["args"]
    parts = ["<!DOCTYPE html>", '<html lang="en"><head><meta charset="utf-8">',
             '<meta name="viewport" content="width=device-width,initial-scale=1">',
             "<title>mindgraph report</title>", f"<style>{CSS}</style></head><body>"]
    ep_groups = ctx.get("episodic") or []
    all_groups = groups + ep_groups
    nruns = sum(len(g["runs"]) for g in all_groups)
    parts.append("<h1>mindgraph report</h1>")
    parts.append(f'<p class="muted">{nruns} run(s) of {len(all_groups)} experiment(s); '
                 f"generated {e(datetime.datetime.now().strftime('%Y-%m-%d %H:%M'))} by "
                 f"mindgraph_report.py (training windows of {args.window} episodes; drive trace "
                 f"of test {args.trace_test}).</p>")
    nav = ('<a href="#findings">findings</a><a href="#summary">summary</a>'
           '<a href="#figures">summary figures</a><a href="#experiments">experiments</a>'
           if groups else "")
    nav += '<a href="#episodic">any world (episodic)</a>' if ep_groups else ""
    nav += '<a href="#graphs">architecture graphs</a>'
    if groups:
        nav += ('<a href="summary.csv">summary.csv</a><a href="summary_runs.csv">'
                'summary_runs.csv</a><a href="findings.csv">findings.csv</a>'
                '<a href="findings.json">findings.json</a>')
    parts.append(f"<nav>{nav}</nav>")
    nincomplete = sum(len(g["incomplete"]) for g in all_groups)
    if nincomplete:
        parts.append(f'<div class="warn"><b>{nincomplete} run(s) are incomplete</b> '
                     '(run.json "completed": false): their numbers cover what was written '
                     "so far.</div>")
    if ctx["warnings"]:
        parts.append('<div class="warn"><b>Warnings</b><ul>' +
                     "".join(f"<li>{e(w)}</li>" for w in ctx["warnings"]) + "</ul></div>")

    if groups:
        parts += _grid_sections(ctx)
    if ep_groups:
        parts += _episodic_section(ctx)
    parts += _graphs_section(ctx)
    return "\n".join(parts) + "\n"


def _grid_sections(ctx):
    """The grid experiments (protocol grid_episodic): findings, summary, each experiment."""
    groups, out_root, formats = ctx["groups"], ctx["out_root"], ctx["formats"]
    parts = _findings_overview(groups, ctx["findings_note"], ctx.get("comparisons", ()),
                               ctx.get("spec"))

    parts.append('<h2 id="summary">Summary</h2>')
    parts.append('<p class="muted">One row per experiment. With several seeds: mean ± std '
                 "across seeds (sample std). Most visited station: the largest mean share of "
                 "the test steps spent inside a station (ties joined by \"/\"), always with "
                 "that share. Test steps in homeostasis: share of the test steps with "
                 "0 ≤ D1 &lt; 1. Test survival: test episodes lasting protocol.test_max_steps."
                 "</p>")
    parts += _summary_table(groups)
    parts += _identical_html(ctx["identical"], ctx["identical_notes"], groups)

    parts.append('<h2 id="figures">Summary figures</h2>')
    parts.append('<p class="muted">Columns: metabolism (slow, regular, fast); rows: model and '
                 "world. Several seeds: the mean of the seeds, with bands or error bars of "
                 "±1 std across seeds and each seed thin; one seed: bands of ±1 std within "
                 "each window. Panels of one figure share their y range (heat maps: one colour "
                 "scale).</p>")
    parts += _figs(out_root, "", ctx["summary_produced"], formats, SUMMARY_CAPTIONS)

    parts.append('<h2 id="experiments">Experiments</h2>')
    for g in groups:
        flag = ('<span class="flag">incomplete</span>' if g["incomplete"] else "")
        parts.append(f'<h3 id="exp-{e(g["id"])}">{e(exp_title(g))}, {e(seeds_text(g))}{flag}'
                     "</h3>")
        parts += _findings_detail(g)
        for r in g["runs"]:
            if r["warnings"] or r["missing"]:
                items = [e(f"seed {r['meta']['seed']}: {w}") for w in r["warnings"]]
                if r["missing"]:
                    items.append(e(f"seed {r['meta']['seed']}: not written: "
                                   + ", ".join(r["missing"])))
                parts.append('<div class="warn"><ul>' + "".join(f"<li>{i}</li>" for i in items)
                             + "</ul></div>")
        parts.append("<h4>Runs</h4>")
        parts += _runs_table(g)
        parts.append(_params_html(g["runs"][0]["meta"]))
        arch = g["runs"][0]["meta"]["raw"].get("architecture")
        if arch is not None:
            parts.append("<details><summary>resolved architecture (run.json)</summary>"
                         f"<pre>{e(json.dumps(arch, indent=2))}</pre></details>")
        p = _graph_for(g, ctx["graph_plan"])
        if p is not None:
            parts.append(f'<p class="muted">Architecture graph: <a href="#graph-{p["stem"]}">'
                         f"{e(p['label'])}</a>.</p>")
        parts += _figs(out_root, g["id"], ctx["produced"][g["id"]], formats, GROUP_CAPTIONS)
        for r in g["runs"]:
            produced = ctx["per_run_produced"].get(r["out_id"])
            if produced:
                parts.append(f"<h4>Seed {r['meta']['seed']} alone</h4>")
                parts += _figs(out_root, r["out_id"], produced, formats, GROUP_CAPTIONS)
    return parts


def _world_text(meta):
    """'corridor (length 8, ...)': the world's type and its own keys (world.config)."""
    cfg = {k: v for k, v in meta["world_config"].items() if k != "type"}
    keys = ", ".join(f"{k} {json.dumps(v)}" for k, v in cfg.items())
    return f"{meta['world_type']}" + (f" ({keys})" if keys else "")


def _need_text(n):
    bits = [f"{k} {n[k]:g}" for k in ("min", "max", "homeostasis") if n[k] is not None]
    return n["name"] + (f" ({', '.join(bits)})" if bits else "")


def _episodic_section(ctx):
    """The episodic experiments (any world, episodic.py): the generic figures only."""
    from .episodic import CAPTIONS, FIG_DIR, run_summary
    out_root, formats = ctx["out_root"], ctx["formats"]
    parts = ['<h2 id="episodic">Any world (protocol episodic)</h2>',
             '<p class="muted">Runs of the protocol <code>episodic</code>, which drives any '
             "world: the figures are the generic ones (training reward and steps, each "
             "need's level, the share of steps in each place, the test phase per start, "
             "the recorded memories). The grid's figures, summaries and the paper's "
             "findings are not drawn for them. Several seeds: the mean of the seeds with "
             "±1 std across seeds, each seed thin; one seed: ±1 std within each window."
             "</p>"]
    for g in ctx["episodic"]:
        m0 = g["runs"][0]["meta"]
        flag = ('<span class="flag">incomplete</span>' if g["incomplete"] else "")
        parts.append(f'<h3 id="episodic-{e(g["id"])}">{e(g["key"])}: {e(m0["world_type"])} '
                     f"world, {e(seeds_text(g))}{flag}</h3>")
        parts.append(
            f"<p>Figures from protocol <b>episodic</b> runs in the world "
            f"<b>{e(_world_text(m0))}</b>: {m0['actions']} actions, needs "
            f"{e('; '.join(_need_text(n) for n in g['needs']) or 'none')}, places "
            f"{e(', '.join(g['places']) or 'none')}"
            + (f", {m0['test_starts']} test starts" if m0["test_starts"] else "")
            + f". Protocol: {m0['episodes']} episodes × ≤ {m0['max_steps']} steps; test "
            f"{m0['test_episodes']} episodes × ≤ {m0['test_max_steps']} steps. Model "
            f"{e(m0['model'])}, architecture file {e(m0['architecture_file'] or '–')}.</p>")
        head = ["seed", "completed", "test survival", "mean test drive", "training time (s)",
                "steps per second", "folder"]
        rows = ["<table><tr>" + "".join(f"<th>{e(h)}</th>" for h in head) + "</tr>"]
        for r in g["runs"]:
            m, s = r["meta"], run_summary(r)
            cls = "" if m["completed"] else ' class="incomplete"'
            surv = "–" if s["tests"] is None else f"{s['survived']}/{s['tests']}"
            rows.append(
                f'<tr{cls}><td class="n">{m["seed"]}</td>'
                f"<td>{'yes' if m['completed'] else 'no'}</td><td class=\"n\">{surv}</td>"
                f'<td class="n">{fmt(s["drive"], "drive")}</td>'
                f'<td class="n">{fmt(m["train_wall_time_s"] or m["wall_time_s"], "time")}</td>'
                f'<td class="n">{fmt(m["steps_per_second"], "rate")}</td>'
                f"<td><code>{e(os.path.abspath(r['dir']))}</code>"
                + (f"<br>not written: {e(', '.join(r['missing']))}" if r["missing"] else "")
                + "</td></tr>")
        rows.append("</table>")
        parts += rows
        arch = m0["raw"].get("architecture")
        if arch is not None:
            parts.append("<details><summary>resolved architecture (run.json)</summary>"
                         f"<pre>{e(json.dumps(arch, indent=2))}</pre></details>")
        p = _graph_for(g, ctx["graph_plan"])
        if p is not None:
            parts.append(f'<p class="muted">Architecture graph: <a href="#graph-{p["stem"]}">'
                         f"{e(p['label'])}</a>.</p>")
        parts += _figs(out_root, f"{FIG_DIR}/{g['id']}", ctx["episodic_produced"][g["id"]],
                       formats, CAPTIONS)
    return parts


def _graphs_section(ctx):
    out_root = ctx["out_root"]
    parts = ['<h2 id="graphs">Architecture graphs</h2>']
    parts.append('<p class="muted">Drawn by <code>mindgraph graph</code> from the resolved '
                 "architecture in run.json: codelets clustered by group and numbered in run "
                 "order, edges labelled with the codelet's port, previous-cycle reads dashed, "
                 "outputs no codelet reads flagged. Experiments with the same memories, "
                 "codelets and bindings share one graph.</p>")
    if ctx["graph_errors"]:
        parts.append('<div class="warn">' + "<br>".join(e(x) for x in ctx["graph_errors"])
                     + "</div>")
    for p in ctx["graph_plan"]:
        if p.get("drawn"):
            parts.append(f'<div id="graph-{p["stem"]}">' + fig_html(
                out_root, f"{GRAPH_DIR}/{p['stem']}", f"Architecture of {p['label']}",
                ["png", "svg", "dot"], img_fmt="png") + "</div>")
    maps = ", viridis heat maps" if ctx["groups"] else ""
    parts.append(f'<p class="muted">Report written in {ctx["elapsed"]:.1f} s. Figures: '
                 f"Okabe-Ito colours{maps}, 150 dpi.</p>")
    parts.append("</body></html>")
    return parts
