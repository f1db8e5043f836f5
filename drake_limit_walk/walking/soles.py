"""The soles' geometry as the walking laws use it, and a sole's pose fitted to measured corners.

`SoleGeometry` holds each foot's 4 corner offsets in its sole frame (from the robot model, read
once by the block), the sole centre in the sole frame and the half width and length. No Drake
here: the block builds it from the plant (`WalkingController`).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from drake_limit_walk.walking.state import FOOT, SteppingState


def rot(psi: float) -> np.ndarray:
    """The 2 x 2 rotation by psi [rad]."""
    c, s = math.cos(psi), math.sin(psi)
    return np.array([[c, -s], [s, c]])


class SoleGeometry(NamedTuple):
    corner_offsets: tuple  # per foot (left, right): 4 x 3 corner positions in the sole frame [m]
    center: np.ndarray  # the sole centre in the sole frame, xy (the same for both feet) [m]
    half_width: float  # lateral: the inner edge's offset from the centre [m]
    half_length: float  # along the sole [m]
    # Per foot: k x 3 vertices of the leg's collision boxes in the sole frame, z their height
    # above the sole [m] (`robot.plant.foot_outlines`); () when the laws are not told the terrain.
    outline: tuple = ()

    @classmethod
    def from_corner_offsets(cls, offsets, outline=()) -> SoleGeometry:
        """From each foot's 4 x 3 corner offsets in its sole frame (left, right) and, optionally,
        each foot's collision-box vertices (``outline``)."""
        offsets = tuple(np.asarray(o, float) for o in offsets)
        return cls(offsets, offsets[0].mean(axis=0)[:2], float(np.ptp(offsets[0][:, 1]) / 2),
                   float(np.ptp(offsets[0][:, 0]) / 2), tuple(np.asarray(o, float) for o in outline))


def sole_centre(soles: SoleGeometry, foot) -> np.ndarray:
    """The sole centre (world xy) of a stored foot pose [x, y, z, yaw] (a state's ``FOOT[i]``)."""
    return foot[:2] + rot(foot[3]) @ soles.center


def feet_centre(soles: SoleGeometry, x) -> np.ndarray:
    """Middle of the two sole centres (world xy) for the landed foot targets of state x."""
    x = SteppingState(x) if not isinstance(x, SteppingState) else x
    return 0.5 * (sole_centre(soles, x[FOOT[0]]) + sole_centre(soles, x[FOOT[1]]))


def measured_sole_pose(soles: SoleGeometry, corners: np.ndarray, foot: int) -> tuple[float, float, float]:
    """The sole frame's (x, y, yaw) in the world that best fits a foot's 4 measured corners
    (least squares in the floor plane) [m, rad]."""
    o = soles.corner_offsets[foot][:, :2]
    m = np.asarray(corners)[:, :2]
    do, dm = o - o.mean(axis=0), m - m.mean(axis=0)
    yaw = math.atan2(float(np.sum(do[:, 0] * dm[:, 1] - do[:, 1] * dm[:, 0])), float(np.sum(do * dm)))
    origin = m.mean(axis=0) - rot(yaw) @ o.mean(axis=0)
    return float(origin[0]), float(origin[1]), yaw
