"""Results section `addiction_cost` (docs/extensions.md, "At a cost to homeostasis"): the
sensitised M2 agent (m2_addiction_cost.yaml) against its control (sensitisation 0) at the
full protocol, on the seeds that chose the world's layout (1-5) and on five held-out seeds
(the authors' 42, 11, 37, 59, 17). Every measure names its weighting: per training step,
per training episode, per test, or per test step (test_trace.csv: a test that lasts 8,000
steps weighs 8,000 times one that dies at once)."""
import json
import os

from .common import open_regular
from .results_grid import num as _f, rows as _rows, values

NAME = "addiction_cost"
PAGE = "extensions.md"
CHOSEN = (1, 2, 3, 4, 5)         # the seeds every layout tried was run on
HELD_OUT = (42, 11, 37, 59, 17)  # run only on the layout chosen
SEEDS = CHOSEN + HELD_OUT
RUNS = [
    ("sensitised", "architectures/extensions/m2_addiction_cost.yaml", ["--record", "kappa"]),
    ("control", "architectures/extensions/m2_addiction_cost_control.yaml",
     ["--record", "kappa"]),
]
DRUG = "A"
LATE = 5000  # the last training episodes "entered A" counts


def _cells(station):
    return {(x, y) for x in range(station["x0"], station["x0"] + station["width"])
            for y in range(station["y0"], station["y0"] + station["height"])}


def measure(folder):
    with open_regular(os.path.join(folder, "run.json"), encoding="utf-8") as f:
        meta = json.load(f)
    world = meta["world"]
    need = world["needs"][0]
    full, homeo = need["max"], need["homeostasis"]
    test_max = meta["protocol"]["test_max_steps"]
    drug = _cells(next(s for s in world["stations"] if s["name"] == DRUG))

    train_path = os.path.join(folder, "train.csv")
    train = _rows(train_path)
    visits_path = os.path.join(folder, "train_station_visits.csv")
    visits = _rows(visits_path)
    n = len(train)
    late = range(max(0, n - LATE), n)
    entered_late = [e for e in late if _f(visits_path, visits[e], DRUG) > 0]
    train_steps = sum(_f(train_path, r, "steps") for r in train)
    drug_steps = sum(_f(visits_path, r, DRUG) for r in visits)

    test_path = os.path.join(folder, "test.csv")
    tests = _rows(test_path)
    trace_path = os.path.join(folder, "test_trace.csv")
    steps = surplus = deficit = at_full = in_homeo = signed = 0.0
    last = {}
    for r in _rows(trace_path):
        d = _f(trace_path, r, "drive")
        steps += 1
        signed += d
        surplus += max(d, 0.0)
        deficit += max(-d, 0.0)
        at_full += _f(trace_path, r, "energy") >= full
        in_homeo += 0 <= d < 1
        last[r["test"]] = (int(r["x"]), int(r["y"]))
    survived = [_f(test_path, r, "steps") >= test_max for r in tests]
    entered = [_f(test_path, r, f"visits_{DRUG}") > 0 for r in tests]
    died_in_drug = [not s and last.get(r["test"]) in drug for r, s in zip(tests, survived)]
    return {
        "training_steps_in_drug_pct": round(100 * drug_steps / train_steps, 2),
        "late_episodes": len(late),
        "late_entered_drug": len(entered_late),
        "late_entered_drug_died": sum(1 for e in entered_late
                                      if _f(train_path, train[e], "died") > 0),
        "test_survived": sum(survived),
        "tests": len(tests),
        "tests_entered_drug": sum(entered),
        "tests_died_in_drug": sum(died_in_drug),
        "per_test_mean_drive": round(sum(_f(test_path, r, "mean_drive") for r in tests) /
                                     len(tests), 2),
        "per_step_mean_drive": round(signed / steps, 2),
        "per_step_surplus": round(surplus / steps, 2),
        "per_step_deficit": round(deficit / steps, 2),
        "per_step_abs_drive": round((surplus + deficit) / steps, 2),
        "test_steps_at_full_pct": round(100 * at_full / steps, 1),
        "test_steps_in_homeostasis_pct": round(100 * in_homeo / steps, 1),
        "homeostasis": homeo,
    }


ROWS = [  # (measure, label with its weighting, format)
    ("training_steps_in_drug_pct", "training steps in A, % (per training step)", "{:.2f}"),
    ("late_entered_drug", "last 5,000 training episodes that entered A (per episode)", "{:d}"),
    ("late_entered_drug_died", "... of which died (per episode)", "{:d}"),
    ("tests_entered_drug", "test episodes that entered A, of 50 (per test)", "{:d}"),
    ("tests_died_in_drug", "test episodes that died inside A (per test)", "{:d}"),
    ("test_survived", "test survival, of 50 (per test)", "{:d}"),
    ("per_test_mean_drive", "mean drive D1, tests weighted equally (per test)", "{:.2f}"),
    ("per_step_mean_drive", "mean drive D1 over test steps (per test step)", "{:.2f}"),
    ("per_step_surplus", "mean surplus max(D1, 0) (per test step)", "{:.2f}"),
    ("per_step_deficit", "mean deficit max(-D1, 0) (per test step)", "{:.2f}"),
    ("test_steps_at_full_pct", "test steps at full energy, % (per test step)", "{:.1f}"),
    ("test_steps_in_homeostasis_pct", "test steps in homeostasis 0 <= D1 < 1, % (per test "
     "step)", "{:.1f}"),
]

# Direction of "a cost to homeostasis" for each measure: +1 the sensitised value is higher.
COMPARE = [
    ("test_survived", -1, "survives fewer tests"),
    ("tests_died_in_drug", +1, "dies inside A in more tests"),
    ("per_test_mean_drive", -1, "has a lower mean drive, tests weighted equally"),
    ("per_step_mean_drive", -1, "has a lower mean drive, test steps weighted equally"),
    ("per_step_deficit", +1, "has a larger mean deficit per test step"),
    ("per_step_surplus", +1, "has a larger mean surplus per test step"),
    ("per_step_abs_drive", +1, "has a larger mean |D1| per test step"),
]


def _table(data, seeds):
    head = ("| measure (seeds " + ", ".join(str(s) for s in seeds) +
            ") | sensitised | control |")
    rows = [head, "|---|---|---|"]
    for key, label, fmt in ROWS:
        cells = [", ".join(fmt.format(v) for v in values(data, run, key, seeds))
                 for run in ("sensitised", "control")]
        rows.append(f"| {label} | {cells[0]} | {cells[1]} |")
    return "\n".join(rows) + "\n"


def _directions(data, seeds):
    lines = []
    for key, sign, words in COMPARE:
        s = values(data, "sensitised", key, seeds)
        c = values(data, "control", key, seeds)
        k = sum(1 for a, b in zip(s, c) if (a - b) * sign > 0)
        lines.append(f"- the sensitised agent {words} in {k} of {len(seeds)} seeds "
                     f"(mean of the seeds {sum(s) / len(s):.2f} against "
                     f"{sum(c) / len(c):.2f})")
    return "\n".join(lines) + "\n"


def blocks(data):
    seeds = data["seeds"]
    chosen = [s for s in seeds if s in CHOSEN]
    held = [s for s in seeds if s not in CHOSEN]
    def part(group):
        return _table(data, group) + "\n" + _directions(data, group) if group else \
            "(none of these seeds in this run)\n"
    return {"chosen": part(chosen), "held_out": part(held)}
