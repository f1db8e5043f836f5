"""Benchmark: the prioritized LM IK per control tick, against Drake's InverseKinematics (SNOPT).

One recorded sequence of targets (2 s at 200 Hz) that touches the kinematic limit: the COM
height target rises from 0.27 m to 0.31 m and back (out of reach above 0.2923 m) while the COM
sways sideways by +-2 cm and each foot in turn lifts 1 cm and moves 3 cm forward and back.

For each IK mode the LM solver runs every tick, warm-started from its previous solution; the
nonlinear program (feet as hard constraints, the same weighted COM, torso and posture costs)
runs on every ``--nlp-stride``-th tick of the same sequence, warm-started from its own previous
solution. Reported: median and p99 time per tick, iterations per tick, the largest foot residual
and the low-priority cost (1/2 sum w |e|^2 over COM, torso, posture), with ratios, in one run
on this machine. Usage::

    python benchmarks/ik_benchmark.py [--nlp-stride 4] [--repeats 3]
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from pydrake.math import RigidTransform

from drake_limit_walk.ik.oracle import SolveIkNlp
from drake_limit_walk.ik.posture import SolveStandingPosture, default_sole_poses, support_center
from drake_limit_walk.ik.solver import IkConfig, IkTargets, PrioritizedIkSolver
from drake_limit_walk.robot.plant import MakeRobotPlant

DT = 0.005


def target_sequence(plant) -> list[IkTargets]:
    """The recorded sequence (see the module docstring)."""
    centre = support_center(plant, default_sole_poses())
    soles = default_sole_poses()
    t = np.arange(0.0, 2.0, DT)
    out = []
    for tk in t:
        z = 0.27 + 0.04 * np.sin(np.pi * tk / 2.0) ** 2
        y = 0.02 * np.sin(2 * np.pi * tk)
        phase = (tk % 1.0) / 1.0
        lift = 0.01 * np.sin(2 * np.pi * phase) ** 2
        dx = 0.03 * np.sin(2 * np.pi * phase) ** 2
        left, right = soles["left"], soles["right"]
        moved = RigidTransform(left.translation() + [dx, 0.0, lift]) if phase < 0.5 else None
        if phase < 0.5:
            feet = (moved, right)
        else:
            feet = (left, RigidTransform(right.translation() + [dx, 0.0, lift]))
        out.append(IkTargets(feet, np.array([centre[0], y, z])))
    return out


def low_priority_cost(solver: PrioritizedIkSolver, q, targets, weights) -> tuple[float, float]:
    """(1/2 sum w e^2 over COM, torso, posture; largest foot-corner residual [m])."""
    e, _, _ = solver.evaluate(q, targets)
    rows = solver.task_rows()
    w = solver.row_weights(weights)
    n_feet = rows[0][1] + rows[1][1]
    cost = 0.5 * float(e[n_feet:] @ (w[n_feet:] * e[n_feet:]))
    feet = float(np.linalg.norm(e[:n_feet].reshape(-1, 3), axis=1).max())
    return cost, feet


def run_lm(plant, q0, sequence, config: IkConfig, repeats: int = 1):
    solver = PrioritizedIkSolver(plant, config)
    corners = PrioritizedIkSolver(plant, IkConfig(foot_task="corners"))
    weights = config.default_weights()
    best_times = None
    for _ in range(repeats):
        q, acc = q0, None
        times, iters, qs = [], [], []
        for targets in sequence:
            start = time.perf_counter()
            result = solver.solve(q, targets, multipliers=acc)
            times.append(time.perf_counter() - start)
            q = result.q
            acc = result.multipliers if config.warm_start_multipliers else None
            iters.append(result.iterations)
            qs.append(q)
        best_times = times if best_times is None else np.minimum(best_times, times)
    costs = [low_priority_cost(corners, qk, tk, weights) for qk, tk in zip(qs, sequence)]
    return np.array(best_times), np.array(iters), np.array(costs), qs


def run_nlp(plant, q0, sequence, stride: int, weights):
    corners = PrioritizedIkSolver(plant, IkConfig(foot_task="corners"))
    q = q0
    times, costs, ok = [], [], []
    for k in range(0, len(sequence), stride):
        q, wall, success = SolveIkNlp(
            plant, sequence[k], q, com_weight=weights[2], torso_weight=weights[3],
            posture_weight=weights[4],
        )
        times.append(wall)
        costs.append(low_priority_cost(corners, q, sequence[k], weights))
        ok.append(success)
    return np.array(times), np.array(costs), np.array(ok)


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--nlp-stride", type=int, default=4)
    parser.add_argument("--repeats", type=int, default=3,
                        help="interleaved rounds of every solver (the fastest per tick is kept)")
    args = parser.parse_args(argv)
    plant = MakeRobotPlant()
    q0 = SolveStandingPosture(plant, 0.27)
    sequence = target_sequence(plant)
    rows = []
    lm = {}
    variants = [(p, f, {}) for p in ("multiplier", "weighted") for f in ("corners", "attitude")]
    # The default stops at 10 um of foot error; at 1 um the LM matches SNOPT's feet residual.
    variants.insert(1, ("multiplier", "corners, feet to 1 um", {"foot_tolerance": 1e-6}))
    # The walking loop's configuration: COM x, y above COM z (see docs/walking.md).
    variants.insert(2, ("multiplier", "corners, + COM x-y multipliers (walking)",
                        {"com_horizontal_multiplier": True}))
    weights = IkConfig().default_weights()
    # Rounds: every solver once per round, interleaved, so a slow spell of this shared machine
    # hits them all; per tick the fastest round is kept.
    nlp_times = None
    for _ in range(args.repeats):
        for priority, label, extra in variants:
            foot_task = label.split(",")[0]
            cfg = IkConfig(priority=priority, foot_task=foot_task, **extra)
            times, iters, costs, _ = run_lm(plant, q0, sequence, cfg)
            if (priority, label) in lm:
                times = np.minimum(times, lm[priority, label][0])
            lm[priority, label] = (times, iters, costs)
        t_nlp, nlp_costs, nlp_ok = run_nlp(plant, q0, sequence, args.nlp_stride, weights)
        nlp_times = t_nlp if nlp_times is None else np.minimum(nlp_times, t_nlp)
    _, _, ref_costs = lm["multiplier", "corners"]
    sub = slice(0, len(sequence), args.nlp_stride)
    print(f"{len(sequence)} ticks at {1 / DT:.0f} Hz; NLP on every {args.nlp_stride}th tick "
          f"({len(nlp_times)} solves, {nlp_ok.mean() * 100:.0f} % reported success)\n")
    header = ("| solver | median ms/tick | p99 ms/tick | iterations/tick (median, max) | "
              "max foot residual [m] | mean low-priority cost | median time vs NLP |")
    print(header)
    print("|" + "---|" * 7)
    nlp_median = np.median(nlp_times)
    for (priority, foot_task), (times, iters, costs) in lm.items():
        rows.append((priority, foot_task))
        print(f"| LM {priority}/{foot_task} | {np.median(times) * 1e3:.3f} | "
              f"{np.percentile(times, 99) * 1e3:.3f} | {np.median(iters):.0f}, {iters.max()} | "
              f"{costs[:, 1].max():.2e} | {costs[sub, 0].mean():.3e} | "
              f"{nlp_median / np.median(times):.0f}x faster |")
    print(f"| Drake IK (SNOPT) | {nlp_median * 1e3:.3f} | {np.percentile(nlp_times, 99) * 1e3:.3f} | - | "
          f"{nlp_costs[:, 1].max():.2e} | {nlp_costs[:, 0].mean():.3e} | 1x |")
    ratio = ref_costs[sub, 0].mean() / nlp_costs[:, 0].mean()
    print(f"\nlow-priority cost, LM multiplier/corners vs NLP on the same ticks: {ratio:.3f}x "
          f"(< 1: the LM is closer to the targets)")


if __name__ == "__main__":
    main()
