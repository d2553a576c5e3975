"""Reading the contract's CSVs (docs/outputs.md) into float64 arrays, checked.

A full-protocol run's test_trace.csv has 400,000 rows (27 MB), and a five-seed report
reads sixty of them, so the parse is numpy's C text parser (np.fromstring) on the whole
body at once; the row and column checks are vectorised byte scans. Only when the fast
parse fails does a slow loop look for the bad field, to name its line and column.
"""
import re
import warnings

import numpy as np

from .common import ReportError, open_regular


def _read_bytes(path):
    try:
        with open_regular(path, "rb") as f:
            data = f.read()
    except FileNotFoundError:
        raise ReportError(f"{path}: file missing") from None
    except OSError as e:
        raise ReportError(f"{path}: cannot read ({e.strerror})") from None
    if data.startswith(b"\xef\xbb\xbf"):
        data = data[3:]
    if b"\r" in data:
        data = data.replace(b"\r\n", b"\n").replace(b"\r", b"\n")
    return data


def _header_mismatch(got, expected):
    for i in range(max(len(got), len(expected))):
        g = got[i] if i < len(got) else None
        e = expected[i] if i < len(expected) else None
        if g != e:
            if e is None:
                return f" (extra column {i + 1} '{g}')"
            if g is None:
                return f" (column {i + 1} '{e}' missing)"
            return f" (column {i + 1} is '{g}', expected '{e}')"
    return ""


def split_header(path, data):
    """(header fields, body bytes) of a CSV file's contents. The body is copied once
    (a trace is 27 MB): no strip() of the whole file."""
    if re.search(rb"\S", data) is None:
        raise ReportError(f"{path}: line 1: empty file, expected a header")
    nl = data.find(b"\n")
    head = (data if nl < 0 else data[:nl]).decode("utf-8", "replace")
    end = len(data)
    while end > nl + 1 and data[end - 1] == 10:  # trailing newlines
        end -= 1
    body = b"" if nl < 0 else data[nl + 1:end]
    return [h.strip() for h in head.split(",")], body


def parse_body(path, body, columns):
    """The numeric body of a CSV with the given column names: rows x len(columns)."""
    ncols = len(columns)
    if not body:
        return np.empty((0, ncols))
    buf = np.frombuffer(body, dtype=np.uint8)
    ends = np.append(np.flatnonzero(buf == 10), len(body))
    starts = np.concatenate(([0], ends[:-1] + 1))
    commas = np.flatnonzero(buf == 44)
    counts = np.searchsorted(commas, ends) - np.searchsorted(commas, starts)
    bad = np.flatnonzero((counts != ncols - 1) | (ends == starts))
    if bad.size:
        i = int(bad[0])
        text = body[starts[i]:ends[i]].decode("utf-8", "replace")
        what = ("empty line" if ends[i] == starts[i]
                else f"{int(counts[i]) + 1} columns, expected {ncols}")
        raise ReportError(f"{path}: line {i + 2}: {what}: '{text[:120]}'")
    nrows = len(ends)
    with warnings.catch_warnings():
        # A field numpy cannot read ends the parse early, with a DeprecationWarning; the
        # short result is what tells us, below.
        warnings.simplefilter("ignore")
        flat = np.fromstring(body.replace(b"\n", b","), dtype=np.float64, sep=",")
    if flat.size == nrows * ncols:
        # numpy reads 'nan', 'inf' and '-inf' as numbers; no column of the contract may hold
        # one (a count, a step, a measure): a damaged or hand-edited file, named by line.
        bad = np.flatnonzero(~np.isfinite(flat))
        if bad.size:
            row, col = divmod(int(bad[0]), ncols)
            field = body[starts[row]:ends[row]].split(b",")[col]
            raise ReportError(
                f"{path}: line {row + 2}: column {col + 1} ({columns[col]}): not a finite "
                f"number: '{field.decode('utf-8', 'replace').strip()[:60]}', expected a "
                f"number (NaN and infinity are not values of a run file)")
        return flat.reshape(nrows, ncols)
    for i, line in enumerate(body.split(b"\n")):
        for j, field in enumerate(line.split(b",")):
            try:
                float(field)
            except ValueError:
                raise ReportError(
                    f"{path}: line {i + 2}: column {j + 1} ({columns[j]}): not a number: "
                    f"'{field.decode('utf-8', 'replace')[:60]}'") from None
    raise ReportError(f"{path}: not a numeric CSV")


def read_csv(path, expected):
    """A CSV whose header must equal `expected`, as a float64 array."""
    data = _read_bytes(path)
    got, body = split_header(path, data)
    if got != expected:
        head = ",".join(got)
        raise ReportError(f"{path}: line 1: header '{head}' does not match the contract "
                          f"'{','.join(expected)}'{_header_mismatch(got, expected)}")
    return parse_body(path, body, expected)


def read_csv_prefixed(path, prefix):
    """A CSV whose header starts with `prefix` and names further columns freely (the
    recorded series). Returns (the further column names, array of all columns)."""
    data = _read_bytes(path)
    got, body = split_header(path, data)
    if got[:len(prefix)] != prefix:
        raise ReportError(f"{path}: line 1: header '{','.join(got)}' should start with "
                          f"'{','.join(prefix)}'{_header_mismatch(got[:len(prefix)], prefix)}")
    names = got[len(prefix):]
    if any(not n for n in names) or len(set(names)) != len(names):
        raise ReportError(f"{path}: line 1: the recorded columns need distinct, non-empty "
                          f"names, got {names}")
    return names, parse_body(path, body, got)
