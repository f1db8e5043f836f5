"""The stepping state: the walking controller's discrete state, by name.

`SteppingState` views a plain float array (the Context's discrete state, or a copy) with
attribute access per field, like Drake's ``namedview`` but without Drake. The slices name the
groups the laws read together; `swing_foot` and `support_foot` name the one idiom every law
repeats (which foot swings for a support side). `SteppingOutput` is the layout of the block's
``stepping_state`` output port, which the stabilizer, the metrics and the touchdown log read.

Feet are indexed 0 (left) and 1 (right); a support side is +1 (left supports, the right foot
swings), -1 (right supports) or 0 (double support).
"""

from __future__ import annotations

import enum

import numpy as np

FIELDS = (
    "support",  # +1: left foot supports (right swings); -1: right supports; 0: double support
    "swing",  # 1 while a foot swings
    "phase",  # swing phase of the last update
    "steps",  # completed swings
    "c_x", "c_y",  # reference point c (world): lateral centre and standing x reference [m]
    "heading",  # psi [rad]
    "walking",  # 1 while the command asks to walk
    "t_switch",  # time of the last lift-off or touchdown [s]
    "swing0_x", "swing0_y", "swing0_yaw",  # swing start of the swing foot, world [m, rad]
    # Landed foot targets (sole frames), world [m, rad].
    "left_x", "left_y", "left_z", "left_yaw", "right_x", "right_y", "right_z", "right_yaw",
    # Per foot: the weight at the last switch and the switch time [s] (contact ramps).
    "left_ramp_weight", "left_ramp_time", "right_ramp_weight", "right_ramp_time",
    "kick",  # 1 (-1: mirrored): apply the lateral start-up kick on the next update
    "target_x", "target_y", "target_yaw",  # the swing foot's landing target, rate-limited
    "stopping",  # 1 from a stop command until the next touchdown
    "t_touchdown",  # time of the last touchdown [s] (the sideward placement's step time)
    # The re-anchoring still to apply (reanchor_time): a rigid motion of the stored poses about
    # (centre_x, centre_y) by yaw d, then a translation (shift_x, shift_y), world [m, rad].
    "reanchor_cx", "reanchor_cy", "reanchor_tx", "reanchor_ty", "reanchor_d",
    # Touchdown detection (``controller.touchdown: contact``): how far the late search has
    # lowered the swing foot below its planned landing height [m], and at the last touchdown the
    # ground found relative to the plan (found - planned sole height; 0 on time) [m].
    "swing_depth", "touchdown_dz",
    "standing_step",  # 1 while the swing is a standing recovery step (its phase on the clock)
    # Told the terrain: 1 once the swing has committed to the level of a foothold, and its height
    # (the sole frame's, world) [m].
    "foothold_set", "foothold_z",
    "swing_z",  # the swing foot's planned sole height of the last tick (before a late search) [m]
    # Told the terrain, a crossing (`Stepping._start_crossing`): 1 while its swing lasts, 2 in the
    # double support after it (until `Stepping._end_crossing`), 3 while the static crossing's
    # trailing foot swings; the point the laws hold the COM over (world [m]) and its phase per
    # tick [-]; after it, the support side (+1, -1) that may not lift again before the
    # oscillation has left its single support (0: none); the static crossing's COM height
    # (`walking.legs.crossing_com_height`, world [m]) and 1 once its swing may travel.
    "crossing", "hold_x", "hold_y", "crossing_rate", "crossing_block", "crossing_z", "crossing_ready",
)


class SteppingState:
    """A view of a state array with one attribute per field of `FIELDS` (reads give the array's
    element, writes store into it); indexing and slicing go to the array."""

    __slots__ = ("_array",)

    def __init__(self, array):
        object.__setattr__(self, "_array", array if isinstance(array, np.ndarray) else np.asarray(array))

    @classmethod
    def Zero(cls) -> SteppingState:
        return cls(np.zeros(len(FIELDS)))

    @staticmethod
    def get_fields() -> tuple[str, ...]:
        return FIELDS

    def __getitem__(self, index):
        return self._array[index]

    def __setitem__(self, index, value):
        self._array[index] = value

    def __len__(self) -> int:
        return len(self._array)

    def __array__(self, dtype=None, copy=None):
        return self._array if dtype is None else self._array.astype(dtype)

    def __repr__(self) -> str:
        return "SteppingState(" + ", ".join(f"{f}={v!r}" for f, v in zip(FIELDS, self._array.tolist())) + ")"


def _field(i: int) -> property:
    def get(self):
        return self._array[i]

    def set(self, value):
        self._array[i] = value

    return property(get, set)


for _i, _name in enumerate(FIELDS):
    setattr(SteppingState, _name, _field(_i))


def fields(first: str, last: str) -> slice:
    """The slice of the fields ``first`` .. ``last`` (inclusive)."""
    return slice(FIELDS.index(first), FIELDS.index(last) + 1)


C = fields("c_x", "c_y")
SWING0 = fields("swing0_x", "swing0_yaw")
FEET = fields("left_x", "right_yaw")
FOOT = (fields("left_x", "left_yaw"), fields("right_x", "right_yaw"))  # per foot: x, y, z, yaw
RAMP_WEIGHT = ("left_ramp_weight", "right_ramp_weight")
RAMP_TIME = ("left_ramp_time", "right_ramp_time")
TARGET = fields("target_x", "target_yaw")


def swing_foot(support: int) -> int:
    """The foot that swings (0 left, 1 right) while side ``support`` supports (+1 left, -1 right)."""
    return 0 if support == -1 else 1


def support_foot(support: int) -> int:
    """The foot (0 left, 1 right) of support side ``support`` (+1 left, -1 right)."""
    return 0 if support == 1 else 1


class SteppingOutput(enum.IntEnum):
    """The ``stepping_state`` output port's layout: ``stepping[SteppingOutput.steps]``."""

    support = 0  # support side (+1 left, -1 right, 0 double support)
    swing = 1  # 1 while a foot swings
    phase = 2  # swing phase [0, 1]
    steps = 3  # completed swings
    heading = 4  # psi [rad]
    c_x = 5  # reference point c, world [m]
    c_y = 6
    walking = 7  # 1 while walking
    crossing = 8  # told, an edge's crossing: 0 none, 1 its swing, 2 the double support after, 3 the
    #               static crossing's trailing swing (ours; `Stepping._start_crossing`)


_OUTPUT_FIELDS = np.array([FIELDS.index(f.name) for f in SteppingOutput])


def stepping_vector(x) -> np.ndarray:
    """The ``stepping_state`` output (`SteppingOutput` layout) of the state array x (a copy)."""
    return np.asarray(x)[_OUTPUT_FIELDS]
