"""The rotation math of `drake_limit_walk.math.rotation` against Drake's own types."""

import numpy as np
import pytest
from pydrake.common.eigen_geometry import AngleAxis, Quaternion
from pydrake.math import RollPitchYaw, RotationMatrix

from drake_limit_walk.math.rotation import quat_exp, quat_multiply, rotation_error, rpy_matrix

RNG = np.random.default_rng(7)
# Random rotation vectors, from tiny (the small-angle branch) to almost a half turn.
ANGLES = (1e-14, 1e-7, 1e-3, 0.3, 1.0, 2.5, 3.14)
VECTORS = [a * v / np.linalg.norm(v) for a, v in zip(ANGLES, RNG.normal(size=(len(ANGLES), 3)))]


def _unit(v):
    return v / np.linalg.norm(v)


@pytest.mark.parametrize("w", VECTORS)
def test_quat_exp_matches_angle_axis(w):
    """exp(w) is Drake's AngleAxis(|w|, w/|w|) as a quaternion, to 1e-12."""
    q = np.array(quat_exp(w))
    theta = np.linalg.norm(w)
    expected = Quaternion(AngleAxis(theta, _unit(w)).rotation()).wxyz()
    # q and -q are the same rotation; pick the sign of Drake's.
    assert np.allclose(q * np.sign(q @ expected), expected, atol=1e-12)
    assert abs(np.linalg.norm(q) - 1) < 1e-12 or theta < 1e-6  # small-angle branch: 1st order


@pytest.mark.parametrize("i", range(5))
def test_quat_multiply_matches_drake(i):
    """a b composes like Drake's Quaternion.multiply (rotation b first, then a)."""
    a = Quaternion(_unit(RNG.normal(size=4)))
    b = Quaternion(_unit(RNG.normal(size=4)))
    assert np.allclose(quat_multiply(a.wxyz(), b.wxyz()), a.multiply(b).wxyz(), atol=1e-14)
    R = RotationMatrix(Quaternion(_unit(quat_multiply(a.wxyz(), b.wxyz())))).matrix()
    assert np.allclose(R, RotationMatrix(a).matrix() @ RotationMatrix(b).matrix(), atol=1e-12)


@pytest.mark.parametrize("w", VECTORS)
def test_rotation_error_is_the_log_map(w):
    """rotation_error(R_d, R) = log(R_d R^T): Drake's AngleAxis of R_d R^T, to 1e-9 rad."""
    R = RotationMatrix(RollPitchYaw(RNG.normal(size=3))).matrix()
    theta = np.linalg.norm(w)
    dR = AngleAxis(theta, _unit(w)).rotation()
    R_d = dR @ R
    e = rotation_error(R_d, R)
    aa = RotationMatrix(R_d @ R.T).ToAngleAxis()
    assert np.allclose(e, aa.angle() * aa.axis(), atol=1e-9)
    assert np.allclose(e, w, atol=1e-9)


def test_rotation_error_near_a_half_turn():
    """Within 1e-8 rad of pi the skew part vanishes: the axis comes from the symmetric part."""
    axis = _unit(np.array([0.3, -0.5, 0.8]))
    theta = np.pi - 1e-8
    e = rotation_error(AngleAxis(theta, axis).rotation(), np.eye(3))
    # +axis and -axis at pi are the same rotation.
    assert np.isclose(np.linalg.norm(e), theta, atol=1e-9)
    assert np.allclose(np.abs(e / np.linalg.norm(e)), np.abs(axis), atol=1e-6)


@pytest.mark.parametrize("rpy", [(0.0, 0.0, 0.0), (0.3, -0.2, 1.1), (-2.0, 1.2, -3.0), (0.0, 0.35, 0.0)])
def test_rpy_matrix_is_drakes_roll_pitch_yaw(rpy):
    """rpy_matrix (the terrain's boxes, the JVRC-1 generator's origins) equals Drake's
    RollPitchYaw(rpy).ToRotationMatrix() to 1e-15 (round-off)."""
    assert np.allclose(rpy_matrix(rpy), RotationMatrix(RollPitchYaw(rpy)).matrix(), atol=1e-15, rtol=0)

