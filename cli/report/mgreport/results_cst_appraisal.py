"""Results section `cst_appraisal` (docs/cst.md, "An appraisal-driven emotion distorting the
drive"): m1.yaml (the reward of the drive) against cst/appraisal_emotion.yaml (the reward of
the drive distorted by an appraisal's fear), 3,000 training episodes, the authors' five
seeds."""
import os

from .results_grid import GridRun, count, grid_measure, spread, summary_table, values

NAME = "cst_appraisal"
PAGE = "cst.md"
SEEDS = (42, 11, 37, 59, 17)
RUNS = [
    ("m1", "architectures/m1.yaml", ["--episodes", "3000"]),
    ("appraisal_emotion", "architectures/cst/appraisal_emotion.yaml", ["--episodes", "3000"]),
]
LAST = 500
LABELS = {"m1": "`m1.yaml` (undistorted drive)",
          "appraisal_emotion": "`appraisal_emotion.yaml` (fear distorts the drive)"}


def measure(folder):
    out = grid_measure(folder, LAST)
    run = GridRun(folder)
    out["training_steps_millions"] = round(sum(run.episode_steps()) / 1e6, 2)
    if os.path.exists(run.path("test_record.csv")):  # the appraisal's recorded fear, urgency
        fear = run.column("test_record.csv", "fear")
        urgent = run.column("test_record.csv", "urgent")
        out["test_mean_fear"] = round(sum(fear) / len(fear), 3)
        out["test_urgent_pct"] = round(100 * sum(urgent) / len(urgent), 1)
    return out


def blocks(data):
    table = summary_table(data, [n for n, _, _ in RUNS], LAST, LABELS)
    em, plain = "appraisal_emotion", "m1"
    le, lp = values(data, em, "last_mean_steps"), values(data, plain, "last_mean_steps")
    se, sp = values(data, em, "test_survived"), values(data, plain, "test_survived")
    de, dp = values(data, em, "per_test_mean_drive"), values(data, plain, "per_test_mean_drive")
    notes = [
        f"- with fear, the last 500 training episodes are longer in "
        f"{count([a > b for a, b in zip(le, lp)])}, shorter in "
        f"{count([a < b for a, b in zip(le, lp)])} ({spread(le, '{:,.0f}')} against "
        f"{spread(lp, '{:,.0f}')})",
        f"- with fear, more tests survived in {count([a > b for a, b in zip(se, sp)])}, fewer in "
        f"{count([a < b for a, b in zip(se, sp)])} ({spread(se)} against {spread(sp)})",
        f"- mean test drive (D1 over the test steps) higher in "
        f"{count([a > b for a, b in zip(de, dp)])} ({spread(de)} against {spread(dp)})",
        f"- in the tests, fear {spread(values(data, em, 'test_mean_fear'), '{:.3f}')} on "
        f"average, the drive urgent in {spread(values(data, em, 'test_urgent_pct'))} % of "
        f"the steps",
        f"- training steps (M): {spread(values(data, em, 'training_steps_millions'))} against "
        f"{spread(values(data, plain, 'training_steps_millions'))}",
    ]
    return {"appraisal": table + "\n" + "\n".join(notes) + "\n"}
