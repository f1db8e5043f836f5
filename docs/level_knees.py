"""Stretched stance knees on the level parts of a terrain run (ours; docs/terrain.md).

    python docs/level_knees.py RESULTS/log.npz [--robot mighty] [--start S]

A run's `stretched_knee_fraction` counts every stance tick, the crossing of an edge included.
This prints, per level the feet stood on together outside the crossings, the stance ticks and the
fraction of them with the stance knee within 3 deg of stretched
(`experiments.metrics.level_stretched_knee_fractions`), from ``--start`` [s] on (e.g. 1 s: after
the start from the standing posture).
"""

import argparse

import numpy as np

from drake_limit_walk.experiments.metrics import (
    corner_contact_flags,
    derived_series,
    level_stretched_knee_fractions,
    stance_flags,
)
from drake_limit_walk.robot.plant import MakeRobotPlant, RobotConfig
from drake_limit_walk.walking.state import SteppingOutput


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("log", help="a physics run's log.npz")
    parser.add_argument("--robot", default="mighty")
    parser.add_argument("--start", type=float, default=0.0, help="leave out the ticks before this time [s]")
    args = parser.parse_args()
    log = dict(np.load(args.log))
    if "corner_forces" not in log:
        raise SystemExit(f"{args.log} has no corner_forces: a physics run's log is needed")
    series = derived_series(MakeRobotPlant(RobotConfig(name=args.robot)), log)
    stance = stance_flags(corner_contact_flags(log))
    steps = log["stepping_state"]
    skip = log["t"] < args.start
    if steps.shape[1] > SteppingOutput.crossing:
        skip |= steps[:, SteppingOutput.crossing] > 0.5
    else:
        print(f"{args.log}: no crossing in its stepping_state (a log from before it): the crossings' ticks are counted")
    levels = level_stretched_knee_fractions(stance, series["corner_heights"], series["knee_bends"], skip)
    for level, (n, fraction) in levels.items():
        print(f"{args.log}: level {1000 * level:+.0f} mm: the stance knee stretched on {fraction:.3f} "
              f"of {n} stance ticks")


if __name__ == "__main__":
    main()
