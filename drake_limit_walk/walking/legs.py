"""The legs' geometry as the static crossing uses it (ours), and the COM height a step allows.

`LegGeometry` holds three lengths read once from the robot model by the block
(`systems.walking_controller.leg_geometry`): the straight leg's hip-to-ankle length (the hip
pitch axis to the knee plus the knee to the ankle pitch axis), the ankle pitch axis's height
above the sole, and the COM's height above the hip pitch axes at the model's zero posture. No
Drake here.

`crossing_com_height` is the geometry of a static step (docs/terrain.md, "The static
crossing"): with the COM, and so the hips, over one foot, a foot s away along the ground is
within the straight leg's reach only while the hips are at most

    z_foot + ankle_height + sqrt(length^2 - s^2)

above the floor; the COM then at most ``com_above_hip`` above (below, when negative) that. A
step from a sole at z_support to one at z_landing asks that of the lower foot at s: during the
swing the COM stays over the support and the landing is at s; after it the COM goes over the new
sole and the trailing foot is at s. A sketch, not the IK: it ignores the hips' lateral offset
and the torso's lean, which is why the crossing keeps a margin below it.
"""

from __future__ import annotations

import math
from typing import NamedTuple


class LegGeometry(NamedTuple):
    length: float  # hip pitch axis -> knee -> ankle pitch axis, the straight leg [m]
    ankle_height: float  # the ankle pitch axis above the sole [m]
    com_above_hip: float  # the COM above the hip pitch axes at the zero posture [m]


def crossing_com_height(legs: LegGeometry, z_support: float, z_landing: float, step: float) -> float:
    """The highest COM (world z) [m] at which the straight legs reach a foot ``step`` [m] away
    along the ground with the COM over the other, for soles at ``z_support`` and ``z_landing``
    [m]: the lower of the two feet is the one at that distance (see the module docstring)."""
    reach = math.sqrt(max(legs.length ** 2 - step ** 2, 0.0))
    return min(z_support, z_landing) + legs.ankle_height + reach + legs.com_above_hip
