"""Each architecture's graph, drawn by `mindgraph graph` (clusters by group, run order,
port names; cli/commands/graph.cpp) from the resolved architecture that run.json keeps.

Why the report calls the program rather than reading a file of the run folder: the graph
is a property of the architecture, not of a run, and run.json already holds the fully
resolved architecture (extends and --set applied), so the picture shows exactly what ran
without the run protocol writing one more file. The twelve experiments share two graphs
(M1 and M2: the world differs, not the codelets), so runs whose memories, codelets and
run bindings are equal share one picture.
"""
import json
import os
import shutil
import subprocess
import tempfile

GRAPH_DIR = "graphs"


def find_mindgraph(explicit):
    """The mindgraph program: --mindgraph, $MINDGRAPH_BIN, the build folder of the
    source tree this script is in, then PATH. None if none is found."""
    here = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    candidates = [explicit, os.environ.get("MINDGRAPH_BIN"),
                  os.path.join(os.path.dirname(here), "build", "bin", "mindgraph"),
                  shutil.which("mindgraph")]
    for c in candidates:
        if c and os.path.isfile(c) and os.access(c, os.X_OK):
            return c
    return None


def _graph_key(arch):
    """What the graph depends on: memories, codelets and the run protocol's bindings."""
    run = arch.get("run") if isinstance(arch.get("run"), dict) else {}
    return json.dumps({"memories": arch.get("memories"), "codelets": arch.get("codelets"),
                       "bindings": run.get("bindings")}, sort_keys=True)


def _label(keys):
    if len(keys) <= 3:
        return ", ".join(keys)
    return f"{keys[0]} to {keys[-1]} ({len(keys)} experiments)"


def plan(groups):
    """[{key, groups: [group keys], arch}] one per distinct graph, in group order."""
    out, index = [], {}
    for g in groups:
        arch = g["runs"][0]["meta"]["raw"].get("architecture")
        if not isinstance(arch, dict) or not arch.get("codelets"):
            continue
        k = _graph_key(arch)
        if k not in index:
            index[k] = len(out)
            out.append({"groups": [], "arch": arch})
        out[index[k]]["groups"].append(g["key"])
    for i, p in enumerate(out):
        p["stem"] = f"graph_{i + 1}"
        p["label"] = _label(p["groups"])
    return out


def draw(p, out_root, mindgraph):
    """Writes graphs/<stem>.dot, .svg and .png; returns None, or why not."""
    folder = os.path.join(out_root, GRAPH_DIR)
    os.makedirs(folder, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="mindgraph_report_graph_") as tmp:
        src = os.path.join(tmp, "architecture.yaml")  # JSON is YAML
        with open(src, "w", encoding="utf-8") as f:
            json.dump(p["arch"], f)
        for fmt_name in ("dot", "svg", "png"):
            final = os.path.join(folder, f"{p['stem']}.{fmt_name}")
            tmp_out = os.path.join(folder, f".{p['stem']}.{fmt_name}.tmp{os.getpid()}")
            try:
                proc = subprocess.run([mindgraph, "graph", src, "--set",
                                       f"name={json.dumps(p['label'])}",
                                       "--format", fmt_name, "-o", tmp_out],
                                      capture_output=True, text=True, timeout=120)
            except (OSError, subprocess.TimeoutExpired) as e:
                return f"mindgraph graph failed ({e})"
            if proc.returncode != 0 or not os.path.exists(tmp_out):
                if os.path.exists(tmp_out):
                    os.remove(tmp_out)
                msg = (proc.stderr.strip().splitlines() or ["no message"])[-1]
                return f"mindgraph graph failed: {msg}"
            os.replace(tmp_out, final)
    return None
