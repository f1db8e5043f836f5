"""How many footholds a told walker finds on the rough floors (Drake-free laws on mighty's soles).

For each seed of the ``walk_rough`` boards (and of the lower boards of ``rough_heights``): along
each foot's straight walking line (the sole frame at y = +/- foot_distance / 2, heading 0), the
sole frame's x from the boards' start to their end in 5 mm increments (FOOTHOLD_INCREMENT), which
positions are footholds by `Stepping.foothold_height` (the told laws' own test: the corners and
their margin level within 3 mm or on one plane, the leg's collision boxes clear), and the longest
stretch without one; then the same where a foothold up to 3 cm outward of the line counts. Prints a
markdown table (kept in docs/terrain.md with ``make_docs.py keep``).

    python docs/rough_footholds.py [--seeds 20]

Each cell: the median over the seeds and both feet, then the range (min..max).
"""

from __future__ import annotations

import argparse
import dataclasses as dc

import numpy as np

from drake_limit_walk.experiments.scenario import load_scenario
from drake_limit_walk.robot.plant import MakeRobotPlant, foot_outlines
from drake_limit_walk.robot.terrain import TerrainMap
from drake_limit_walk.systems.walking_controller import sole_geometry
from drake_limit_walk.walking.config import WalkingControllerConfig
from drake_limit_walk.walking.stepping import FOOTHOLD_INCREMENT, Stepping

# How far outward of its line a foot may be placed in the second column [m], in 1 cm increments
# (inward, the soles would come closer than min_foot_separation, 4 mm inside foot_distance).
ACROSS = (0.0, 0.01, 0.02, 0.03)


def line_footholds(stepping: Stepping, foot: int, y: float, x0: float, x1: float,
                   across=(0.0,)) -> tuple[float, float]:
    """(fraction of the positions along x with a foothold at one of the ``across`` offsets from
    y, longest stretch without one [m])."""
    xs = np.arange(x0, x1 + 1e-9, FOOTHOLD_INCREMENT)
    ok = np.array([any(stepping.foothold_height(foot, np.array([x, y + dy]), 0.0) is not None for dy in across)
                   for x in xs])
    longest, run = 0, 0
    for good in ok:
        run = 0 if good else run + 1
        longest = max(longest, run)
    return float(ok.mean()), longest * FOOTHOLD_INCREMENT


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=20)
    args = parser.parse_args()
    scenario = load_scenario("walk_rough")
    cfg = WalkingControllerConfig()
    soles = sole_geometry(MakeRobotPlant(scenario.robot), foot_outlines(scenario.robot))
    print("| boards within | seeds | positions with a foothold, on the line | longest stretch without, on the "
          "line [cm] | positions with a foothold up to 3 cm outward | longest stretch without, up to 3 cm "
          "outward [cm] |")
    print("|---|---|---|---|---|---|")
    for height_range in (scenario.terrain.rough.height_range, 0.0025):
        columns = {(0.0,): ([], []), ACROSS: ([], [])}
        for seed in range(args.seeds):
            rough = dc.replace(scenario.terrain.rough, seed=seed, height_range=height_range)
            terrain = TerrainMap(dc.replace(scenario.terrain, rough=rough))
            stepping = Stepping(cfg, 0.005, soles, terrain)
            for foot, side in ((0, 1.0), (1, -1.0)):
                for across, (fractions, gaps) in columns.items():
                    f, g = line_footholds(stepping, foot, side * cfg.foot_distance / 2, rough.start_x,
                                          rough.start_x + rough.length - 0.1, [side * a for a in across])
                    fractions.append(f)
                    gaps.append(g)
        cells = []
        for fractions, gaps in columns.values():
            fr, gp = np.array(fractions), 100 * np.array(gaps)
            cells += [f"{np.median(fr):.0%} ({fr.min():.0%}..{fr.max():.0%})",
                      f"{np.median(gp):.1f} ({gp.min():.1f}..{gp.max():.1f})"]
        print(f"| ±{1000 * height_range:g} mm | {args.seeds} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
