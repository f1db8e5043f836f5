"""Every notebook in notebooks/ executes without error (short runs: DRAKE_LIMIT_WALK_SHORT=1)."""

from pathlib import Path

import nbformat
import pytest
from conftest import REPO
from nbclient import NotebookClient

pytestmark = [pytest.mark.notebook, pytest.mark.physics]

NOTEBOOKS = sorted((REPO / "notebooks").glob("*.ipynb"))


def test_there_are_notebooks():
    assert len(NOTEBOOKS) >= 4


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_notebook_executes(path: Path, tmp_path, monkeypatch):
    monkeypatch.setenv("DRAKE_LIMIT_WALK_SHORT", "1")
    monkeypatch.setenv("MPLBACKEND", "Agg")
    nb = nbformat.read(path, as_version=4)
    client = NotebookClient(nb, timeout=600, kernel_name="python3",
                            resources={"metadata": {"path": str(tmp_path)}})
    client.execute()
    errors = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])
              if o.get("output_type") == "error"]
    assert not errors
