"""The paper's findings (findings.yaml, next to the report script) checked against the
runs: each check on each seed, then the fraction of seeds that agree.

A check's evaluation on one run gives a Verdict: agrees (True / False, or None when the
run cannot tell, e.g. a station the world does not have or a missing file), the measured
value, and a short text of what was measured.
"""
import os

import numpy as np

from .common import ReportError, fmt, mean_std
from .measures import range_key

FINDINGS_FILE = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                             "findings.yaml")
PHASES = ("train", "test")
KIND_PARAMS = {
    "share": {"phase", "stations", "at_least", "at_most", "each"},
    "near": {"phase", "stations", "at_least", "at_most", "each"},
    "top": {"phase", "stations", "ordered", "by"},
    "top_one_of": {"phase", "stations", "by"},
    "drive": {"ranges", "at_least", "at_most"},
    "mean_drive": {"lower_than"},
    "in_nearest": {"at_least", "at_most"},
    "same_stations_as": {"experiment", "at_least"},
    "trend": {"series", "direction"},
}
COMMON_KEYS = {"says", "kind"}


class Verdict:
    __slots__ = ("ok", "value", "text")

    def __init__(self, ok, value=None, text=""):
        self.ok, self.value, self.text = ok, value, text


# ----------------------------------------------------------------------------------------
# Loading and checking the findings file.

def load(path=FINDINGS_FILE):
    """The findings, checked; (None, reason) when they cannot be read (python3-yaml
    missing): the report then says the findings were not checked, and goes on."""
    try:
        import yaml
    except ImportError:
        return None, "the findings were not checked: python3-yaml is missing"
    try:
        with open(path, encoding="utf-8") as f:
            doc = yaml.safe_load(f)
    except FileNotFoundError:
        raise ReportError(f"{path}: file missing (the paper's findings)") from None
    except yaml.YAMLError as e:
        raise ReportError(f"{path}: malformed YAML ({e})") from None
    if not isinstance(doc, dict) or not isinstance(doc.get("experiments"), dict):
        raise ReportError(f"{path}: expected a mapping with 'experiments'")
    near = doc.get("near_cells", 2)
    if not isinstance(near, int) or near < 0:
        raise ReportError(f"{path}: near_cells should be an integer >= 0")
    spec = {"path": path, "near_cells": near, "experiments": {}, "identical": []}
    for exp, entry in doc["experiments"].items():
        where = f"{path}: experiments.{exp}"
        if not isinstance(entry, dict) or not isinstance(entry.get("checks"), list):
            raise ReportError(f"{where}: expected 'paper' and a list of 'checks'")
        checks = [_check_entry(c, f"{where}.checks[{i}]") for i, c in enumerate(entry["checks"])]
        spec["experiments"][str(exp)] = {"paper": str(entry.get("paper", "")).strip(),
                                         "checks": checks}
    for i, item in enumerate(doc.get("identical") or []):
        exps = item.get("experiments") if isinstance(item, dict) else None
        if not (isinstance(exps, list) and len(exps) == 2 and isinstance(item.get("why"), str)):
            raise ReportError(f"{path}: identical[{i}]: expected 'experiments' (two names) "
                              "and 'why'")
        spec["identical"].append({"experiments": [str(e) for e in exps],
                                  "why": item["why"].strip()})
    return spec, None


def _check_entry(c, where):
    if not isinstance(c, dict):
        raise ReportError(f"{where}: expected a mapping")
    kind = c.get("kind")
    if kind not in KIND_PARAMS:
        raise ReportError(f"{where}: kind '{kind}' is not one of {', '.join(KIND_PARAMS)}")
    if not isinstance(c.get("says"), str):
        raise ReportError(f"{where}: 'says' (the statement in words) missing")
    unknown = set(c) - KIND_PARAMS[kind] - COMMON_KEYS
    if unknown:
        raise ReportError(f"{where}: unknown key(s) {sorted(unknown)} for kind {kind}")
    if "phase" in KIND_PARAMS[kind] and c.get("phase") not in PHASES:
        raise ReportError(f"{where}: phase should be train or test")
    if "stations" in KIND_PARAMS[kind]:
        st = c.get("stations")
        if not (st == "all" or (isinstance(st, list) and st and all(isinstance(s, str)
                                                                    for s in st))):
            raise ReportError(f"{where}: stations should be a list of names or 'all'")
    if c.get("by", "inside") not in ("inside", "near"):
        raise ReportError(f"{where}: by should be inside or near")
    bounds = [k for k in ("at_least", "at_most") if k in c]
    if kind in ("share", "near", "drive", "in_nearest") and not bounds:
        raise ReportError(f"{where}: at_least or at_most needed")
    for k in bounds:
        if not isinstance(c[k], (int, float)) or not 0 <= c[k] <= 1:
            raise ReportError(f"{where}: {k} should be a share in [0, 1]")
    if kind == "drive":
        rs = c.get("ranges")
        ok = isinstance(rs, list) and rs and all(
            isinstance(r, list) and len(r) == 2 and isinstance(r[0], (int, float))
            and (isinstance(r[1], (int, float)) or r[1] == "max") for r in rs)
        if not ok:
            raise ReportError(f"{where}: ranges should be [[lo, hi], ...] (hi a number or max)")
        c = dict(c, ranges=[(float(lo), hi if hi == "max" else float(hi)) for lo, hi in rs])
    if kind == "mean_drive" and not isinstance(c.get("lower_than"), str):
        raise ReportError(f"{where}: lower_than (an experiment) needed")
    if kind == "same_stations_as" and not (isinstance(c.get("experiment"), str)
                                           and "at_least" in c):
        raise ReportError(f"{where}: experiment and at_least needed")
    if kind == "trend" and (c.get("series") not in ("reward", "reward_per_step", "steps")
                            or c.get("direction") not in ("down", "up")):
        raise ReportError(f"{where}: series (reward | reward_per_step | steps) and direction "
                          "(down | up) needed")
    return c


def drive_ranges(spec):
    """Every drive range the checks use (the workers measure exactly these)."""
    out = []
    for entry in (spec or {}).get("experiments", {}).values():
        for c in entry["checks"]:
            for r in c.get("ranges", []):
                if r not in out:
                    out.append(r)
    return out


# ----------------------------------------------------------------------------------------
# Evaluating one check on one run.

def _bounds(c, value):
    ok = True
    if "at_least" in c:
        ok = ok and value >= c["at_least"]
    if "at_most" in c:
        ok = ok and value <= c["at_most"]
    return ok


def _bound_text(c):
    parts = []
    if "at_least" in c:
        parts.append(f"≥ {100 * c['at_least']:g}%")
    if "at_most" in c:
        parts.append(f"≤ {100 * c['at_most']:g}%")
    return " and ".join(parts)


def _station_idx(c, names):
    """Indices of the check's stations in this run's world, or None if one is missing."""
    if c["stations"] == "all":
        return list(range(len(names)))
    if any(s not in names for s in c["stations"]):
        return None
    return [names.index(s) for s in c["stations"]]


def _shares(c, m, by):
    key = {("train", "inside"): "train_share", ("test", "inside"): "test_share",
           ("train", "near"): "train_near", ("test", "near"): "test_near"}[(c["phase"], by)]
    return m[key]


def _missing(what):
    return Verdict(None, None, f"not measurable: {what}")


def _share_like(c, m, names, by):
    shares = _shares(c, m, by)
    idx = _station_idx(c, names)
    if shares is None:
        return _missing(f"no {c['phase']} data")
    if idx is None:
        return _missing("a station the world does not have")
    label = "all stations" if c["stations"] == "all" else "+".join(c["stations"])
    if c.get("each"):
        vals = [float(shares[i]) for i in idx]
        text = ", ".join(f"{names[i]} {fmt(v, 'pct')}" for i, v in zip(idx, vals))
        return Verdict(all(_bounds(c, v) for v in vals), max(vals), text)
    if by == "near" and c["stations"] == "all":
        v = m[f"{c['phase']}_near_any"]  # near several stations at once counts once
    else:
        v = float(sum(shares[i] for i in idx))
    return Verdict(_bounds(c, v), v, f"{label} {fmt(v, 'pct')}")


def _ranking(shares, names):
    order = sorted(range(len(names)), key=lambda i: (-shares[i], i))
    return [names[i] for i in order], [float(shares[i]) for i in order]


def _top(c, m, names):
    shares = _shares(c, m, c.get("by", "inside"))
    if shares is None:
        return _missing(f"no {c['phase']} data")
    ranked, vals = _ranking(shares, names)
    k = len(c["stations"])
    got = ranked[:k]
    ok = got == c["stations"] if c.get("ordered") else sorted(got) == sorted(c["stations"])
    # A tie at the cut makes the answer depend on the order of the stations: say "no".
    if k < len(vals) and vals[k - 1] == vals[k]:
        ok = False
    text = ", ".join(f"{n} {fmt(v, 'pct')}" for n, v in zip(ranked[:k + 1], vals[:k + 1]))
    return Verdict(ok, vals[k - 1] if k <= len(vals) else None, text)


def _top_one_of(c, m, names):
    shares = _shares(c, m, c.get("by", "inside"))
    if shares is None:
        return _missing(f"no {c['phase']} data")
    ranked, vals = _ranking(shares, names)
    tie = len(vals) > 1 and vals[0] == vals[1]
    ok = ranked[0] in c["stations"] and not tie
    return Verdict(ok, vals[0], ", ".join(f"{n} {fmt(v, 'pct')}"
                                          for n, v in zip(ranked[:2], vals[:2])))


def _drive(c, m):
    if not m["drive_shares"]:
        return _missing("no test trace")
    v = sum(m["drive_shares"][range_key(lo, hi)] for lo, hi in c["ranges"])
    return Verdict(_bounds(c, v), v, f"{fmt(v, 'pct')} of the test steps")


def _in_nearest(c, m):
    v = m["in_nearest"]
    if v is None:
        return _missing("no test data")
    return Verdict(_bounds(c, v), v, f"{fmt(v, 'pct')} of the test steps "
                                     f"(nearest station most visited in "
                                     f"{fmt(m['tests_at_nearest'], 'pct')} of the tests)")


def _mean_drive(c, m, other):
    if other is None:
        return _missing(f"no {c['lower_than']} run with this seed")
    a, b = m["mean_test_drive"], other["measures"]["mean_test_drive"]
    if a is None or b is None:
        return _missing("no test data")
    return Verdict(a < b, a - b, f"{fmt(a, 'drive')} vs {c['lower_than']} {fmt(b, 'drive')}")


def _same_stations(c, m, other):
    if other is None:
        return _missing(f"no {c['experiment']} run with this seed")
    om = other["measures"]
    if m["dominant"] is None or om["dominant"] is None or len(m["dominant"]) != len(
            om["dominant"]):
        return _missing("test episodes differ")
    v = float(np.mean(m["dominant"] == om["dominant"]))
    return Verdict(_bounds(c, v), v, f"same station in {fmt(v, 'pct')} of the tests")


def _trend(c, m):
    d = m.get(f"{c['series']}_deciles")
    if d is None or len(d) < 10:
        return _missing("fewer than ten training episodes")
    late, mid = float(d[-1]), float(d[4])
    ok = late < mid if c["direction"] == "down" else late > mid
    return Verdict(ok, late - mid, f"last tenth {fmt(late, 'reward')} vs fifth tenth "
                                   f"{fmt(mid, 'reward')}")


def evaluate(c, run, other=None):
    m, names = run["measures"], run["names"]
    kind = c["kind"]
    if kind in ("share", "near"):
        if c["stations"] != "all" and _station_idx(c, names) is None:
            return _missing("a station the world does not have")
        return _share_like(c, m, names, "inside" if kind == "share" else "near")
    if kind in ("top", "top_one_of"):
        if _station_idx(c, names) is None:
            return _missing("a station the world does not have")
        return _top(c, m, names) if kind == "top" else _top_one_of(c, m, names)
    if kind == "drive":
        return _drive(c, m)
    if kind == "in_nearest":
        return _in_nearest(c, m)
    if kind == "mean_drive":
        return _mean_drive(c, m, other)
    if kind == "same_stations_as":
        return _same_stations(c, m, other)
    return _trend(c, m)


# ----------------------------------------------------------------------------------------
# Over the seeds of a group.

def _other_experiment(c):
    return c.get("lower_than") or (c["experiment"] if c["kind"] == "same_stations_as" else None)


def check_group(g, spec, runs_by_key):
    """Rows for the group's experiment: one per check, with per-seed verdicts.
    runs_by_key: {(experiment, command, seed): run} for the cross-experiment checks."""
    entry = (spec or {}).get("experiments", {}).get(g["experiment"])
    if entry is None:
        return None
    rows = []
    for c in entry["checks"]:
        other_exp = _other_experiment(c)
        per_seed = []
        for r in g["runs"]:
            other = (runs_by_key.get((other_exp, g["command"], r["meta"]["seed"]))
                     if other_exp else None)
            per_seed.append((r["meta"]["seed"], evaluate(c, r, other)))
        measured = [v for _, v in per_seed if v.ok is not None]
        k = sum(1 for v in measured if v.ok)
        n = len(measured)
        mark = ("not checked" if n == 0 else "agrees" if k == n
                else "disagrees" if k == 0 else "mixed")
        rows.append({"check": c, "says": c["says"], "per_seed": per_seed, "agree": k, "n": n,
                     "mark": mark, "head": _head(c, g, per_seed), "bound": _bound_text(c)})
    return {"paper": entry["paper"], "rows": rows}


def _head(c, g, per_seed):
    """What the runs show, over the seeds, in one line (each seed's own text is listed
    beside it on the page)."""
    vals = [v.value for _, v in per_seed if v.ok is not None and v.value is not None]
    if not vals:
        return "–"
    mean, std, _ = mean_std(vals)
    kind = c["kind"]
    if kind in ("top", "top_one_of"):
        key = {("train", "inside"): "train_share", ("test", "inside"): "test_share",
               ("train", "near"): "train_near", ("test", "near"): "test_near"}[
                   (c["phase"], c.get("by", "inside"))]
        shares = [r["measures"][key] for r in g["runs"] if r["measures"][key] is not None]
        names = g["runs"][0]["names"]
        if not shares or any(r["names"] != names for r in g["runs"]):
            return "–"
        ranked, v = _ranking(np.mean(shares, axis=0), names)
        where = "inside" if c.get("by", "inside") == "inside" else "near"
        return (f"mean {where}-share over the seeds: "
                + ", ".join(f"{n} {fmt(x, 'pct')}" for n, x in zip(ranked, v)))
    pm = "" if std is None else " ± {}"
    if kind == "mean_drive":
        return f"difference {fmt(mean, 'drive')}" + (pm.format(fmt(std, "drive")) if pm else "")
    if kind == "trend":
        return (f"last minus fifth tenth {fmt(mean, 'reward')}"
                + (pm.format(fmt(std, "reward")) if pm else ""))
    return fmt(mean, "pct") + (f" ± {100 * std:.1f} points" if std is not None else "")
