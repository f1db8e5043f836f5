"""Benchmark: the walking loop against its cost floor, and against another revision, in one run.

Each measurement runs in its own Python process: this checkout and, with ``--rev``, a git
worktree of that revision (each put on ``PYTHONPATH``), under this interpreter and every
``--python`` one given (e.g. a Python 3.12 environment with the newest drake), alternating round
by round so that a slow spell of this shared machine hits every version and interpreter alike.

The runs (10 s simulated each): walk_forward in physics (the whole loop of Fig. 2, default
logging); stand, the same plant and servo holding a posture (the cost floor); and walk_forward on
the ideal robot (the paper's kinematic setting: the control loop alone, no plant). Without
``--rev``, also the servo as the plant's own PD controllers and a 2 ms plant step, each beside its
own floor (``--all-variants`` adds them with ``--rev`` too). Last, the sweep throughput: runs per
minute of walk_forward (the whole run: build, simulate, metrics) on 1 and 2 worker processes
(BLAS/OpenMP threads pinned to 1), per version and interpreter, and, without ``--rev``, the
split per block from cProfile on a shorter run (profiling slows Python down, so only the fractions
are reported). Usage::

    python benchmarks/walk_benchmark.py [--rev main] [--python .venv312/bin/python] [--duration 10]
        [--rounds 3] [--sweep-runs 4] [--all-variants] [--csv OUT.csv]
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent

# Which block a profiled function belongs to (by its file path inside the package).
BLOCKS = {
    "ik/": "IK (ik/, prioritized_ik)",
    "systems/prioritized_ik": "IK (ik/, prioritized_ik)",
    "systems/walking_controller": "controller (walking_controller, com_zmp)",
    "walking/": "controller (walking_controller, com_zmp)",
    "math/com_zmp": "controller (walking_controller, com_zmp)",
    "systems/joint_servo": "servo (joint_servo)",
    "systems/torso_stabilizer": "stabilizer + estimators",
    "systems/com_state_estimator": "stabilizer + estimators",
    "systems/sole_corner_estimator": "stabilizer + estimators",
    "systems/contact_monitor": "stabilizer + estimators",
    "systems/balance_feedback": "stabilizer + estimators",
    "math/rotation": "IK (ik/, prioritized_ik)",
    "systems/reference_com_integrator": "integrator, mitigation, weights",
    "systems/velocity_mitigation": "integrator, mitigation, weights",
    "systems/task_weight_scheduler": "integrator, mitigation, weights",
    "systems/command_limiter": "command limiter",
    "systems/tick_recorder": "the log (tick_recorder)",
}

# name -> (scenario, plant time step or None, overrides, the floor it is compared with, label)
VARIANTS = {
    "walk": ("walk_forward", None, (), "stand", "walk_forward (whole loop of Fig. 2)"),
    "stand": ("stand", None, (), None, "stand (same plant, servo holding a posture): the floor"),
    "walk_ideal": ("walk_forward", None, ("walking.robot=ideal",), "stand",
                   "walk_forward, ideal robot (the control loop alone, no plant)"),
    "walk_pd": ("walk_forward", None, ("servo.implementation=plant",), "stand_pd", "walk_forward, servo = plant PD"),
    "stand_pd": ("stand", None, ("servo.implementation=plant",), None, "stand, servo = plant PD"),
    "walk2": ("walk_forward", 0.002, (), "stand2", "walk_forward, plant step 2 ms"),
    "stand2": ("stand", 0.002, (), None, "stand, plant step 2 ms"),
}
CORE = ("walk", "stand", "walk_ideal")


# Worker side (runs in the version's process). ------------------------------------------------
def _timed_run(name: str, duration: float, time_step: float | None = None, overrides=()) -> float:
    from drake_limit_walk.experiments.runner import build_diagram, simulate
    from drake_limit_walk.experiments.scenario import load_scenario

    sc = load_scenario(name, list(overrides))
    sc.duration = duration
    if time_step is not None:
        sc.robot.plant.time_step = time_step
    built = build_diagram(sc)
    _, wall = simulate(built, duration)
    return wall


def _one_walk(duration: float) -> None:
    from drake_limit_walk.experiments.runner import run_scenario
    from drake_limit_walk.experiments.scenario import load_scenario

    run_scenario(load_scenario("walk_forward", ["record.replay=false", f"duration={duration}"]), progress=False)


def _sweep_throughput(duration: float, workers: int, runs: int) -> float:
    """Runs per minute of ``runs`` walk_forward runs on ``workers`` worker processes."""
    import time
    from concurrent.futures import ProcessPoolExecutor

    start = time.perf_counter()
    with ProcessPoolExecutor(max_workers=workers) as pool:
        list(pool.map(_one_walk, [duration] * runs))
    return runs / ((time.perf_counter() - start) / 60.0)


def _block_of(filename: str) -> str:
    if "drake_limit_walk" not in filename:
        return "Drake (plant, simulator, bindings), numpy, the IK's numba kernels, the rest"
    rel = filename.split("drake_limit_walk/", 1)[-1]
    for prefix, block in BLOCKS.items():
        if rel.startswith(prefix):
            return block
    return "other package code"


def _block_split(duration: float) -> dict[str, float]:
    import cProfile
    import pstats

    from drake_limit_walk.experiments.runner import build_diagram, simulate
    from drake_limit_walk.experiments.scenario import load_scenario

    sc = load_scenario("walk_forward")
    sc.duration = duration
    built = build_diagram(sc)
    profiler = cProfile.Profile()
    profiler.enable()
    simulate(built, duration)
    profiler.disable()
    stats = pstats.Stats(profiler)
    total = sum(v[2] for v in stats.stats.values())  # total internal time
    split: dict[str, float] = {}
    for (filename, _, _), (_, _, tottime, _, _) in stats.stats.items():
        split[_block_of(filename)] = split.get(_block_of(filename), 0.0) + tottime
    return {k: v / total for k, v in split.items()}


def _worker(kind: str, args: list[str]) -> None:
    import platform

    import pydrake

    import drake_limit_walk

    if kind == "run":
        name, duration, step, *overrides = args
        value = _timed_run(name, float(duration), None if step == "-" else float(step), overrides)
    elif kind == "sweep":
        value = _sweep_throughput(float(args[0]), int(args[1]), int(args[2]))
    else:
        value = _block_split(float(args[0]))
    drake_version = getattr(pydrake, "__version__", None) or _drake_version()
    print(json.dumps({"value": value, "python": platform.python_version(), "drake": drake_version,
                      "package": drake_limit_walk.__file__}))


def _drake_version() -> str:
    from importlib.metadata import version

    return version("drake")


# Driver side. -----------------------------------------------------------------------------------
def _call(python: str, path: Path, kind: str, args: list[str]) -> dict:
    env = dict(os.environ, PYTHONPATH=str(path), OMP_NUM_THREADS="1", OPENBLAS_NUM_THREADS="1")
    out = subprocess.run([python, str(Path(__file__).resolve()), "--worker", kind, *args], env=env,
                         capture_output=True, text=True)
    if out.returncode != 0:
        raise SystemExit(f"{python} ({path}) {kind} {args} failed:\n{out.stderr[-2000:]}")
    result = json.loads(out.stdout.strip().splitlines()[-1])
    if not Path(result["package"]).resolve().is_relative_to(path.resolve()):
        raise SystemExit(f"{python} imported drake_limit_walk from {result['package']}, not from {path}")
    return result


def _short_rev(rev: str) -> str:
    return subprocess.run(["git", "-C", str(REPO), "rev-parse", "--short", rev], capture_output=True, text=True,
                          check=True).stdout.strip()


def _spread(values: list[float]) -> str:
    return f"{statistics.median(values):.2f} ({min(values):.2f}..{max(values):.2f})"


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rev", help="a git revision to measure beside this checkout (e.g. main)")
    parser.add_argument("--python", action="append", default=[],
                        help="another interpreter to measure with (its environment has the package's dependencies)")
    parser.add_argument("--duration", type=float, default=10.0)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--sweep-runs", type=int, default=4, help="walks per throughput measurement (0: skip)")
    parser.add_argument("--all-variants", action="store_true", help="with --rev: the plant-PD and 2 ms runs too")
    parser.add_argument("--csv", type=Path, help="also write the tables' rows here")
    args = parser.parse_args(argv)
    d = args.duration
    pythons = [sys.executable, *args.python]
    dirty = subprocess.run(["git", "-C", str(REPO), "status", "--porcelain", "drake_limit_walk"],
                           capture_output=True, text=True).stdout.strip()
    here = _short_rev("HEAD") + ("+changes" if dirty else "")
    variants = list(VARIANTS) if (args.all_variants or not args.rev) else list(CORE)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        versions = {f"this checkout ({here})": REPO}
        if args.rev:
            old = Path(tmp) / "rev"
            subprocess.run(["git", "-C", str(REPO), "worktree", "add", "--detach", str(old), args.rev],
                           check=True, capture_output=True)
            versions = {_short_rev(args.rev): old, **versions}
        try:
            walls: dict[tuple, list[float]] = {}
            meta: dict[str, tuple[str, str]] = {}
            for _ in range(args.rounds):  # alternating, so a slow spell hits every run
                for python in pythons:
                    for label, path in versions.items():
                        for key in variants:
                            name, step, overrides, _, _ = VARIANTS[key]
                            r = _call(python, path, "run", [name, str(d), "-" if step is None else str(step),
                                                            *overrides])
                            walls.setdefault((python, label, key), []).append(r["value"])
                            meta[python] = (r["python"], r["drake"])
            throughput: dict[tuple, float] = {}
            if args.sweep_runs > 0:
                for python in pythons:
                    for label, path in versions.items():
                        for workers in (1, 2):
                            throughput[(python, label, workers)] = _call(
                                python, path, "sweep", [str(d), str(workers), str(args.sweep_runs)])["value"]
            split = None if args.rev else _call(sys.executable, REPO, "split", [str(min(d, 4.0))])["value"]
        finally:
            if args.rev:
                subprocess.run(["git", "-C", str(REPO), "worktree", "remove", "--force", str(old)],
                               capture_output=True)
    labels = list(versions)
    print(f"{args.rounds} runs each of {d:g} s simulated, alternating, on this machine\n")
    print("| Python, drake | version | run | wall time median [s] (min..max) | real-time factor (median) | "
          f"vs its cost floor |{' vs ' + labels[0] + ' |' if args.rev else ''}")
    print("|---|---|---|---|---|---|" + ("---|" if args.rev else ""))
    for python in pythons:
        py, drake = meta[python]
        for key in variants:
            for label in labels:
                w = walls[(python, label, key)]
                floor = VARIANTS[key][3]
                vs = "1x"
                if floor:
                    vs = f"{statistics.median(w) / statistics.median(walls[(python, label, floor)]):.2f}x"
                cells = [f"{py}, {drake}", label, VARIANTS[key][4], _spread(w), f"{d / statistics.median(w):.2f}", vs]
                if args.rev:
                    base = walls[(python, labels[0], key)]
                    cells.append(f"{statistics.median(w) / statistics.median(base):.2f}x")
                rows.append(cells)
                print("| " + " | ".join(cells) + " |")
    if throughput:
        print(f"\nSweep throughput, {args.sweep_runs} walk_forward runs of {d:g} s each (the whole run):\n")
        print("| Python, drake | version | worker processes | runs per minute |"
              f"{' vs ' + labels[0] + ' |' if args.rev else ''}")
        print("|---|---|---|---|" + ("---|" if args.rev else ""))
        for python in pythons:
            py, drake = meta[python]
            for workers in (1, 2):
                for label in labels:
                    value = throughput[(python, label, workers)]
                    cells = [f"{py}, {drake}", label, str(workers), f"{value:.2f}"]
                    if args.rev:
                        cells.append(f"{value / throughput[(python, labels[0], workers)]:.2f}x")
                    print("| " + " | ".join(cells) + " |")
                    rows.append([cells[0], label, f"sweep throughput, {workers} worker(s) [runs/min]", cells[3],
                                 "", "", *cells[4:]])
    if split:
        print("\nTime split of walk_forward by block (cProfile, internal time):\n")
        print("| block | share |")
        print("|---|---|")
        for block, share in sorted(split.items(), key=lambda kv: -kv[1]):
            print(f"| {block} | {share * 100:.0f} % |")
    if args.csv:
        with open(args.csv, "w", newline="") as f:
            writer = csv.writer(f)
            writer.writerow(["python_drake", "version", "run", "wall_median_s", "real_time_factor", "vs_floor",
                             *(["vs_rev"] if args.rev else [])])
            writer.writerows(rows)


if __name__ == "__main__":
    if len(sys.argv) > 2 and sys.argv[1] == "--worker":
        _worker(sys.argv[2], sys.argv[3:])
    else:
        main()
