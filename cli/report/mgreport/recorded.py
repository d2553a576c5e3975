"""The recorded series' columns (docs/outputs.md, "Recorded memories") grouped into
panels: the elements of one vector memory (`needs_0`, `needs_1`, ...; in training
`needs_0_mean`, `needs_1_mean`) share a panel, one line each, so that a recorded
50-element vector is one panel, not fifty; any other column is a panel of its own."""
import re

import numpy as np

AGGREGATES = ("mean", "min", "max", "last", "sum")
_TRAIN = re.compile(r"^(?P<name>.+)_(?P<i>\d+)_(?P<agg>" + "|".join(AGGREGATES) + r")$")
_TEST = re.compile(r"^(?P<name>.+)_(?P<i>\d+)$")


def panels(columns, training):
    """[(panel title, [column indices])] in the order of first appearance."""
    pattern = _TRAIN if training else _TEST
    keys = []
    for c in columns:
        m = pattern.match(c)
        if m:
            keys.append(f"{m['name']}_*_{m['agg']}" if training else f"{m['name']}_*")
        else:
            keys.append(c)
    out, index = [], {}
    for j, k in enumerate(keys):
        if k not in index:
            index[k] = len(out)
            out.append((k, []))
        out[index[k]][1].append(j)
    # A "group" of one element is just that column.
    return [(columns[js[0]] if len(js) == 1 else title, js) for title, js in out]


def window_means(values, w):
    """Means over consecutive windows of w values, NaN-aware: an episode of no steps is
    recorded as nan and must not blank its whole window."""
    n = len(values)
    if n == 0:
        return np.empty(0)
    nfull = n // w
    parts = []
    with np.errstate(all="ignore"), _quiet():
        if nfull:
            parts.append(np.nanmean(values[:nfull * w].reshape(nfull, w), axis=1))
        if n > nfull * w:
            parts.append(np.array([np.nanmean(values[nfull * w:])]))
    return np.concatenate(parts)


class _quiet:
    """Silences numpy's 'Mean of empty slice' for all-NaN windows (they stay NaN)."""

    def __enter__(self):
        import warnings
        self._ctx = warnings.catch_warnings()
        self._ctx.__enter__()
        warnings.simplefilter("ignore", RuntimeWarning)

    def __exit__(self, *exc):
        return self._ctx.__exit__(*exc)
