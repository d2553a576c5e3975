"""Results section `cst_behaviour` (docs/cst.md, "Behaviour network"): M1 (architectures/
m1.yaml, learning) beside cst/behaviour_network_grid.yaml (a Maes behaviour network with
hand-declared competences, no learning), at Maes' parameters and with the threshold theta
lowered to 20; 3,000 episodes of at most 5,000 steps (the network does not learn in them),
50 tests of at most 8,000 steps, the authors' five seeds."""
import os
import re

from .common import ReportError
from .results_grid import GridRun, count, grid_measure, num, spread, values

NAME = "cst_behaviour"
PAGE = "cst.md"
SEEDS = (42, 11, 37, 59, 17)
BN = "architectures/cst/behaviour_network_grid.yaml"
RUNS = [
    ("m1", "architectures/m1.yaml", ["--episodes", "3000"]),
    ("behaviour_network", BN, ["--episodes", "3000"]),
    ("behaviour_network_theta20", BN,
     ["--episodes", "3000", "--set", "codelets.network.params.theta=20"]),
]
LAST = 500
LABELS = {"m1": "`m1.yaml` (M1, learning)",
          "behaviour_network": "`behaviour_network_grid.yaml` (Maes' parameters)",
          "behaviour_network_theta20": "`behaviour_network_grid.yaml`, theta 20"}
# The competences of behaviour_network_grid.yaml, in its order (`chosen` is the index).
COMPETENCES = ["approach_up", "approach_down", "approach_left", "approach_right", "recharge",
               "leave", "wander_up", "wander_down", "wander_left", "wander_right"]
GROUPS = [("none selected", lambda k: k < 0),
          ("approach", lambda k: k >= 0 and COMPETENCES[k].startswith("approach")),
          ("recharge", lambda k: k >= 0 and COMPETENCES[k] == "recharge"),
          ("leave", lambda k: k >= 0 and COMPETENCES[k] == "leave"),
          ("wander", lambda k: k >= 0 and COMPETENCES[k].startswith("wander"))]


def declared_competences(path):
    """The competence names of the architecture file, in order (the `chosen` indices)."""
    with open(path, encoding="utf-8") as f:
        text = f.read()
    block = text.split("competences:", 1)[1].split("goals:", 1)[0]
    return re.findall(r'^\s*- "(\w+):', block, re.M)


def measure(folder):
    from .results import SOURCE
    declared = declared_competences(os.path.join(SOURCE, BN))
    if declared != COMPETENCES:
        raise ReportError(f"{BN} declares the competences {declared}, this section labels "
                          f"{COMPETENCES}: update COMPETENCES in results_cst_behaviour.py")
    run = GridRun(folder)
    out = grid_measure(folder, LAST)
    del out["training_share_pct"]
    drive = run.column("test_trace.csv", "drive")
    out["test_homeostasis_pct"] = round(100 * sum(1 for d in drive if d >= 0) / len(drive), 1)
    out["test_steps"] = len(drive)
    if os.path.exists(run.path("test_record.csv")):  # the network's recorded `chosen`
        path = run.path("test_record.csv")
        chosen = [int(num(path, r, "chosen")) for r in run.table("test_record.csv")]
        out["test_competence_pct"] = {
            str(k): round(100 * sum(1 for c in chosen if c == k) / len(chosen), 2)
            for k in range(-1, len(COMPETENCES))}
    return out


def blocks(data):
    seeds = "/".join(str(s) for s in data["seeds"])
    names = [n for n, _, _ in RUNS]
    rows = [f"| architecture | survived ({seeds}) | mean | mean test drive | test steps in "
            f"homeostasis | episode length, last {LAST} | deaths, last {LAST} |",
            "|---|---|---|---|---|---|---|"]
    for name in names:
        survived = values(data, name, "test_survived")
        drive = values(data, name, "per_test_mean_drive")
        home = values(data, name, "test_homeostasis_pct")
        deaths = values(data, name, "last_deaths_pct")
        rows.append(
            f"| {LABELS[name]} | {' / '.join(str(s) for s in survived)} | "
            f"{sum(survived) / len(survived):.1f} | {sum(drive) / len(drive):.1f} | "
            f"{sum(home) / len(home):.1f} % | "
            f"{spread(values(data, name, 'last_mean_steps'), '{:,.0f}')} | "
            f"{sum(deaths) / len(deaths):.0f} % |")
    shares = ["", "Competences selected in the tests (% of test steps, mean of the seeds):", "",
              "| architecture | " + " | ".join(g for g, _ in GROUPS) + " |",
              "|---|" + "---|" * len(GROUPS)]
    for name in names[1:]:
        per = values(data, name, "test_competence_pct")
        cells = []
        for _, member in GROUPS:
            pct = [sum(v for k, v in s.items() if member(int(k))) for s in per]
            cells.append(f"{sum(pct) / len(pct):.1f}")
        shares.append(f"| {LABELS[name]} | " + " | ".join(cells) + " |")
    bn, tuned, m1 = "behaviour_network", "behaviour_network_theta20", "m1"
    sb, st, sm = (values(data, n, "test_survived") for n in (bn, tuned, m1))
    hb, ht, hm = (values(data, n, "test_homeostasis_pct") for n in (bn, tuned, m1))
    notes = [
        "",
        f"- survived tests, Maes' parameters against M1: more in "
        f"{count([a > b for a, b in zip(sb, sm)])}, fewer in "
        f"{count([a < b for a, b in zip(sb, sm)])} ({spread(sb)} against {spread(sm)})",
        f"- theta 20 against M1: more in {count([a > b for a, b in zip(st, sm)])}, fewer in "
        f"{count([a < b for a, b in zip(st, sm)])} ({spread(st)} against {spread(sm)})",
        f"- test steps in homeostasis (%): {spread(hb)}, theta 20 {spread(ht)}, M1 {spread(hm)}",
    ]
    return {"behaviour": "\n".join(rows) + "\n" + "\n".join(shares) + "\n" + "\n".join(notes)
            + "\n"}
