#!/usr/bin/env bash
# `pip install .` into a fresh virtual environment, offline, with Debian's tools (issue 31,
# item 3; docs/python.md, "Installing with pip"):
#   pip_install.sh SOURCE_DIR WORK_DIR
# copies the source tree (no build folders, no .git) to WORK_DIR/src, makes a venv with
# /usr/bin/python3 -m venv --system-site-packages (numpy, setuptools, wheel: Debian's), runs
# pip install --no-build-isolation --no-index WORK_DIR/src in it, deletes the copy (the
# installed package must not need it), and from another folder, without PYTHONPATH, imports
# mindgraph from the venv, checks mindgraph.__version__ against CMakeLists.txt's
# project(VERSION) and the installed metadata, and runs a few steps of a mind and an env.
# The CMake build in the copy is WORK_DIR/src/build, at the depth of the main build, so that
# ccache (when it works; CCACHE_BASEDIR the copy) finds most objects of the main build.
set -euo pipefail
source_dir=$(cd "$1" && pwd)
work=$2
rm -rf "$work"
mkdir -p "$work/src" "$work/run"
tar -C "$source_dir" --exclude='./build*' --exclude=./.git --exclude='./results*' \
  --exclude='./out*' --exclude=./.ccache --exclude='./examples/*/build' \
  --exclude=./tests/live/browser/node_modules -cf - . | tar -C "$work/src" -xf -
if command -v ccache >/dev/null 2>&1 && command -v c++ >/dev/null 2>&1; then
  printf 'int main() { return 0; }\n' >"$work/probe.cpp"
  if ccache c++ -c "$work/probe.cpp" -o "$work/probe.o" >/dev/null 2>&1; then
    export CMAKE_CXX_COMPILER_LAUNCHER=ccache CCACHE_BASEDIR="$work/src" CCACHE_NOHASHDIR=1
    export CCACHE_IGNOREOPTIONS="${CCACHE_IGNOREOPTIONS:--Werror}"
  fi
fi
export CMAKE_BUILD_PARALLEL_LEVEL=${CMAKE_BUILD_PARALLEL_LEVEL:-2}
export MINDGRAPH_CMAKE_BUILD_DIR="$work/src/build"
unset PYTHONPATH
/usr/bin/python3 -m venv --system-site-packages "$work/venv"
t0=$SECONDS
"$work/venv/bin/python" -m pip install --no-build-isolation --no-index --no-deps \
  --disable-pip-version-check -q "$work/src"
echo "== pip install: $((SECONDS - t0)) s"
version=$(sed -n 's/^project(mindgraph VERSION \([0-9.]*\).*/\1/p' "$source_dir/CMakeLists.txt")
rm -rf "$work/src"
cd "$work/run"
"$work/venv/bin/python" - "$version" "$source_dir" "$work/venv" <<'PY'
import importlib.metadata
import pathlib
import sys

version, source, venv = sys.argv[1], pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3])
import mindgraph as mg

where = pathlib.Path(mg.__file__).resolve()
assert str(where).startswith(str(venv.resolve())), f"mindgraph imported from {where}"
assert mg.__version__ == version, (mg.__version__, version)
assert importlib.metadata.version("mindgraph") == version
mind = mg.load(source / "architectures/experiments/exp06.yaml").build(seed=1)
mind.step(5)
assert mind.cycle == 5
env = mg.GridEnv(source / "architectures/extensions/two_drives.yaml", seed=0)
obs, info = env.reset()
for _ in range(5):
    obs, reward, terminated, truncated, info = env.step(1)
assert obs.shape == (51,) and info["step"] == 5
venv_env = mg.GridVectorEnv(source / "architectures/experiments/exp06.yaml", num_envs=8, seed=0)
venv_env.reset()
assert venv_env.step([0] * 8)[0].shape == (8, 50)
print(f"mindgraph {mg.__version__} from {where.parent}: ok")
PY
