"""`pip install .` for the Python module (docs/python.md, "Installing with pip").

setuptools builds one extension, mindgraph._mindgraph, by running CMake on this tree:
configure with MINDGRAPH_PYTHON_WHEEL=ON (RPATH $ORIGIN: the module beside its libraries),
no tests and no benchmarks, for the interpreter that runs pip (Python3_EXECUTABLE), then
build the target _mindgraph alone (the framework, grid, codelets and experiment libraries
it links; not the CLI, the live server or the tests), and copy the module and those
libraries into the package. The version is project(VERSION) of CMakeLists.txt, which is
also the module's mindgraph.__version__.

Environment: CMAKE_BUILD_PARALLEL_LEVEL (jobs, default 2), CMAKE_CXX_COMPILER_LAUNCHER
(e.g. ccache: CMake reads it), MINDGRAPH_CMAKE_ARGS (more -D options, split on spaces),
MINDGRAPH_CMAKE_BUILD_DIR (the CMake build folder; default: under setuptools' build_temp).
A folder already configured is reused as it is (delete it to change options).
Needs cmake, a C++20 compiler and the libraries .ci/install-deps.sh installs (pybind11-dev,
python3-dev among them).
"""
import os
import pathlib
import re
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent


def cmake_version():
    text = (ROOT / "CMakeLists.txt").read_text()
    m = re.search(r"project\(\s*mindgraph\s+VERSION\s+([0-9][0-9.]*)", text)
    if not m:
        raise RuntimeError("CMakeLists.txt: no project(mindgraph VERSION x.y.z)")
    return m.group(1)


class CMakeExtension(Extension):
    def __init__(self, name):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = pathlib.Path(os.environ.get("MINDGRAPH_CMAKE_BUILD_DIR") or
                             pathlib.Path(self.build_temp) / "cmake").resolve()
        build.mkdir(parents=True, exist_ok=True)
        args = [
            "-DCMAKE_BUILD_TYPE=Release",
            "-DMINDGRAPH_PYTHON_WHEEL=ON",
            "-DMINDGRAPH_BUILD_PYTHON=ON",
            "-DMINDGRAPH_BUILD_TESTS=OFF",
            "-DMINDGRAPH_BUILD_BENCHMARKS=OFF",
            f"-DPython3_EXECUTABLE={sys.executable}",
            f"-DPYTHON_EXECUTABLE={sys.executable}",
        ]
        if shutil.which("ninja"):
            args += ["-G", "Ninja"]
        args += os.environ.get("MINDGRAPH_CMAKE_ARGS", "").split()
        if not (build / "CMakeCache.txt").exists():
            subprocess.run(["cmake", "-S", str(ROOT), "-B", str(build), *args], check=True)
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", "2")
        subprocess.run(["cmake", "--build", str(build), "-j", jobs, "--target", "_mindgraph"],
                       check=True)
        module = sorted((build / "python" / "mindgraph").glob("_mindgraph*.so"))
        if len(module) != 1:
            raise RuntimeError(f"expected one built module in {build}/python/mindgraph, got "
                               f"{[m.name for m in module]}")
        target = pathlib.Path(self.get_ext_fullpath(ext.name)).resolve()
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(module[0], target)
        for lib in sorted((build / "lib").glob("libmindgraph*.so*")):
            shutil.copyfile(lib, target.parent / lib.name)


setup(
    version=cmake_version(),
    packages=["mindgraph"],
    package_dir={"": "python"},
    ext_modules=[CMakeExtension("mindgraph._mindgraph")],
    cmdclass={"build_ext": CMakeBuild},
    zip_safe=False,
)
