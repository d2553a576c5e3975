"""What the results sections read from a single-agent grid run folder (docs/outputs.md),
with each measure's weighting in its name: per training step, per training episode, per
test, per test step."""
import csv
import json
import os

from .common import ReportError, open_regular


def rows(path):
    try:
        with open_regular(path, newline="", encoding="utf-8") as f:
            return list(csv.DictReader(f))
    except OSError as e:
        raise ReportError(f"{path}: cannot read ({e.strerror})") from None


def num(path, row, key):
    try:
        return float(row[key])
    except (KeyError, TypeError, ValueError):
        raise ReportError(f"{path}: column '{key}' missing or not a number") from None


class GridRun:
    """A run folder's files, read once each when first asked for."""

    def __init__(self, folder):
        self.folder = folder
        with open_regular(os.path.join(folder, "run.json"), encoding="utf-8") as f:
            self.meta = json.load(f)
        self.stations = [s["name"] for s in self.meta["world"]["stations"]]
        self._cache = {}

    def path(self, name):
        return os.path.join(self.folder, name)

    def table(self, name):
        if name not in self._cache:
            self._cache[name] = rows(self.path(name))
        return self._cache[name]

    def column(self, name, key):
        p = self.path(name)
        return [num(p, r, key) for r in self.table(name)]

    # --- training ------------------------------------------------------------------------
    def episode_steps(self):
        return self.column("train.csv", "steps")

    def training_station_share_pct(self):
        """% of all training steps spent in each station (per training step)."""
        total = sum(self.episode_steps())
        return {s: 100 * sum(self.column("train_station_visits.csv", s)) / total
                for s in self.stations}

    # --- test ----------------------------------------------------------------------------
    def test_survived(self):
        """Tests that lasted all their steps (per test)."""
        limit = self.meta["protocol"]["test_max_steps"]
        return sum(1 for s in self.column("test.csv", "steps") if s >= limit)

    def test_station_share_pct(self):
        """% of all test steps spent in each station (per test step)."""
        total = sum(self.column("test.csv", "steps"))
        return {s: 100 * sum(self.column("test.csv", f"visits_{s}")) / total
                for s in self.stations}

    def per_test_mean_drive(self):
        """test.csv's mean_drive averaged over the tests, each test weighted equally."""
        d = self.column("test.csv", "mean_drive")
        return sum(d) / len(d)


def windows(values, width):
    """Means of consecutive windows of `width` (the last partial window dropped)."""
    return [sum(values[i:i + width]) / width for i in range(0, len(values) - width + 1, width)]


def per_seed(values, fmt="{:.1f}"):
    return ", ".join(fmt.format(v) for v in values)


def spread(values, fmt="{:.1f}"):
    mean = sum(values) / len(values)
    return f"{fmt.format(mean)} ({fmt.format(min(values))} to {fmt.format(max(values))})"


def count(flags):
    return f"{sum(1 for f in flags if f)} of {len(flags)} seeds"


def values(data, run, key, seeds=None):
    seeds = data["seeds"] if seeds is None else seeds
    return [data["runs"][run]["seeds"][str(s)][key] for s in seeds]


def training_summary(run, last):
    """Per episode over the last `last` training episodes: mean length and % that died."""
    steps = run.episode_steps()
    died = run.column("train.csv", "died")
    n = min(last, len(steps))
    return {"last_mean_steps": round(sum(steps[-n:]) / n, 0),
            "last_deaths_pct": round(100 * sum(1 for d in died[-n:] if d > 0) / n, 0)}


def summary_table(data, names, last, labels=None):
    """One row per run name: survival per seed and its mean, the last episodes' length
    (mean of the seeds, lowest to highest) and deaths, the mean test drive (per test, mean
    of the seeds), training station shares (per training step, mean of the seeds)."""
    labels = labels or {}
    seeds = "/".join(str(s) for s in data["seeds"])
    some = next(iter(data["runs"][names[0]]["seeds"].values()))
    stations = list(some["training_share_pct"])
    rows = [f"| architecture | survived ({seeds}) | mean | episode length, last {last} | "
            f"deaths, last {last} | mean test drive | training: steps in "
            f"{' / '.join(stations)} |", "|---|---|---|---|---|---|---|"]
    for name in names:
        survived = values(data, name, "test_survived")
        shares = values(data, name, "training_share_pct")
        deaths = values(data, name, "last_deaths_pct")
        drive = values(data, name, "per_test_mean_drive")
        rows.append(
            f"| {labels.get(name, f'`{name}.yaml`')} | {' / '.join(str(s) for s in survived)} | "
            f"{sum(survived) / len(survived):.1f} | "
            f"{spread(values(data, name, 'last_mean_steps'), '{:,.0f}')} | "
            f"{sum(deaths) / len(deaths):.0f} % | {sum(drive) / len(drive):.1f} | " +
            " / ".join(f"{sum(s[k] for s in shares) / len(shares):.1f}" for k in stations) +
            " % |")
    return "\n".join(rows) + "\n"


def grid_measure(folder, last):
    run = GridRun(folder)
    out = {"test_survived": run.test_survived(),
           "per_test_mean_drive": round(run.per_test_mean_drive(), 2),
           "training_share_pct": {s: round(v, 1)
                                  for s, v in run.training_station_share_pct().items()}}
    out.update(training_summary(run, last))
    return out
