"""What the version benchmarks share: another git revision checked out beside this one, and
workers that run a version's package (`ik_versions.py`, `walk_versions.py`, `walk_benchmark.py`,
`log_versions.py`)."""

from __future__ import annotations

import contextlib
import json
import os
import subprocess
import tempfile
from collections.abc import Iterator
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent


def short_rev(rev: str = "HEAD") -> str:
    """The short hash of ``rev`` in this checkout."""
    return subprocess.run(["git", "-C", str(REPO), "rev-parse", "--short", rev], capture_output=True, text=True,
                          check=True).stdout.strip()


def this_checkout() -> str:
    """This checkout's label: its short hash, "+changes" when the package has uncommitted ones."""
    dirty = subprocess.run(["git", "-C", str(REPO), "status", "--porcelain", "drake_limit_walk"],
                           capture_output=True, text=True).stdout.strip()
    return short_rev() + ("+changes" if dirty else "")


@contextlib.contextmanager
def worktree(rev: str) -> Iterator[Path]:
    """``rev`` checked out in a temporary git worktree (removed afterwards)."""
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "rev"
        subprocess.run(["git", "-C", str(REPO), "worktree", "add", "--detach", str(path), rev],
                       check=True, capture_output=True)
        try:
            yield path
        finally:
            subprocess.run(["git", "-C", str(REPO), "worktree", "remove", "--force", str(path)],
                           capture_output=True)


def run_worker(path: Path, command: list[str], env: dict | None = None) -> dict:
    """Runs ``command`` (a Python worker printing one JSON line last, with its ``package``: the
    imported ``drake_limit_walk.__file__``) on the version at ``path``; returns that JSON.

    In the version's folder, on ``PYTHONPATH``: ``python -c`` (and ``-m``) put the working
    directory first on ``sys.path``, so a worker started in this checkout's root would import
    this checkout whatever ``PYTHONPATH`` says. The package it imported is checked."""
    env = dict(os.environ if env is None else env, PYTHONPATH=str(path))
    out = subprocess.run(command, env=env, cwd=path, capture_output=True, text=True)
    if out.returncode != 0:
        raise SystemExit(f"{' '.join(command[:3])} ... on {path} failed:\n{out.stderr[-2000:]}")
    result = json.loads(out.stdout.strip().splitlines()[-1])
    if not Path(result["package"]).resolve().is_relative_to(path.resolve()):
        raise SystemExit(f"the worker imported drake_limit_walk from {result['package']}, not from {path}")
    return result
