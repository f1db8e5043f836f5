"""Shared fixtures. Matplotlib renders off-screen; the shared data folder is optional."""

import os

os.environ.setdefault("MPLBACKEND", "Agg")

from pathlib import Path  # noqa: E402

import pytest  # noqa: E402

REPO = Path(__file__).resolve().parent.parent
# The robot's source data lives beside the checkout; a user's machine need not have it.
SHARED_ZTK = REPO.parent / "shared" / "robots" / "mighty" / "mighty.ztk"


@pytest.fixture(scope="session")
def plant():
    """A stand-alone finalized mighty plant (kinematics only)."""
    from drake_limit_walk.robot.plant import MakeRobotPlant

    return MakeRobotPlant()


@pytest.fixture(scope="session")
def com_height_limits(plant):
    """((z_min, q), (z_max, q)) from Drake's InverseKinematics: soles flat, torso upright."""
    from drake_limit_walk.ik.posture import FindComHeightLimits

    return FindComHeightLimits(plant)


@pytest.fixture(scope="session")
def kin():
    """(plant, standing posture at COM 0.27 m): the small blocks' common set-up."""
    from drake_limit_walk.ik.posture import SolveStandingPosture
    from drake_limit_walk.robot.plant import MakeRobotPlant

    plant = MakeRobotPlant()
    return plant, SolveStandingPosture(plant, 0.27)


@pytest.fixture(scope="session")
def solve_across_the_limit(plant):
    """A function: (solver) -> [(iterations, q)] for 60 warm-started ticks (5 ms) whose COM target
    rises from 0.27 m to 0.31 m and back (out of reach above ~0.29 m: the knees stretch to their
    bound) while swaying 2 cm sideways, the feet at the default stance."""
    import numpy as np

    from drake_limit_walk.ik.config import IkTargets
    from drake_limit_walk.ik.posture import SolveStandingPosture, default_sole_poses, support_center

    soles = default_sole_poses()
    centre = support_center(plant, soles)
    feet = (soles["left"], soles["right"])
    q0 = SolveStandingPosture(plant, 0.27)

    def run(solver):
        q, acc, out = q0, None, []
        for k in range(60):
            z = 0.27 + 0.04 * np.sin(np.pi * k / 60)
            result = solver.solve(q, IkTargets(feet, np.array([centre[0], 0.02 * np.sin(k / 5), z])),
                                  multipliers=acc)
            q, acc = result.q, result.multipliers
            out.append((result.iterations, q))
        return out

    return run
