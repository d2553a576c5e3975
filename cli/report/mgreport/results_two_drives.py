"""Results section `two_drives` (docs/extensions.md, "Two drives"): two_drives.yaml (M1
with a second need and attention) and its control without attention, 3,000 training
episodes, the authors' five seeds. Training curves in windows of 100 episodes (per
episode); test shares per test step."""
from .results_grid import GridRun, count, per_seed, spread, values, windows

NAME = "two_drives"
PAGE = "extensions.md"
SEEDS = (42, 11, 37, 59, 17)
RUNS = [
    ("two_drives", "architectures/extensions/two_drives.yaml", ["--episodes", "3000"]),
    ("two_drives_no_attention", "architectures/extensions/two_drives_no_attention.yaml",
     ["--episodes", "3000"]),
]
WINDOW = 100
AT = 1200      # the window starting here is the one the page used to quote
REACHED = 2000  # the episode length whose first window the page reports


def measure(folder):
    run = GridRun(folder)
    steps = run.episode_steps()
    w = windows(steps, WINDOW)
    first = next((i * WINDOW for i, v in enumerate(w) if v >= REACHED), None)
    return {
        "test_survived": run.test_survived(),
        "last_500_mean_steps": round(sum(steps[-500:]) / min(500, len(steps)), 0),
        "window_at_1200_mean_steps": round(w[AT // WINDOW], 0) if len(w) > AT // WINDOW else None,
        "first_window_reaching_2000": first,
        "training_steps_millions": round(sum(steps) / 1e6, 2),
        "test_share_pct": {s: round(v, 1) for s, v in run.test_station_share_pct().items()},
    }


def blocks(data):
    seeds = data["seeds"]
    rows = ["| architecture | test survival of 50 (seeds " + "/".join(str(s) for s in seeds) +
            ") | mean | episode length, last 500 | 100-episode window from episode 1,200 | "
            "first window at 2,000 steps or more | training steps (M) |",
            "|---|---|---|---|---|---|---|"]
    for name, *_ in RUNS:
        survived = values(data, name, "test_survived")
        at = [v for v in values(data, name, "window_at_1200_mean_steps") if v is not None]
        first = values(data, name, "first_window_reaching_2000")
        first_txt = ", ".join("none" if f is None else f"{f:,}" for f in first)
        rows.append(f"| `{name}.yaml` | {per_seed(survived, '{:d}')} | "
                    f"{sum(survived) / len(survived):.1f} | "
                    f"{spread(values(data, name, 'last_500_mean_steps'), '{:,.0f}')} | "
                    f"{spread(at, '{:,.0f}') if at else '-'} | {first_txt} | "
                    f"{spread(values(data, name, 'training_steps_millions'), '{:.1f}')} |")
    shares = values(data, "two_drives", "test_share_pct")
    mean = {s: sum(x[s] for x in shares) / len(shares) for s in shares[0]}
    reached = values(data, "two_drives", "first_window_reaching_2000")
    lines = [
        "- test steps per station with attention, mean of the seeds: " +
        ", ".join(f"{s} {v:.1f} %" for s, v in mean.items()),
        f"- with attention, a 100-episode window reaches 2,000 steps in "
        f"{count([r is not None for r in reached])}",
    ]
    return {"table": "\n".join(rows) + "\n\n" + "\n".join(lines) + "\n"}
