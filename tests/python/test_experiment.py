"""mg.Experiment.run: the CLI's run folder byte for byte, the callback, Ctrl-C."""
import json
import os
import pathlib
import signal
import subprocess
import sys
import time

import mindgraph as mg

TIMING = {"wall_time_s", "train_wall_time_s", "test_wall_time_s", "steps_per_second"}


def _files(d):
    return sorted(p.name for p in pathlib.Path(d).iterdir())


def test_run_writes_the_cli_files(tmp_path, exp06, cli):
    py_out, cli_out = tmp_path / "py", tmp_path / "cli"
    seen = []
    arch = mg.load(exp06, overrides={"world.distance": "manhattan"})
    summary = mg.Experiment(arch, seed=7).run(episodes=300, test_episodes=5, out=str(py_out),
                                              on_episode=lambda e, s: seen.append((e, s)))
    subprocess.run([cli, "run", exp06, "--set", "world.distance=manhattan", "--seed", "7",
                    "--episodes", "300", "--test-episodes", "5", "--out", str(cli_out),
                    "--quiet"], check=True, capture_output=True)
    assert summary["completed"] and summary["train_steps"] > 0
    assert _files(py_out) == _files(cli_out)
    csvs = [n for n in _files(cli_out) if n.endswith(".csv")]
    assert "train.csv" in csvs and "test_trace.csv" in csvs and "weights_last.csv" in csvs
    for name in csvs:
        assert (py_out / name).read_bytes() == (cli_out / name).read_bytes(), name
    # run.json: equal but for the clocks.
    a, b = (json.loads((d / "run.json").read_text()) for d in (py_out, cli_out))
    for j in (a, b):
        for k in TIMING:
            j.pop(k, None)
    assert a == b
    # The callback saw every episode of both phases, in order, with its statistics.
    train = [s for _, s in seen if s["phase"] == "train"]
    test = [s for _, s in seen if s["phase"] == "test"]
    assert [e for e, s in seen if s["phase"] == "train"] == list(range(300))
    assert len(test) == 5
    assert sum(s["steps"] for s in train) == summary["train_steps"]


def test_callback_exception_stops_and_propagates(tmp_path, exp06):
    class Boom(Exception):
        pass

    def cb(e, s):
        if e == 20:
            raise Boom("stop here")

    out = tmp_path / "run"
    try:
        mg.Experiment(mg.load(exp06), seed=1).run(episodes=400, test_episodes=2, out=str(out),
                                                  on_episode=cb, checkpoint_every=10)
        raise AssertionError("no exception")
    except Boom as e:
        assert "stop here" in str(e)
    info = json.loads((out / "run.json").read_text())
    assert info["completed"] is False
    # The checkpoint at the stop continues from Python too.
    again = mg.Experiment(mg.load(exp06), seed=1).run(resume=str(out))
    assert again["completed"] and again["resumed"]
    assert again["episodes_done"] == 400
    assert json.loads((out / "run.json").read_text())["completed"] is True


CHILD = r"""
import sys, mindgraph as mg
arch = mg.load(sys.argv[1])
def cb(e, s):
    if e == 5:
        print("running", flush=True)
try:
    mg.Experiment(arch, seed=3).run(episodes=25000, test_episodes=50, out=sys.argv[2],
                                    on_episode=cb, checkpoint_every=50)
    print("completed", flush=True)
except KeyboardInterrupt:
    print("interrupted", flush=True)
    sys.exit(130)
"""


def test_ctrl_c_stops_cleanly_and_the_folder_resumes(tmp_path, exp06, cli, build_dir):
    out = tmp_path / "run"
    env = dict(os.environ, PYTHONPATH=str(build_dir / "python"))
    p = subprocess.Popen([sys.executable, "-c", CHILD,
                          exp06, str(out)], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         text=True, env=env)
    assert p.stdout.readline().strip() == "running"
    time.sleep(0.3)
    p.send_signal(signal.SIGINT)
    stdout, stderr = p.communicate(timeout=60)
    assert p.returncode == 130, stderr
    assert stdout.strip() == "interrupted"
    info = json.loads((out / "run.json").read_text())
    assert info["completed"] is False
    assert (out / "checkpoint.bin").exists() or any(n.startswith("checkpoint") for n in _files(out))
    assert (out / "train.csv").exists()  # the outputs so far
    # The CLI continues it (a short run: fewer episodes would not agree with the
    # checkpoint, so it finishes the 25000 in seconds).
    r = subprocess.run([cli, "run", "--resume", str(out), "--quiet"], capture_output=True,
                       text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    assert json.loads((out / "run.json").read_text())["completed"] is True


MIND_CHILD = r"""
import sys, mindgraph as mg
mind = mg.load(sys.argv[1]).build(seed=1)
mind.step(10)
print("running", flush=True)
try:
    mind.step(10**12)
except KeyboardInterrupt:
    print("interrupted at", mind.cycle, flush=True)
    sys.exit(130)
"""


def test_ctrl_c_stops_a_long_mind_step(exp06, build_dir):
    env = dict(os.environ, PYTHONPATH=str(build_dir / "python"))
    p = subprocess.Popen([sys.executable, "-c", MIND_CHILD, exp06], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True, env=env)
    assert p.stdout.readline().strip() == "running"
    time.sleep(0.3)
    p.send_signal(signal.SIGINT)
    stdout, stderr = p.communicate(timeout=60)
    assert p.returncode == 130, stderr
    assert stdout.startswith("interrupted at")
    assert int(stdout.split()[-1]) > 10
