"""Results section `arena` (docs/arena.md, "The study"): architectures/arena's M1 and M2
over one need and scenarios I, II and III (Lewis and Canamero 2016), at the files' own
protocol, the authors' five seeds. Per run: test survival (per test), test steps, training
episode length in the first and last tenth (per episode), time in homeostasis per need and
resource visits per kind (per test step, per test)."""
import json
import os

from .common import open_regular
from .results_grid import count, num, rows

NAME = "arena"
PAGE = "arena.md"
SEEDS = (42, 11, 37, 59, 17)
SCENARIOS = (("one need", "one_need"), ("I", "scenario_i"), ("II", "scenario_ii"),
             ("III", "scenario_iii"))
RUNS = [(f"{m}_{s}", f"architectures/arena/{m}_{s}.yaml", []) for _, s in SCENARIOS
        for m in ("m1", "m2")]


def measure(folder):
    with open_regular(os.path.join(folder, "run.json"), encoding="utf-8") as f:
        info = json.load(f)
    needs = info["world"]["needs"]
    places = info["world"]["places"]
    kind_of = {r["name"]: r["kind"] for r in info["world"]["config"]["resources"]}
    kinds = sorted(set(kind_of.values()))
    train_path = os.path.join(folder, "train.csv")
    steps = [num(train_path, r, "steps") for r in rows(train_path)]
    tenth = max(1, len(steps) // 10)
    test_path = os.path.join(folder, "test.csv")
    test = rows(test_path)
    trace_path = os.path.join(folder, "test_trace.csv")
    in_homeostasis = {n["name"]: 0 for n in needs}
    visits = {k: 0 for k in kinds}
    last_place, last_test, n_steps = -1, None, 0
    for r in rows(trace_path):
        n_steps += 1
        if r["test"] != last_test:
            last_place, last_test = -1, r["test"]
        for n in needs:
            if num(trace_path, r, n["name"]) >= n["homeostasis"]:
                in_homeostasis[n["name"]] += 1
        place = int(num(trace_path, r, "place"))
        if place >= 0 and place != last_place:
            visits[kind_of[places[place]]] += 1
        last_place = place
    n_steps = max(1, n_steps)
    return {
        "first_tenth_steps": round(sum(steps[:tenth]) / tenth, 1),
        "last_tenth_steps": round(sum(steps[-tenth:]) / tenth, 1),
        "test_survived_share": round(sum(1 for r in test if num(test_path, r, "died") == 0) /
                                     len(test), 3),
        "test_mean_steps": round(sum(num(test_path, r, "steps") for r in test) / len(test), 1),
        "homeostasis_share": {k: round(v / n_steps, 3) for k, v in in_homeostasis.items()},
        "visits_per_test": {k: round(v / len(test), 2) for k, v in visits.items()},
    }


def _spread(values, fmt="{:.2f}"):
    m = sum(values) / len(values)
    return (fmt + " [" + fmt + ", " + fmt + "]").format(m, min(values), max(values))


def _runs(data, name):
    return [data["runs"][name]["seeds"][str(s)] for s in data["seeds"]]


def blocks(data):
    n = len(data["seeds"])
    study = ["| scenario | model | test survival | test steps | training steps, first tenth -> "
             "last tenth | learning visible (last tenth >= 1.1 x first) |", "|---|---|---|---|---|---|"]
    needs = ["| scenario | model | homeostasis per need | visits per kind |", "|---|---|---|---|"]
    pleasure = ["| scenario | test survival, M2 - M1 (same seed) | M2 better / worse / equal | "
                "mean homeostasis time, M2 - M1 | M2 better |", "|---|---|---|---|---|"]
    for label, s in SCENARIOS:
        for model in ("m1", "m2"):
            v = _runs(data, f"{model}_{s}")
            learned = count([x["last_tenth_steps"] >= 1.1 * x["first_tenth_steps"] for x in v])
            study.append(
                f"| {label} | {model.upper()} | {_spread([x['test_survived_share'] for x in v])} | "
                f"{_spread([x['test_mean_steps'] for x in v], '{:.0f}')} | "
                f"{sum(x['first_tenth_steps'] for x in v) / n:.0f} -> "
                f"{sum(x['last_tenth_steps'] for x in v) / n:.0f} | {learned} |")
            h = "; ".join(f"{k} {_spread([x['homeostasis_share'][k] for x in v])}"
                          for k in v[0]["homeostasis_share"])
            k = "; ".join(f"{kind} {_spread([x['visits_per_test'][kind] for x in v], '{:.1f}')}"
                          for kind in v[0]["visits_per_test"])
            needs.append(f"| {label} | {model.upper()} | {h} | {k} |")
        a, b = _runs(data, f"m1_{s}"), _runs(data, f"m2_{s}")
        ds = [y["test_survived_share"] - x["test_survived_share"] for x, y in zip(a, b)]
        hs = [sum(y["homeostasis_share"].values()) / len(y["homeostasis_share"]) -
              sum(x["homeostasis_share"].values()) / len(x["homeostasis_share"])
              for x, y in zip(a, b)]
        better, worse = sum(1 for d in ds if d > 0), sum(1 for d in ds if d < 0)
        pleasure.append(f"| {label} | {_spread(ds, '{:+.2f}')} | {better} / {worse} / "
                        f"{n - better - worse} of {n} seeds | {_spread(hs, '{:+.3f}')} | "
                        f"{count([h > 0 for h in hs])} |")
    note = ("\nMean [lowest, highest] over the seeds " +
            ", ".join(str(s) for s in data["seeds"]) + ".\n")
    return {"study": "\n".join(study) + "\n" + note, "needs": "\n".join(needs) + "\n",
            "pleasure": "\n".join(pleasure) + "\n"}
