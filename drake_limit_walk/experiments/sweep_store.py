"""A sweep's results folder: ``points.jsonl`` gets one line per finished point as it finishes
(fsync'd; the record of what is done), and ``sweep.parquet`` / ``sweep.csv`` (one row per point
of the spec: its axes, status, error text, wall time and every metric of `metrics.METRIC_KEYS`)
are rewritten atomically after each point. A torn last line (a sweep killed while writing) is
skipped when read back.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import yaml

from drake_limit_walk.experiments.results import json_line
from drake_limit_walk.experiments.sweep_spec import Point, SweepError, SweepSpec


class SweepStore:
    """``points.jsonl`` (append-only record) and the table, in ``out_dir``."""

    def __init__(self, out_dir: str | Path):
        self.out = Path(out_dir)
        self.log = self.out / "points.jsonl"

    def open(self, spec: SweepSpec, points: list[Point]) -> None:
        self.out.mkdir(parents=True, exist_ok=True)
        _atomic_text(self.out / "spec.yaml", spec.text or yaml.safe_dump({"name": spec.name}))
        _atomic_text(self.out / "points.yaml", yaml.safe_dump(
            [{"point": p.id, "index": p.index, "seed": p.seed, "axes": p.axes} for p in points], sort_keys=False))

    def finished(self) -> dict[str, dict]:
        """point id -> its last recorded row (a torn last line from a killed run is skipped)."""
        rows = {}
        if self.log.is_file():
            for line in self.log.read_text(encoding="utf-8").splitlines():
                try:
                    row = json.loads(line)
                except json.JSONDecodeError:
                    continue
                if isinstance(row, dict) and "point" in row:
                    rows[row["point"]] = row
        return rows

    def append(self, row: dict) -> None:
        with open(self.log, "a", encoding="utf-8") as f:
            f.write(json_line(row) + "\n")
            f.flush()
            os.fsync(f.fileno())

    def write_table(self, rows: list[dict]):
        import pandas as pd

        table = pd.DataFrame(sorted(rows, key=lambda r: r["index"]))
        for name, write in (("sweep.parquet", lambda p: table.to_parquet(p, index=False)),
                            ("sweep.csv", lambda p: table.to_csv(p, index=False))):
            tmp = self.out / f".{name}.tmp"
            write(tmp)
            os.replace(tmp, self.out / name)
        return table


def _atomic_text(path: Path, text: str) -> None:
    tmp = path.with_name(f".{path.name}.tmp")
    tmp.write_text(text, encoding="utf-8")
    os.replace(tmp, path)


def read_table(out_dir: str | Path):
    """The sweep table of a results folder (pandas DataFrame)."""
    import pandas as pd

    path = Path(out_dir) / "sweep.parquet"
    if not path.is_file():
        raise SweepError(f"{str(out_dir)!r} has no sweep.parquet: run the sweep first")
    return pd.read_parquet(path)
