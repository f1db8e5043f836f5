"""Re-anchoring the stored feet to the measured ones (ours; ``controller.reanchor_time``).

The landed feet are stored as planned, where the IK holds them, but on the physics robot the
stance feet creep under the contact model (mostly in yaw while turning), so the IK's world and
the measured one drift apart: turning at |vx| 0.12 x |yaw| 0.3 the real torso lagged the planned
heading by 0.17 rad after 7 s, the COM sat 5 cm outside c in the planned frame and the walk fell
at 8-10 s. At each touchdown `start` takes the support foot's drift (stored -> measured pose,
when >= 3 of its corners touch) and `apply` moves the stored feet, the swing's start and target,
c and the heading by it, a fraction period / reanchor_time per tick. Applied at once, or to the
feet without the heading, most of those walks fell earlier: a step of a few mm in the feet
relative to the COM target asks the COM for tens of m/s^2, and holding the planned heading
against the drift turns the torso against the stance feet. On the kinematic robot the measured
soles are the IK's, within its 1e-5 m residual.
"""

from __future__ import annotations

import math

import numpy as np

from drake_limit_walk.walking.soles import SoleGeometry, measured_sole_pose, rot
from drake_limit_walk.walking.state import FOOT, SWING0, TARGET, C, SteppingState


def start(x: SteppingState, soles: SoleGeometry, i_sup: int, corners: np.ndarray, contact: np.ndarray) -> None:
    """Set the pending rigid motion of state x: support foot ``i_sup`` stored -> measured (when
    >= 3 of its corners touch; else nothing)."""
    if contact[4 * i_sup : 4 * i_sup + 4].sum() < 3:
        return
    mx, my, myaw = measured_sole_pose(soles, corners[4 * i_sup : 4 * i_sup + 4], i_sup)
    sx, sy, _, syaw = x[FOOT[i_sup]]
    x.reanchor_cx, x.reanchor_cy = sx, sy
    x.reanchor_tx, x.reanchor_ty = mx - sx, my - sy
    x.reanchor_d = math.remainder(myaw - syaw, 2 * math.pi)


def apply(x: SteppingState, alpha: float) -> None:
    """Apply the fraction alpha of the pending rigid motion to the stored poses of state x."""
    d, t = alpha * x.reanchor_d, alpha * np.array([x.reanchor_tx, x.reanchor_ty])
    if d == 0.0 and not t.any():
        return
    centre = np.array([x.reanchor_cx, x.reanchor_cy])
    Rd = rot(d)

    def move(p):
        return centre + Rd @ (np.asarray(p) - centre) + t

    for i in range(2):
        f = x[FOOT[i]]
        x[FOOT[i]] = [*move(f[:2]), f[2], f[3] + d]
    for sl in (SWING0, TARGET):
        f = x[sl]
        x[sl] = [*move(f[:2]), f[2] + d]
    x[C] = move(x[C])
    x.heading += d
    x.reanchor_cx, x.reanchor_cy = centre + t
    x.reanchor_d -= d
    x.reanchor_tx, x.reanchor_ty = (1 - alpha) * np.array([x.reanchor_tx, x.reanchor_ty])
