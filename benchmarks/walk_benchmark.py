"""Benchmark: the walking loop against its cost floor, and against another revision, in one run.

Each measurement runs in its own Python process: this checkout and, with ``--rev``, a git
worktree of that revision (each put on ``PYTHONPATH``), under this interpreter and every
``--python`` one given (e.g. a Python 3.12 environment with the newest drake), alternating round
by round so that a slow spell of this shared machine hits every version and interpreter alike.

The runs (10 s simulated each): walk_forward in physics (the whole loop of Fig. 2, default
logging); stand, the same plant and servo holding a posture (the cost floor); and walk_forward on
the ideal robot (the paper's kinematic setting: the control loop alone, no plant). Without
``--rev``, also the servo as the plant's own PD controllers and a 2 ms plant step, each beside its
own floor (``--all-variants`` adds them with ``--rev`` too); with ``--terrain``, walk_slope told
the terrain beside the same walk not told (its floor). Last, the sweep throughput: runs per
minute of walk_forward (the whole run: build, simulate, metrics) on 1 and 2 worker processes
(BLAS/OpenMP threads pinned to 1), per version and interpreter; per version, how often each
block's law is evaluated per control tick, and for this checkout the split per block, from
cProfile on a shorter run (profiling slows Python down, so only the counts and fractions are
reported). Beside each wall time, the same runs' CPU time, which the neighbours' load on a shared
machine moves less. Usage::

    python benchmarks/walk_benchmark.py [--rev main] [--python .venv312/bin/python] [--duration 10]
        [--rounds 3] [--sweep-runs 4] [--all-variants] [--terrain] [--csv OUT.csv]
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import shutil
import statistics
import sys
from pathlib import Path

from _versions import REPO, run_worker, short_rev, this_checkout, worktree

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
    "walk_told": ("walk_slope", None, ("terrain.known=true",), "walk_not_told",
                  "walk_slope told the terrain (the told footholds and swing)"),
    "walk_not_told": ("walk_slope", None, (), None, "walk_slope not told: the floor of the told one"),
}
TERRAIN = ("walk_told", "walk_not_told")
CORE = ("walk", "stand", "walk_ideal")
# Functions whose calls per control tick the split counts (file suffix, function): how often each
# block's law is evaluated (the loop needs one a tick; the servo one a plant step, 5 a tick).
COUNTED = {
    "the input design (eqs. 1-6)": ("walking/input_design.py", "design"),
    "the stepping's targets (the tick, and the IK stage after its update)": ("walking/stepping.py", "targets"),
    "the IK's solve": ("ik/solver.py", "solve"),
    "the mitigation's target (eqs. 10-12)": ("systems/velocity_mitigation.py", "_compute"),
    "the balance law": ("walking/balance.py", "balance_com"),
    "the servo's PD torque and limits": ("systems/joint_servo.py", "_unclipped_and_limits"),
    "the sole-corner estimator": ("systems/sole_corner_estimator.py", "_calc_positions"),
    "the contact monitor's pass over the contact pairs": ("systems/contact_monitor.py", "_forces"),
}


# Worker side (runs in the version's process). ------------------------------------------------
def _timed_run(name: str, duration: float, time_step: float | None = None, overrides=()) -> tuple[float, float]:
    """The simulation's wall time and this process's CPU time over it [s]."""
    import time

    from drake_limit_walk.experiments.runner import build_diagram, simulate
    from drake_limit_walk.experiments.scenario import load_scenario

    sc = load_scenario(name, list(overrides))
    sc.duration = duration
    if time_step is not None:
        sc.robot.plant.time_step = time_step
    built = build_diagram(sc)
    cpu = time.process_time()
    _, wall = simulate(built, duration)
    return wall, time.process_time() - cpu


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


def _block_split(duration: float) -> dict:
    """The shares of cProfile's internal time by block, and the calls per control tick of
    `COUNTED` (walk_forward, physics)."""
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
    counts = dict.fromkeys(COUNTED, 0.0)
    ticks = duration / sc.walking.period
    for (filename, _, function), (_, calls, tottime, _, _) in stats.stats.items():
        split[_block_of(filename)] = split.get(_block_of(filename), 0.0) + tottime / total
        for label, (suffix, name) in COUNTED.items():
            if function == name and filename.endswith(suffix):
                counts[label] += calls / ticks
    return {"split": split, "counts": counts}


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
    env = dict(os.environ, OMP_NUM_THREADS="1", OPENBLAS_NUM_THREADS="1")
    return run_worker(path, [python, str(Path(__file__).resolve()), "--worker", kind, *args], env)


def _table(head: list[str], rows: list[list[str]]) -> None:
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for cells in rows:
        print("| " + " | ".join(cells) + " |")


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
    parser.add_argument("--terrain", action="store_true",
                        help="also walk_slope told the terrain, beside the same walk not told")
    parser.add_argument("--csv", type=Path, help="also write the tables' rows here")
    args = parser.parse_args(argv)
    if args.rev:
        with worktree(args.rev) as old:
            _measure(args, {short_rev(args.rev): old, f"this checkout ({this_checkout()})": REPO})
    else:
        _measure(args, {f"this checkout ({this_checkout()})": REPO})


def _measure(args, versions: dict[str, Path]) -> None:
    d = args.duration
    # (Absolute: the workers run in the version's folder.)
    pythons = [sys.executable, *(os.path.abspath(p) if os.sep in p else shutil.which(p) or p for p in args.python)]
    labels = list(versions)
    compared = len(labels) > 1
    variants = [k for k in VARIANTS if k not in TERRAIN] if (args.all_variants or not compared) else list(CORE)
    variants += list(TERRAIN) if args.terrain else []
    walls: dict[tuple, list[float]] = {}
    cpus: dict[tuple, list[float]] = {}  # the same runs' CPU time (less sensitive to the neighbours' load)
    meta: dict[str, tuple[str, str]] = {}
    for _ in range(args.rounds):  # alternating, so a slow spell hits every run
        for python in pythons:
            for label, path in versions.items():
                for key in variants:
                    name, step, overrides, _, _ = VARIANTS[key]
                    r = _call(python, path, "run", [name, str(d), "-" if step is None else str(step), *overrides])
                    walls.setdefault((python, label, key), []).append(r["value"][0])
                    cpus.setdefault((python, label, key), []).append(r["value"][1])
                    meta[python] = (r["python"], r["drake"])
    throughput = {(python, label, workers): _call(python, path, "sweep", [str(d), str(workers),
                                                                          str(args.sweep_runs)])["value"]
                  for python in pythons for label, path in versions.items() for workers in (1, 2)
                  if args.sweep_runs > 0}
    splits = {label: _call(sys.executable, path, "split", [str(min(d, 4.0))])["value"]
              for label, path in versions.items()}
    m = statistics.median
    vs_rev = [f"vs {labels[0]}"] if compared else []
    rows, csv_rows = [], []

    def ratio(value: float, base: float) -> list[str]:
        return [f"{value / base:.2f}x"] if compared else []

    for python in pythons:
        for key in variants:
            for label in labels:
                w, floor = walls[(python, label, key)], VARIANTS[key][3]
                vs = f"{m(w) / m(walls[(python, label, floor)]):.2f}x" if floor else "1x"
                c = cpus[(python, label, key)]
                rows.append([", ".join(meta[python]), label, VARIANTS[key][4], _spread(w),
                             f"{d / m(w):.2f}", vs, *ratio(m(w), m(walls[(python, labels[0], key)])), _spread(c),
                             *ratio(m(c), m(cpus[(python, labels[0], key)]))])
    print(f"{args.rounds} runs each of {d:g} s simulated, alternating, on this machine\n")
    _table(["Python, drake", "version", "run", "wall time median [s] (min..max)", "real-time factor (median)",
            "vs its cost floor", *vs_rev, "CPU time median [s] (min..max)", *(f"CPU {v}" for v in vs_rev)], rows)
    csv_rows += rows
    if throughput:
        rows = [[", ".join(meta[python]), label, str(workers), f"{throughput[(python, label, workers)]:.2f}",
                 *ratio(throughput[(python, label, workers)], throughput[(python, labels[0], workers)])]
                for python in pythons for workers in (1, 2) for label in labels]
        print(f"\nSweep throughput, {args.sweep_runs} walk_forward runs of {d:g} s each (the whole run):\n")
        _table(["Python, drake", "version", "worker processes", "runs per minute", *vs_rev], rows)
        csv_rows += [[r[0], r[1], f"sweep throughput, {r[2]} worker(s) [runs/min]", r[3], "", "", *r[4:], "",
                      *([""] if compared else [])] for r in rows]
    print(f"\nEvaluations per control tick, walk_forward in physics ({min(d, 4.0):g} s, cProfile's call counts):\n")
    _table(["law", *labels], [[law, *(f"{splits[label]['counts'][law]:.2f}" for label in labels)]
                              for law in COUNTED])
    print(f"\nTime split of walk_forward by block (cProfile, internal time; {labels[-1]}):\n")
    split = splits[labels[-1]]["split"]
    _table(["block", "share"], [[block, f"{share * 100:.0f} %"]
                                for block, share in sorted(split.items(), key=lambda kv: -kv[1])])
    if args.csv:
        with open(args.csv, "w", newline="") as f:
            writer = csv.writer(f)
            writer.writerow(["python_drake", "version", "run", "wall_s", "real_time_factor", "vs_floor",
                             *(["vs_rev"] if compared else []), "cpu_s", *(["cpu_vs_rev"] if compared else [])])
            writer.writerows(csv_rows)


if __name__ == "__main__":
    if len(sys.argv) > 2 and sys.argv[1] == "--worker":
        _worker(sys.argv[2], sys.argv[3:])
    else:
        main()
