"""The COM-ZMP model (paper eqs. 1-6) and its input-design laws, as pure functions.

No Drake systems here: `walking_controller.WalkingController` and `reference_com_integrator`
call these, and the tests check them against the equations directly.

Model (eqs. 1-4): x'' = zeta^2 (x - x_Z), y'' = zeta^2 (y - y_Z), z'' = f_z / m - g,
zeta^2 = f_z / (m (z - z_Z)). Constraints (eqs. 5, 6): p_Z in S, f_z >= 0.

Laws (see docs/walking.md; [ref] = Sugihara's COM-ZMP controller family):

- vertical [ref]: f_z = max(0, m [g - xi^2 q1 q2 (z - z_d) - xi (q1 + q2) z']), xi = sqrt(g / z_d)
- sagittal [ref]: x_Z = x + q1 q2 (x - x_d) + (q1 + q2) / zeta (x' - v_d)
- lateral, dynamics morphing [ref]:
  y_Z = y + q1 q2 (y - y_d) + (q1 + q2) / zeta * eta * (y' - v_yd),
  eta = 1 - rho exp(k_r (1 - ((1 + q1 q2) / (d / 2))^2 r^2)),
  r^2 = (y - y_d)^2 + (y' - v_yd)^2 / (zeta^2 q1 q2)
  (the lateral drift v_yd is this package's sideward walking, a [choice]).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

GRAVITY = 9.81


def vertical_force(mass: float, z: float, zdot: float, z_ref: float, q1: float = 1.0, q2: float = 1.0,
                   g: float = GRAVITY, max_error: float = 0.0) -> float:
    """f_z [N] regulating the COM height to z_ref, clamped to f_z >= 0 (eq. 6).

    max_error > 0 (ours): the height error z - z_ref is saturated at +-max_error [m], so a
    reference the legs cannot reach asks for at most m xi^2 q1 q2 max_error of force off mg."""
    if z_ref <= 0:
        raise ValueError(f"z_ref={z_ref!r} must be positive")
    xi = math.sqrt(g / z_ref)
    error = z - z_ref
    if max_error > 0:
        error = min(max(error, -max_error), max_error)
    fz = mass * (g - xi * xi * q1 * q2 * error - xi * (q1 + q2) * zdot)
    return max(0.0, fz)


def zeta_squared(mass: float, fz: float, z: float, z_zmp: float = 0.0) -> float:
    """zeta^2 = f_z / (m (z - z_Z)) (eq. 4); the height is floored at 1 cm to stay finite."""
    return fz / (mass * max(z - z_zmp, 0.01))


def sagittal_zmp(x: float, xdot: float, x_ref: float, v_ref: float, zeta: float,
                 q1: float, q2: float) -> float:
    """x_Z of the sagittal regulator (q1 = 0: velocity regulation only)."""
    return x + q1 * q2 * (x - x_ref) + (q1 + q2) / zeta * (xdot - v_ref)


def lateral_zmp(y: float, ydot: float, y_ref: float, v_ref: float, zeta: float, q1: float, q2: float,
                rho: float, k_r: float, foot_distance: float) -> tuple[float, float]:
    """(y_Z, eta) of the lateral regulator/oscillator ("dynamics morphing").

    rho = 0: a regulator to y_ref. rho = 1: a limit cycle whose ZMP swings between the feet
    (y_ref +- d/2).
    """
    dy, dv = y - y_ref, ydot - v_ref
    r2 = dy * dy + dv * dv / (zeta * zeta * q1 * q2)
    half = foot_distance / 2.0
    eta = 1.0 - rho * math.exp(k_r * (1.0 - ((1.0 + q1 * q2) / half) ** 2 * r2))
    return y + q1 * q2 * dy + (q1 + q2) / zeta * eta * dv, eta


def com_acceleration(p: np.ndarray, zmp: np.ndarray, fz: float, mass: float,
                     g: float = GRAVITY) -> np.ndarray:
    """COM acceleration of the model (eqs. 1-3) for COM p, ZMP and vertical force [m/s^2]."""
    z2 = zeta_squared(mass, fz, p[2], zmp[2])
    return np.array([z2 * (p[0] - zmp[0]), z2 * (p[1] - zmp[1]), fz / mass - g])


# ----------------------------------------------------------------------------------------
# Support polygon
def convex_hull(points: np.ndarray) -> np.ndarray:
    """Counter-clockwise convex hull of 2-D points (Andrew's monotone chain); (k, 2)."""
    pts = sorted({(p[0], p[1]) for p in np.asarray(points, float).tolist()})
    if len(pts) <= 2:
        return np.array(pts).reshape(-1, 2)
    # The turn test, cross(o, a, b) = (a - o) x (b - o) <= 1e-15, is written out in both chains
    # (this runs 1-2 times a control tick).
    lower: list = []
    for p in pts:
        while len(lower) >= 2:
            (ox, oy), (ax, ay) = lower[-2], lower[-1]
            if (ax - ox) * (p[1] - oy) - (ay - oy) * (p[0] - ox) > 1e-15:
                break
            lower.pop()
        lower.append(p)
    upper: list = []
    for p in reversed(pts):
        while len(upper) >= 2:
            (ox, oy), (ax, ay) = upper[-2], upper[-1]
            if (ax - ox) * (p[1] - oy) - (ay - oy) * (p[0] - ox) > 1e-15:
                break
            upper.pop()
        upper.append(p)
    return np.array(lower[:-1] + upper[:-1])


def polygon_area(hull: np.ndarray) -> float:
    if len(hull) < 3:
        return 0.0
    x, y = hull[:, 0], hull[:, 1]
    return 0.5 * abs(float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1))))


def inside_polygon(point: np.ndarray, hull: np.ndarray, tol: float = 1e-12) -> bool:
    """Is a 2-D point in the (counter-clockwise) convex polygon (boundary included)?"""
    n = len(hull)
    if n == 0:
        return False
    if n < 3:
        return bool(np.linalg.norm(project_to_polygon(point, hull) - point) <= tol)
    px, py = float(point[0]), float(point[1])
    h = hull.tolist()  # Python floats: the same arithmetic, without numpy's per-item cost
    for i in range(n):
        (ax, ay), (bx, by) = h[i], h[(i + 1) % n]
        if (bx - ax) * (py - ay) - (by - ay) * (px - ax) < -tol:
            return False
    return True


def polygon_margin(point: np.ndarray, hull: np.ndarray) -> float:
    """Signed distance of a 2-D point to the edge of a (counter-clockwise) convex polygon [m]:
    > 0 inside, < 0 outside; a polygon of fewer than 3 vertices has no inside (<= 0)."""
    point = np.asarray(point, float)
    if len(hull) < 3:
        return -float(np.linalg.norm(project_to_polygon(point, hull) - point)) if len(hull) else -math.inf
    if not inside_polygon(point, hull, tol=0.0):
        return -float(np.linalg.norm(project_to_polygon(point, hull) - point))
    edges = np.roll(hull, -1, axis=0) - hull
    normals = np.stack([-edges[:, 1], edges[:, 0]], axis=1) / np.linalg.norm(edges, axis=1)[:, None]
    return float(np.min(np.einsum("ij,ij->i", point - hull, normals)))


def project_to_polygon(point: np.ndarray, hull: np.ndarray) -> np.ndarray:
    """Euclidean projection of a 2-D point onto a convex polygon (a point or segment too)."""
    point = np.asarray(point, float)
    n = len(hull)
    if n == 0:
        return point.copy()
    if n == 1:
        return hull[0].copy()
    if n >= 3 and inside_polygon(point, hull):
        return point.copy()
    best, best_d = None, math.inf
    edges = [(hull[i], hull[(i + 1) % n]) for i in range(n if n >= 3 else 1)]
    for a, b in edges:
        ab = b - a
        t = 0.0 if not ab.any() else float(np.clip(np.dot(point - a, ab) / np.dot(ab, ab), 0.0, 1.0))
        c = a + t * ab
        d = float(np.dot(point - c, point - c))
        if d < best_d:
            best, best_d = c, d
    return best


# ----------------------------------------------------------------------------------------
# Step timing from the lateral oscillation
class StepPhase(NamedTuple):
    """Where single support on one side is, from the lateral state (`step_phase`)."""

    phase: float  # in [0, 1]: 0 at the entry point, 1 at the exit point
    remaining: float  # angle left to the exit point [rad] (divide by omega for a time)


def step_phase(u: float, w: float, u_in: float, side: float) -> StepPhase | None:
    """Phase of single support on one side from the lateral state, or None outside it.

    The lateral state rotates counter-clockwise, at about omega, on a circle in the plane of
    z_hat = u - j w, with u = y_Z - y_d (ZMP from the lateral centre) and
    w = (1 + q1 q2) (y' - v_yd) / omega: on the limit cycle u = A cos(omega t), w = -A sin(omega t).
    Single support on ``side`` (+1: the left foot, u > 0) lasts while the ZMP is beyond that
    foot's inner edge, u >= u_in: the arc of half-angle alpha = acos(u_in / |z_hat|) centred on
    the u axis (angle 0 for the left foot, pi for the right), from the entry point p0 to its mirror
    conj(p0).

    Args:
        u: ZMP offset from the lateral centre [m].
        w: scaled lateral velocity [m].
        u_in: offset of the support foot's inner edge from the centre, positive [m].
        side: +1 for the left foot (u > 0 side), -1 for the right.

    Returns:
        `StepPhase` (phase in [0, 1], remaining angle to the exit point [rad]), or None when the
        ZMP is not beyond this foot's inner edge.
    """
    if side * u < u_in:
        return None
    radius = math.hypot(u, w)
    alpha = math.acos(min(1.0, u_in / radius)) if radius > 0 else 0.0
    if alpha <= 1e-9:
        return StepPhase(1.0, 0.0)
    theta = math.atan2(-w, u)  # angle of z_hat
    if side < 0:
        theta = (theta - math.pi + math.pi) % (2.0 * math.pi) - math.pi  # relative to pi
    phase = (theta + alpha) / (2.0 * alpha)
    phase = min(max(phase, 0.0), 1.0)
    return StepPhase(phase, max(alpha - theta, 0.0))
