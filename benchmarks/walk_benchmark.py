"""Benchmark: wall time and real-time factor of walk_forward (physics), side by side with the
same plant and servo holding a fixed posture (the cost floor), and the time split per block.

Both runs happen in this process, one after the other, so their ratio is meaningful on a noisy
machine. The split per block comes from cProfile on a third, shorter run (profiling slows Python
down, so only the fractions are reported). Usage::

    python benchmarks/walk_benchmark.py [--duration 10] [--repeats 3]
"""

from __future__ import annotations

import argparse
import cProfile
import pstats

import numpy as np

from drake_limit_walk.experiments.runner import build_diagram, simulate
from drake_limit_walk.experiments.scenario import load_scenario

# Which block a profiled function belongs to (by its module).
BLOCKS = {
    "ik_solver": "IK (prioritized_ik, ik_solver)",
    "prioritized_ik": "IK (prioritized_ik, ik_solver)",
    "walking_controller": "controller (walking_controller, com_zmp)",
    "com_zmp": "controller (walking_controller, com_zmp)",
    "joint_servo": "servo (joint_servo)",
    "torso_stabilizer": "stabilizer + estimators",
    "com_estimator": "stabilizer + estimators",
    "sole_corner_estimator": "stabilizer + estimators",
    "contact_monitor": "stabilizer + estimators",
    "reference_com_integrator": "integrator, mitigation, weights",
    "velocity_mitigation": "integrator, mitigation, weights",
    "task_weights": "integrator, mitigation, weights",
}


def timed_run(name: str, duration: float, time_step: float | None = None) -> float:
    sc = load_scenario(name)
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
        module = filename.rsplit("/", 1)[-1].removesuffix(".py")
        block = BLOCKS.get(module)
        if block is None:
            block = ("Drake (plant, simulator, bindings), numpy, the rest" if "drake_limit_walk" not in filename
                     else "other package code")
        split[block] = split.get(block, 0.0) + tottime
    return {k: v / total for k, v in split.items()}


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=10.0)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args(argv)
    walks, holds, walks2, holds2 = [], [], [], []
    for _ in range(args.repeats):
        walks.append(timed_run("walk_forward", args.duration))
        holds.append(timed_run("stand", args.duration))
        walks2.append(timed_run("walk_forward", args.duration, time_step=0.002))
        holds2.append(timed_run("stand", args.duration, time_step=0.002))
    walks, holds, walks2, holds2 = map(np.array, (walks, holds, walks2, holds2))
    d = args.duration
    print(f"{args.repeats} runs each of {d:g} s simulated, alternating, on this machine\n")
    print("| run | wall time median [s] (min..max) | real-time factor (median) | vs cost floor |")
    print("|---|---|---|---|")
    print(f"| walk_forward (whole loop of Fig. 2) | {np.median(walks):.2f} ({walks.min():.2f}..{walks.max():.2f}) | "
          f"{d / np.median(walks):.2f} | {np.median(walks) / np.median(holds):.2f}x |")
    print(f"| stand (same plant, servo holding a posture) | {np.median(holds):.2f} "
          f"({holds.min():.2f}..{holds.max():.2f}) | "
          f"{d / np.median(holds):.2f} | 1x |")
    print(f"| walk_forward, plant step 2 ms | {np.median(walks2):.2f} ({walks2.min():.2f}..{walks2.max():.2f}) | "
          f"{d / np.median(walks2):.2f} | {np.median(walks2) / np.median(holds2):.2f}x of its floor |")
    print(f"| stand, plant step 2 ms | {np.median(holds2):.2f} ({holds2.min():.2f}..{holds2.max():.2f}) | "
          f"{d / np.median(holds2):.2f} | 1x |")
    split = block_split(min(d, 4.0))
    print("\nTime split of walk_forward by block (cProfile, internal time):\n")
    print("| block | share |")
    print("|---|---|")
    for block, share in sorted(split.items(), key=lambda kv: -kv[1]):
        print(f"| {block} | {share * 100:.0f} % |")


if __name__ == "__main__":
    main()
