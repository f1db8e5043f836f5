"""Shared fixtures. Matplotlib renders off-screen; the shared data folder is optional."""

import os

os.environ.setdefault("MPLBACKEND", "Agg")

from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
import pytest  # noqa: E402

REPO = Path(__file__).resolve().parent.parent
# The robot's source data lives beside the checkout; a user's machine need not have it.
SHARED_ZTK = REPO.parent / "shared" / "robots" / "mighty" / "mighty.ztk"


def _mighty_soles():
    from drake_limit_walk.walking.soles import SoleGeometry

    return SoleGeometry.from_corner_offsets([np.array([[0.0564, s * 0.036, 0.0] for s in (1, -1)]
                                                      + [[-0.0426, s * 0.036, 0.0] for s in (1, -1)])] * 2)


# mighty's sole corners (the model's, in the sole frame), for the stepping's Drake-free tests.
SOLES = _mighty_soles()


def crossing_swing():
    """A told crossing's swing (the stepping tests): the left foot supports at the edge
    (x = 0.289 m); the right swings from x = 0.221 m."""
    from drake_limit_walk.walking.state import FOOT, SWING0, SteppingState

    x = SteppingState.Zero()
    x[FOOT[0]] = [0.289, 0.042, 0.0, 0.0]
    x[FOOT[1]] = [0.221, -0.042, 0.0, 0.0]
    x[SWING0] = [0.221, -0.042, 0.0]
    x.support, x.swing, x.walking = 1.0, 1.0, 1.0
    return x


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
