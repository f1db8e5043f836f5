"""Parameter sweeps: a base scenario, axes over its fields, one run per point, one table.

`run_sweep(spec, out_dir, engine=...)` expands the spec (`sweep_spec`: every point's scenario
validated before anything runs), hands the points not yet finished to an engine
(`sweep_engines`: each point in a fresh process, hard timeout, crash isolation) and records each
one in the results folder as it finishes (`sweep_store`). Rerun with the same folder: finished
points (failed ones included, unless ``retry_failed``) are read back, not recomputed.

Modules: `sweep_spec` (the spec and its points), `sweep_engines` (where points run),
`sweep_point` (one point, in its own process), `sweep_store` (the results folder), this one (the
run: `run_sweep`, and the summary), `sweep_plots` (the maps).
"""

from __future__ import annotations

import dataclasses as dc
import sys
import time
from pathlib import Path

from drake_limit_walk.experiments.sweep_engines import (  # noqa: F401 (re-exported)
    DaskEngine,
    LocalEngine,
    kill_running_points,
    run_task,
)
from drake_limit_walk.experiments.sweep_spec import (  # noqa: F401 (re-exported)
    METHOD_AXIS,
    SCENARIO_AXIS,
    STATUSES,
    SWEEP_DIR,
    TIMING_COLUMNS,
    MapsConfig,
    Point,
    SweepError,
    SweepSpec,
    builtin_sweeps,
    expand,
    load_sweep,
    parse_sweep,
    with_quick,
)
from drake_limit_walk.experiments.sweep_store import SweepStore, _atomic_text, read_table  # noqa: F401 (re-exported)


@dc.dataclass
class SweepOutcome:
    table: object  # pandas DataFrame
    ran: int
    reused: int
    wall_time_s: float
    engine: str


def run_sweep(spec: SweepSpec, out_dir: str | Path, *, engine=None, keep_runs: bool = False,
              retry_failed: bool = False, progress: bool = True,
              timeout_s: float | None = None) -> SweepOutcome:
    """Runs every point not yet finished in ``out_dir``; returns the whole table.

    Args:
        spec: a parsed spec (`load_sweep`, `with_quick`).
        out_dir: the results folder (created; reused to resume).
        engine: `LocalEngine` (default, one job per core) or `DaskEngine`.
        keep_runs: also write each point's results folder under ``runs/<point>``.
        retry_failed: run again the points recorded as failed or timed out.
        progress: a tqdm bar over the points (stderr).
        timeout_s: per-point timeout [s] (default: the spec's ``timeout_s``).
    """
    from tqdm import tqdm

    points = expand(spec)
    engine = engine or LocalEngine()
    store = SweepStore(out_dir)
    store.open(spec, points)
    done = store.finished()
    rows, todo = {}, []
    for p in points:
        row = done.get(p.id)
        if row is not None and (row.get("status") == "ok" or not retry_failed):
            rows[p.id] = row
        else:
            todo.append(p)
    timeout = spec.timeout_s if timeout_s is None else timeout_s
    runs = store.out / "runs"
    tasks = [{"point": p.id, "index": p.index, "seed": p.seed, "axes": p.axes,
              "scenario_yaml": p.scenario_yaml, "timeout_s": timeout,
              "keep_dir": str((runs / f"{p.index:04d}-{p.id}").resolve()) if keep_runs else None}
             for p in todo]
    start = time.perf_counter()
    bar = tqdm(total=len(points), initial=len(rows), desc=spec.name, unit="point", disable=not progress,
               file=sys.stderr, dynamic_ncols=True)
    try:
        if rows:
            store.write_table(list(rows.values()))
        for row in engine.run(tasks):
            store.append(row)
            rows[row["point"]] = row
            store.write_table(list(rows.values()))
            bar.update(1)
            bar.set_postfix_str(_status_counts(rows.values()))
    finally:
        bar.close()
    wall = time.perf_counter() - start
    table = store.write_table(list(rows.values())) if rows else None
    outcome = SweepOutcome(table, len(tasks), len(points) - len(tasks), wall, engine.describe())
    _atomic_text(store.out / "summary.md", summary_markdown(spec, outcome))
    return outcome


def _status_counts(rows) -> str:
    counts = {s: 0 for s in STATUSES}
    for r in rows:
        counts[r["status"]] = counts.get(r["status"], 0) + 1
    return ", ".join(f"{k} {v}" for k, v in counts.items() if v)


def summary_markdown(spec: SweepSpec, outcome: SweepOutcome) -> str:
    """Points by status and, per method, how many walked and fell; wall time and throughput."""
    table = outcome.table
    lines = [f"# Sweep {spec.name}", ""] + ([spec.description, ""] if spec.description else []) + [
             f"- engine: {outcome.engine}",
             f"- points: {len(table)} ({outcome.ran} run now, {outcome.reused} read back from points.jsonl)",
             f"- status: {_status_counts(table.to_dict('records'))}",
             f"- wall time of this invocation: {outcome.wall_time_s:.1f} s"
             + (f", {outcome.ran / outcome.wall_time_s * 60:.1f} points per minute" if outcome.ran else ""),
             ""]
    ok = table[table["status"] == "ok"]
    if len(ok) and METHOD_AXIS in table:
        lines += ["| method | points | walked | fell | failed |", "|---|---|---|---|---|"]
        for method, group in table.groupby(METHOD_AXIS, sort=False):
            good = group[group["status"] == "ok"]
            fell = int(good["fell"].astype(bool).sum())
            lines.append(f"| {method} | {len(group)} | {len(good) - fell} | {fell} | {len(group) - len(good)} |")
    return "\n".join(lines) + "\n"
