"""Results section `multi_agent` (docs/multi-agent.md): the five multi-agent files over
five seeds at the files' full protocol. Per run and agent: test survival, the share of test
steps in each station (weighted by step), and over the last 1,000 training episodes (or all,
in a shorter run) the steps per episode each agent held each station and was denied a
recharge; per run, the contested steps per episode. The readings are counted per seed
("k of n seeds"), never read off one seed."""
from . import multi_agent

NAME = "multi_agent"
PAGE = "multi-agent.md"
SEEDS = (42, 11, 37, 59, 17)
RUNS = [
    ("two_m1_different", "architectures/multi_agent/two_m1_different.yaml", []),
    ("fast_m1_vs_slow_m2", "architectures/multi_agent/fast_m1_vs_slow_m2.yaml", []),
    ("best_station_b", "architectures/multi_agent/best_station_b.yaml", []),
    ("best_station_b_closing", "architectures/multi_agent/best_station_b_closing.yaml", []),
    ("two_m1_social", "architectures/multi_agent/two_m1_social.yaml", []),
]
WINDOW = 1000  # the last training episodes the training measures average


def _mean(xs):
    return sum(xs) / len(xs) if xs else 0.0


def measure(folder):
    run = multi_agent.load(folder)
    n = run["episodes"]
    w = min(WINDOW, n)
    tail = slice(n - w, n)
    out = {"window": w, "contested": round(_mean(run["contested"][tail]), 2), "agents": {}}
    for a in run["agents"]:
        t = run["test"][a]
        out["agents"][a] = {
            "survived": t["_survived"],
            "tests": t["_tests"],
            "test_share": {s: round(100 * t[s], 1) for s in run["stations"]},
            "held": {s: round(_mean(run["held"][a][s][tail]), 1) for s in run["stations"]},
            "denied": round(_mean(run["denied"][a][tail]), 1),
        }
    return out


# --- tables ------------------------------------------------------------------------------

def _spread(values, digits=1):
    lo, hi = min(values), max(values)
    return f"{_mean(values):.{digits}f} ({lo:.{digits}f} to {hi:.{digits}f})"


def _per_seed(values):
    return " / ".join(str(v) for v in values)


def _runs(data):
    """(name, seeds, [per-seed measures]) in the section's order."""
    seeds = data["seeds"]
    for name, run in data["runs"].items():
        yield name, seeds, [run["seeds"][str(s)] for s in seeds]


def _agents(per_seed):
    return list(per_seed[0]["agents"])


def _stations(per_seed):
    first = per_seed[0]["agents"]
    return list(next(iter(first.values()))["test_share"])


def _test_table(data):
    seeds = "/".join(str(s) for s in data["seeds"])
    some = next(iter(data["runs"].values()))["seeds"]
    stations = _stations([next(iter(some.values()))])
    tests = next(iter(next(iter(some.values()))["agents"].values()))["tests"]
    head = (f"| file | agent | survived / {tests} (seeds {seeds}) | mean | " +
            " | ".join(f"% test steps in {s}" for s in stations) + " |")
    rows = [head, "|" + "---|" * (4 + len(stations))]
    for name, _, per_seed in _runs(data):
        for a in _agents(per_seed):
            m = [p["agents"][a] for p in per_seed]
            survived = [x["survived"] for x in m]
            cells = [_spread([x["test_share"][s] for x in m]) for s in stations]
            rows.append(f"| `{name}` | {a} | {_per_seed(survived)} | {_mean(survived):.1f} | " +
                        " | ".join(cells) + " |")
    return "\n".join(rows) + "\n\nEach share cell: mean of the seeds (lowest to highest).\n"


def _training_table(data):
    some = next(iter(data["runs"].values()))["seeds"]
    first = next(iter(some.values()))
    stations = _stations([first])
    head = ("| file | agent | " + " | ".join(f"held {s}" for s in stations) +
            " | denied | contested |")
    rows = [head, "|" + "---|" * (4 + len(stations))]
    for name, _, per_seed in _runs(data):
        contested = _spread([p["contested"] for p in per_seed])
        for i, a in enumerate(_agents(per_seed)):
            m = [p["agents"][a] for p in per_seed]
            cells = [_spread([x["held"][s] for x in m]) for s in stations]
            rows.append(f"| `{name}` | {a} | " + " | ".join(cells) +
                        f" | {_spread([x['denied'] for x in m])} | "
                        f"{contested if i == 0 else ''} |")
    w = first["window"]
    return ("\n".join(rows) +
            f"\n\nSteps per training episode, mean of the last {w:,} episodes, then the mean "
            "of the seeds (lowest to highest): `held S`, steps the agent recharged in S; "
            "`denied`, steps it stood in a full station held by the other; `contested`, "
            "steps two agents wanted one station, summed over the stations.\n")


def _count(flags):
    return f"{sum(1 for f in flags if f)} of {len(flags)} seeds"


def _top_two(shares):
    return sorted(sorted(shares), key=lambda s: -shares[s])[:2]


def _readings(data):
    seeds = data["seeds"]
    runs = {name: per_seed for name, _, per_seed in _runs(data)}
    lines = []
    if "two_m1_different" in runs:
        per_seed = runs["two_m1_different"]
        tops = [{a: _top_two(p["agents"][a]["test_share"]) for a in p["agents"]}
                for p in per_seed]
        both = [all(set(t) == {"A", "D"} for t in top.values()) for top in tops]
        detail = "; ".join(f"{s}: " + ", ".join(f"{a} {'+'.join(t)}" for a, t in top.items())
                           for s, top in zip(seeds, tops))
        lines.append(f"- `two_m1_different`: both agents' two most-visited test stations are "
                     f"A and D in {_count(both)} ({detail}).")
    if "fast_m1_vs_slow_m2" in runs:
        per_seed = runs["fast_m1_vs_slow_m2"]
        fast, slow = _agents(per_seed)[:2]
        held = [(p["agents"][fast]["held"]["B"], p["agents"][slow]["held"]["B"])
                for p in per_seed]
        denied = [p["agents"][slow]["denied"] for p in per_seed]
        lines.append(
            f"- `fast_m1_vs_slow_m2`: {fast} holds B more than {slow} late in training in "
            f"{_count([f > s for f, s in held])} (steps per episode, {fast} vs {slow}: " +
            ", ".join(f"{s}: {f:.0f} vs {w:.0f}" for s, (f, w) in zip(seeds, held)) +
            f"); {slow} is denied {_per_seed(denied)} steps per episode.")
    if "best_station_b" in runs:
        per_seed = runs["best_station_b"]
        a, b = _agents(per_seed)[:2]
        held = [(p["agents"][a]["held"]["B"], p["agents"][b]["held"]["B"]) for p in per_seed]
        lines.append(
            f"- `best_station_b`: {a} holds B more than {b} late in training in "
            f"{_count([x > y for x, y in held])}, {b} more than {a} in "
            f"{_count([y > x for x, y in held])} (" +
            ", ".join(f"{s}: {x:.1f} vs {y:.1f}" for s, (x, y) in zip(seeds, held)) + ").")
    if "best_station_b" in runs and "best_station_b_closing" in runs:
        for agent in _agents(runs["best_station_b"]):
            open_ = [p["agents"][agent]["survived"] for p in runs["best_station_b"]]
            closing = [p["agents"][agent]["survived"] for p in runs["best_station_b_closing"]]
            lower = [c < o for c, o in zip(closing, open_)]
            lines.append(
                f"- `best_station_b_closing` against `best_station_b`, agent {agent}: test "
                f"survival {_mean(closing):.1f} against {_mean(open_):.1f} of 50 (means of the "
                f"seeds; per seed {_per_seed(closing)} against {_per_seed(open_)}: lower in "
                f"{_count(lower)}).")
    if "two_m1_social" in runs and "two_m1_different" in runs:
        social = [p["contested"] for p in runs["two_m1_social"]]
        plain = [p["contested"] for p in runs["two_m1_different"]]
        overlap = min(social) <= max(plain) and min(plain) <= max(social)
        lines.append(
            f"- `two_m1_social` against `two_m1_different` (different agents, so seeds are "
            f"not paired): contested steps per episode {_spread(social)} against "
            f"{_spread(plain)}; the ranges {'overlap' if overlap else 'do not overlap'}.")
    return "\n".join(lines) + "\n"


def blocks(data):
    return {"test": _test_table(data), "training": _training_table(data),
            "readings": _readings(data)}
