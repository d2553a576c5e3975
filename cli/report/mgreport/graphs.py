"""Each architecture's graph, drawn by `mindgraph graph` (clusters by group, run order,
port names; cli/commands/graph.cpp).

Why the report calls the program rather than reading a file of the run folder: the graph
is a property of the architecture, not of a run, and run.json already holds the fully
resolved architecture (extends and --set applied), so the picture shows exactly what ran
without the run protocol writing one more file. (A run.json without it falls back to its
architecture_file, looked up from the current folder, then from the source tree.)

The twelve experiments share two graphs (M1 and M2: the world differs, not the codelets):
each group's DOT text is made under one neutral name, and groups with the same text
share one picture, named after all of them.
"""
import json
import os
import shutil
import subprocess
import tempfile

GRAPH_DIR = "graphs"
SOURCE_ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__)))))


def find_mindgraph(explicit):
    """The mindgraph program: --mindgraph, $MINDGRAPH_BIN, the build folder of the
    source tree this script is in, then PATH. None if none is found."""
    candidates = [explicit, os.environ.get("MINDGRAPH_BIN"),
                  os.path.join(SOURCE_ROOT, "build", "bin", "mindgraph"),
                  shutil.which("mindgraph")]
    for c in candidates:
        if c and os.path.isfile(c) and os.access(c, os.X_OK):
            return c
    return None


def _source(meta, tmp, i):
    """A file `mindgraph graph` can read for this run's architecture, or None."""
    arch = meta["raw"].get("architecture")
    if isinstance(arch, dict) and arch.get("codelets"):
        path = os.path.join(tmp, f"architecture_{i}.yaml")  # JSON is YAML
        with open(path, "w", encoding="utf-8") as f:
            json.dump(arch, f)
        return path
    rel = meta.get("architecture_file")
    for root in (os.getcwd(), SOURCE_ROOT):
        if rel and os.path.isfile(os.path.join(root, rel)):
            return os.path.join(root, rel)
    return None


def _label(keys):
    if len(keys) <= 3:
        return ", ".join(keys)
    return f"{keys[0]} to {keys[-1]} ({len(keys)} experiments)"


def _graph(mindgraph, src, name, fmt_name, out):
    """Runs `mindgraph graph`; None, or the reason it failed."""
    try:
        proc = subprocess.run([mindgraph, "graph", src, "--title", name,
                               "--format", fmt_name, "-o", out],
                              capture_output=True, text=True, timeout=120)
    except (OSError, subprocess.TimeoutExpired) as e:
        return f"mindgraph graph failed ({e})"
    if proc.returncode != 0 or not os.path.exists(out):
        msg = (proc.stderr.strip().splitlines() or ["no message"])[-1]
        return f"mindgraph graph failed: {msg}"
    return None


def plan(groups, mindgraph, tmp):
    """([{stem, label, groups: [keys], src}] one per distinct graph, [problems]). The
    sources are written into `tmp`, which must live until draw() has run."""
    out, by_text, problems = [], {}, []
    for i, g in enumerate(groups):
        src = _source(g["runs"][0]["meta"], tmp, i)
        if src is None:
            continue
        dot = os.path.join(tmp, f"probe_{i}.dot")
        err = _graph(mindgraph, src, "architecture", "dot", dot)
        if err:
            problems.append(f"{g['key']}: {err}")
            continue
        with open(dot, encoding="utf-8") as f:
            text = f.read()
        if text not in by_text:
            by_text[text] = len(out)
            out.append({"groups": [], "src": src})
        out[by_text[text]]["groups"].append(g["key"])
    for i, p in enumerate(out):
        p["stem"] = f"graph_{i + 1}"
        p["label"] = _label(p["groups"])
    return out, problems


def draw(p, out_root, mindgraph):
    """Writes graphs/<stem>.dot, .svg and .png; returns None, or why not."""
    folder = os.path.join(out_root, GRAPH_DIR)
    os.makedirs(folder, exist_ok=True)
    for fmt_name in ("dot", "svg", "png"):
        final = os.path.join(folder, f"{p['stem']}.{fmt_name}")
        tmp_out = os.path.join(folder, f".{p['stem']}.{fmt_name}.tmp{os.getpid()}")
        err = _graph(mindgraph, p["src"], p["label"], fmt_name, tmp_out)
        if err:
            if os.path.exists(tmp_out):
                os.remove(tmp_out)
            return err
        os.replace(tmp_out, final)
    return None


def temp_folder():
    return tempfile.TemporaryDirectory(prefix="mindgraph_report_graphs_")
