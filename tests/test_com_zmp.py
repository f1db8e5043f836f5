"""COM-ZMP laws (eqs. 1-6 and the regulators of `math.com_zmp`), polygons, step phase."""

import math

import numpy as np
import pytest

from drake_limit_walk.math import com_zmp

M, G = 5.531, com_zmp.GRAVITY


def test_vertical_force_law_and_clamp():
    """f_z = m [g - xi^2 q1 q2 (z - z_d) - xi (q1 + q2) z'], clamped at 0 (eq. 6)."""
    z_d = 0.30
    xi = math.sqrt(G / z_d)
    for z, zd in ((0.29, 0.0), (0.31, 0.1), (0.30, -0.2)):
        expected = M * (G - xi**2 * (z - z_d) - 2 * xi * zd)
        assert com_zmp.vertical_force(M, z, zd, z_d) == pytest.approx(max(0.0, expected), rel=1e-12)
    assert com_zmp.vertical_force(M, 0.6, 2.0, z_d) == 0.0  # would be negative: clamped
    with pytest.raises(ValueError, match="z_ref=0 must be positive"):
        com_zmp.vertical_force(M, 0.3, 0.0, 0)


def test_eq4_and_model_acceleration():
    """zeta^2 = f_z / (m (z - z_Z)) (eq. 4); a = [zeta^2 (x - x_Z), zeta^2 (y - y_Z), f_z/m - g] (1-3)."""
    p, zmp, fz = np.array([0.05, -0.02, 0.28]), np.array([0.03, 0.01, 0.0]), 60.0
    z2 = fz / (M * 0.28)
    assert com_zmp.zeta_squared(M, fz, 0.28) == pytest.approx(z2)
    a = com_zmp.com_acceleration(p, zmp, fz, M)
    assert np.allclose(a, [z2 * 0.02, z2 * -0.03, fz / M - G])


def test_sagittal_law_poles():
    """Closed loop of the sagittal law on the model has poles -zeta q1, -zeta q2."""
    zeta, q1, q2, x_d, v_d = 5.7, 1.0, 1.0, 0.0, 0.0
    # Linear: x'' = zeta^2 (x - x_Z) = -zeta^2 q1 q2 (x - x_d) - zeta (q1 + q2)(x' - v_d)
    A = np.array([[0, 1], [-zeta**2 * q1 * q2, -zeta * (q1 + q2)]])
    for x, xd in ((0.01, 0.0), (0.0, 0.1)):
        x_zmp = com_zmp.sagittal_zmp(x, xd, x_d, v_d, zeta, q1, q2)
        assert zeta**2 * (x - x_zmp) == pytest.approx((A @ [x, xd])[1])
    assert np.allclose(sorted(np.linalg.eigvals(A).real), [-zeta * q2, -zeta * q1])


def test_lateral_morphing_regulator_and_limit_cycle():
    """rho = 0 is a regulator; rho = 1 grows a limit cycle whose ZMP swings about +-d/2.

    Point-mass check: z_d 0.29, d 0.084, q = 1, k_r = 1: ZMP swing ~ d
    (measured 0.083 m peak to peak), period ~ 2 pi / zeta (1.08 s)."""
    zeta = math.sqrt(G / 0.29)
    y_zmp, eta = com_zmp.lateral_zmp(0.01, 0.0, 0.0, 0.0, zeta, 1, 1, 0.0, 1.0, 0.084)
    assert eta == 1.0 and y_zmp == pytest.approx(0.02)
    dt, y, v = 0.001, 0.0, 1e-5
    zmps, ys = [], []
    for _ in range(int(8 / dt)):
        y_zmp, _ = com_zmp.lateral_zmp(y, v, 0.0, 0.0, zeta, 1, 1, 1.0, 1.0, 0.084)
        v += zeta**2 * (y - y_zmp) * dt
        y += v * dt
        zmps.append(y_zmp)
        ys.append(y)
    late = np.array(zmps[-3000:])
    assert np.ptp(late) == pytest.approx(0.084, rel=0.1)
    crossings = np.flatnonzero(np.diff(np.sign(ys[-3000:])) > 0)
    period = np.diff(crossings).mean() * dt
    assert period == pytest.approx(2 * math.pi / zeta, rel=0.1)


def test_polygon_hull_area_inside_and_projection():
    square = np.array([[0, 0], [1, 0], [1, 1], [0, 1], [0.5, 0.5]], float)
    hull = com_zmp.convex_hull(square)
    assert len(hull) == 4 and com_zmp.polygon_area(hull) == pytest.approx(1.0)
    assert com_zmp.inside_polygon(np.array([0.5, 0.2]), hull)
    assert not com_zmp.inside_polygon(np.array([1.5, 0.2]), hull)
    assert np.allclose(com_zmp.project_to_polygon(np.array([0.5, 0.2]), hull), [0.5, 0.2])
    assert np.allclose(com_zmp.project_to_polygon(np.array([2.0, 0.5]), hull), [1.0, 0.5])
    assert np.allclose(com_zmp.project_to_polygon(np.array([2.0, 2.0]), hull), [1.0, 1.0])
    # Degenerate supports: a segment (two corners) and a point.
    seg = com_zmp.convex_hull(np.array([[0, 0], [1, 0]], float))
    assert np.allclose(com_zmp.project_to_polygon(np.array([0.5, 1.0]), seg), [0.5, 0.0])
    assert np.allclose(com_zmp.project_to_polygon(np.array([3.0, 1.0]), seg), [1.0, 0.0])


def test_step_phase_on_the_cycle():
    """On a circle of radius A the phase runs 0 -> 1 between the inner-edge crossings, 0.5 at
    the ZMP's extreme; the remaining angle is the arc left to the exit."""
    A, u_in = 0.04, 0.006
    alpha = math.acos(u_in / A)
    for side, centre in ((1, 0.0), (-1, math.pi)):
        for frac in (1e-6, 0.25, 0.5, 0.75, 1 - 1e-6):  # the ends: just inside the arc
            ang = centre - alpha + 2 * alpha * frac
            u, w = A * math.cos(ang), -A * math.sin(ang)
            phase, remaining = com_zmp.step_phase(u, w, u_in, side)
            assert phase == pytest.approx(frac, abs=1e-8)
            assert remaining == pytest.approx(2 * alpha * (1 - frac), abs=1e-8)
        # Outside the single-support arc of this foot: None.
        assert com_zmp.step_phase(-side * 0.02, 0.0, u_in, side) is None


def test_vertical_force_height_error_saturation():
    """max_error (ours): beyond it the P term stops growing; within it the law is unchanged.
    refz 0.20 with the COM held at 0.228 m: 0.86 mg as is, 0.95 mg saturated at 1 cm."""
    m, g = 5.531, com_zmp.GRAVITY
    as_is = com_zmp.vertical_force(m, 0.228, 0.0, 0.20)
    saturated = com_zmp.vertical_force(m, 0.228, 0.0, 0.20, max_error=0.01)
    assert as_is / (m * g) == pytest.approx(1 - 0.028 / 0.20, abs=1e-12)
    assert saturated / (m * g) == pytest.approx(1 - 0.01 / 0.20, abs=1e-12)
    # Within 1 cm of refz, or with max_error 0: bit for bit the law.
    assert com_zmp.vertical_force(m, 0.292, 0.01, 0.30, max_error=0.01) == com_zmp.vertical_force(m, 0.292, 0.01, 0.30)
    assert com_zmp.vertical_force(m, 0.228, 0.0, 0.20, max_error=0.0) == as_is


def test_polygon_margin_is_the_signed_distance_to_the_edge():
    """A 0.10 x 0.06 m rectangle (a sole): its centre is 0.03 m from the nearest (long) edge; a
    point 1 cm outside a side is -0.01; on an edge 0; a segment has no inside."""
    sole = com_zmp.convex_hull(np.array([[0.0, 0.0], [0.1, 0.0], [0.1, 0.06], [0.0, 0.06]]))
    assert com_zmp.polygon_margin(np.array([0.05, 0.03]), sole) == pytest.approx(0.03, abs=1e-15)
    assert com_zmp.polygon_margin(np.array([0.09, 0.03]), sole) == pytest.approx(0.01, abs=1e-15)
    assert com_zmp.polygon_margin(np.array([0.11, 0.03]), sole) == pytest.approx(-0.01, abs=1e-15)
    assert com_zmp.polygon_margin(np.array([0.1, 0.03]), sole) == pytest.approx(0.0, abs=1e-15)
    assert com_zmp.polygon_margin(np.array([0.05, 0.0]), sole[:2]) <= 0.0
