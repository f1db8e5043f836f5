"""Benchmark: the IK of this checkout against the IK of another git revision, in one run.

The target sequence of `ik_benchmark.py` (2 s at 200 Hz across the kinematic limit) is solved
tick by tick, warm-started, by each version in its own Python process (a version is a git
worktree put on ``PYTHONPATH``), alternating round by round so that a slow spell of this shared
machine hits both; per tick the fastest round is kept. Reported per IK mode: median and p99 ms
per tick with the spread of the per-round medians, iterations, the largest foot residual, and
the largest joint difference between the two versions' solutions (same results?). Usage::

    python benchmarks/ik_versions.py REV [--rounds 5]     # e.g. REV = HEAD~3 or a commit
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

import numpy as np
from _versions import REPO, run_worker, this_checkout, worktree

# The modes measured (the first is the walking loop's default).
MODES = {
    "multiplier/corners + COM x-y (walking default)": dict(com_horizontal_multiplier=True),
    "multiplier/corners": {},
    "multiplier/attitude": dict(foot_task="attitude"),
    "weighted/corners": dict(priority="weighted"),
}


def _worker() -> None:
    """Runs in the version's process: solves the sequence for every mode, prints JSON."""
    import inspect
    import time

    from pydrake.math import RigidTransform

    from drake_limit_walk import IkConfig, IkTargets, MakeMightyPlant, PrioritizedIkSolver, SolveStandingPosture
    try:
        from drake_limit_walk.ik.posture import default_sole_poses, support_center
    except ImportError:  # revisions before the subpackages
        from drake_limit_walk.posture import default_sole_poses, support_center

    dt = 0.005
    plant = MakeMightyPlant()
    q0 = SolveStandingPosture(plant, 0.27)
    soles = default_sole_poses()
    centre = support_center(plant, soles)
    sequence = []
    for tk in np.arange(0.0, 2.0, dt):
        z = 0.27 + 0.04 * np.sin(np.pi * tk / 2.0) ** 2
        y = 0.02 * np.sin(2 * np.pi * tk)
        phase = tk % 1.0
        lift = 0.01 * np.sin(2 * np.pi * phase) ** 2
        dx = 0.03 * np.sin(2 * np.pi * phase) ** 2
        left, right = soles["left"], soles["right"]
        if phase < 0.5:
            feet = (RigidTransform(left.translation() + [dx, 0.0, lift]), right)
        else:
            feet = (left, RigidTransform(right.translation() + [dx, 0.0, lift]))
        sequence.append(IkTargets(feet, np.array([centre[0], y, z])))
    import drake_limit_walk

    out = {"package": drake_limit_walk.__file__}
    for name, extra in MODES.items():
        try:
            config = IkConfig(**extra)
        except TypeError:  # a setting this version does not have
            continue
        solver = PrioritizedIkSolver(plant, config)
        q, acc = q0, None
        times, iters, feet, qs = [], [], [], []
        # (Older revisions took the tick as ``dt``, for a joint-speed bound that was off.)
        extra_args = {"dt": dt} if "dt" in inspect.signature(solver.solve).parameters else {}
        for targets in sequence:
            start = time.perf_counter()
            result = solver.solve(q, targets, multipliers=acc, **extra_args)
            times.append(time.perf_counter() - start)
            q, acc = result.q, result.multipliers
            iters.append(result.iterations)
            feet.append(float(result.residuals[:2].max()))
            qs.append(q.tolist())
        out[name] = dict(times=times, iterations=iters, feet=feet, q=qs)
    json.dump(out, sys.stdout)


def _run(path: Path) -> dict:
    env = {**os.environ, "OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1"}
    return run_worker(path, [sys.executable, str(Path(__file__).resolve()), "--worker"], env)


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("rev", help="the git revision to compare against")
    parser.add_argument("--rounds", type=int, default=5)
    args = parser.parse_args(argv)
    with worktree(args.rev) as old:
        runs = {"rev": [], "this": []}
        for _ in range(args.rounds):
            runs["rev"].append(_run(old))
            runs["this"].append(_run(REPO))
    label = {"rev": f"{args.rev}", "this": f"this checkout ({this_checkout()})"}
    print(f"{len(runs['this'][0][next(iter(MODES))]['times'])} ticks at 200 Hz, {args.rounds} "
          "alternating rounds per version (fastest round per tick; spread = range of the "
          "round medians)\n")
    print("| IK mode | version | median ms/tick (spread) | p99 ms/tick | iterations/tick (median, "
          "max) | max foot residual [m] | max joint difference to the other version [rad] |")
    print("|---|---|---|---|---|---|---|")
    # A mode the revision lacks is compared with the revision's default (first) mode.
    default = next(iter(MODES))
    for mode in MODES:
        have = [k for k in ("rev", "this") if mode in runs[k][0]]
        q = {k: np.array(runs[k][0][mode]["q"]) for k in have}
        diff = float(np.abs(q["this"] - q["rev"]).max()) if len(have) == 2 else float("nan")
        medians = {}
        for key in have:
            t = np.min([r[mode]["times"] for r in runs[key]], axis=0) * 1e3
            per_round = [np.median(r[mode]["times"]) * 1e3 for r in runs[key]]
            it = np.array(runs[key][0][mode]["iterations"])
            medians[key] = np.median(t)
            print(f"| {mode} | {label[key]} | {np.median(t):.3f} ({min(per_round):.3f}..{max(per_round):.3f}) | "
                  f"{np.percentile(t, 99):.3f} | {np.median(it):.0f}, {it.max()} | "
                  f"{max(runs[key][0][mode]['feet']):.2e} | {diff:.1e} |")
        ref_mode = mode if "rev" in medians else default
        ref = np.median(np.min([r[ref_mode]["times"] for r in runs["rev"]], axis=0)) * 1e3
        print(f"| {mode} | ratio this / rev{'' if ref_mode == mode else ' (default mode)'} | "
              f"{medians['this'] / ref:.2f} | | | | |")

if __name__ == "__main__":
    if sys.argv[1:] == ["--worker"]:
        _worker()
    else:
        main()
