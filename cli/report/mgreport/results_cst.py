"""Results section `cst` (docs/cst.md, "Two drives through the workspace"): two_drives.yaml
(the summed reward) against cst/two_drives_workspace.yaml (the drive in the spotlight alone
is rewarded), 3,000 training episodes, the authors' five seeds."""
from .results_grid import GridRun, count, grid_measure, spread, summary_table, values

NAME = "cst"
PAGE = "cst.md"
SEEDS = (42, 11, 37, 59, 17)
RUNS = [
    ("two_drives", "architectures/extensions/two_drives.yaml", ["--episodes", "3000"]),
    ("two_drives_workspace", "architectures/cst/two_drives_workspace.yaml",
     ["--episodes", "3000"]),
]
LAST = 500
LABELS = {"two_drives": "`two_drives.yaml` (summed reward)",
          "two_drives_workspace": "`two_drives_workspace.yaml` (workspace)"}


def measure(folder):
    out = grid_measure(folder, LAST)
    out["training_steps_millions"] = round(sum(GridRun(folder).episode_steps()) / 1e6, 2)
    return out


def blocks(data):
    table = summary_table(data, [n for n, _, _ in RUNS], LAST, LABELS)
    ws, plain = "two_drives_workspace", "two_drives"
    lw, lp = values(data, ws, "last_mean_steps"), values(data, plain, "last_mean_steps")
    sw, sp = values(data, ws, "test_survived"), values(data, plain, "test_survived")
    notes = [
        f"- the workspace's last 500 training episodes are shorter in "
        f"{count([a < b for a, b in zip(lw, lp)])} ({spread(lw, '{:,.0f}')} against "
        f"{spread(lp, '{:,.0f}')})",
        f"- the workspace survives more tests in {count([a > b for a, b in zip(sw, sp)])}, fewer "
        f"in {count([a < b for a, b in zip(sw, sp)])} ({spread(sw)} against {spread(sp)})",
        f"- training steps (M): {spread(values(data, ws, 'training_steps_millions'))} against "
        f"{spread(values(data, plain, 'training_steps_millions'))}",
    ]
    return {"workspace": table + "\n" + "\n".join(notes) + "\n"}
