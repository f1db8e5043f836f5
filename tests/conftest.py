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
    from drake_limit_walk.robot.plant import MakeMightyPlant

    return MakeMightyPlant()


@pytest.fixture(scope="session")
def com_height_limits(plant):
    """((z_min, q), (z_max, q)) from Drake's InverseKinematics: soles flat, torso upright."""
    from drake_limit_walk.ik.posture import FindComHeightLimits

    return FindComHeightLimits(plant)


@pytest.fixture(scope="session")
def kin():
    """(plant, standing posture at COM 0.27 m): the small blocks' common set-up."""
    from drake_limit_walk.ik.posture import SolveStandingPosture
    from drake_limit_walk.robot.plant import MakeMightyPlant

    plant = MakeMightyPlant()
    return plant, SolveStandingPosture(plant, 0.27)
