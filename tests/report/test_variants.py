"""Tests of cli/report/mgreport/variants.py: a sweep's runs grouped by grid variant (docs/sweeps.md).

Run with Debian's interpreter (numpy, matplotlib, pytest):
    /usr/bin/python3 -m pytest tests/report/test_variants.py
The sweep folders are written here by hand (sweep.json, run.json, test.csv) or, for the
report's hook, with make_fake_run.py; the expected numbers are recomputed with the
statistics module, not with the module's own code.
"""
import csv
import json
import os
import statistics
import subprocess
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
REPORT_DIR = os.path.join(HERE, "..", "..", "cli", "report")
sys.path.insert(0, REPORT_DIR)

from mgreport import variants  # noqa: E402

PNG = b"\x89PNG\r\n\x1a\n"
GRID = [{"key": "codelets.learner.params.alpha", "alias": "alpha", "values": ["0.001", "0.01"]},
        {"key": "world.metabolism", "alias": "metabolism", "values": ["slow", "fast"]}]


def write_run(folder, config_hash, tests, max_steps=100, completed=True):
    """tests: [(steps, mean_drive)]."""
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, "run.json"), "w") as f:
        json.dump({"completed": completed, "config_hash": config_hash,
                   "protocol": {"test_max_steps": max_steps}}, f)
    with open(os.path.join(folder, "test.csv"), "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["test", "start_x", "start_y", "steps", "mean_drive", "final_energy"])
        for i, (steps, drive) in enumerate(tests):
            w.writerow([i, 0, 0, steps, drive, 1.0])


def make_sweep(root, grid=GRID, seeds=(42, 11)):
    """Runs of EXP01 and EXP02 for every variant and seed; test results that depend on them.
    Returns (sweep_dir, {(experiment, variant): [(survival, drive) per seed]})."""
    runs, expected = [], {}
    variants_list = [[]]
    for axis in grid:
        variants_list = [v + [(axis, value)] for v in variants_list for value in axis["values"]]
    for e, experiment in enumerate(("EXP01", "EXP02")):
        for v, assignment in enumerate(variants_list):
            label = ",".join(f"{a['alias']}={value}" for a, value in assignment)
            for s, seed in enumerate(seeds):
                folder = f"{experiment}/{label}/seed{seed}" if label else f"{experiment}/seed{seed}"
                config_hash = f"{e:04x}{v:04x}{s:08x}"
                tests = [(100 if (t + v + s) % 3 else 50, -1.0 * (e + 1) - 0.5 * v + 0.1 * t + s)
                         for t in range(4)]
                write_run(os.path.join(root, folder), config_hash, tests)
                survival = sum(1 for steps, _ in tests if steps == 100) / len(tests)
                drive = statistics.mean(d for _, d in tests)
                expected.setdefault((experiment, label), []).append((survival, drive))
                runs.append({"index": len(runs), "experiment": experiment, "architecture": "x",
                             "variant": label, "values": {a["key"]: value for a, value in assignment},
                             "seed": seed, "folder": folder, "config_hash": config_hash})
    with open(os.path.join(root, "sweep.json"), "w") as f:
        json.dump({"format": "mindgraph sweep 1", "plan_hash": "0", "grid": grid,
                   "seeds": list(seeds), "runs": runs}, f)
    return root, expected


def test_rows_are_mean_and_sample_std_across_seeds(tmp_path):
    sweep, expected = make_sweep(str(tmp_path / "sweep"))
    rows = variants.variant_rows(sweep)
    assert len(rows) == 8
    assert [(r["experiment"], r["variant"]) for r in rows] == list(expected)
    for r in rows:
        got = expected[(r["experiment"], r["variant"])]
        assert r["seeds"] == [42, 11]
        assert r["survival_mean"] == pytest.approx(statistics.mean(s for s, _ in got))
        assert r["survival_std"] == pytest.approx(statistics.stdev(s for s, _ in got))
        assert r["drive_mean"] == pytest.approx(statistics.mean(d for _, d in got))
        assert r["drive_std"] == pytest.approx(statistics.stdev(d for _, d in got))
        assert r["missing"] == []
    assert rows[1]["values"] == {"codelets.learner.params.alpha": "0.001",
                                 "world.metabolism": "fast"}


def test_runs_not_complete_are_listed_not_counted(tmp_path):
    sweep, _ = make_sweep(str(tmp_path / "sweep"))
    first = os.path.join(sweep, "EXP01", "alpha=0.001,metabolism=slow")
    write_run(os.path.join(first, "seed42"), "00000000" + "00000000", [(100, 0.0)],
              completed=False)
    write_run(os.path.join(first, "seed11"), "another", [(100, 0.0)])
    os.remove(os.path.join(sweep, "EXP02", "alpha=0.01,metabolism=fast", "seed42", "run.json"))
    rows = variants.variant_rows(sweep)
    assert rows[0]["seeds"] == []
    assert sorted(why for _, why in rows[0]["missing"]) == [
        "another configuration in the folder", "not complete"]
    assert rows[0]["survival_mean"] != rows[0]["survival_mean"]  # nan: nothing to count
    last = rows[-1]
    assert last["seeds"] == [11]
    assert last["missing"] == [("EXP02/alpha=0.01,metabolism=fast/seed42", "no readable run.json")]
    assert last["survival_std"] != last["survival_std"]  # one seed: no std


def test_section_writes_a_figure_per_grid_key_and_the_table(tmp_path):
    sweep, _ = make_sweep(str(tmp_path / "sweep"))
    out = str(tmp_path / "report")
    fragment = variants.variants_section(sweep, out, ("png", "svg"))
    for alias in ("alpha", "metabolism"):
        png = os.path.join(out, "variants", f"variants_{alias}.png")
        with open(png, "rb") as f:
            assert f.read(8) == PNG
        assert os.path.getsize(os.path.join(out, "variants", f"variants_{alias}.svg")) > 1000
        assert f'src="variants/variants_{alias}.svg"' in fragment
    assert fragment.count("<tr>") == 1 + 8
    assert "<td>EXP02</td><td>alpha=0.01,metabolism=fast</td>" in fragment
    with open(os.path.join(out, "variants", "variants.csv"), newline="") as f:
        table = list(csv.DictReader(f))
    assert len(table) == 8
    assert table[0]["codelets.learner.params.alpha"] == "0.001"
    assert table[0]["world.metabolism"] == "slow"
    assert table[0]["seeds"] == "2"


def test_figures_are_the_same_bytes_every_time(tmp_path):
    sweep, _ = make_sweep(str(tmp_path / "sweep"))
    texts = []
    for n in range(2):
        out = str(tmp_path / f"report{n}")
        variants.variants_section(sweep, out, ("svg",))
        with open(os.path.join(out, "variants", "variants_alpha.svg"), "rb") as f:
            texts.append(f.read())
    assert texts[0] == texts[1]


def test_a_sweep_without_grid_and_a_single_seed(tmp_path):
    sweep, _ = make_sweep(str(tmp_path / "sweep"), grid=[], seeds=(42,))
    out = str(tmp_path / "report")
    fragment = variants.variants_section(sweep, out)
    assert "has no --grid" in fragment
    assert not os.path.exists(os.path.join(out, "variants", "variants_alpha.png"))
    rows = variants.variant_rows(sweep)
    assert [r["variant"] for r in rows] == ["", ""]


def test_bad_indexes_name_the_file(tmp_path):
    sweep = tmp_path / "sweep"
    sweep.mkdir()
    with pytest.raises(variants.VariantError, match="sweep.json: cannot read"):
        variants.load_index(str(sweep))
    (sweep / "sweep.json").write_text("{")
    with pytest.raises(variants.VariantError, match="sweep.json: not JSON"):
        variants.load_index(str(sweep))
    (sweep / "sweep.json").write_text('{"format": "other"}')
    with pytest.raises(variants.VariantError, match="not a sweep index"):
        variants.load_index(str(sweep))
    (sweep / "sweep.json").write_text(
        '{"format": "mindgraph sweep 1", "grid": [], "runs": [{"experiment": "E"}]}')
    with pytest.raises(variants.VariantError, match=r"runs\[0\] has no 'variant'"):
        variants.load_index(str(sweep))


def test_add_to_page_only_with_a_sweep_index(tmp_path):
    sweep, _ = make_sweep(str(tmp_path / "sweep"))
    page = "<html><body><p>report</p></body></html>"
    out = str(tmp_path / "report")
    assert variants.add_to_page(page, [str(tmp_path)], out) == page  # no sweep.json there
    with_section = variants.add_to_page(page, [sweep], out)
    assert with_section.startswith("<html><body><p>report</p>")
    assert with_section.endswith("</body></html>")
    assert '<h2 id="variants">' in with_section


def test_the_report_shows_the_variants_of_a_sweep(tmp_path):
    """mindgraph_report.py on a sweep folder: its page has the variants section."""
    fake = os.path.join(REPORT_DIR, "make_fake_run.py")
    sweep = tmp_path / "sweep"
    runs = []
    for v, metabolism in enumerate(("slow", "fast")):  # two runs: the report is slow
        for seed in (42,):
            folder = f"EXP01/metabolism={metabolism}/seed{seed}"
            subprocess.run([sys.executable, fake, str(sweep / folder), "EXP01", "M1", metabolism,
                            "same", str(seed), "100", "2", "--max-steps", "300",
                            "--test-max-steps", "300"], check=True, capture_output=True)
            meta_path = sweep / folder / "run.json"
            meta = json.loads(meta_path.read_text())
            meta["config_hash"] = f"{v}{seed}"
            meta_path.write_text(json.dumps(meta))
            runs.append({"index": len(runs), "experiment": "EXP01", "architecture": "x",
                         "variant": f"metabolism={metabolism}",
                         "values": {"world.metabolism": metabolism}, "seed": seed,
                         "folder": folder, "config_hash": f"{v}{seed}"})
    (sweep / "sweep.json").write_text(json.dumps({
        "format": "mindgraph sweep 1", "plan_hash": "0", "seeds": [42], "runs": runs,
        "grid": [{"key": "world.metabolism", "alias": "metabolism", "values": ["slow", "fast"]}]}))
    out = tmp_path / "report"
    env = dict(os.environ, MPLCONFIGDIR=str(tmp_path / "mpl"))
    r = subprocess.run([sys.executable, os.path.join(REPORT_DIR, "mindgraph_report.py"),
                        str(sweep), "--out", str(out), "--formats", "png", "--jobs", "1"],
                       capture_output=True, text=True, env=env)
    assert r.returncode == 0, r.stderr
    page = (out / "index.html").read_text()
    assert '<h2 id="variants">' in page
    assert "<td>EXP01</td><td>metabolism=fast</td>" in page
    assert (out / "variants" / "variants_metabolism.png").read_bytes()[:8] == PNG
    # A broken index is the report's input error (exit 2), naming the file.
    (sweep / "sweep.json").write_text("{")
    r = subprocess.run([sys.executable, os.path.join(REPORT_DIR, "mindgraph_report.py"),
                        str(sweep), "--out", str(out), "--formats", "png", "--jobs", "1"],
                       capture_output=True, text=True, env=env)
    assert r.returncode == 2
    assert "sweep.json: not JSON" in r.stderr
