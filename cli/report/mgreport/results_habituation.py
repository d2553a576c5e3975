"""Results section `habituation` (docs/extensions.md, "Learned liking: habituation"): M2
and M2 with habituating pleasure, 3,000 training episodes, the authors' five seeds."""
from .results_grid import GridRun, count, per_seed, spread, values

NAME = "habituation"
PAGE = "extensions.md"
SEEDS = (42, 11, 37, 59, 17)
RUNS = [
    ("m2", "architectures/m2.yaml", ["--episodes", "3000"]),
    ("m2_habituation", "architectures/extensions/m2_habituation.yaml", ["--episodes", "3000"]),
]


def measure(folder):
    run = GridRun(folder)
    share = run.training_station_share_pct()
    in_stations = sum(share.values())
    return {
        "training_share_pct": {s: round(v, 1) for s, v in share.items()},
        "most_visited_share_of_station_steps": round(max(share.values()) / in_stations, 2),
        "test_survived": run.test_survived(),
        "per_test_mean_drive": round(run.per_test_mean_drive(), 2),
    }


def blocks(data):
    seeds = data["seeds"]
    head = ("| architecture | training: % of steps in " +
            " / ".join(next(iter(data["runs"]["m2"]["seeds"].values()))["training_share_pct"]) +
            " (mean of the seeds) | most visited station's share of station steps (seeds " +
            ", ".join(str(s) for s in seeds) + ") | test survival of 50 (same seeds) | mean |")
    rows = [head, "|---|---|---|---|---|"]
    for name in ("m2", "m2_habituation"):
        shares = values(data, name, "training_share_pct")
        mean_share = " / ".join(f"{sum(s[k] for s in shares) / len(shares):.1f}"
                                for k in shares[0])
        survived = values(data, name, "test_survived")
        rows.append(f"| `{name}.yaml` | {mean_share} | "
                    f"{per_seed(values(data, name, 'most_visited_share_of_station_steps'), '{:.2f}')} | "
                    f"{per_seed(survived, '{:d}')} | {sum(survived) / len(survived):.1f} |")
    plain = values(data, "m2", "most_visited_share_of_station_steps")
    hab = values(data, "m2_habituation", "most_visited_share_of_station_steps")
    s_plain = values(data, "m2", "test_survived")
    s_hab = values(data, "m2_habituation", "test_survived")
    lines = [
        f"- the most visited station's share is lower with habituation in "
        f"{count([h < p for h, p in zip(hab, plain)])}: {spread(hab, '{:.2f}')} against "
        f"{spread(plain, '{:.2f}')} (mean of the seeds, lowest to highest)",
        f"- test survival: {spread(s_hab)} against {spread(s_plain)} of 50; higher with "
        f"habituation in {count([h > p for h, p in zip(s_hab, s_plain)])}, lower in "
        f"{count([h < p for h, p in zip(s_hab, s_plain)])}",
    ]
    return {"table": "\n".join(rows) + "\n\n" + "\n".join(lines) + "\n"}
