"""Results section `addiction` (docs/extensions.md, "Addiction: a sensitising liking"):
m2_addiction.yaml (A sensitising, in EXP11's world) against EXP11 itself, full protocol,
seeds 1 to 5. Training shares per training step, test shares per test step, the mean drive
per test."""
from .results_grid import GridRun, count, per_seed, spread, values

NAME = "addiction"
PAGE = "extensions.md"
SEEDS = (1, 2, 3, 4, 5)
RUNS = [
    ("m2_addiction", "architectures/extensions/m2_addiction.yaml", []),
    ("exp11", "architectures/experiments/exp11.yaml", []),
]


def measure(folder):
    run = GridRun(folder)
    return {
        "training_share_A_pct": round(run.training_station_share_pct()["A"], 1),
        "test_share_A_pct": round(run.test_station_share_pct()["A"], 1),
        "test_survived": run.test_survived(),
        "per_test_mean_drive": round(run.per_test_mean_drive(), 2),
    }


ROWS = [("training_share_A_pct", "training steps in A, % (per training step)", "{:.1f}"),
        ("test_share_A_pct", "test steps in A, % (per test step)", "{:.1f}"),
        ("test_survived", "test survival, of 50 (per test)", "{:d}"),
        ("per_test_mean_drive", "mean drive D1, tests weighted equally (per test)", "{:.2f}")]


def blocks(data):
    seeds = data["seeds"]
    rows = ["| measure (seeds " + ", ".join(str(s) for s in seeds) +
            ") | `m2_addiction.yaml` | EXP11 |", "|---|---|---|"]
    for key, label, fmt in ROWS:
        rows.append(f"| {label} | {per_seed(values(data, 'm2_addiction', key), fmt)} | "
                    f"{per_seed(values(data, 'exp11', key), fmt)} |")
    lines = []
    for key, words in (("training_share_A_pct", "spends more of its training steps in A"),
                       ("test_share_A_pct", "spends more of its test steps in A"),
                       ("test_survived", "survives more tests")):
        s, e = values(data, "m2_addiction", key), values(data, "exp11", key)
        lines.append(f"- the sensitised agent {words} in {count([a > b for a, b in zip(s, e)])} "
                     f"({spread(s)} against {spread(e)})")
    return {"table": "\n".join(rows) + "\n\n" + "\n".join(lines) + "\n"}
