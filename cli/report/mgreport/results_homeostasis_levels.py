"""Results section `homeostasis_levels` (docs/extensions.md, "Homeostasis levels"): EXP05
with the energy's set point at 10, 20, 30 (the paper's) and 40, full protocol, the authors'
five seeds. Survival per test; the mean drive per test (tests weighted equally)."""
from .results_grid import GridRun, per_seed, spread, values

NAME = "homeostasis_levels"
PAGE = "extensions.md"
SEEDS = (42, 11, 37, 59, 17)
LEVELS = (10, 20, 30, 40)
RUNS = [(f"homeostasis{h}", "architectures/experiments/exp05.yaml",
         ["--set", f"world.energy.homeostasis={h}"]) for h in LEVELS]


def measure(folder):
    run = GridRun(folder)
    return {"test_survived": run.test_survived(),
            "per_test_mean_drive": round(run.per_test_mean_drive(), 2)}


def blocks(data):
    seeds = "/".join(str(s) for s in data["seeds"])
    rows = [f"| set point | test survival of 50 ({seeds}) | mean (lowest to highest) | "
            f"mean test drive, per test (mean of the seeds, lowest to highest) |",
            "|---|---|---|---|"]
    survival_means = []
    for h in LEVELS:
        name = f"homeostasis{h}"
        s = values(data, name, "test_survived")
        survival_means.append(sum(s) / len(s))
        rows.append(f"| {h} | {per_seed(s, '{:d}')} | {spread(s)} | "
                    f"{spread(values(data, name, 'per_test_mean_drive'), '{:.1f}')} |")
    rising = all(a < b for a, b in zip(survival_means, survival_means[1:]))
    per_seed_rising = sum(
        1 for i in range(len(data["seeds"]))
        if all(values(data, f"homeostasis{a}", "test_survived")[i] <=
               values(data, f"homeostasis{b}", "test_survived")[i]
               for a, b in zip(LEVELS, LEVELS[1:])))
    note = (f"\nMean survival {'rises' if rising else 'does not rise'} with every step of the "
            f"set point; survival never falls from one set point to the next in "
            f"{per_seed_rising} of {len(data['seeds'])} seeds.\n")
    return {"table": "\n".join(rows) + "\n" + note}
