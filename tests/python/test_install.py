"""cmake --install puts the package under PREFIX/lib/python3/dist-packages/mindgraph, and
it imports and runs from there (its RPATH finds the installed libraries)."""
import os
import shutil
import subprocess
import sys

import pytest


@pytest.mark.skipif(shutil.which("cmake") is None, reason="needs cmake")
def test_installed_package_imports(tmp_path, build_dir, exp06):
    prefix = tmp_path / "prefix"
    subprocess.run(["cmake", "--install", str(build_dir), "--prefix", str(prefix)], check=True,
                   capture_output=True)
    site = prefix / "lib" / "python3" / "dist-packages"
    assert (site / "mindgraph" / "__init__.py").is_file()
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(site)
    code = ("import mindgraph as mg, sys; m = mg.load(sys.argv[1]).build(seed=1); m.step(3); "
            "print(mg.__file__); print(m.cycle)")
    r = subprocess.run([sys.executable, "-c", code, exp06], capture_output=True, text=True,
                       env=env, cwd=str(tmp_path))
    assert r.returncode == 0, r.stderr
    where, cycle = r.stdout.split()
    assert where.startswith(str(site)) and cycle == "3"
