"""Results section `distress_learning` (docs/extensions.md, "Emotions that change
learning"): M2 + distress with the learning rate fed by distress, against M2 + distress at
constant rates 0.0001 (its own), 0.0002 and 0.0005; 500 training episodes, five seeds."""
from .results_grid import count, grid_measure, summary_table, values

NAME = "distress_learning"
PAGE = "extensions.md"
SEEDS = (42, 11, 37, 59, 17)
DISTRESS = "architectures/extensions/m2_distress.yaml"
RUNS = [
    ("m2_distress", DISTRESS, ["--episodes", "500"]),
    ("alpha0.0002", DISTRESS, ["--episodes", "500", "--set",
                               "codelets.learner.params.alpha=0.0002"]),
    ("alpha0.0005", DISTRESS, ["--episodes", "500", "--set",
                               "codelets.learner.params.alpha=0.0005"]),
    ("m2_distress_learning", "architectures/extensions/m2_distress_learning.yaml",
     ["--episodes", "500"]),
]
LAST = 100
LABELS = {"m2_distress": "`m2_distress.yaml` (alpha 0.0001)", "alpha0.0002": "alpha 0.0002",
          "alpha0.0005": "alpha 0.0005", "m2_distress_learning": "`m2_distress_learning.yaml`"}


def measure(folder):
    return grid_measure(folder, LAST)


def blocks(data):
    names = [n for n, _, _ in RUNS]
    table = summary_table(data, names, LAST, LABELS)
    mod = values(data, "m2_distress_learning", "test_survived")
    notes = []
    for other in names[:-1]:
        o = values(data, other, "test_survived")
        notes.append(f"- the distress-fed rate survives more tests than {LABELS[other]} in "
                     f"{count([a > b for a, b in zip(mod, o)])}")
    return {"table": table + "\n" + "\n".join(notes) + "\n"}
