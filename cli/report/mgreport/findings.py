"""The paper's findings (findings.yaml, next to the report script) checked against the
runs (docs/figures.md, "The paper's findings, checked").

Two sorts of statement:
  - per experiment: each check is evaluated on each seed (a Verdict: agrees True / False,
    or None when the run cannot tell, the measured value, a short text), then the fraction
    of seeds that agree, its Wilson 95% interval and the verdict rule over the seeds;
  - comparisons across experiments: the seed means of a quantity, the Welch 95% interval
    of their difference, and a verdict from where that interval lies.
Claims the model satisfies for any policy, or for none, are `not_scored`: listed with the
arithmetic, never given a verdict. Every row carries the protocol of its runs and a caveat
when that protocol is not the paper's full one.
"""
import math
import os

import numpy as np

from .common import ReportError, fmt, mean_std

FINDINGS_FILE = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                             "findings.yaml")
PHASES = ("train", "test")
BOUNDS = ("at_least", "at_most", "more_than")
KIND_PARAMS = {
    "share": {"phase", "stations", "each", *BOUNDS},
    "near": {"phase", "stations", "each", *BOUNDS},
    "top": {"phase", "stations", "ordered", "by"},
    "top_one_of": {"phase", "stations", "by"},
    "test_drive": {"ranges", *BOUNDS},
    "in_nearest": set(BOUNDS),
    "same_stations_as": {"experiment", "at_least"},
    "trend": {"series", "direction"},
    "onset": {"near", "tolerance", "at_least"},
    "converged": {"tolerance"},
    "plateau": {"span", "tolerance"},
    "not_scored": {"arithmetic", "phase"},
}
COMMON_KEYS = {"says", "kind", "id", "quote", "claim", "quote_status", "reason", "note"}
COMPARISON_KEYS = {"id", "experiments", "says", "quote", "claim", "quote_status", "reason",
                   "quantity", "relation", "margin", "note"}
QUANTITIES = {
    "drive_distance": "mean distance of the per-test mean drive from the band [0, 1) "
                      "(test.csv mean_drive)",
    "mean_test_drive": "mean of the per-test mean drives (test.csv mean_drive)",
    "late_reward": "mean per-episode reward over the second half of training (train.csv)",
    "reward_spread": "mean within-window std of the per-episode reward over the second half "
                     "of training (train.csv, the smoothing windows)",
    "final_reward": "mean per-episode reward over the last tenth of training (train.csv)",
}
RELATIONS = {"less": 2, "greater": 2, "between": 3, "similar": 2, "increasing": 2,
             "highest": 2}  # the least number of experiments
FULL_PROTOCOL = {"episodes": 25000, "max_steps": 5000, "test_episodes": 50,
                 "test_max_steps": 8000}
Z95 = 1.959963984540054
# Two-sided 95% quantiles of Student's t, df 1..30 (beyond: the normal's).
T95 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179,
       2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
       2.060, 2.056, 2.052, 2.048, 2.045, 2.042]
VERDICTS = ("agrees", "mixed", "disagrees", "not scored", "not checked")


class Verdict:
    __slots__ = ("ok", "value", "text")

    def __init__(self, ok, value=None, text=""):
        self.ok, self.value, self.text = ok, value, text


# ----------------------------------------------------------------------------------------
# Statistics.

def wilson(k, n, z=Z95):
    """Wilson score interval of k successes in n trials ((lo, hi); None when n is 0)."""
    if n <= 0:
        return None
    p = k / n
    den = 1 + z * z / n
    centre = (p + z * z / (2 * n)) / den
    half = z / den * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return max(0.0, centre - half), min(1.0, centre + half)


def t95(df):
    if df < 1:
        return T95[0]
    return T95[int(math.floor(df)) - 1] if df < len(T95) + 1 else Z95


def welch(a, b):
    """(difference of means a - b, (lo, hi) its Welch 95% interval); the interval is None
    when either side has fewer than two values."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    d = float(a.mean() - b.mean())
    if len(a) < 2 or len(b) < 2:
        return d, None
    va, vb = a.var(ddof=1) / len(a), b.var(ddof=1) / len(b)
    se = math.sqrt(va + vb)
    if se == 0:
        return d, (d, d)
    df = (va + vb) ** 2 / (va ** 2 / (len(a) - 1) + vb ** 2 / (len(b) - 1))
    h = t95(df) * se
    return d, (d - h, d + h)


def verdict_of(k, n, rule):
    """The verdict rule over the seeds (docs/figures.md): agrees when the fraction of the
    measured seeds that agree is at least rule['agrees_at_least'], disagrees when it is at
    most rule['disagrees_at_most'], mixed in between."""
    if n == 0:
        return "not checked"
    f = k / n
    if f >= rule["agrees_at_least"] - 1e-12:
        return "agrees"
    if f <= rule["disagrees_at_most"] + 1e-12:
        return "disagrees"
    return "mixed"


def protocol_of(runs, full):
    """The runs' protocol (run.json), whether it is the paper's full one, and the caveat
    shown beside every verdict when it is not."""
    keys = ("episodes", "max_steps", "test_episodes", "test_max_steps")
    seen = sorted({tuple(r["meta"][k] for k in keys) for r in runs})
    if not seen:
        return {"full": None, "caveat": ""}
    p = dict(zip(keys, seen[0]))
    p["full"] = len(seen) == 1 and all(p[k] == full[k] for k in keys)
    if len(seen) > 1:
        p["caveat"] = "the seeds ran different protocols"
    elif not p["full"]:
        p["caveat"] = (f"shortened protocol: {p['episodes']:,} of {full['episodes']:,} "
                       f"episodes, ≤ {p['max_steps']:,} of {full['max_steps']:,} steps; "
                       f"{p['test_episodes']} of {full['test_episodes']} tests, "
                       f"≤ {p['test_max_steps']:,} of {full['test_max_steps']:,} steps: "
                       "not the paper's protocol")
    else:
        p["caveat"] = ""
    return p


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
    spec = {"path": path, "experiments": {}, "identical": [], "comparisons": []}
    for key, default in (("near_cells", 2), ("smoothing_window", 100), ("onset_run", 10)):
        v = doc.get(key, default)
        if not isinstance(v, int) or isinstance(v, bool) or v < (0 if key == "near_cells"
                                                                   else 1):
            raise ReportError(f"{path}: {key} should be an integer >= "
                              f"{0 if key == 'near_cells' else 1}")
        spec[key] = v
    level = doc.get("onset_level", 0.2)
    if not isinstance(level, (int, float)) or not 0 < level < 1:
        raise ReportError(f"{path}: onset_level should be a number in (0, 1)")
    spec["onset_level"] = float(level)
    full = doc.get("full_protocol", FULL_PROTOCOL)
    if not (isinstance(full, dict) and set(full) == set(FULL_PROTOCOL)
            and all(isinstance(v, int) and v > 0 for v in full.values())):
        raise ReportError(f"{path}: full_protocol should give episodes, max_steps, "
                          "test_episodes and test_max_steps (integers > 0)")
    spec["full_protocol"] = dict(full)
    rule = doc.get("verdict", {"agrees_at_least": 0.8, "disagrees_at_most": 0.2})
    if not (isinstance(rule, dict) and set(rule) == {"agrees_at_least", "disagrees_at_most"}
            and all(isinstance(v, (int, float)) and 0 <= v <= 1 for v in rule.values())
            and rule["disagrees_at_most"] < rule["agrees_at_least"]):
        raise ReportError(f"{path}: verdict should give agrees_at_least and "
                          "disagrees_at_most (shares, the second below the first)")
    spec["verdict"] = {k: float(v) for k, v in rule.items()}
    for exp, entry in doc["experiments"].items():
        where = f"{path}: experiments.{exp}"
        if not isinstance(entry, dict) or not isinstance(entry.get("statements"), list):
            raise ReportError(f"{where}: expected 'paper' and a list of 'statements'")
        checks = [_check_entry(c, f"{where}.statements[{i}]")
                  for i, c in enumerate(entry["statements"])]
        ids = [c["id"] for c in checks]
        if len(set(ids)) != len(ids):
            raise ReportError(f"{where}: statement ids repeat ({', '.join(ids)})")
        spec["experiments"][str(exp)] = {"paper": str(entry.get("paper", "")).strip(),
                                         "checks": checks}
    for i, c in enumerate(doc.get("comparisons") or []):
        spec["comparisons"].append(_comparison_entry(c, f"{path}: comparisons[{i}]"))
    ids = [c["id"] for c in spec["comparisons"]]
    if len(set(ids)) != len(ids):
        raise ReportError(f"{path}: comparisons: ids repeat")
    for i, item in enumerate(doc.get("identical") or []):
        exps = item.get("experiments") if isinstance(item, dict) else None
        if not (isinstance(exps, list) and len(exps) == 2 and isinstance(item.get("why"), str)):
            raise ReportError(f"{path}: identical[{i}]: expected 'experiments' (two names) "
                              "and 'why'")
        spec["identical"].append({"experiments": [str(e) for e in exps],
                                  "why": item["why"].strip()})
    return spec, None


def _words(c, where):
    """The paper's words (quote) or a paraphrase (claim), and which it is."""
    if not isinstance(c.get("says"), str):
        raise ReportError(f"{where}: 'says' (the statement in words) missing")
    if not isinstance(c.get("id"), str) or not c["id"]:
        raise ReportError(f"{where}: 'id' (the statement's name) missing")
    if not (isinstance(c.get("quote"), str) or isinstance(c.get("claim"), str)):
        raise ReportError(f"{where}: 'quote' (the paper's words) or 'claim' (a paraphrase) "
                          "needed")
    if not isinstance(c.get("quote_status"), str):
        raise ReportError(f"{where}: 'quote_status' needed (what the quote or claim is)")
    if c["kind"] != "not_scored" and not isinstance(c.get("reason"), str):
        raise ReportError(f"{where}: 'reason' (why this threshold) missing")


def _check_entry(c, where):
    if not isinstance(c, dict):
        raise ReportError(f"{where}: expected a mapping")
    kind = c.get("kind")
    if kind not in KIND_PARAMS:
        raise ReportError(f"{where}: kind '{kind}' is not one of {', '.join(KIND_PARAMS)}")
    _words(c, where)
    unknown = set(c) - KIND_PARAMS[kind] - COMMON_KEYS
    if unknown:
        raise ReportError(f"{where}: unknown key(s) {sorted(unknown)} for kind {kind}")
    if kind in ("share", "near", "top", "top_one_of") and c.get("phase") not in PHASES:
        raise ReportError(f"{where}: phase should be train or test")
    if "stations" in KIND_PARAMS[kind]:
        st = c.get("stations")
        if not (st == "all" or (isinstance(st, list) and st and all(isinstance(s, str)
                                                                    for s in st))):
            raise ReportError(f"{where}: stations should be a list of names or 'all'")
    if c.get("by", "inside") not in ("inside", "near"):
        raise ReportError(f"{where}: by should be inside or near")
    bounds = [k for k in BOUNDS if k in c]
    if kind in ("share", "near", "test_drive", "in_nearest") and not bounds:
        raise ReportError(f"{where}: at_least, at_most or more_than needed")
    for k in bounds:
        if not isinstance(c[k], (int, float)) or not 0 <= c[k] <= 1:
            raise ReportError(f"{where}: {k} should be a share in [0, 1]")
    if kind == "test_drive":
        rs = c.get("ranges")
        ok = isinstance(rs, list) and rs and all(
            isinstance(r, list) and len(r) == 2 and isinstance(r[0], (int, float))
            and (isinstance(r[1], (int, float)) or r[1] == "max") for r in rs)
        if not ok:
            raise ReportError(f"{where}: ranges should be [[lo, hi], ...] (hi a number or max)")
        c = dict(c, ranges=[(float(lo), hi if hi == "max" else float(hi)) for lo, hi in rs])
    if kind == "same_stations_as" and not (isinstance(c.get("experiment"), str)
                                           and "at_least" in c):
        raise ReportError(f"{where}: experiment and at_least needed")
    if kind == "trend" and (c.get("series") not in ("reward", "reward_per_step", "steps")
                            or c.get("direction") not in ("down", "not_down", "up")):
        raise ReportError(f"{where}: series (reward | reward_per_step | steps) and direction "
                          "(down | not_down | up) needed")
    if kind == "onset" and not (("near" in c and "tolerance" in c and "at_least" not in c)
                                or ("at_least" in c and "near" not in c)):
        raise ReportError(f"{where}: onset needs near and tolerance, or at_least")
    for k in ("near", "tolerance"):
        if k in c and not (isinstance(c[k], (int, float)) and 0 <= c[k] <= 1):
            raise ReportError(f"{where}: {k} should be a fraction in [0, 1]")
    if kind in ("converged", "plateau") and "tolerance" not in c:
        raise ReportError(f"{where}: tolerance needed")
    if kind == "plateau":
        sp = c.get("span")
        if not (isinstance(sp, list) and len(sp) == 2
                and all(isinstance(x, (int, float)) for x in sp) and 0 <= sp[0] < sp[1] <= 1):
            raise ReportError(f"{where}: span should be [from, to], fractions of the training")
    if kind == "not_scored" and not isinstance(c.get("arithmetic"), str):
        raise ReportError(f"{where}: arithmetic (why it is not scored) missing")
    return c


def _comparison_entry(c, where):
    if not isinstance(c, dict):
        raise ReportError(f"{where}: expected a mapping")
    c = dict(c, kind="compare")
    _words(c, where)
    unknown = set(c) - COMPARISON_KEYS - {"kind"}
    if unknown:
        raise ReportError(f"{where}: unknown key(s) {sorted(unknown)}")
    if c.get("quantity") not in QUANTITIES:
        raise ReportError(f"{where}: quantity should be one of {', '.join(QUANTITIES)}")
    rel = c.get("relation")
    if rel not in RELATIONS:
        raise ReportError(f"{where}: relation should be one of {', '.join(RELATIONS)}")
    exps = c.get("experiments")
    if not (isinstance(exps, list) and all(isinstance(x, str) for x in exps)
            and len(exps) >= RELATIONS[rel] and len(set(exps)) == len(exps)):
        raise ReportError(f"{where}: experiments should name at least {RELATIONS[rel]} "
                          "distinct experiments")
    if rel in ("less", "greater", "similar") and len(exps) != 2:
        raise ReportError(f"{where}: {rel} compares exactly two experiments")
    if rel == "between" and len(exps) != 3:
        raise ReportError(f"{where}: between needs three experiments [x, a, b]")
    if rel == "similar" and not (isinstance(c.get("margin"), (int, float)) and c["margin"] > 0):
        raise ReportError(f"{where}: similar needs a margin > 0")
    return c


def drive_ranges(spec):
    """The per-step drive ranges the workers measure besides the band (none: every drive
    statement is per test)."""
    return []


# ----------------------------------------------------------------------------------------
# What each kind measures, in words (the phase and the quantity of the paper's evidence).

def phase_of(c):
    if c["kind"] in ("share", "near", "top", "top_one_of"):
        return "training" if c["phase"] == "train" else "test"
    if c["kind"] in ("trend", "onset", "converged", "plateau"):
        return "training"
    if c["kind"] == "not_scored":
        return "training" if c.get("phase") == "train" else "test"
    if c["kind"] == "compare":
        return "training" if c["quantity"] in ("late_reward", "reward_spread",
                                                "final_reward") else "test"
    return "test"


def quantity_of(c, spec):
    k = c["kind"]
    window = f"means over windows of {spec.get('smoothing_window', 100)} episodes"
    if k in ("share", "near", "top", "top_one_of"):
        src = ("train_station_visits.csv" if c["phase"] == "train" else "test.csv visits")
        by = "near" if k == "near" or c.get("by") == "near" else "inside"
        if by == "near":
            src = "train_visits.csv" if c["phase"] == "train" else "test_trace.csv"
            return (f"share of the {phase_of(c)} steps within {spec.get('near_cells', 2)} "
                    f"cells of each station ({src}), per seed")
        return f"share of the {phase_of(c)} steps inside each station ({src}), per seed"
    if k == "test_drive":
        return "per-test mean drive (test.csv mean_drive): the share of the tests in range"
    if k == "in_nearest":
        return "share of the test steps inside the station nearest the start (test.csv)"
    if k == "same_stations_as":
        return (f"most-visited station of each test (test.csv) against {c['experiment']}'s, "
                "same seed and start")
    if k == "trend":
        return f"per-episode {c['series'].replace('_', ' ')} (train.csv), tenths of training"
    if k in ("onset", "converged", "plateau"):
        return f"per-episode reward (train.csv), {window}"
    if k == "compare":
        return QUANTITIES[c["quantity"]] + "; seed means, Welch 95% interval"
    return "–"


def _range_text(ranges):
    return " or ".join(f"[{lo:g}, {'max' if hi == 'max' else f'{hi:g}'})" if hi != "max"
                       else f"[{lo:g}, max]" for lo, hi in ranges)


def threshold_of(c, spec):
    """The statement's test in words (derived from its parameters, so it cannot drift)."""
    k = c["kind"]
    b = _bound_text(c)
    if k in ("share", "near"):
        what = "all stations" if c["stations"] == "all" else "+".join(c["stations"])
        return f"{what}{' each' if c.get('each') else ''} {b}"
    if k == "top":
        return (f"the {len(c['stations'])} largest {c.get('by', 'inside')}-shares are "
                + ("in this order " if c.get("ordered") else "") + ", ".join(c["stations"]))
    if k == "top_one_of":
        return f"the largest {c.get('by', 'inside')}-share is {' or '.join(c['stations'])}"
    if k == "test_drive":
        return f"tests with mean drive in {_range_text(c['ranges'])} {b}"
    if k == "in_nearest":
        return f"test steps inside the nearest station {b}"
    if k == "same_stations_as":
        return f"same most-visited station {b} of the tests"
    if k == "trend":
        rel = {"down": "<", "not_down": "≥", "up": ">"}[c["direction"]]
        return f"mean of the last tenth {rel} mean of the fifth tenth"
    if k == "onset":
        crit = (f"first window after the low point from which {spec.get('onset_run', 10)} "
                f"windows in a row exceed the low + {100 * spec.get('onset_level', 0.2):g}% of "
                "the rise to the last tenth")
        if "near" in c:
            return (f"onset within {100 * c['tolerance']:g}% of training of "
                    f"{100 * c['near']:g}% ({crit})")
        return f"onset at {100 * c['at_least']:g}% of training or later ({crit})"
    if k == "converged":
        return (f"|last tenth − ninth tenth| ≤ {100 * c['tolerance']:g}% of the smoothed "
                "curve's range")
    if k == "plateau":
        return (f"1,000-episode block means from {100 * c['span'][0]:g}% to "
                f"{100 * c['span'][1]:g}% of training within {100 * c['tolerance']:g}% of the "
                "smoothed curve's range (blocks of ten windows)")
    if k == "compare":
        ex, rel = c["experiments"], c["relation"]
        if rel == "less":
            return f"{ex[0]} < {ex[1]}: the interval of the difference below 0"
        if rel == "greater":
            return f"{ex[0]} > {ex[1]}: the interval of the difference above 0"
        if rel == "between":
            return f"{ex[0]} between {ex[1]} and {ex[2]}: both intervals resolved"
        if rel == "similar":
            return f"|{ex[0]} − {ex[1]}|: the interval inside ±{c.get('margin', 0):g}"
        if rel == "increasing":
            return " < ".join(ex) + ": each interval below 0"
        return f"{ex[0]} above each of the others: each interval above 0"
    return "not scored"


# ----------------------------------------------------------------------------------------
# Evaluating one check on one run.

def _bounds(c, value):
    ok = True
    if "at_least" in c:
        ok = ok and value >= c["at_least"]
    if "at_most" in c:
        ok = ok and value <= c["at_most"]
    if "more_than" in c:
        ok = ok and value > c["more_than"]
    return ok


def _bound_text(c):
    parts = []
    if "at_least" in c:
        parts.append(f"≥ {100 * c['at_least']:g}%")
    if "at_most" in c:
        parts.append(f"≤ {100 * c['at_most']:g}%")
    if "more_than" in c:
        parts.append(f"> {100 * c['more_than']:g}%")
    return " and ".join(parts)


def _station_idx(c, names):
    """Indices of the check's stations in this run's world, or None if one is missing."""
    if c["stations"] == "all":
        return list(range(len(names)))
    if any(s not in names for s in c["stations"]):
        return None
    return [names.index(s) for s in c["stations"]]


def _share_key(c, by):
    return {("train", "inside"): "train_share", ("test", "inside"): "test_share",
            ("train", "near"): "train_near", ("test", "near"): "test_near"}[(c["phase"], by)]


def _missing(what):
    return Verdict(None, None, f"not measurable: {what}")


def _share_like(c, m, names, by):
    shares = m[_share_key(c, by)]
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
    shares = m[_share_key(c, c.get("by", "inside"))]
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
    shares = m[_share_key(c, c.get("by", "inside"))]
    if shares is None:
        return _missing(f"no {c['phase']} data")
    ranked, vals = _ranking(shares, names)
    tie = len(vals) > 1 and vals[0] == vals[1]
    ok = ranked[0] in c["stations"] and not tie
    return Verdict(ok, vals[0], ", ".join(f"{n} {fmt(v, 'pct')}"
                                          for n, v in zip(ranked[:2], vals[:2])))


def in_ranges(drives, ranges, drive_max):
    """Boolean per value: inside one of the [lo, hi) ranges (hi 'max': drive_max included)."""
    d = np.asarray(drives, float)
    inside = np.zeros(len(d), dtype=bool)
    for lo, hi in ranges:
        inside |= (d >= lo) & ((d <= drive_max + 1e-9) if hi == "max" else (d < hi))
    return inside


def _test_drive(c, m):
    d = m.get("test_drives")
    if d is None or not len(d):
        return _missing("no test.csv")
    inside = in_ranges(d, c["ranges"], m.get("drive_max", 20.0))
    v = float(inside.mean())
    mean = fmt(float(np.mean(d)), "drive")
    return Verdict(_bounds(c, v), v, f"{int(inside.sum())} of {len(d)} tests "
                                     f"({fmt(v, 'pct')}); mean drive {mean}")


def _in_nearest(c, m):
    v = m["in_nearest"]
    if v is None:
        return _missing("no test data")
    return Verdict(_bounds(c, v), v, f"{fmt(v, 'pct')} of the test steps "
                                     f"(nearest station most visited in "
                                     f"{fmt(m['tests_at_nearest'], 'pct')} of the tests)")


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
    ok = {"down": late < mid, "not_down": late >= mid, "up": late > mid}[c["direction"]]
    return Verdict(ok, late - mid, f"last tenth {fmt(late, 'reward')} vs fifth tenth "
                                   f"{fmt(mid, 'reward')}")


def _curve(m):
    w = m.get("reward_windows")
    return None if w is None or len(w) < 10 else np.asarray(w, float)


def onset_window(w, level, run):
    """Index of the onset window of a smoothed curve (None when it never rises): the rise
    starts from the curve's low point (the lowest mean of `run` consecutive windows, so
    that a curve that first falls is not said to learn at episode 0) and ends at the mean
    of its last tenth; the onset is the first window after the low point from which `run`
    windows in a row are above low + level x (last - low)."""
    n = len(w)
    run = max(1, min(run, n))
    tenth = max(1, n // 10)
    last = float(np.mean(w[-tenth:]))
    runs = np.convolve(w, np.ones(run) / run, mode="valid")  # runs[i]: mean of w[i:i+run]
    low_at = int(np.argmin(runs))
    low = float(runs[low_at])
    if last - low <= 1e-9 * max(1.0, abs(last), abs(low)):  # no rise (rounding apart)
        return None
    above = w > low + level * (last - low)
    for i in range(low_at, n - run + 1):
        if above[i:i + run].all():
            return i
    return None


def _onset(c, m, spec):
    w = _curve(m)
    if w is None:
        return _missing("fewer than ten smoothing windows")
    i = onset_window(w, spec.get("onset_level", 0.2), spec.get("onset_run", 10))
    if i is None:
        return Verdict(False, None, "the smoothed reward does not rise")
    frac = i / len(w)
    ep = i * m["smoothing_window"]
    if "near" in c:
        ok = abs(frac - c["near"]) <= c["tolerance"] + 1e-12
    else:
        ok = frac >= c["at_least"] - 1e-12
    return Verdict(ok, frac, f"onset at episode {ep:,} ({fmt(frac, 'pct')} of training)")


def _converged(c, m):
    w = _curve(m)
    d = m.get("reward_deciles")
    if w is None or d is None or len(d) < 10:
        return _missing("fewer than ten smoothing windows")
    rng = float(w.max() - w.min())
    diff = abs(float(d[-1]) - float(d[-2]))
    v = diff / rng if rng > 0 else 0.0
    return Verdict(v <= c["tolerance"] + 1e-12, v,
                   f"|last − ninth tenth| {fmt(diff, 'reward')} = {fmt(v, 'pct')} of the range")


def _plateau(c, m):
    w = _curve(m)
    if w is None:
        return _missing("fewer than ten smoothing windows")
    n = len(w)
    a, b = int(round(c["span"][0] * n)), int(round(c["span"][1] * n))
    block = max(1, n // 25)  # ten windows of 100 at the full protocol
    seg = w[a:b]
    blocks = [seg[i:i + block].mean() for i in range(0, len(seg) - block + 1, block)]
    if len(blocks) < 2:
        return _missing("the span holds fewer than two blocks")
    rng = float(w.max() - w.min())
    spread = float(max(blocks) - min(blocks))
    v = spread / rng if rng > 0 else 0.0
    win = m["smoothing_window"]
    return Verdict(v <= c["tolerance"] + 1e-12, v,
                   f"episodes {a * win:,}–{b * win:,}: block means within "
                   f"{fmt(spread, 'reward')} = {fmt(v, 'pct')} of the range")


def evaluate(c, run, other=None, spec=None):
    m, names = run["measures"], run["names"]
    spec = spec or {}
    kind = c["kind"]
    if kind in ("share", "near"):
        if c["stations"] != "all" and _station_idx(c, names) is None:
            return _missing("a station the world does not have")
        return _share_like(c, m, names, "inside" if kind == "share" else "near")
    if kind in ("top", "top_one_of"):
        if _station_idx(c, names) is None:
            return _missing("a station the world does not have")
        return _top(c, m, names) if kind == "top" else _top_one_of(c, m, names)
    if kind == "test_drive":
        return _test_drive(c, m)
    if kind == "in_nearest":
        return _in_nearest(c, m)
    if kind == "same_stations_as":
        return _same_stations(c, m, other)
    if kind == "onset":
        return _onset(c, m, spec)
    if kind == "converged":
        return _converged(c, m)
    if kind == "plateau":
        return _plateau(c, m)
    return _trend(c, m)


# ----------------------------------------------------------------------------------------
# Over the seeds of a group.

def _words_of(c):
    return {"quote": c.get("quote"), "claim": c.get("claim"),
            "quote_status": c["quote_status"], "reason": c.get("reason"),
            "note": c.get("note")}


def check_group(g, spec, runs_by_key):
    """Rows for the group's experiment: one per statement, with per-seed verdicts.
    runs_by_key: {(experiment, command, variant, seed): run} for same_stations_as."""
    entry = (spec or {}).get("experiments", {}).get(g["experiment"])
    if entry is None:
        return None
    rule = spec.get("verdict", {"agrees_at_least": 0.8, "disagrees_at_most": 0.2})
    protocol = protocol_of(g["runs"], spec.get("full_protocol", FULL_PROTOCOL))
    rows = []
    for c in entry["checks"]:
        row = {"check": c, "id": c["id"], "says": c["says"], "phase": phase_of(c),
               "quantity": quantity_of(c, spec), "threshold": threshold_of(c, spec),
               "protocol": protocol, **_words_of(c)}
        if c["kind"] == "not_scored":
            row.update(per_seed=[], agree=0, n=0, fraction=None, interval=None,
                       mark="not scored", head="not scored: " + c["arithmetic"].strip(),
                       bound="", arithmetic=c["arithmetic"].strip())
            rows.append(row)
            continue
        per_seed = []
        for r in g["runs"]:
            other = None
            if c["kind"] == "same_stations_as":
                other = runs_by_key.get((c["experiment"], g["command"], g.get("variant", ""),
                                         r["meta"]["seed"])) or runs_by_key.get(
                    (c["experiment"], g["command"], "", r["meta"]["seed"]))
            per_seed.append((r["meta"]["seed"], evaluate(c, r, other, spec)))
        measured = [v for _, v in per_seed if v.ok is not None]
        k = sum(1 for v in measured if v.ok)
        n = len(measured)
        row.update(per_seed=per_seed, agree=k, n=n, fraction=(k / n if n else None),
                   interval=wilson(k, n), mark=verdict_of(k, n, rule),
                   head=_head(c, g, per_seed), bound=threshold_of(c, spec))
        rows.append(row)
    return {"paper": entry["paper"], "rows": rows, "protocol": protocol}


def _head(c, g, per_seed):
    """What the runs show, over the seeds, in one line (each seed's own text is listed
    beside it on the page)."""
    vals = [v.value for _, v in per_seed if v.ok is not None and v.value is not None]
    if not vals:
        return "–"
    mean, std, _ = mean_std(vals)
    kind = c["kind"]
    if kind in ("top", "top_one_of"):
        key = _share_key(c, c.get("by", "inside"))
        shares = [r["measures"][key] for r in g["runs"] if r["measures"][key] is not None]
        names = g["runs"][0]["names"]
        if not shares or any(r["names"] != names for r in g["runs"]):
            return "–"
        ranked, v = _ranking(np.mean(shares, axis=0), names)
        where = "inside" if c.get("by", "inside") == "inside" else "near"
        phase = "training" if c["phase"] == "train" else "test"
        return (f"mean {phase} {where}-share over the seeds: "
                + ", ".join(f"{n} {fmt(x, 'pct')}" for n, x in zip(ranked, v)))
    pm = "" if std is None else " ± {}"
    if kind == "trend":
        return (f"last minus fifth tenth {fmt(mean, 'reward')}"
                + (pm.format(fmt(std, "reward")) if pm else ""))
    if kind == "onset":
        return "onset at " + fmt(mean, "pct") + " of training" + (
            f" ± {100 * std:.1f} points" if std is not None else "")
    if kind == "test_drive":
        return "share of the tests in range " + fmt(mean, "pct") + (
            f" ± {100 * std:.1f} points" if std is not None else "")
    return fmt(mean, "pct") + (f" ± {100 * std:.1f} points" if std is not None else "")


# ----------------------------------------------------------------------------------------
# Comparisons across experiments.

def _resolved(iv, side):
    """'yes' when the interval lies on `side` of 0 (below: -1, above: +1), 'no' when on
    the other side, 'open' when it holds 0 or there is none."""
    if iv is None:
        return "open"
    lo, hi = iv
    if (side < 0 and hi < 0) or (side > 0 and lo > 0):
        return "yes"
    if (side < 0 and lo > 0) or (side > 0 and hi < 0):
        return "no"
    return "open"


def check_comparisons(groups, spec):
    """One row per comparison: each experiment's seeds and values, the differences with
    their Welch 95% intervals, the verdict (agrees: every interval resolved the paper's
    way; disagrees: one resolved the other way; mixed otherwise; not checked without two
    seeds of each)."""
    if not spec:
        return []
    by_exp = {}
    for g in groups:
        if g["command"] == "run":
            by_exp.setdefault(g["experiment"], []).append(g)
    rows = []
    for c in spec.get("comparisons", []):
        q = c["quantity"]
        row = {"check": c, "id": c["id"], "says": c["says"], "phase": phase_of(c),
               "quantity": quantity_of(c, spec), "threshold": threshold_of(c, spec),
               "experiments": list(c["experiments"]), **_words_of(c), "values": {},
               "differences": [], "mark": "not checked", "head": "–", "bound": ""}
        why = None
        gs = []
        for ex in c["experiments"]:
            lst = by_exp.get(ex, [])
            if not lst:
                why = f"no {ex} run"
                break
            if len(lst) > 1:
                why = f"{ex} has several variants: compare them by hand"
                break
            gs.append(lst[0])
        if why is None:
            for ex, g in zip(c["experiments"], gs):
                vals = [(r["meta"]["seed"], r["measures"].get(q)) for r in g["runs"]]
                vals = [(s, float(v)) for s, v in vals if v is not None]
                row["values"][ex] = vals
                if len(vals) < 2:
                    why = why or f"an interval needs two seeds of each ({ex}: {len(vals)})"
        row["protocol"] = protocol_of([r for g in gs for r in g["runs"]],
                                      spec.get("full_protocol", FULL_PROTOCOL))
        if why is not None:
            row["head"] = f"not measurable: {why}"
            rows.append(row)
            continue
        v = {ex: np.array([x for _, x in row["values"][ex]]) for ex in c["experiments"]}
        ex = c["experiments"]
        rel = c["relation"]
        diffs = []  # (a, b, side): a - b should be on `side` of 0

        if rel == "less":
            diffs = [(ex[0], ex[1], -1)]
        elif rel == "greater":
            diffs = [(ex[0], ex[1], +1)]
        elif rel == "increasing":
            diffs = [(ex[i], ex[i + 1], -1) for i in range(len(ex) - 1)]
        elif rel == "highest":
            diffs = [(ex[0], o, +1) for o in ex[1:]]
        elif rel == "between":
            lo_e, hi_e = (ex[1], ex[2]) if v[ex[1]].mean() <= v[ex[2]].mean() else (ex[2], ex[1])
            diffs = [(ex[0], lo_e, +1), (ex[0], hi_e, -1)]
        outcomes = []
        for a, b, side in diffs:
            d, iv = welch(v[a], v[b])
            res = _resolved(iv, side)
            outcomes.append(res)
            row["differences"].append({"a": a, "b": b, "difference": d, "interval": iv,
                                       "expected": "below 0" if side < 0 else "above 0",
                                       "resolved": res})
        if rel == "similar":
            d, iv = welch(v[ex[0]], v[ex[1]])
            mg = c["margin"]
            res = ("yes" if -mg <= iv[0] and iv[1] <= mg else
                   "no" if iv[0] > mg or iv[1] < -mg else "open")
            outcomes.append(res)
            row["differences"].append({"a": ex[0], "b": ex[1], "difference": d, "interval": iv,
                                       "expected": f"inside ±{mg:g}", "resolved": res})
        row["mark"] = ("agrees" if all(o == "yes" for o in outcomes) else
                       "disagrees" if any(o == "no" for o in outcomes) else "mixed")
        kind = "drive" if q in ("drive_distance", "mean_test_drive") else "reward"
        row["head"] = "; ".join(
            f"{e_} {fmt(float(v[e_].mean()), kind)}" for e_ in ex) + " — " + "; ".join(
            f"{dd['a']} − {dd['b']} {fmt(dd['difference'], kind)} "
            f"[{fmt(dd['interval'][0], kind)}, {fmt(dd['interval'][1], kind)}]"
            for dd in row["differences"])
        rows.append(row)
    return rows


# ----------------------------------------------------------------------------------------
# findings.json

FORMAT = "mindgraph findings 1"


def _num(x):
    if x is None:
        return None
    x = float(x)
    return x if math.isfinite(x) else None


def to_json(groups, comparisons, spec):
    """The machine-readable form of every verdict (docs/figures.md, findings.json)."""
    out = {"format": FORMAT,
           "verdict_rule": dict(spec["verdict"]) if spec else None,
           "full_protocol": dict(spec["full_protocol"]) if spec else None,
           "statements": [], "comparisons": []}
    for g in groups:
        f = g.get("findings")
        if not f:
            continue
        for row in f["rows"]:
            out["statements"].append({
                "experiment": g["experiment"], "group": g["key"],
                "variant": g.get("variant", ""),
                "id": f"{g['experiment']}/{row['id']}", "says": row["says"],
                "quote": row["quote"], "claim": row["claim"],
                "quote_status": row["quote_status"], "phase": row["phase"],
                "quantity": row["quantity"], "kind": row["check"]["kind"],
                "threshold": row["threshold"], "reason": row["reason"],
                "arithmetic": row.get("arithmetic"), "note": row["note"],
                "per_seed": [{"seed": s, "value": _num(v.value), "agrees": v.ok,
                              "measured": v.text} for s, v in row["per_seed"]],
                "agree": row["agree"], "n": row["n"], "fraction": _num(row["fraction"]),
                "interval": (None if row["interval"] is None
                             else [_num(x) for x in row["interval"]]),
                "verdict": row["mark"], "protocol": row["protocol"]})
    for row in comparisons:
        out["comparisons"].append({
            "id": row["id"], "experiments": row["experiments"], "says": row["says"],
            "quote": row["quote"], "claim": row["claim"], "quote_status": row["quote_status"],
            "phase": row["phase"], "quantity": row["quantity"], "kind": "compare",
            "relation": row["check"]["relation"], "threshold": row["threshold"],
            "reason": row["reason"], "note": row["note"],
            "per_seed": {ex: [{"seed": s, "value": _num(x)} for s, x in vals]
                         for ex, vals in row["values"].items()},
            "differences": [{"a": d["a"], "b": d["b"], "difference": _num(d["difference"]),
                             "interval": (None if d["interval"] is None
                                          else [_num(x) for x in d["interval"]]),
                             "expected": d["expected"], "resolved": d["resolved"]}
                            for d in row["differences"]],
            "verdict": row["mark"], "measured": row["head"], "protocol": row["protocol"]})
    return out
