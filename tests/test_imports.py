"""Importing the package loads what building and simulating a diagram needs, and not the
plotting or the distributed engines (they load when a run writes plots or a sweep goes to Dask)."""

import subprocess
import sys


def test_import_loads_neither_matplotlib_nor_dask():
    code = ("import sys, drake_limit_walk\n"
            "heavy = sorted({m.split('.')[0] for m in sys.modules} & {'matplotlib', 'dask', 'distributed'})\n"
            "print(','.join(heavy))")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert result.stdout.strip() == ""
