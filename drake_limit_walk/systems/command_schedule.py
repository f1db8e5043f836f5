"""`CommandSchedule`: the user's walking command over time (the controller's only reference).

    CommandSchedule ──► walking_command = [vx, vy, yaw_rate, refz]

Piecewise constant: segment i holds from its ``start`` until the next segment's. Velocities are
in the robot's heading frame [m/s, rad/s]; refz is the referential COM height [m].
"""


import dataclasses as dc

import numpy as np
from pydrake.systems.framework import BasicVector, Context, LeafSystem

# Bounds that catch typos (a command of 10 m/s) rather than limit the controller [m/s, rad/s, m].
MAX_SPEED_X = 0.5
MAX_SPEED_Y = 0.3
MAX_YAW_RATE = 2.0
REFZ_RANGE = (0.05, 0.6)  # (mighty's: a robot's own is its description's com_height_bounds.refz)


@dc.dataclass
class CommandSegment:
    """One piece of the schedule."""

    # Start time [s]; segments must be in increasing order, the first at 0.
    start: float = 0.0
    # Forward velocity in the heading frame [m/s].
    vx: float = 0.0
    # Sideward velocity in the heading frame [m/s].
    vy: float = 0.0
    # Yaw rate [rad/s].
    yaw_rate: float = 0.0
    # Referential COM height [m] (may be out of reach: that is the point).
    refz: float = 0.30


def validate_schedule(schedule: list[CommandSegment], where: str = "schedule",
                      refz_range: tuple[float, float] = REFZ_RANGE) -> None:
    """Raises ValueError naming the segment, the field and what is allowed (``refz_range``: the
    robot's typo bounds on refz [m]; default mighty's, `REFZ_RANGE`)."""
    if not schedule:
        raise ValueError(f"{where} is empty: give at least one segment (start: 0)")
    for i, seg in enumerate(schedule):
        for name in ("start", "vx", "vy", "yaw_rate", "refz"):
            value = getattr(seg, name)
            if not isinstance(value, (int, float)) or not np.isfinite(value):
                raise ValueError(f"{where}[{i}].{name}={value!r} must be a finite number")
        if seg.refz <= 0:
            raise ValueError(f"{where}[{i}].refz={seg.refz!r} must be positive [m]")
        if not refz_range[0] <= seg.refz <= refz_range[1]:
            raise ValueError(f"{where}[{i}].refz={seg.refz!r} must be in {list(refz_range)} m")
        for name, bound in (("vx", MAX_SPEED_X), ("vy", MAX_SPEED_Y), ("yaw_rate", MAX_YAW_RATE)):
            value = getattr(seg, name)
            if abs(value) > bound:
                raise ValueError(f"{where}[{i}].{name}={value!r} is outside [-{bound}, {bound}]")
    if schedule[0].start != 0:
        raise ValueError(f"{where}[0].start={schedule[0].start!r} must be 0")
    for i in range(1, len(schedule)):
        if not schedule[i].start > schedule[i - 1].start:
            raise ValueError(
                f"{where}[{i}].start={schedule[i].start!r} must be after "
                f"{where}[{i - 1}].start={schedule[i - 1].start!r} (segments in time order)"
            )


class CommandSchedule(LeafSystem):
    """Source of the piecewise-constant walking command.

    Output ports:
        walking_command: [vx, vy, yaw_rate, refz] at the current time.
    """

    def __init__(self, schedule: list[CommandSegment], *, refz_range: tuple[float, float] = REFZ_RANGE):
        """``refz_range``: the robot's typo bounds on refz [m] (`validate_schedule`)."""
        super().__init__()
        validate_schedule(schedule, refz_range=refz_range)
        self._starts = np.array([s.start for s in schedule])
        self._values = np.array([[s.vx, s.vy, s.yaw_rate, s.refz] for s in schedule])
        self.DeclareVectorOutputPort("walking_command", 4, self._calc, {self.time_ticket()})

    def command_at(self, t: float) -> np.ndarray:
        i = int(np.searchsorted(self._starts, t, side="right")) - 1
        return self._values[max(i, 0)]

    def _calc(self, context: Context, output: BasicVector) -> None:
        output.SetFromVector(self.command_at(context.get_time()))
