"""The edge probe (ours): how a walker that is not told the terrain finds a step with its foot.

Not told the terrain, a swing lands at the support foot's height. Over a step's edge that sole
meets the ground with one end only: its heels on the upper level of a step down, its toes on the
upper level of a step up; the other end hangs, unloaded, below the loaded one as the sole rolls
(`end_contact`). A ramp shows the same at first, so the swing does not land there: it *probes*.
It holds its place and pitches the sole about its loaded end (`probed_pose`) towards the hanging
end, up to the steepest ground a sole lands on (``terrain_max_foothold_tilt``). If that end
touches, the ground is a ramp and the swing lands. If it does not, the sole straddles an edge:
the edge lies between its ends, and the stepping learns it as a step map (`EdgeMap`: the near
level the support stands on up to the sole's front end, the far level beyond), which the told
laws then read, so the walker crosses it with the static crossing (`walking.stepping`), after
which the map is forgotten.

The far level of a step up is the loaded toes' height; a step down's is unknown, so it is taken
``touchdown_search_depth`` below the near level, and the crossing's swing lands by its early
touchdown on the ground it meets. Everything here is ours (the paper walks a flat floor).
"""

from __future__ import annotations

import math

import numpy as np

# A sole counts as hanging over an edge when its unloaded end is this far below the mean height of
# its loaded corners [m] (ours: 25 ms after a straddled landing the toes hang 1.1-1.4 mm below the
# heels; an unloaded corner on the flat floor is above the ground, a loaded one sinks ~0.02 mm).
PROBE_HANG = 0.0005
# How fast a probe pitches the sole about its loaded end [rad/s] (ours).
PROBE_SPEED = 0.5


class EdgeMap:
    """A learned step: the ground at ``near_z`` [m] behind a straight edge through ``point``
    (world xy [m]) across the direction ``heading`` [rad], ``far_z`` beyond it. Answers
    ``heights_at`` as `robot.terrain.TerrainMap` does, so the told laws read it."""

    def __init__(self, point, heading: float, near_z: float, far_z: float):
        self.point = np.asarray(point, float)
        self.along = np.array([math.cos(heading), math.sin(heading)])
        self.near_z, self.far_z = float(near_z), float(far_z)

    def heights_at(self, xy) -> np.ndarray:
        """The ground's height at each point of ``xy`` (k x 2) [m]."""
        ahead = (np.asarray(xy, float).reshape(-1, 2) - self.point) @ self.along
        return np.where(ahead > 0.0, self.far_z, self.near_z)


def front_corners(offsets: np.ndarray) -> np.ndarray:
    """Which of a sole's corners (their offsets in the sole frame, 4 x 3) are at its front (+x)."""
    offsets = np.asarray(offsets, float)
    return offsets[:, 0] > offsets[:, 0].mean()


def end_contact(contact, heights, front) -> tuple[int, float]:
    """Whether one end of a sole alone touches: (+1 its back end (heels) alone, -1 its front end
    (toes) alone, 0 neither or both ends; how far its other end hangs below the mean height of its
    touching corners [m], negative when above). ``contact``: its 4 corners' flags; ``heights``:
    their heights [m]; ``front``: which are at its front (`front_corners`)."""
    contact = np.asarray(contact, bool)
    heights = np.asarray(heights, float)
    front = np.asarray(front, bool)
    loaded_front, loaded_back = (contact & front).any(), (contact & ~front).any()
    if loaded_front == loaded_back:
        return 0, 0.0
    loaded = contact & (front if loaded_front else ~front)
    other = ~front if loaded_front else front
    return (-1 if loaded_front else +1), float(heights[loaded].mean() - heights[other].max())


def probed_pose(pose, pitch: float, line_x: float) -> np.ndarray:
    """A level sole pose (x, y, z, roll, pitch, yaw) pitched by ``pitch`` [rad] (positive: toes
    down) about the line across the sole at ``line_x`` [m] in its frame (its loaded end), so that
    the loaded end stays where it is."""
    pose = np.array(pose, float)
    yaw = pose[5]
    dx, dz = line_x * (1.0 - math.cos(pitch)), line_x * math.sin(pitch)
    pose[0] += dx * math.cos(yaw)
    pose[1] += dx * math.sin(yaw)
    pose[2] += dz
    pose[4] = pitch
    return pose
