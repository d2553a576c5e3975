"""Small helpers shared by the modules: the input error, atomic writes, number text."""
import errno
import math
import os
import re
import stat

EXIT_INPUT = 2
EXIT_OUTPUT = 5


class ReportError(Exception):
    """An input problem: reported as one line, exit status 2."""


class OutputFault(Exception):
    """The report cannot be written (a folder that cannot be made, a read-only or pseudo
    file system, a full disk): reported as one line with the path, exit status 5, as
    mindgraph's own output faults (docs/robustness.md)."""


def output_fault(path, err, written_nothing=True):
    """The OutputFault of OSError `err` met writing `path`, saying how to go on."""
    cause = err.strerror or str(err)
    at = os.path.abspath(path)
    while not os.path.lexists(at) and os.path.dirname(at) != at:
        at = os.path.dirname(at)
    if os.path.lexists(at) and not os.path.isdir(at):
        cause += f" ('{at}' is a file, not a folder)"
    elif err.errno in (errno.ENOENT, errno.EPERM, errno.EROFS, errno.EACCES):
        cause += (f" ('{at}' cannot be written: read-only, a pseudo file system such as "
                  "/proc or /sys, or no permission)")
    then = ("Nothing was written" if written_nothing else
            "No file was left half-written (each is renamed into place whole)")
    return OutputFault(f"cannot write the report in '{path}': {cause}. {then}: give --out a "
                       "folder that can be created and written, and run the command again")


def make_output_folder(path):
    """Makes the report folder and checks that a file can be written in it, before any
    figure is drawn: OutputFault otherwise."""
    try:
        os.makedirs(path, exist_ok=True)
        probe = os.path.join(path, f".mgreport-probe.{os.getpid()}")
        fd = os.open(probe, os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_NOFOLLOW, 0o600)
        os.close(fd)
        os.remove(probe)
    except OSError as e:
        raise output_fault(path, e) from None


class NotRegularFile(OSError):
    """A run file that is a FIFO, a device, a socket or a folder: never read (a FIFO would
    block the report for ever, a device never end)."""


def open_regular(path, mode="r", **kwargs):
    """open(path, mode) for reading, only when path is a regular file (a symbolic link to
    one is followed): the open does not block on a FIFO, and anything but a regular file
    raises NotRegularFile, an OSError whose strerror says what it is."""
    fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0))
    try:
        if not stat.S_ISREG(os.fstat(fd).st_mode):
            raise NotRegularFile(errno.EINVAL, "not a regular file (a FIFO, a device, a "
                                 "socket or a folder)", path)
        return os.fdopen(fd, mode, **kwargs)
    except BaseException:
        os.close(fd)
        raise


def write_text_atomic(path, text):
    """Writes under a temporary name in the same folder, then renames: a file under its
    final name is never half written."""
    tmp = os.path.join(os.path.dirname(path) or ".",
                       f".{os.path.basename(path)}.tmp{os.getpid()}")
    try:
        # A new file, never one found at the name (a planted link is not written through).
        if os.path.lexists(tmp):
            os.remove(tmp)
        fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_NOFOLLOW, 0o644)
        with os.fdopen(fd, "w", encoding="utf-8", newline="\n") as f:
            f.write(text)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise


def nat_key(s):
    """Sort key that puts EXP2 before EXP10."""
    return [int(t) if t.isdigit() else t.lower() for t in re.split(r"(\d+)", s)]


def safe_name(text):
    """A folder or file name made of [A-Za-z0-9._+-]."""
    return re.sub(r"[^A-Za-z0-9._+-]+", "_", text).strip("_") or "_"


def num(v):
    """Machine-readable number for the CSVs (shortest round-trip); '' for None."""
    if v is None:
        return ""
    if isinstance(v, bool):
        return "1" if v else "0"
    if isinstance(v, int):
        return str(v)
    v = float(v)
    if math.isfinite(v) and v.is_integer() and abs(v) < 1e15:
        return str(int(v))
    return repr(v)


def fmt(v, kind):
    """Human-readable number for the page."""
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "–"
    if kind == "drive":
        return f"{v:.2f}"
    if kind == "pct":
        return f"{100.0 * v:.1f}%"
    if kind == "time":
        return f"{v:.2f}" if abs(v) < 10 else f"{v:.1f}" if abs(v) < 1000 else f"{v:,.0f}"
    if kind == "rate":
        if abs(v) >= 1e6:
            return f"{v / 1e6:.2f} M"
        if abs(v) >= 1e3:
            return f"{v / 1e3:.1f} k"
        return f"{v:.0f}"
    if kind == "count":
        return f"{v:.1f}" if not float(v).is_integer() else f"{int(v)}"
    if kind == "reward":
        return f"{v:,.1f}" if abs(v) < 1e5 else f"{v:,.0f}"
    return str(v)


def mean_std(values):
    """(mean, sample std or None, n) of the values that are not None."""
    v = [x for x in values if x is not None]
    if not v:
        return None, None, 0
    m = sum(v) / len(v)
    if len(v) < 2:
        return m, None, len(v)
    var = sum((x - m) ** 2 for x in v) / (len(v) - 1)
    return m, math.sqrt(var), len(v)


def exp_title(d, seed=None):
    """'EXP10 (M2, slow, different)' for a group or a run's meta, with the seed(s); an
    episodic group or run: 'CORRIDOR (M1, corridor world)'."""
    name = d.get("key", d.get("experiment"))
    if d.get("protocol") == "episodic":  # any world: its type, not the grid's parameters
        t = f"{name} ({d['model']}, {d['world_type']} world)"
    else:
        t = f"{name} ({d['model']}, {d['metabolism_name']}, {d['world_name']})"
    if seed is not None:
        t += f", seed {seed}"
    return t


def seeds_text(g):
    n = len(g["runs"])
    text = f"{n} seeds" if n > 1 else f"seed {g['seeds'][0]}"
    if g["incomplete"]:
        text += " [incomplete]"
    return text
