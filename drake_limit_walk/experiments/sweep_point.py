"""One sweep point, run in its own process: ``python -m drake_limit_walk.experiments.sweep_point``.

Reads one JSON object on stdin — ``{"scenario_yaml": ..., "seed": ..., "keep_dir": ...}`` —
builds the diagram from the scenario text, simulates it and writes one JSON line to stdout:
``{"metrics": {...}}``, or ``{"error": "Type: message"}`` with exit status 1 when the run raised.

Why a process per point (see docs/sweeps.md): a hung point can then be killed at its timeout on
any engine (a thread cannot be), a crash in a native library costs one point and not the worker,
and each run starts from a fresh interpreter (no state carried between points; ~1 s of imports,
a few per cent of a 10 s walk). BLAS/OpenMP threads are pinned to 1 by the parent's environment.
A watchdog ends this process if its parent goes away (an interrupted sweep leaves no orphans).
"""

import json
import os
import sys
import threading
import time

RESULT_PREFIX = "SWEEP-POINT-RESULT "


def _watch_parent(parent: int) -> None:
    while True:
        if os.getppid() != parent:
            os._exit(3)
        time.sleep(0.5)


def run(task: dict) -> dict:
    """Runs the point in this process; returns its metrics (raises what the run raises)."""
    import numpy as np

    from drake_limit_walk.experiments.runner import run_scenario
    from drake_limit_walk.experiments.scenario import load_scenario_text

    np.random.seed(int(task.get("seed", 0)) % 2**32)  # nothing in a run draws today; recorded anyway
    scenario = load_scenario_text(task["scenario_yaml"], source=f"point {task.get('point', '?')}")
    keep = task.get("keep_dir")
    result = run_scenario(scenario, keep, replay=False, progress=False)
    return result.metrics


def main() -> int:
    threading.Thread(target=_watch_parent, args=(os.getppid(),), daemon=True).start()
    task = json.loads(sys.stdin.read())
    try:
        out = {"metrics": run(task)}
        code = 0
    except Exception as e:  # reported to the sweep as this point's error, the sweep goes on
        out = {"error": f"{type(e).__name__}: {' '.join(str(e).split())}"}
        code = 1
    from drake_limit_walk.experiments.results import json_line

    sys.stdout.write(RESULT_PREFIX + json_line(out) + "\n")
    sys.stdout.flush()
    return code


if __name__ == "__main__":
    sys.exit(main())
