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


def test_version_is_the_cmake_projects(repo):
    """mindgraph.__version__ (the C++ MINDGRAPH_VERSION) is project(VERSION) of
    CMakeLists.txt, which setup.py gives pip too (pip_install.sh checks the installed one)."""
    import re

    import mindgraph as mg
    text = (repo / "CMakeLists.txt").read_text()
    assert mg.__version__ == re.search(r"project\(mindgraph VERSION ([0-9.]+)", text).group(1)
    r = subprocess.run([sys.executable, "setup.py", "--version"], cwd=str(repo),
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert r.stdout.split()[-1] == mg.__version__
