"""Importing the package loads what building and simulating a diagram needs, and not the
plotting or the distributed engines (they load when a run writes plots or a sweep goes to Dask)."""

import ast
import subprocess
import sys
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[1] / "drake_limit_walk"


def test_import_loads_neither_matplotlib_nor_dask():
    code = ("import sys, drake_limit_walk\n"
            "heavy = sorted({m.split('.')[0] for m in sys.modules} & {'matplotlib', 'dask', 'distributed'})\n"
            "print(','.join(heavy))")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert result.stdout.strip() == ""


def test_layers_point_one_way():
    """The builders, the blocks and the laws import nothing from `experiments/` (the CLI, the
    scenario loader, presets and sweeps sit above them)."""
    below = [PACKAGE / f for f in ("walking_diagram.py", "hold_diagram.py", "robot_diagrams.py", "built_diagram.py",
                                   "scenario.py")]
    for folder in ("systems", "walking", "ik", "robot", "math"):
        below += sorted((PACKAGE / folder).rglob("*.py"))
    assert len(below) > 30
    for path in below:
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.ImportFrom) and node.module:
                assert not node.module.startswith("drake_limit_walk.experiments"), (path.name, node.module)
            if isinstance(node, ast.Import):
                assert not any(a.name.startswith("drake_limit_walk.experiments") for a in node.names), path.name
