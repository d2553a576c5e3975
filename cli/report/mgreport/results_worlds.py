"""Results section `worlds` (docs/extensions.md, "Less friendly worlds"): EXP05 against
EXP05 with B closed half the time, M1 against M1 with slips, and M1 in a 30 x 30 grid;
3,000 training episodes, the authors' five seeds."""
from .results_grid import GridRun, count, grid_measure, per_seed, summary_table, values

NAME = "worlds"
PAGE = "extensions.md"
SEEDS = (42, 11, 37, 59, 17)
SHORT = ["--episodes", "3000"]
RUNS = [
    ("exp05", "architectures/experiments/exp05.yaml", SHORT),
    ("closed_stations", "architectures/extensions/closed_stations.yaml", SHORT),
    ("m1", "architectures/m1.yaml", SHORT),
    ("slippery", "architectures/extensions/slippery.yaml", SHORT),
    ("grid30", "architectures/extensions/grid30.yaml", SHORT),
]
LAST = 500
LABELS = {"exp05": "`experiments/exp05.yaml`", "closed_stations": "`extensions/closed_stations.yaml`",
          "m1": "`m1.yaml`", "slippery": "`extensions/slippery.yaml`",
          "grid30": "`extensions/grid30.yaml`"}


def measure(folder):
    out = grid_measure(folder, LAST)
    run = GridRun(folder)
    out["test_steps_in_B"] = int(sum(run.column("test.csv", "visits_B")))
    return out


def _fewer(data, a, b, key, words):
    x, y = values(data, a, key), values(data, b, key)
    return f"- {words} in {count([p < q for p, q in zip(x, y)])}"


def blocks(data):
    closed = summary_table(data, ["exp05", "closed_stations"], LAST, LABELS)
    b_steps = values(data, "closed_stations", "test_steps_in_B")
    closed += "\n" + "\n".join([
        _fewer(data, "closed_stations", "exp05", "test_survived",
               "with B closing, fewer tests survive than EXP05's"),
        f"- test steps inside B with B closing, per seed: {per_seed(b_steps, '{:d}')}",
    ]) + "\n"
    slips = summary_table(data, ["m1", "slippery"], LAST, LABELS)
    slips += "\n" + "\n".join([
        _fewer(data, "slippery", "m1", "test_survived", "with slips, fewer tests survive than M1's"),
        _fewer(data, "slippery", "m1", "last_mean_steps",
               "with slips, the last 500 training episodes are shorter than M1's"),
    ]) + "\n"
    return {"closed": closed, "slips": slips,
            "grid30": summary_table(data, ["grid30", "m1"], LAST, LABELS)}
