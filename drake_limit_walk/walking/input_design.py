"""The input design (paper eqs. 1-6): the vertical force and the ZMP from the actual COM state.

`design` evaluates the laws of `math.com_zmp` in the heading frame H (the world rotated by the
heading psi of the stepping state): the vertical force f_z from the height error (eq. 3, with
the error saturated at ``max_height_error``, ours), the COM-ZMP model's zeta from f_z and the
ground under the robot, the sagittal ZMP (eq. 4: velocity regulation while walking, position
regulation to c standing) and the lateral one (the morphing oscillator about c; during a told
crossing, ours, a regulator to rest at the stepping state's hold point; in a static crossing,
ours, the sagittal one too, with refz capped at the crossing's height), then projects the ZMP
into S (eq. 5): the convex hull of the sole corners in contact, or (``support_region:
soles``, ours, the default) of every corner of each sole with a corner in contact; f_z >= 0
(eq. 6) is the law's clamp. A function of the inputs and the stepping state only (not of time).

Stopping: when the command returns to zero the stepping state's ``stopping`` flag keeps the
walking laws with zero velocities until the next touchdown, so the ZMP sits at the capture point
and the last step lands there: the robot comes to rest over its feet instead of braking against
the toes.
"""

from __future__ import annotations

import dataclasses as dc
import math

import numpy as np

from drake_limit_walk.math import com_zmp
from drake_limit_walk.walking.config import WalkingControllerConfig
from drake_limit_walk.walking.soles import rot
from drake_limit_walk.walking.state import C, SteppingState


@dc.dataclass
class InputDesign:
    """The input design at one instant: the vertical force and the ZMP, designed on the COM-ZMP
    model and projected into S, with the frame quantities the stepping reuses."""

    fz: float = 0.0  # vertical force, clamped >= 0 [N]
    zeta: float = 0.0  # the COM-ZMP model's natural frequency [1/s]
    designed_H: np.ndarray = dc.field(default_factory=lambda: np.zeros(2))  # heading frame [m]
    designed_zmp: np.ndarray = dc.field(default_factory=lambda: np.zeros(3))  # before projection
    zmp: np.ndarray = dc.field(default_factory=lambda: np.zeros(3))  # projected into S [m]
    outside: bool = False  # the designed ZMP was outside S
    bounds: np.ndarray = dc.field(default_factory=lambda: np.zeros(4))  # S's x, y ranges [m]
    walking: bool = False  # walking laws on (commanded or stopping)
    commanded: bool = False  # a non-zero velocity command
    stopping: bool = False  # finishing the last step after a stop command
    eta: float = 0.0  # the lateral oscillator's morphing variable
    R: np.ndarray = dc.field(default_factory=lambda: np.eye(2))  # heading rotation (xy)
    p_H: np.ndarray = dc.field(default_factory=lambda: np.zeros(2))  # COM xy, heading frame
    v_H: np.ndarray = dc.field(default_factory=lambda: np.zeros(2))  # COM velocity xy, heading
    c_H: np.ndarray = dc.field(default_factory=lambda: np.zeros(2))  # reference point, heading
    command: np.ndarray = dc.field(default_factory=lambda: np.zeros(4))  # as applied
    corners: np.ndarray = dc.field(default_factory=lambda: np.zeros((8, 3)))  # measured [m]
    com_z: float = 0.0  # the COM's height and vertical velocity, world [m, m/s]
    com_vz: float = 0.0


def mean_height(corners: np.ndarray, contact: np.ndarray) -> float:
    """Mean z of the corners in contact (0 if none) [m], on Python floats but summed in numpy's
    pairwise order (one by one below 8 values, the 8-way tree at 8), so that it equals
    ``corners[contact, 2].mean()`` to the bit without numpy's per-call cost."""
    zs = [c[2] for c, touching in zip(corners.tolist(), contact.tolist()) if touching]
    if not zs:
        return 0.0
    if len(zs) == 8:
        total = ((zs[0] + zs[1]) + (zs[2] + zs[3])) + ((zs[4] + zs[5]) + (zs[6] + zs[7]))
    else:
        total = 0.0
        for z in zs:
            total += z
    return total / len(zs)


def stance_width(cfg: WalkingControllerConfig, vy: float, zeta: float) -> float:
    """Lateral distance between the sole centres the stepping aims at for a sideward speed vy
    [m/s] and the model's zeta [1/s]: ``foot_distance`` when vy = 0, else at least
    ``min_foot_separation`` plus ``sideward_width_gain`` x |vy| x the nominal step time pi /
    omega (ours; `Stepping.landing_target`) [m]."""
    if vy == 0.0:
        return cfg.foot_distance
    nominal_step_time = math.pi / (zeta * math.sqrt(cfg.q_y1 * cfg.q_y2))
    return max(cfg.foot_distance,
               cfg.min_foot_separation + cfg.sideward_width_gain * abs(vy) * nominal_step_time)


def support_corners(region: str, contact: np.ndarray) -> np.ndarray:
    """The 8 flags of the corners that span S: those in contact ("corners"), or every corner of
    each sole with a corner in contact ("soles"; corners in `corner_order`, 4 per sole)."""
    if region == "corners":
        return contact
    return np.repeat(contact.reshape(2, 4).any(axis=1), 4)


def design(cfg: WalkingControllerConfig, mass: float, gravity: float, x, command: np.ndarray,
           p: np.ndarray, v: np.ndarray, corners: np.ndarray, contact: np.ndarray) -> InputDesign:
    """The vertical force and the ZMP from the actual COM state, the ZMP projected into S.

    Args:
        cfg: the gains; mass [kg]; gravity [m/s^2].
        x: the stepping state (`SteppingState` layout).
        command: [vx, vy, yaw_rate, refz], heading frame [m/s, m/s, rad/s, m]; refz > 0, over
            ``cfg.com_height_reference`` (z = 0, or the mean height of the stored feet).
        p, v: the actual COM position and velocity, world [m, m/s].
        corners: 8 x 3 sole corners, world [m]; contact: 8 flags.
    """
    x = SteppingState(x)
    vx, vy, yaw_rate, refz = command
    if not (math.isfinite(vx) and math.isfinite(vy) and math.isfinite(yaw_rate)
            and math.isfinite(refz) and refz > 0):
        raise ValueError(f"walking_command={command.tolist()}: must be finite with refz > 0")
    commanded = abs(vx) > 1e-9 or abs(vy) > 1e-9 or abs(yaw_rate) > 1e-9
    stopping = not commanded and x.stopping > 0.5
    walking = commanded or stopping
    if stopping:
        vx = vy = yaw_rate = 0.0
    R = rot(x.heading)
    p_H, v_H = R.T @ p[:2], R.T @ v[:2]
    c_H = R.T @ x[C]
    # Ground height under the robot: the mean height of the corners in contact.
    z_ground = mean_height(corners, contact)
    # refz over the stored feet ("feet", ours) or over z = 0 ("world", the paper's flat floor).
    z_ref = refz + 0.5 * (x.left_z + x.right_z) if cfg.com_height_reference == "feet" else refz
    # A static crossing (ours): the COM lowered to where the straight legs reach the step.
    static = x.crossing > 0.5 and cfg.terrain_crossing_mode == "static"
    if static:
        z_ref = min(z_ref, x.crossing_z - 2.0 * cfg.terrain_crossing_margin)
    fz = com_zmp.vertical_force(mass, p[2], v[2], z_ref, cfg.q_z1, cfg.q_z2, g=gravity,
                                max_error=cfg.max_height_error)
    zeta = math.sqrt(max(com_zmp.zeta_squared(mass, fz, p[2], z_ground), 1e-2))
    q_x1 = cfg.q_x1_walk if walking else cfg.q_x1_stand
    # A crossing's hold point, heading frame.
    hold_H = R.T @ np.array([x.hold_x, x.hold_y]) if x.crossing > 0.5 else None
    if static:
        # ... and brought to rest over its hold point along the heading too (the standing gains).
        x_zmp = com_zmp.sagittal_zmp(p_H[0], v_H[0], float(hold_H[0]), 0.0, zeta, cfg.q_x1_stand, cfg.q_x2)
    else:
        x_zmp = com_zmp.sagittal_zmp(p_H[0], v_H[0], c_H[0], vx if walking else 0.0, zeta, q_x1, cfg.q_x2)
    v_yd = vy if walking else 0.0
    rho = 1.0 if walking else 0.0
    # The limit cycle's ZMP swings between the feet: d of the stance walked (ours, with
    # sideward_oscillation_width; the same as foot_distance at vy = 0), or foot_distance.
    d = stance_width(cfg, v_yd, zeta) if cfg.sideward_oscillation_width else cfg.foot_distance
    if x.crossing > 0.5:
        # A told crossing (ours): the lateral law regulates the COM to rest (rho = 0) over its
        # hold point on the support sole while the foot swings, and at c in the double support
        # after it, until the capture point is over the new sole (`Stepping._end_crossing`); in
        # a static one over its hold point throughout (the new sole's after the swing).
        hold = x.crossing < 1.5 or static
        y_hold = float(hold_H[1]) if hold else float(c_H[1])
        y_zmp, eta = com_zmp.lateral_zmp(p_H[1], v_H[1], y_hold, 0.0, zeta, cfg.q_y1, cfg.q_y2, 0.0, cfg.k_r, d)
    else:
        y_zmp, eta = com_zmp.lateral_zmp(p_H[1], v_H[1], c_H[1], v_yd, zeta, cfg.q_y1, cfg.q_y2, rho,
                                         cfg.k_r, d)
    if walking and abs(x.kick) > 0.5:
        y_zmp -= cfg.start_kick * x.kick  # (-1 after a crossing whose trailing foot is the left)
    designed_H = np.array([x_zmp, y_zmp])
    designed = np.array([*(R @ designed_H), z_ground])
    # Support region S: hull of the corners in contact ("soles": of every corner of each sole
    # with a corner in contact); with none, of all corners.
    pts = corners[support_corners(cfg.support_region, contact), :2] if contact.any() else corners[:, :2]
    hull = com_zmp.convex_hull(pts)
    zmp_xy = com_zmp.project_to_polygon(designed[:2], hull)
    dx, dy = float(zmp_xy[0] - designed[0]), float(zmp_xy[1] - designed[1])
    outside = math.sqrt(dx * dx + dy * dy) > 1e-9 or not contact.any()
    xs, ys = pts[:, 0].tolist(), pts[:, 1].tolist()
    bounds = np.array([min(xs), max(xs), min(ys), max(ys)])
    # Every field given (no default factories run: this is evaluated 1-2 times a tick).
    return InputDesign(
        fz=fz, zeta=zeta, designed_H=designed_H, designed_zmp=designed,
        zmp=np.array([*zmp_xy, z_ground]), outside=outside, bounds=bounds, walking=walking,
        commanded=commanded, stopping=stopping, eta=eta, R=R, p_H=p_H, v_H=v_H, c_H=c_H,
        command=np.array([vx, vy, yaw_rate, refz]), corners=corners, com_z=float(p[2]), com_vz=float(v[2]))
