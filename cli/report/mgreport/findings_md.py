"""findings.json as a Markdown page (docs/reproduction.md is this page for the runs of
./reproduce.sh): the verdict rule, the counts, every statement's per-seed values in one
table, where the model disagrees with the paper, one table per experiment, the
comparisons, and the claims not scored.

    /usr/bin/python3 cli/report/findings_markdown.py results/paper/report/findings.json \\
        --out docs/reproduction.md

The report writes the same page beside findings.json (findings.md).
"""
from .findings import FORMAT

ORDER = ("agrees", "mixed", "disagrees", "not checked", "not scored")


def _esc(text):
    return str(text if text is not None else "–").replace("|", "\\|").replace("\n", " ")


def _num(x, digits=3):
    if x is None:
        return "–"
    return f"{x:.{digits}g}" if abs(x) < 1e4 else f"{x:,.0f}"


def _pct(x):
    return "–" if x is None else f"{100 * x:.0f}%"


def _words(s):
    if s.get("quote"):
        return f"“{_esc(s['quote'])}” — quoted: {_esc(s['quote_status'])}"
    return f"{_esc(s['claim'])} — {_esc(s['quote_status'])}"


def _protocol(p):
    if p.get("full"):
        return "full"
    return p.get("caveat") or "shortened"


def _verdict(s):
    v = s["verdict"]
    p = s.get("protocol") or {}
    if v not in ("not scored", "not checked") and p.get("full") is False:
        v += " ⚠ shortened protocol"
    return f"**{v}**"


def markdown(doc, source="findings.json"):
    if doc.get("format") != FORMAT:
        raise ValueError(f"{source}: not a findings file (format is not '{FORMAT}')")
    st, cmp_ = doc["statements"], doc["comparisons"]
    rule = doc.get("verdict_rule") or {}
    full = doc.get("full_protocol") or {}
    lines = ["# Reproduction: the paper's findings against mindgraph's runs", "",
             "<!-- Generated from findings.json (written by `mindgraph report`, which "
             "./reproduce.sh runs) by `/usr/bin/python3 cli/report/findings_markdown.py "
             "results/paper/report/findings.json --out docs/reproduction.md`. "
             "Do not edit by hand: run the command again. -->", ""]
    protos = sorted({_protocol(s["protocol"]) for s in st + cmp_
                     if (s.get("protocol") or {}).get("full") is not None})
    seeds = sorted({p["seed"] for s in st for p in s["per_seed"]})
    lines += [f"Runs: seeds {', '.join(map(str, seeds)) or '–'}; protocol: "
              + "; ".join(protos) + f" (the paper's: {full.get('episodes', '–'):,} episodes of "
              f"at most {full.get('max_steps', '–'):,} steps, then {full.get('test_episodes')} "
              f"tests of at most {full.get('test_max_steps', '–'):,} steps).", ""]
    lines += ["How to read it (docs/figures.md, \"The paper's findings, checked\"): each "
              "statement names the phase and the quantity the paper's evidence uses "
              "(training station shares for the heat-map claims, the per-test mean drive for "
              "the drive claims, the per-episode reward smoothed over 100-episode windows for "
              "the curves), with its threshold and the reason for it. Per statement the value "
              "on each seed, the number of seeds that agree with a Wilson 95% interval, and "
              f"the verdict: **agrees** when at least {_pct(rule.get('agrees_at_least'))} of "
              f"the measured seeds agree, **disagrees** when at most "
              f"{_pct(rule.get('disagrees_at_most'))} do, **mixed** in between. Comparisons "
              "across experiments use the seed means and a Welch 95% interval of the "
              "difference: agrees when every interval lies on the paper's side, disagrees when "
              "one lies on the other side, mixed otherwise. Quotes are fragments of the paper's "
              "words where they were at hand; every other claim is a paraphrase and says so.",
              ""]
    counts = {v: sum(1 for s in st if s["verdict"] == v) for v in ORDER}
    ccounts = {v: sum(1 for s in cmp_ if s["verdict"] == v) for v in ORDER}
    lines += ["## Verdicts", "",
              f"- {len(st)} statements on single experiments: "
              + ", ".join(f"{counts[v]} {v}" for v in ORDER if counts[v]),
              f"- {len(cmp_)} comparisons across experiments: "
              + ", ".join(f"{ccounts[v]} {v}" for v in ORDER if ccounts[v])]
    for phase in ("training", "test"):
        ph = [s for s in st if s["phase"] == phase and s["verdict"] != "not scored"]
        pc = {v: sum(1 for s in ph if s["verdict"] == v) for v in ORDER}
        lines.append(f"- statements measured on the {phase} phase: {len(ph)}: "
                     + ", ".join(f"{pc[v]} {v}" for v in ORDER if pc[v]))
    lines.append("")
    seed_cols = seeds
    lines += ["## All statements over the seeds", "",
              "The value each seed measured (✓ agrees, ✗ not), the seeds agreeing with the "
              "Wilson 95% interval, the verdict; the details (words, thresholds, reasons) "
              "follow per experiment.", "",
              "| statement | phase | " + " | ".join(f"seed {x}" for x in seed_cols)
              + " | agreeing [95%] | verdict |",
              "|---|---|" + "---|" * len(seed_cols) + "---|---|"]
    for s in st:
        if s["verdict"] == "not scored":
            continue
        by = {p["seed"]: p for p in s["per_seed"]}
        cells = []
        for x in seed_cols:
            p = by.get(x)
            cells.append("" if p is None else _num(p["value"]) + (
                "" if p["agrees"] is None else (" ✓" if p["agrees"] else " ✗")))
        iv = s["interval"]
        frac = f"{s['agree']}/{s['n']} [{_pct(iv[0])}, {_pct(iv[1])}]" if iv else "–"
        lines.append(f"| {_esc(s['group'])} {_esc(s['id'].split('/', 1)[1])}: "
                     f"{_esc(s['says'])} | {s['phase']} | " + " | ".join(cells)
                     + f" | {frac} | {_verdict(s)} |")
    lines.append("")
    bad = [s for s in st if s["verdict"] in ("disagrees", "mixed")]
    badc = [s for s in cmp_ if s["verdict"] in ("disagrees", "mixed")]
    lines += ["## Where the model disagrees with the paper", ""]
    if not bad and not badc:
        lines.append("Nowhere: every scored statement agrees.")
    for s in bad:
        vals = ", ".join(_num(p["value"]) for p in s["per_seed"])
        lines.append(f"- **{_esc(s['id'])}** ({s['verdict']}, {s['agree']}/{s['n']} seeds): "
                     f"{_esc(s['says'])}. Measured per seed: {vals} (threshold: "
                     f"{_esc(s['threshold'])})." + (f" Known cause: {_esc(s['note'])}"
                                                    if s.get("note") else ""))
    for s in badc:
        lines.append(f"- **{_esc(s['id'])}** ({s['verdict']}): {_esc(s['says'])}. "
                     f"{_esc(s['measured'])}." + (f" Known cause: {_esc(s['note'])}"
                                                 if s.get("note") else ""))
    lines.append("")
    exps = []
    for s in st:
        if s["group"] not in exps:
            exps.append(s["group"])
    lines += ["## Per experiment", ""]
    for g in exps:
        lines += [f"### {g}", "",
                  "| statement | the paper | phase, quantity | threshold (reason) | "
                  "per seed | seeds agreeing [95% interval] | verdict |",
                  "|---|---|---|---|---|---|---|"]
        for s in st:
            if s["group"] != g or s["verdict"] == "not scored":
                continue
            per = "<br>".join(f"{p['seed']}: {_esc(p['measured'])} "
                              + ("" if p["agrees"] is None else ("✓" if p["agrees"] else "✗"))
                              for p in s["per_seed"])
            iv = s["interval"]
            frac = (f"{s['agree']}/{s['n']} [{_pct(iv[0])}, {_pct(iv[1])}]" if iv else "–")
            lines.append(f"| {_esc(s['id'])}: {_esc(s['says'])} | {_words(s)} | "
                         f"{_esc(s['phase'])}: {_esc(s['quantity'])} | {_esc(s['threshold'])} "
                         f"({_esc(s['reason'])}) | {per} | {frac} | {_verdict(s)} |")
        lines.append("")
    lines += ["## Comparisons across experiments", "",
              "| comparison | the paper | quantity | threshold (reason) | seed means and "
              "differences [Welch 95%] | verdict |", "|---|---|---|---|---|---|"]
    for s in cmp_:
        lines.append(f"| {_esc(s['id'])}: {_esc(s['says'])} | {_words(s)} | "
                     f"{_esc(s['quantity'])} | {_esc(s['threshold'])} ({_esc(s['reason'])}) | "
                     f"{_esc(s['measured'])} | {_verdict(s)} |")
    lines += ["", "## Claims not scored", "",
              "Claims that any policy satisfies, or none can, in this model: listed with the "
              "arithmetic, never given a verdict.", ""]
    for s in st:
        if s["verdict"] == "not scored":
            lines.append(f"- **{_esc(s['id'])}** — {_words(s)}: {_esc(s['arithmetic'])}")
    lines.append("")
    return "\n".join(lines)
