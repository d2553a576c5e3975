#!/usr/bin/env python3
"""The arena study's tables (docs/arena.md), made from the run folders of
`./reproduce.sh --arena` (a `mindgraph sweep` of architectures/arena/m*.yaml over five seeds):

    python3 scripts/arena_tables.py results/arena > results/arena/results.md

Per run folder (NAME/seedSEED): train.csv (survival by episode: steps, died), test.csv,
test_trace.csv (each test step's need levels and the place, the patch the robot is on) and
run.json (the world: needs with their homeostasis, patches with their kind). Reads nothing
else and writes Markdown on stdout; every figure of docs/arena.md's tables comes from here.
"""
import csv
import json
import statistics
import sys
from pathlib import Path

ORDER = [
    ("one need", "ARENA_M1_ONE_NEED", "ARENA_M2_ONE_NEED"),
    ("I", "ARENA_M1_SCENARIO_I", "ARENA_M2_SCENARIO_I"),
    ("II", "ARENA_M1_SCENARIO_II", "ARENA_M2_SCENARIO_II"),
    ("III", "ARENA_M1_SCENARIO_III", "ARENA_M2_SCENARIO_III"),
]


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def run_figures(folder):
    """The figures of one run folder."""
    info = json.loads((folder / "run.json").read_text())
    needs = info["world"]["needs"]
    places = info["world"]["places"]
    kind_of = {r["name"]: r["kind"] for r in info["world"]["config"]["resources"]}
    kinds = sorted(set(kind_of.values()))
    train = rows(folder / "train.csv")
    tenth = max(1, len(train) // 10)
    steps = [float(r["steps"]) for r in train]
    test = rows(folder / "test.csv")
    trace = rows(folder / "test_trace.csv")
    in_homeostasis = {n["name"]: 0 for n in needs}
    visits = {k: 0 for k in kinds}
    last_place, last_test = -1, None
    for r in trace:
        if r["test"] != last_test:
            last_place, last_test = -1, r["test"]
        for n in needs:
            if float(r[n["name"]]) >= n["homeostasis"]:
                in_homeostasis[n["name"]] += 1
        place = int(r["place"])
        if place >= 0 and place != last_place:
            visits[kind_of[places[place]]] += 1
        last_place = place
    n_steps = max(1, len(trace))
    return {
        "first": statistics.mean(steps[:tenth]),
        "last": statistics.mean(steps[-tenth:]),
        "survived": sum(1 for r in test if float(r["died"]) == 0) / len(test),
        "test_steps": statistics.mean(float(r["steps"]) for r in test),
        "homeostasis": {k: v / n_steps for k, v in in_homeostasis.items()},
        "visits": {k: v / len(test) for k, v in visits.items()},
        "episodes": len(train),
        "max_steps": info["config"]["run"]["max_steps"] if "run" in info.get("config", {}) else None,
    }


def spread(values, fmt="{:.2f}"):
    m = statistics.mean(values)
    lo, hi = min(values), max(values)
    return (fmt + " [" + fmt + ", " + fmt + "]").format(m, lo, hi)


def main(root):
    root = Path(root)
    out = []
    figures = {}
    for _, m1, m2 in ORDER:
        for name in (m1, m2):
            seeds = sorted((root / name).glob("seed*"), key=lambda p: int(p.name[4:]))
            figures[name] = {int(s.name[4:]): run_figures(s) for s in seeds
                             if (s / "test_trace.csv").exists()}
    out.append("| scenario | model | seeds | test survival | test steps | training steps, first tenth -> last tenth | learning visible (seeds: last tenth >= 1.1 x first) |")
    out.append("|---|---|---|---|---|---|---|")
    for label, m1, m2 in ORDER:
        for name, model in ((m1, "M1"), (m2, "M2")):
            f = figures[name]
            if not f:
                continue
            v = list(f.values())
            learned = sum(1 for x in v if x["last"] >= 1.1 * x["first"])
            out.append(
                f"| {label} | {model} | {len(v)} | {spread([x['survived'] for x in v])} | "
                f"{spread([x['test_steps'] for x in v], '{:.0f}')} | "
                f"{statistics.mean(x['first'] for x in v):.0f} -> {statistics.mean(x['last'] for x in v):.0f} | "
                f"{learned} of {len(v)} |")
    out.append("")
    out.append("Time in homeostasis (share of test steps with the level at or above its homeostasis) "
               "and resource visits (entries onto a patch, per test episode), mean [min, max] over seeds:")
    out.append("")
    out.append("| scenario | model | homeostasis per need | visits per kind |")
    out.append("|---|---|---|---|")
    for label, m1, m2 in ORDER:
        for name, model in ((m1, "M1"), (m2, "M2")):
            v = list(figures[name].values())
            if not v:
                continue
            needs = v[0]["homeostasis"].keys()
            kinds = v[0]["visits"].keys()
            h = "; ".join(f"{n} {spread([x['homeostasis'][n] for x in v])}" for n in needs)
            k = "; ".join(f"{n} {spread([x['visits'][n] for x in v], '{:.1f}')}" for n in kinds)
            out.append(f"| {label} | {model} | {h} | {k} |")
    out.append("")
    out.append("Does M2's pleasure help? Paired by seed (the same seed's M1 and M2 runs): M2 minus M1.")
    out.append("")
    out.append("| scenario | test survival, M2 - M1 | M2 better / worse / equal (seeds) | mean homeostasis time, M2 - M1 | M2 better (seeds) |")
    out.append("|---|---|---|---|---|")
    for label, m1, m2 in ORDER:
        a, b = figures[m1], figures[m2]
        seeds = sorted(set(a) & set(b))
        if not seeds:
            continue
        ds = [b[s]["survived"] - a[s]["survived"] for s in seeds]
        hs = [statistics.mean(b[s]["homeostasis"].values()) - statistics.mean(a[s]["homeostasis"].values())
              for s in seeds]
        better = sum(1 for d in ds if d > 0)
        worse = sum(1 for d in ds if d < 0)
        out.append(
            f"| {label} | {spread(ds, '{:+.2f}')} | {better} / {worse} / {len(ds) - better - worse} of {len(ds)} | "
            f"{spread(hs, '{:+.3f}')} | {sum(1 for h in hs if h > 0)} of {len(hs)} |")
    print("\n".join(out))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: arena_tables.py RESULTS_FOLDER (the sweep's --out, e.g. results/arena)")
    main(sys.argv[1])
