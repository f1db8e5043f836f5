"""Benchmark: wall time and real-time factor of walk_forward (physics), side by side with the
same plant and servo holding a fixed posture (the cost floor), and the time split per block.

Every variant runs in this process, alternating round by round, so their ratios are meaningful
on a noisy machine: the default (Python servo at the 1 ms plant step), the servo as the plant's
own PD controllers (``servo.implementation=plant``), and a 2 ms plant step, each beside its own
floor; and the same walk on the ideal robot (no plant: the control loop's own cost, which the
physics loop pays on top of its floor). The split per block comes from cProfile on a shorter
run (profiling slows Python down, so only the fractions are reported). Last, the sweep
throughput: runs per minute of the same walk on 1 and 2 worker processes (BLAS/OpenMP threads
pinned to 1). Usage::

    python benchmarks/walk_benchmark.py [--duration 10] [--repeats 3] [--sweep-runs 4]
"""

from __future__ import annotations

import argparse
import cProfile
import pstats

import numpy as np

from drake_limit_walk.experiments.runner import build_diagram, simulate
from drake_limit_walk.experiments.scenario import load_scenario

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
    "math/rotation": "IK (ik/, prioritized_ik)",
    "systems/reference_com_integrator": "integrator, mitigation, weights",
    "systems/velocity_mitigation": "integrator, mitigation, weights",
    "systems/task_weight_scheduler": "integrator, mitigation, weights",
    "systems/command_limiter": "command limiter",
}


def _block_of(filename: str) -> str:
    if "drake_limit_walk" not in filename:
        return "Drake (plant, simulator, bindings), numpy, the IK's numba kernels, the rest"
    rel = filename.split("drake_limit_walk/", 1)[-1]
    for prefix, block in BLOCKS.items():
        if rel.startswith(prefix):
            return block
    return "other package code"


def timed_run(name: str, duration: float, time_step: float | None = None,
              overrides: tuple[str, ...] = ()) -> float:
    sc = load_scenario(name, list(overrides))
    sc.duration = duration
    if time_step is not None:
        sc.robot.plant.time_step = time_step
    built = build_diagram(sc)
    _, wall = simulate(built, duration)
    return wall


def block_split(duration: float) -> dict[str, float]:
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
        block = _block_of(filename)
        split[block] = split.get(block, 0.0) + tottime
    return {k: v / total for k, v in split.items()}


def _one_walk(duration: float) -> float:
    return timed_run("walk_forward", duration)


def sweep_throughput(duration: float, workers: int, runs: int) -> float:
    """Runs per minute of ``runs`` walk_forward runs on ``workers`` worker processes."""
    import os
    import time
    from concurrent.futures import ProcessPoolExecutor

    os.environ.setdefault("OMP_NUM_THREADS", "1")
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    start = time.perf_counter()
    with ProcessPoolExecutor(max_workers=workers) as pool:
        list(pool.map(_one_walk, [duration] * runs))
    return runs / ((time.perf_counter() - start) / 60.0)


def _row(label: str, walls: np.ndarray, d: float, floor: np.ndarray | None, floor_label: str = "x") -> str:
    ratio = f"{np.median(walls) / np.median(floor):.2f}{floor_label}" if floor is not None else "1x"
    return (f"| {label} | {np.median(walls):.2f} ({walls.min():.2f}..{walls.max():.2f}) | "
            f"{d / np.median(walls):.2f} | {ratio} |")


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=10.0)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--sweep-runs", type=int, default=4,
                        help="walks per throughput measurement (0: skip the throughput lines)")
    args = parser.parse_args(argv)
    d = args.duration
    plant_pd = ("servo.implementation=plant",)
    variants = {
        "walk": ("walk_forward", None, ()),
        "stand": ("stand", None, ()),
        "walk_ideal": ("walk_forward", None, ("walking.robot=ideal",)),
        "walk_pd": ("walk_forward", None, plant_pd),
        "stand_pd": ("stand", None, plant_pd),
        "walk2": ("walk_forward", 0.002, ()),
        "stand2": ("stand", 0.002, ()),
    }
    walls = {k: [] for k in variants}
    for _ in range(args.repeats):  # alternating, so a slow spell hits every variant
        for key, (name, step, overrides) in variants.items():
            walls[key].append(timed_run(name, d, step, overrides))
    w = {k: np.array(v) for k, v in walls.items()}
    print(f"{args.repeats} runs each of {d:g} s simulated, alternating, on this machine\n")
    print("| run | wall time median [s] (min..max) | real-time factor (median) | vs cost floor |")
    print("|---|---|---|---|")
    print(_row("walk_forward (whole loop of Fig. 2)", w["walk"], d, w["stand"]))
    print(_row("stand (same plant, servo holding a posture): the floor", w["stand"], d, None))
    print(_row("walk_forward, ideal robot (the control loop alone, no plant)", w["walk_ideal"], d,
               w["stand"], "x of the floor"))
    print(_row("walk_forward, servo = plant PD", w["walk_pd"], d, w["stand_pd"], "x of its floor"))
    print(_row("stand, servo = plant PD", w["stand_pd"], d, None))
    print(_row("walk_forward, plant step 2 ms", w["walk2"], d, w["stand2"], "x of its floor"))
    print(_row("stand, plant step 2 ms", w["stand2"], d, None))
    split = block_split(min(d, 4.0))
    print("\nTime split of walk_forward by block (cProfile, internal time):\n")
    print("| block | share |")
    print("|---|---|")
    for block, share in sorted(split.items(), key=lambda kv: -kv[1]):
        print(f"| {block} | {share * 100:.0f} % |")
    if args.sweep_runs > 0:
        print(f"\nSweep throughput, {args.sweep_runs} walk_forward runs of {d:g} s each:\n")
        print("| worker processes | runs per minute |")
        print("|---|---|")
        for workers in (1, 2):
            print(f"| {workers} | {sweep_throughput(d, workers, args.sweep_runs):.2f} |")


if __name__ == "__main__":
    main()
