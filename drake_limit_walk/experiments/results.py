"""Results folders: written completely or not at all.

A run writes into a hidden temporary folder beside the target and renames it into place once every
file is written; an existing folder of the same name is replaced only then. If anything fails, the
temporary folder is removed and the target is left as it was.

Contents: ``metrics.json``, ``log.npz`` (every logged series, time in ``t``), PNG plots, and
``replay.html`` (a self-contained Meshcat recording) when a replay was recorded.
"""

from __future__ import annotations

import json
import math
import os
import shutil
import tempfile
from pathlib import Path

import numpy as np


def check_writable(out_dir: str | Path) -> Path:
    """Raises OSError with a clear message if ``out_dir`` cannot be created or written."""
    out = Path(out_dir).resolve()
    parent = out.parent
    probe = parent
    while not probe.exists():
        probe = probe.parent
    if out.exists() and not out.is_dir():
        raise OSError(f"--out {str(out_dir)!r} exists and is not a folder")
    # Try it: permission bits do not tell for root or for special file systems.
    try:
        if not probe.is_dir():
            raise OSError("not a folder")
        Path(tempfile.mkdtemp(prefix=".write-check-", dir=probe)).rmdir()
    except OSError as e:
        reason = e.strerror or str(e)
        raise OSError(f"--out {str(out_dir)!r}: cannot write in {str(probe)!r} ({reason})") from None
    return out


def _json_ready(value):
    if isinstance(value, dict):
        return {k: _json_ready(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_json_ready(v) for v in value]
    if isinstance(value, (np.floating, float)):
        v = float(value)
        return v if math.isfinite(v) else None
    if isinstance(value, (np.integer,)):
        return int(value)
    if isinstance(value, np.bool_):
        return bool(value)
    return value


def write_folder(out_dir: str | Path, writer) -> Path:
    """Creates ``out_dir`` atomically: ``writer(tmp)`` fills a temporary folder beside it, which
    then replaces ``out_dir`` (an existing folder is replaced only once the new one is complete).
    On any error the temporary folder is removed and ``out_dir`` is left as it was."""
    out = check_writable(out_dir)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.tmp-", dir=out.parent))
    try:
        writer(tmp)
        if out.exists():
            old = Path(tempfile.mkdtemp(prefix=f".{out.name}.old-", dir=out.parent))
            os.replace(out, old / out.name)
            os.replace(tmp, out)
            shutil.rmtree(old, ignore_errors=True)
        else:
            os.replace(tmp, out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return out


def json_text(data) -> str:
    """JSON with non-finite floats as null (a stable, strict interface)."""
    return json.dumps(_json_ready(data), indent=2) + "\n"


def json_line(data) -> str:
    """`json_text` on one line (no newline at the end), e.g. for a JSON-lines file."""
    return json.dumps(_json_ready(data), separators=(",", ":"))


def write_results(
    out_dir: str | Path,
    *,
    metrics: dict,
    logs: dict[str, np.ndarray],
    figures: dict[str, object] | None = None,
    replay_html: str | None = None,
    extra_files: dict[str, str] | None = None,
) -> Path:
    """Writes a results folder atomically; returns its path.

    Args:
        out_dir: the results folder (created, or replaced when complete).
        metrics: JSON-serialisable metrics (non-finite floats become null).
        logs: arrays saved in ``log.npz``.
        figures: file name -> matplotlib Figure, saved as PNG.
        replay_html: the Meshcat recording as one HTML text.
        extra_files: file name -> text (e.g. the scenario YAML).
    """

    def writer(tmp: Path) -> None:
        (tmp / "metrics.json").write_text(json_text(metrics), encoding="utf-8")
        np.savez_compressed(tmp / "log.npz", **{k: np.asarray(v) for k, v in logs.items()})
        for name, fig in (figures or {}).items():
            fig.savefig(tmp / name, dpi=110)
        if replay_html is not None:
            (tmp / "replay.html").write_text(replay_html, encoding="utf-8")
        for name, text in (extra_files or {}).items():
            (tmp / name).write_text(text, encoding="utf-8")

    return write_folder(out_dir, writer)
