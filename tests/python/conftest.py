"""The Python front end's tests (docs/python.md), run by CTest (`ctest -R python`) with
Debian's /usr/bin/python3 -m pytest. MINDGRAPH_BUILD_DIR names the build tree (its
python/ folder is put on sys.path, its bin/mindgraph is the CLI compared against)."""
import os
import pathlib
import sys

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
BUILD = pathlib.Path(os.environ.get("MINDGRAPH_BUILD_DIR", REPO / "build"))
sys.path.insert(0, str(BUILD / "python"))


@pytest.fixture(scope="session")
def repo():
    return REPO


@pytest.fixture(scope="session")
def build_dir():
    return BUILD


@pytest.fixture(scope="session")
def cli():
    return str(BUILD / "bin" / "mindgraph")


@pytest.fixture(scope="session")
def exp06():
    return str(REPO / "architectures" / "experiments" / "exp06.yaml")


@pytest.fixture(scope="session")
def exp07():  # an M2 file (reward R2)
    return str(REPO / "architectures" / "experiments" / "exp07.yaml")
