"""The notebook of examples/notebooks/ runs clean (nbclient, Debian's python3-nbclient and
python3-ipykernel): any cell error fails."""
import os
import shutil

import nbformat
import pytest
from nbclient import NotebookClient


def test_notebook_runs_clean(repo, build_dir, tmp_path):
    # Run as a copy outside the repository: it finds the architecture through
    # mg.find_data_file (the source tree the module was built from), not the working directory.
    path = tmp_path / "mindgraph_python.ipynb"
    shutil.copy(repo / "examples" / "notebooks" / "mindgraph_python.ipynb", path)
    nb = nbformat.read(str(path), as_version=4)
    os.environ["PYTHONPATH"] = str(build_dir / "python")  # the kernel's environment
    os.environ["MPLBACKEND"] = "module://matplotlib_inline.backend_inline"
    client = NotebookClient(nb, timeout=600, kernel_name="python3",
                            resources={"metadata": {"path": str(path.parent)}})
    client.execute()
    errors = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])
              if o.get("output_type") == "error"]
    assert not errors
    printed = "".join(o.get("text", "") for o in nb.cells[1].get("outputs", []))
    assert str(repo / "architectures" / "experiments" / "exp06.yaml") in printed
    images = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])
              if "image/png" in o.get("data", {})]
    assert len(images) >= 2  # the two training curves were drawn
