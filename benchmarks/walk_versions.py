"""Benchmark: the walking loop of this checkout against that of another git revision, in one run.

walk_forward (10 s by default) in physics and on the ideal robot, each version in its own Python
process (a version is a git worktree put on ``PYTHONPATH``), alternating round by round so that a
slow spell of this shared machine hits both. Reported per robot and version: the simulation's
wall time (median and range over the rounds), the whole run's (with the metrics and the derived
series), and the distance walked, which must agree to the bit where the change is meant to keep
the behaviour. Usage::

    python benchmarks/walk_versions.py REV [--rounds 3] [--duration 10]
"""

from __future__ import annotations

import argparse
import statistics
import sys
from pathlib import Path

from _versions import REPO, run_worker, this_checkout, worktree

ROBOTS = ("physics", "ideal")
_WORKER = r"""
import json, sys, time
import drake_limit_walk
from drake_limit_walk.experiments.runner import run_scenario
from drake_limit_walk.experiments.scenario import load_scenario
robot, duration = sys.argv[1], sys.argv[2]
overrides = ["record.replay=false", f"walking.robot={robot}"]
run_scenario(load_scenario("walk_forward", [*overrides, "duration=1"]), progress=False)  # compile, caches
start = time.perf_counter()
r = run_scenario(load_scenario("walk_forward", [*overrides, f"duration={duration}"]), progress=False)
print(json.dumps({"sim": r.metrics["wall_time_s"], "run": time.perf_counter() - start,
                  "distance": r.metrics["distance_x_m"], "package": drake_limit_walk.__file__}))
"""


def _run(path: Path, robot: str, duration: float) -> dict:
    return run_worker(path, [sys.executable, "-c", _WORKER, robot, str(duration)])


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("rev", help="the git revision to compare against")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--duration", type=float, default=10.0)
    args = parser.parse_args(argv)
    here = this_checkout()
    runs: dict[tuple[str, str], list[dict]] = {}
    with worktree(args.rev) as old:
        for _ in range(args.rounds):
            for label, path in ((args.rev, old), (f"this checkout ({here})", REPO)):
                for robot in ROBOTS:
                    runs.setdefault((robot, label), []).append(_run(path, robot, args.duration))
    print(f"walk_forward {args.duration:g} s, {args.rounds} alternating rounds per version\n")
    print("| robot | version | simulation wall time median [s] (min..max) | whole run [s] (min..max) | distance [m] |")
    print("|---|---|---|---|---|")
    for (robot, label), rows in sorted(runs.items()):
        sim, run = [r["sim"] for r in rows], [r["run"] for r in rows]
        print(f"| {robot} | {label} | {statistics.median(sim):.2f} ({min(sim):.2f}..{max(sim):.2f}) | "
              f"{statistics.median(run):.2f} ({min(run):.2f}..{max(run):.2f}) | {rows[0]['distance']:.6f} |")


if __name__ == "__main__":
    main()
