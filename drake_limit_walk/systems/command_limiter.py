"""`CommandLimiter`: the walking command the robot can follow, and why it differs from the asked.

    walking_command (asked) ──►┌────────────────┐──► limited_command = [vx, vy, yaw_rate, refz]
                               │ CommandLimiter │──► limit_reason    = [vx, vy, yaw_rate] codes
                               └────────────────┘

Ours, beyond the paper (its commands were gentle steps; the paper preset leaves this block out).
Two limits per velocity axis (heading frame):

- **reach**: |v| <= the largest speed the stepping can follow on this robot, with two shared
  reaches (vx with vy; vx with the yaw rate) (reason 1, "clipped": the user asked for
  more than the robot can do);
- **rate**: the applied command moves towards the clipped one by at most the axis' acceleration x
  period per tick (reason 2, "ramping"); a stop (all three asked 0) passes at once, the
  controller's stopping law takes it from there. Measured why: a step from rest to vx 0.12 m/s at refz
  0.30 falls in physics at 1.7 s (the ZMP outside S on 63 % of ticks before the first step lands),
  the same command reached in 2 s walks at 0.92 of it.

Reason 0: passed as asked. refz passes unchanged (its jumps are the abrupt-change experiments).
The defaults are measured on the physics robot (docs/walking.md, "Following the command").

State: the applied velocities of the last tick (discrete, updated every period). The outputs are
direct feedthrough of the asked command and that state, so the controller sees this tick's value;
they and the update share one cached computation per tick.
"""

import dataclasses as dc
import math

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.systems.framework import Context, DiscreteValues, LeafSystem, ValueProducer

# Reason codes of the limit_reason output, per axis.
PASSED, CLIPPED, RAMPING = 0, 1, 2
AXES = ("vx", "vy", "yaw_rate")


@dc.dataclass
class CommandLimiterConfig:
    """Reach and rate limits of the velocity command (ours; heading frame)."""

    # False: no limiter in the diagram (the controller gets the schedule as is).
    enabled: bool = True
    # Largest |vx| [m/s], |vy| [m/s], |yaw rate| [rad/s] the stepping follows.
    max_forward_speed: float = 0.15
    max_sideward_speed: float = 0.06
    max_yaw_rate: float = 0.3
    # Walking and turning share a reach: |vx| / max_forward_speed + |yaw rate| / turn_yaw_rate
    # <= 1 (scaled along the asked direction) [rad/s]. Measured (physics, re-anchoring on): the
    # only commands of the direction grids whose ZMP left S on more than 0.3 % of ticks were
    # |vx| at the forward reach with |yaw| 0.3 (1.8-7 %), and those fall: (0.12, 0.3) at 10.5 and
    # 10.9 s in 15 s runs at refz 0.30 and 0.25, (0.1, +-0.3) crouched (refz 0.20) at 9.8-10.3 s
    # (without re-anchoring at 11.6-12.2 s), backward 0.11-0.12 turning left at 0.3 at 5.3-9.6 s;
    # (-0.10, 0.3), (0.1, 0.15) and (0.05, 0.3) crouched walk 15 s with the ZMP in S. 0.75 keeps
    # |vx| <= 0.09 at 0.3 rad/s and passes (0.12, 0.15) and (0.08, 0.3).
    turn_yaw_rate: float = 0.75
    # Fastest change of vx and of vy [m/s^2] and of the yaw rate [rad/s^2].
    max_forward_acceleration: float = 0.1
    max_sideward_acceleration: float = 0.3
    max_yaw_acceleration: float = 0.5
    # Fastest change of refz [m/s] (ours; 0: off, refz passes as asked). Measured (physics):
    # refz jumping 0.30 <-> 0.20 every 2 s, standing and walking at 0.1 m/s, falls at 2.68 s and
    # 6.66 s as a step; ramped at 0.05 or 0.1 m/s both walk the 8 s with the ZMP in S and the
    # COM down to 0.217-0.222 m (0.02 m/s never reaches the crouch within the 2 s segments).
    max_height_rate: float = 0.05

    def validate(self) -> None:
        for f in dc.fields(self):
            if f.name == "enabled":
                if not isinstance(self.enabled, bool):
                    raise ValueError(f"command_limits.enabled={self.enabled!r} must be true or false")
                continue
            value = getattr(self, f.name)
            if f.name == "max_height_rate":
                if not isinstance(value, (int, float)) or not np.isfinite(value) or value < 0:
                    raise ValueError(f"command_limits.max_height_rate={value!r} must be a number >= 0 [m/s] "
                                     "(0: off)")
                continue
            if not isinstance(value, (int, float)) or not np.isfinite(value) or value <= 0:
                raise ValueError(f"command_limits.{f.name}={value!r} must be a positive number")

    def reach(self) -> np.ndarray:
        return np.array([self.max_forward_speed, self.max_sideward_speed, self.max_yaw_rate])

    def rates(self) -> np.ndarray:
        return np.array([self.max_forward_acceleration, self.max_sideward_acceleration,
                         self.max_yaw_acceleration])


def limit(asked: np.ndarray, previous: np.ndarray, reach: np.ndarray, rate_step: np.ndarray,
          turn_yaw_rate: float = math.inf) -> tuple[np.ndarray, np.ndarray]:
    """(applied velocities, reason codes) for the asked [vx, vy, yaw_rate] after ``previous``.

    A stop (all three asked exactly 0) passes at once: the controller has its own stopping law
    (one more step to the capture point, then stand; docs/walking.md), and ramping down took
    three steps instead of one (start_walk_stop, measured)."""
    # On Python floats (3 axes: numpy's per-call cost was most of the time; the same
    # arithmetic, so the same numbers to the bit).
    a, prev, r, step = (np.asarray(x, float).tolist() for x in (asked, previous, reach, rate_step))
    if not any(a):
        return np.zeros(3), np.full(3, float(PASSED))
    clipped = [min(max(a[k], -r[k]), r[k]) for k in range(3)]
    # vx and vy share the legs' reach: |vx| / reach_x + |vy| / reach_y <= 1, scaled along the
    # asked direction. Measured at refz 0.30 (physics, 10 s): on the ellipse of the two reaches
    # six of the grid's combined corners fell (2.1-9.3 s); clipped to this line five of the six
    # walked (tracking 0.92-0.99 of the clipped command), (-0.073, 0.031) fell at 8.7 s.
    _share_reach(clipped, 1, r[0], r[1])
    # vx and the yaw rate share it too (|vx| / reach_x + |yaw| / turn_yaw_rate <= 1): measured
    # in 15 s runs, (0.12, 0.3) fell at 10.5-10.9 s, crouched (0.1, +-0.3) at 9.8-10.3 s; clipped
    # to (0.10, 0.25) they walk (docs/walking.md).
    _share_reach(clipped, 2, r[0], turn_yaw_rate)
    applied = [prev[k] + min(max(clipped[k] - prev[k], -step[k]), step[k]) for k in range(3)]
    reason = [float(RAMPING) if abs(applied[k] - clipped[k]) > 1e-12
              else float(CLIPPED) if abs(clipped[k] - a[k]) > 1e-12 else float(PASSED)
              for k in range(3)]
    return np.array(applied), np.array(reason)


def _share_reach(v: list[float], axis: int, reach_x: float, reach_axis: float) -> None:
    """Scales v[0] and v[axis] (in place) onto |v_0| / reach_x + |v_axis| / reach_axis <= 1,
    along the direction they point in."""
    share = abs(v[0]) / reach_x + abs(v[axis]) / reach_axis
    if share > 1.0:
        v[0] /= share
        v[axis] /= share


def reach_messages(schedule, config: CommandLimiterConfig) -> list[str]:
    """One line per schedule segment and axis the reach clips (for the log): the per-axis reach
    and the shared ones, as `limit` applies them (what the controller follows once ramped)."""
    out = []
    reach = config.reach()
    for i, segment in enumerate(schedule):
        asked = np.array([getattr(segment, axis) for axis in AXES], float)
        followed, _ = limit(asked, asked, reach, np.full(3, np.inf), config.turn_yaw_rate)
        for k, axis in enumerate(AXES):
            if abs(followed[k] - asked[k]) <= 1e-12:
                continue
            unit = "rad/s" if axis == "yaw_rate" else "m/s"
            shared = "" if abs(asked[k]) > reach[k] else ", shared with the other axes"
            out.append(f"walking.schedule[{i}].{axis}={float(asked[k])!r} is beyond the robot's reach "
                       f"{reach[k]} {unit}{shared} (walking.command_limits): the controller follows "
                       f"{followed[k]:.6g}")
    return out


class CommandLimiter(LeafSystem):
    """Reach and rate limits on the walking command (see the module docstring).

    Input ports:
        walking_command: [vx, vy, yaw_rate, refz] as asked [m/s, m/s, rad/s, m].
    Output ports:
        limited_command: [vx, vy, yaw_rate, refz] the controller follows (refz rate-limited at
            ``max_height_rate`` when it is > 0, else as asked).
        limit_reason: per velocity axis 0 (as asked), 1 (clipped at the reach), 2 (ramping).
    """

    def __init__(self, config: CommandLimiterConfig | None = None, *, period: float, offset: float = 0.0):
        super().__init__()
        self.config = config or CommandLimiterConfig()
        self.config.validate()
        if not period > 0:
            raise ValueError(f"command limiter period={period!r} must be positive")
        self._reach, self._step = self.config.reach(), self.config.rates() * period
        self._height_step = self.config.max_height_rate * period
        self._asked = self.DeclareVectorInputPort("walking_command", 4)
        self._state = self.DeclareDiscreteState(4)  # the applied [vx, vy, yaw_rate, refz] of the last tick
        self.DeclarePeriodicDiscreteUpdateEvent(period, offset, self._update)
        self.DeclareInitializationDiscreteUpdateEvent(self._initialize)
        # [applied vx, vy, yaw_rate, refz, reason x 3], computed once per input or state change
        # (the two outputs and the update read it).
        self._limited = self.DeclareCacheEntry(
            "limited", ValueProducer(allocate=lambda: AbstractValue.Make(np.zeros(7)), calc=self._calc_limited),
            {self._asked.ticket(), self.discrete_state_ticket(self._state)})
        t = {self._limited.ticket()}
        self.DeclareVectorOutputPort(
            "limited_command", 4, lambda c, o: o.SetFromVector(self._limited.Eval(c)[:4]), t)
        self.DeclareVectorOutputPort(
            "limit_reason", 3, lambda c, o: o.SetFromVector(self._limited.Eval(c)[4:]), t)

    def _calc_limited(self, context: Context, value: AbstractValue) -> None:
        asked = np.array(self._asked.Eval(context))
        if not np.all(np.isfinite(asked)):
            raise ValueError(f"walking_command={asked.tolist()} must be finite")
        previous = context.get_discrete_state(self._state).value()
        applied, reason = limit(asked[:3], previous[:3], self._reach, self._step,
                                self.config.turn_yaw_rate)
        refz = asked[3]
        if self._height_step > 0:
            refz = previous[3] + min(max(refz - previous[3], -self._height_step), self._height_step)
        value.set_value(np.concatenate([applied, [refz], reason]))

    def _initialize(self, context: Context, discrete_state: DiscreteValues) -> None:
        # The first refz is taken as asked (the ramp acts on its changes).
        discrete_state.set_value(self._state, np.concatenate([np.zeros(3), self._asked.Eval(context)[3:]]))

    def _update(self, context: Context, discrete_state: DiscreteValues) -> None:
        discrete_state.set_value(self._state, self._limited.Eval(context)[:4])
