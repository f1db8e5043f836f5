"""Balance that sees the robot (ours): the COM state the input design and the stepping read.

In physics the integrator needs the IK's achieved COM (the kinematic saturation of eq. 9), but
balance needs the robot's: a push moves the real COM and leaves the IK's where it was. The
measured COM itself cannot replace the IK's in the laws: it sits off the IK's by the servo's
static error, and the regulators then push on that offset (measured: the walks fall within
0.5 s, docs/walking.md). So the laws read the IK's COM plus the measured deviation from it with
its slow part removed:

    d      = p_measured - p_ik
    d_slow <- d_slow + (dt / tau) (d - d_slow)              (first order, time constant tau)
    p_bal  = p_ik + k_p (d - d_slow)
    v_bal  = v_ik + k_v (v_measured - v_ik)

A push shows up in p_bal and v_bal at once and fades from p_bal over tau as the robot settles
in its new posture; the servo's static error, slow, does not. The vertical rows are left to the
IK's COM (the vertical law regulates the kinematic height; a push is horizontal).

The recovery step (ours, `capture_point_offset`) reads the same balance COM for one thing only:
how far the robot's capture point is from the one of the COM the laws read,

    dxi = (p_bal - p) + (v_bal - v) / zeta                  (horizontal, heading frame)

and the stepping moves the landing target by a gain times it (`walking.stepping`). The block is
in the diagram when either reads it: ``enabled`` (the laws read the balance COM) or a recovery
step gain above 0 (``walking.controller.recovery_step_*_gain``; the laws keep the IK's COM
unless ``enabled``). Its gains and time constant serve both.
"""

import dataclasses as dc
import math

import numpy as np


@dc.dataclass
class BalanceFeedbackConfig:
    """The measured COM in the laws of the walking controller (ours; off: the paper's loop)."""

    # On: the controller's laws read the IK's COM plus the measured deviation (module docstring);
    # off: the IK's achieved COM (``walking.actual_com``), as the integrator's. (The recovery
    # step reads the balance COM either way.)
    enabled: bool = False
    # Time constant of the deviation's slow part, removed as the servo's static error [s].
    time_constant: float = 0.5
    # Gains on the fast deviation of the position and on the velocity deviation [-].
    position_gain: float = 1.0
    velocity_gain: float = 1.0

    def validate(self) -> None:
        if not (math.isfinite(self.time_constant) and self.time_constant > 0):
            raise ValueError(f"balance.time_constant={self.time_constant!r} must be a positive time [s]")
        for name in ("position_gain", "velocity_gain"):
            v = getattr(self, name)
            if not (math.isfinite(v) and 0 <= v <= 2):
                raise ValueError(f"balance.{name}={v!r} must be in [0, 2]")

HORIZONTAL = np.array([1.0, 1.0, 0.0])

def next_slow_deviation(d_slow: np.ndarray, d: np.ndarray, dt: float, tau: float) -> np.ndarray:
    """The slow part of the deviation after one tick of ``dt`` [m]."""
    return d_slow + min(1.0, dt / tau) * (d - d_slow)

def balance_com(cfg: BalanceFeedbackConfig, d_slow: np.ndarray, p_ik: np.ndarray, v_ik: np.ndarray,
                p_measured: np.ndarray, v_measured: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(p_bal, v_bal): the COM state the laws read, world [m, m/s]."""
    d = np.asarray(p_measured) - p_ik
    return (p_ik + cfg.position_gain * HORIZONTAL * (d - d_slow),
            v_ik + cfg.velocity_gain * HORIZONTAL * (np.asarray(v_measured) - v_ik))


def capture_point_offset(p_bal: np.ndarray, v_bal: np.ndarray, p: np.ndarray, v: np.ndarray,
                         zeta: float, R: np.ndarray) -> np.ndarray:
    """The capture point of (p_bal, v_bal) less that of (p, v), in the heading frame of the
    rotation R (2 x 2, heading to world) [m]; zeta the COM-ZMP model's frequency [1/s]."""
    dp = np.asarray(p_bal)[:2] - np.asarray(p)[:2]
    dv = np.asarray(v_bal)[:2] - np.asarray(v)[:2]
    return R.T @ (dp + dv / zeta)
