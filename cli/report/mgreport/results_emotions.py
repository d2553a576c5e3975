"""Results section `emotions` (docs/extensions.md, "What changes in behaviour"): M2, M2 +
distress and M2 + mood, 3,000 training episodes, the authors' five seeds, in M2's world and
in a harsher one where the pleasant stations do not feed."""
from .results_grid import count, grid_measure, spread, summary_table, values

NAME = "emotions"
PAGE = "extensions.md"
SEEDS = (42, 11, 37, 59, 17)
HARSH = ["--set", "world.recharge=[0.5,3,0.5,3]", "--set", "world.pleasure=[4,1,4,1]"]
FILES = (("m2", "architectures/m2.yaml"), ("m2_distress", "architectures/extensions/m2_distress.yaml"),
         ("m2_mood", "architectures/extensions/m2_mood.yaml"))
RUNS = [(n, f, ["--episodes", "3000"]) for n, f in FILES] + \
       [(n + "_harsh", f, ["--episodes", "3000"] + HARSH) for n, f in FILES]
LAST = 500


def measure(folder):
    return grid_measure(folder, LAST)


def _compare(data, a, b, key, words):
    x, y = values(data, a, key), values(data, b, key)
    return (f"{words} in {count([p > q for p, q in zip(x, y)])} ({spread(x, '{:,.1f}')} against "
            f"{spread(y, '{:,.1f}')})")


def blocks(data):
    names = [n for n, _ in FILES]
    same = summary_table(data, names, LAST)
    harsh = summary_table(data, [n + "_harsh" for n in names], LAST,
                          {n + "_harsh": f"`{n}.yaml`, harsh world" for n in names})
    notes = [
        "- " + _compare(data, "m2_distress", "m2", "last_mean_steps",
                        "distress's last 500 training episodes are longer than M2's"),
        "- " + _compare(data, "m2_distress", "m2", "test_survived",
                        "distress survives more tests than M2"),
        "- " + _compare(data, "m2_mood", "m2", "test_survived", "mood survives more tests than M2"),
        "- " + _compare(data, "m2_distress_harsh", "m2_harsh", "last_mean_steps",
                        "harsh world: distress's last 500 training episodes are longer than M2's"),
        "- " + _compare(data, "m2_distress_harsh", "m2_harsh", "test_survived",
                        "harsh world: distress survives more tests than M2"),
    ]
    c_mood = [s["C"] for s in values(data, "m2_mood", "training_share_pct")]
    c_m2 = [s["C"] for s in values(data, "m2", "training_share_pct")]
    notes.append(f"- mood spends less of its training in C than M2 in "
                 f"{count([m < p for m, p in zip(c_mood, c_m2)])}")
    return {"same": same, "harsh": harsh + "\n" + "\n".join(notes) + "\n"}
