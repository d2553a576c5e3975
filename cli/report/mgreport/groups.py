"""Runs of one experiment (its seeds) as a group, the numbers pooled across seeds, and
experiments whose test results are identical."""
import json

import numpy as np

from .common import mean_std, nat_key, safe_name
from .measures import most_visited

METABOLISM_ORDER = ["slow", "regular", "fast"]
WORLD_ORDER = ["same", "different"]


def group_key(meta):
    return meta["experiment"] + ("" if meta["command"] == "run" else f" ({meta['command']})")


def _variant_key(meta):
    return json.dumps(meta.get("variant_of") or {}, sort_keys=True)


def variant_labels(runs):
    """{variant key: label} for the runs of one experiment: "" when they are all one
    variant; else the settings that differ between the variants ("key=value, ...", the
    shortest dotted key that still names each setting)."""
    ids = {}
    for r in runs:
        ids.setdefault(_variant_key(r["meta"]), r["meta"].get("variant_of") or {})
    if len(ids) < 2:
        return {k: "" for k in ids}
    keys = sorted({k for v in ids.values() for k in v})
    differ = [k for k in keys if len({v.get(k) for v in ids.values()}) > 1]
    out = {}
    for vk, v in ids.items():
        parts = []
        for k in differ:
            short = k.split(".", 1)[1] if "." in k else k
            val = v.get(k)
            parts.append(f"{short}={'–' if val is None else json.loads(val)}")
        out[vk] = ", ".join(parts)
    return out


def build_groups(runs):
    """Runs grouped by experiment (and command), and within one experiment by variant:
    runs that differ in their architecture or protocol (a sweep's grid values) are groups
    of their own, "EXP01 [alpha=0.001]", never pooled as seeds."""
    by_exp = {}
    for r in runs:
        by_exp.setdefault(group_key(r["meta"]), []).append(r)
    by_key = {}
    for key, rs in by_exp.items():
        labels = variant_labels(rs)
        for r in rs:
            label = labels[_variant_key(r["meta"])]
            full = key + (f" [{label}]" if label else "")
            by_key.setdefault(full, (label, []))[1].append(r)
    out = []
    for key in sorted(by_key, key=nat_key):
        label, rs = by_key[key]
        rs = sorted(rs, key=lambda r: (r["meta"]["seed"], r["dir"]))
        m0 = rs[0]["meta"]
        g = {"key": key, "id": safe_name(key), "runs": rs, "experiment": m0["experiment"],
             "variant": label,
             "model": m0["model"], "metabolism_name": m0["metabolism_name"],
             "world_name": m0["world_name"], "command": m0["command"],
             "seeds": [r["meta"]["seed"] for r in rs], "warnings": []}
        for field in ("model", "metabolism_name", "world_name"):
            vals = sorted({r["meta"][field] for r in rs})
            if len(vals) > 1:
                g["warnings"].append(f"{key}: runs disagree on {field} ({', '.join(vals)}); "
                                     f"using '{m0[field]}'")
        if len(set(g["seeds"])) != len(g["seeds"]):
            g["warnings"].append(f"{key}: the same seed appears in several run folders")
        g["incomplete"] = [r["meta"]["seed"] for r in rs if not r["meta"]["completed"]]
        g["stats"] = group_stats(g)
        out.append(g)
    return out


def _pooled_shares(rs, key):
    """Mean over the seeds of a share vector (None if no run has it, or worlds differ)."""
    vals = [r["measures"][key] for r in rs if r["measures"][key] is not None]
    if not vals or any(r["names"] != rs[0]["names"] for r in rs):
        return None, None
    arr = np.array(vals)
    return arr.mean(axis=0), (arr.std(axis=0, ddof=1) if len(arr) > 1 else None)


def group_stats(g):
    rs = g["runs"]
    s = {}
    for k in ("mean_test_drive", "survival_k", "band_share", "test_near_any",
              "in_nearest"):
        s[k] = mean_std([r["measures"][k] for r in rs])
    for k in ("train_wall_time_s", "steps_per_second"):
        s[k] = mean_std([None if r["meta"]["command"] == "evaluate" else r["meta"][k]
                         for r in rs])
    s["survival_n"] = sorted({r["measures"]["survival_n"] for r in rs
                              if r["measures"]["survival_n"] is not None})
    for phase in ("train", "test"):
        s[f"{phase}_share"] = _pooled_shares(rs, f"{phase}_share")
        s[f"{phase}_near"] = _pooled_shares(rs, f"{phase}_near")
        mean = s[f"{phase}_share"][0]
        s[f"most_visited_{phase}"] = (most_visited(rs[0]["names"], mean)
                                      if mean is not None else None)
    return s


def grid_layout(groups):
    """The paper's layout: columns the metabolism, rows model-world."""
    cols = [m for m in METABOLISM_ORDER if any(g["metabolism_name"] == m for g in groups)]
    cols += sorted({g["metabolism_name"] for g in groups} - set(METABOLISM_ORDER), key=nat_key)

    def world_key(w):
        return (WORLD_ORDER.index(w) if w in WORLD_ORDER else len(WORLD_ORDER), nat_key(w))

    row_keys = sorted({(g["model"], g["world_name"]) for g in groups},
                      key=lambda k: (nat_key(k[0]), world_key(k[1])))
    cells = {}
    for g in groups:
        cells.setdefault(((g["model"], g["world_name"]), g["metabolism_name"]), []).append(g)
    rows, grid = [], {}
    for rk in row_keys:
        depth = max(len(cells.get((rk, c), [])) for c in cols)
        for k in range(depth):
            label = f"{rk[0]}-{rk[1]}" + (f" #{k + 1}" if k else "")
            for ci, c in enumerate(cols):
                lst = cells.get((rk, c), [])
                if k < len(lst):
                    grid[(len(rows), ci)] = lst[k]
            rows.append(label)
    return cols, rows, grid


def identical_results(groups):
    """Pairs of groups whose test.csv is identical, seed by seed: [{a, b, seeds (the
    identical ones), common (seeds both have), trace_same (test_trace.csv too, apart from
    the reward), behaviour_same (the same station and energy at every test step)}], for
    pairs identical in at least one seed."""
    out = []
    for i, ga in enumerate(groups):
        for gb in groups[i + 1:]:
            a = {r["meta"]["seed"]: r for r in ga["runs"] if r["test_digest"] is not None}
            b = {r["meta"]["seed"]: r for r in gb["runs"] if r["test_digest"] is not None}
            common = sorted(set(a) & set(b))
            same = [s for s in common if a[s]["test_digest"] == b[s]["test_digest"]]
            if not same:
                continue
            def all_same(key):
                return all(a[s][key] is not None and a[s][key] == b[s][key] for s in same)

            out.append({"a": ga["key"], "b": gb["key"], "seeds": same, "common": common,
                        "trace_same": all_same("trace_digest"),
                        "behaviour_same": all_same("behaviour_digest")})
    return out
