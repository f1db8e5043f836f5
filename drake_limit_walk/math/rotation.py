"""Rotation math shared by the IK, the torso stabilizer and the Drake-free robot and terrain
code (no Drake objects in the hot loop).

Quaternions are (w, x, y, z) arrays, Drake's order. Rotation vectors are axis x angle [rad].
Each function is checked against Drake's `Quaternion`, `AngleAxis` and `RotationMatrix` in
``tests/test_rotation.py``; these plain-numpy versions exist because the IK calls them a few
times per LM iteration, where constructing Drake objects would cost more than the math.
"""

import math

import numpy as np


def quat_exp(w: np.ndarray) -> tuple[float, float, float, float]:
    """Unit quaternion (w, x, y, z) of the rotation vector ``w`` [rad] (the exponential map)."""
    x, y, z = float(w[0]), float(w[1]), float(w[2])
    theta = math.sqrt(x * x + y * y + z * z)
    if theta < 1e-12:
        return (1.0, 0.5 * x, 0.5 * y, 0.5 * z)
    s = math.sin(0.5 * theta) / theta
    return (math.cos(0.5 * theta), s * x, s * y, s * z)


def quat_multiply(a, b) -> np.ndarray:
    """Hamilton product a b of (w, x, y, z) quaternions: rotation b, then a (world frame)."""
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return np.array([
        aw * bw - ax * bx - ay * by - az * bz,
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
    ])


def rpy_matrix(rpy) -> np.ndarray:
    """Rotation matrix of roll-pitch-yaw angles [rad], Drake's `RollPitchYaw` convention:
    R = Rz(yaw) Ry(pitch) Rx(roll)."""
    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


def rotation_error(R_desired: np.ndarray, R: np.ndarray) -> np.ndarray:
    """Rotation vector of R_d R^T (world frame) [rad]: the attitude error, log(R_d R^T).

    Args:
        R_desired, R: 3x3 rotation matrices.
    Returns:
        The rotation vector (angle in [0, pi]); near a half turn the axis comes from the
        symmetric part, where the skew part vanishes.
    """
    R_err = R_desired @ R.T
    v = np.array([R_err[2, 1] - R_err[1, 2], R_err[0, 2] - R_err[2, 0], R_err[1, 0] - R_err[0, 1]])
    cos = min(1.0, max(-1.0, 0.5 * (R_err[0, 0] + R_err[1, 1] + R_err[2, 2] - 1.0)))
    theta = math.acos(cos)
    if theta < 1e-6:
        return 0.5 * v
    if math.pi - theta < 1e-6:
        M = 0.5 * (R_err + np.eye(3))
        i = int(np.argmax(np.diag(M)))
        axis = M[:, i] / math.sqrt(max(M[i, i], 1e-300))
        return theta * axis / np.linalg.norm(axis)
    return (theta / (2.0 * math.sin(theta))) * v
