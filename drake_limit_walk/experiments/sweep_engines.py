"""Where a sweep's points run: `LocalEngine` (``jobs`` points at a time on this machine) and
`DaskEngine` (a Dask ``distributed`` scheduler: a ``LocalCluster``, ``dask-jobqueue`` or
Kubernetes deployment). Either way each point runs `run_task`: its scenario YAML text and seed
in a fresh process (`sweep_point`: hard timeout, crash isolation), one thread of BLAS each.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor, as_completed
from pathlib import Path

from drake_limit_walk.experiments.metrics import METRIC_KEYS
from drake_limit_walk.experiments.sweep_point import RESULT_PREFIX
from drake_limit_walk.experiments.sweep_spec import PINNED_THREADS, SweepError

# The point processes running in this process (killed on an interrupt).
_LIVE: set[subprocess.Popen] = set()
_LIVE_LOCK = threading.Lock()


def run_task(task: dict) -> dict:
    """Runs one point in a fresh process; returns its row (never raises for the point's sake).

    ``task``: point, index, seed, axes, scenario_yaml, timeout_s, keep_dir (or None).
    """
    started = time.time()
    t0 = time.perf_counter()
    _remove_partial_results(task["keep_dir"])  # left by an interrupted sweep
    env = {**os.environ, **PINNED_THREADS}
    proc = subprocess.Popen([sys.executable, "-m", "drake_limit_walk.experiments.sweep_point"],
                            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, env=env)
    with _LIVE_LOCK:
        _LIVE.add(proc)
    payload = json.dumps({k: task[k] for k in ("point", "seed", "scenario_yaml", "keep_dir")})
    status, error, metrics = "ok", "", {}
    try:
        out, err = proc.communicate(payload, timeout=task["timeout_s"])
        lines = [ln for ln in out.splitlines() if ln.startswith(RESULT_PREFIX)]
        result = json.loads(lines[-1][len(RESULT_PREFIX):]) if lines else None
        if result is None:
            tail = " | ".join(err.strip().splitlines()[-3:])
            status, error = "failed", f"the point's process exited with {proc.returncode} and no result: {tail}"
        elif "error" in result:
            status, error = "failed", result["error"]
        else:
            metrics = result["metrics"]
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.communicate()
        status, error = "timeout", f"no result within timeout_s={task['timeout_s']:g} s; killed"
    finally:
        with _LIVE_LOCK:
            _LIVE.discard(proc)
    if status != "ok":  # a point killed while writing its folder leaves the temporary one
        _remove_partial_results(task["keep_dir"])
    row = {"point": task["point"], "index": task["index"], "seed": task["seed"], **task["axes"],
           "status": status, "error": error, "started_at": started,
           "point_wall_time_s": time.perf_counter() - t0}
    row.update({k: metrics.get(k) for k in METRIC_KEYS})
    return row


def _remove_partial_results(keep_dir: str | None) -> None:
    """Removes the temporary folders a killed point left beside its results folder
    (`results.write_folder` writes ``.<name>.tmp-*`` and renames it only when complete)."""
    if keep_dir is None:
        return
    keep = Path(keep_dir)
    if keep.parent.is_dir():
        for tmp in keep.parent.glob(f".{keep.name}.tmp-*"):
            shutil.rmtree(tmp, ignore_errors=True)


def kill_running_points() -> None:
    """Kills the point processes this process started (an interrupted local sweep)."""
    with _LIVE_LOCK:
        for proc in list(_LIVE):
            proc.kill()


# ------------------------------------------------------------------------------------------
# Engines: each runs tasks and yields rows as they finish.


class LocalEngine:
    """``jobs`` points at a time on this machine (threads that each wait on a point's process)."""

    def __init__(self, jobs: int | None = None):
        if jobs is None:
            jobs = os.cpu_count() or 1
        if not isinstance(jobs, int) or jobs < 1:
            raise SweepError(f"--jobs={jobs!r} must be an integer >= 1")
        self.jobs = jobs

    def describe(self) -> str:
        return f"local, {self.jobs} worker process(es)"

    def run(self, tasks: list[dict]):
        pool = ThreadPoolExecutor(max_workers=self.jobs)
        try:
            futures = [pool.submit(run_task, task) for task in tasks]
            for future in as_completed(futures):
                yield future.result()
        finally:
            pool.shutdown(wait=False, cancel_futures=True)
            kill_running_points()


SCHEDULER_ADDRESS = re.compile(r"^(tcp|tls|ucx|ws|wss)://[^\s:/]+:\d{1,5}$")


class DaskEngine:
    """The points on a Dask ``distributed`` scheduler: an address (``tcp://host:8786``) or a
    ``distributed.Client`` / ``LocalCluster`` the caller made. Each worker runs one point at a time
    per thread (start workers with ``--nthreads 1``); the point itself runs in a child process."""

    def __init__(self, scheduler, *, connect_timeout: float = 10.0):
        from distributed import Client

        self._own = False
        if isinstance(scheduler, str):
            if not SCHEDULER_ADDRESS.match(scheduler):
                raise SweepError(f"--scheduler {scheduler!r} is not a scheduler address; e.g. tcp://host:8786")
            try:
                self.client = Client(scheduler, timeout=f"{connect_timeout}s")
            except (OSError, TimeoutError) as e:
                raise SweepError(f"--scheduler {scheduler!r}: cannot reach a Dask scheduler within "
                                 f"{connect_timeout:g} s ({type(e).__name__})") from None
            self._own = True
        elif isinstance(scheduler, Client):
            self.client = scheduler
        else:  # a cluster object (LocalCluster, a dask-jobqueue cluster, ...)
            self.client = Client(scheduler)
            self._own = True

    def describe(self) -> str:
        workers = self.client.scheduler_info().get("workers", {})
        return f"Dask at {self.client.scheduler.address}, {len(workers)} worker(s)"

    def run(self, tasks: list[dict]):
        from distributed import as_completed as dask_as_completed

        futures = [self.client.submit(run_task, task, key=f"sweep-point-{task['point']}", pure=False)
                   for task in tasks]
        try:
            for future in dask_as_completed(futures):
                yield future.result()
        finally:
            self.client.cancel(futures)

    def close(self) -> None:
        if self._own:
            self.client.close()


# ------------------------------------------------------------------------------------------
# The results folder
