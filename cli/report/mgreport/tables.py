"""The report's CSV files: summary.csv (one row per experiment, seeds pooled),
summary_runs.csv (one row per run) and findings.csv (one row per checked statement and
seed). Numbers in full precision (shortest round-trip form)."""
import csv
import io
import os

from .common import num

SUMMARY_COLS = ["experiment", "model", "metabolism", "world", "seeds", "n_seeds",
                "completed", "most_visited_test", "most_visited_test_share",
                "mean_test_drive", "mean_test_drive_std", "test_in_homeostasis",
                "test_in_homeostasis_std", "test_survival", "test_survival_std",
                "train_wall_time_s", "train_wall_time_s_std", "steps_per_second",
                "steps_per_second_std", "findings_agree", "findings_checked"]
RUN_COLS = ["run_id", "experiment", "model", "metabolism", "world", "seed", "command",
            "completed", "most_visited_test", "most_visited_test_share", "mean_test_drive",
            "test_in_homeostasis", "test_survival", "train_wall_time_s", "steps_per_second",
            "train_episodes", "test_episodes", "run_dir"]
FINDING_COLS = ["experiment", "id", "statement", "kind", "phase", "seed", "agrees", "value",
                "measured", "verdict"]


def survival_text(k, ns):
    """'k/N' with k possibly a mean across seeds."""
    if k is None:
        return ""
    n = "/".join(str(x) for x in ns) if ns else "?"
    return f"{num(k)}/{n}"


def _most(pair):
    if not pair or not pair[0]:
        return "none" if pair is not None else "", ""
    return "/".join(pair[0]), num(pair[1])


def summary_rows(groups):
    rows = []
    for g in groups:
        s = g["stats"]
        most, share = _most(s["most_visited_test"])
        checked = g.get("findings")
        rows.append({
            "experiment": g["key"], "model": g["model"], "metabolism": g["metabolism_name"],
            "world": g["world_name"], "seeds": " ".join(str(x) for x in g["seeds"]),
            "n_seeds": str(len(g["runs"])),
            "completed": f"{len(g['runs']) - len(g['incomplete'])}/{len(g['runs'])}",
            "most_visited_test": most, "most_visited_test_share": share,
            "mean_test_drive": num(s["mean_test_drive"][0]),
            "mean_test_drive_std": num(s["mean_test_drive"][1]),
            "test_in_homeostasis": num(s["band_share"][0]),
            "test_in_homeostasis_std": num(s["band_share"][1]),
            "test_survival": survival_text(s["survival_k"][0], s["survival_n"]),
            "test_survival_std": num(s["survival_k"][1]),
            "train_wall_time_s": num(s["train_wall_time_s"][0]),
            "train_wall_time_s_std": num(s["train_wall_time_s"][1]),
            "steps_per_second": num(s["steps_per_second"][0]),
            "steps_per_second_std": num(s["steps_per_second"][1]),
            "findings_agree": ("" if not checked else
                               str(sum(1 for row in checked["rows"] if row["mark"] == "agrees"))),
            "findings_checked": "" if not checked else str(
                sum(1 for row in checked["rows"] if row["mark"] != "not scored")),
        })
    return rows


def run_rows(groups):
    rows = []
    for g in groups:
        for r in g["runs"]:
            m, meta = r["measures"], r["meta"]
            most, share = _most(m["most_visited_test"] if m["test_share"] is not None else None)
            ev = meta["command"] == "evaluate"
            rows.append({
                "run_id": r["out_id"], "experiment": meta["experiment"], "model": meta["model"],
                "metabolism": meta["metabolism_name"], "world": meta["world_name"],
                "seed": str(meta["seed"]), "command": meta["command"],
                "completed": "1" if meta["completed"] else "0",
                "most_visited_test": most, "most_visited_test_share": share,
                "mean_test_drive": num(m["mean_test_drive"]),
                "test_in_homeostasis": num(m["band_share"]),
                "test_survival": ("" if m["survival_k"] is None
                                  else f"{m['survival_k']}/{m['survival_n']}"),
                "train_wall_time_s": "" if ev else num(meta["train_wall_time_s"]),
                "steps_per_second": "" if ev else num(meta["steps_per_second"]),
                "train_episodes": "" if r["train"] is None else str(len(r["train"]["steps"])),
                "test_episodes": "" if r["test"] is None else str(len(r["test"]["index"])),
                "run_dir": os.path.abspath(r["dir"]),
            })
    return rows


def finding_rows(groups):
    rows = []
    for g in groups:
        f = g.get("findings")
        if not f:
            continue
        for row in f["rows"]:
            for seed, v in row["per_seed"]:
                rows.append({"experiment": g["key"], "id": row["id"], "statement": row["says"],
                             "kind": row["check"]["kind"], "phase": row["phase"],
                             "seed": str(seed),
                             "agrees": "" if v.ok is None else ("1" if v.ok else "0"),
                             "value": num(v.value), "measured": v.text,
                             "verdict": row["mark"]})
    return rows


def csv_text(cols, rows):
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=cols, lineterminator="\n")
    w.writeheader()
    w.writerows(rows)
    return buf.getvalue()
