"""The prioritized LM IK (numerics core): accuracy, the kinematic limit, priority, robustness."""

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from pydrake.math import RigidTransform, RollPitchYaw

from drake_limit_walk.ik import lm_reference
from drake_limit_walk.ik.lm_reference import spd_solve
from drake_limit_walk.ik.lm_step import lm_step
from drake_limit_walk.ik.posture import (
    FindComHeightLimits,
    SolveStandingPosture,
    default_sole_poses,
    support_center,
)
from drake_limit_walk.ik.solver import IkConfig, IkTargets, PrioritizedIkSolver, rotation_error


@pytest.fixture(scope="module")
def q_stand(plant):
    return SolveStandingPosture(plant, 0.27)


@pytest.fixture(scope="module")
def centre(plant):
    return support_center(plant, default_sole_poses())


def _solver(plant, **kw):
    return PrioritizedIkSolver(plant, IkConfig(**kw))


def _targets(solver, q, com):
    return IkTargets(solver.foot_poses_from_q(q), np.asarray(com, float))


@pytest.mark.parametrize("priority", ["weighted", "multiplier"])
@pytest.mark.parametrize("foot_task", ["corners", "attitude"])
def test_reachable_targets_are_met(plant, q_stand, centre, priority, foot_task):
    """Reachable COM (0.26, 0.28 m, and 1 cm sideways): corners within 1e-6 m, COM within 1e-5 m.

    Cold start from the 0.27 m posture, up to 100 iterations, with tight stopping tolerances
    (the per-tick defaults stop at a 1e-4 step and 10 um of foot error, refined on later ticks).
    The posture term (1e-8) and the torso task pull a little against the COM; with these weights
    the COM residual is ~6e-6 m.
    """
    solver = _solver(plant, priority=priority, foot_task=foot_task, max_iterations=100,
                     step_tolerance=1e-10, foot_tolerance=1e-9)
    for com in ([centre[0], 0.0, 0.26], [centre[0], 0.0, 0.28], [centre[0] + 0.01, 0.01, 0.27]):
        result = solver.solve(q_stand, _targets(solver, q_stand, com))
        corners = _solver(plant, foot_task="corners")
        e, _, _ = corners.evaluate(result.q, _targets(corners, q_stand, com))
        assert np.abs(e[:24]).max() < 1e-6
        assert np.linalg.norm(result.com - com) < 1e-5


@pytest.mark.parametrize("height,limit", [(0.30, "max"), (0.20, "min")])
def test_unreachable_height_settles_at_the_limit(plant, q_stand, centre, height, limit):
    """COM target 0.30 m (or 0.20 m) with the soles flat is out of reach.

    The knees end at their limit (0 deg for 0.30, 100 deg for 0.20) within 0.5 deg, corner
    residual <= 0.5 mm, and the achieved height is within 1 mm of the highest (lowest) height
    Drake's InverseKinematics (SNOPT) finds for the same feet, with the COM's x, y where our IK
    put them and the torso upright. Measured: 0.013 mm (0.30) and 0.014 mm (0.20) apart.
    """
    for priority in ("weighted", "multiplier"):
        solver = _solver(plant, priority=priority, max_iterations=100)
        result = solver.solve(q_stand, _targets(solver, q_stand, [centre[0], 0.0, height]))
        knees = np.rad2deg(solver.leg_positions(result.q)[[3, 9]])
        expected_knee = 0.0 if limit == "max" else 100.0
        assert np.abs(knees - expected_knee).max() < 0.5, priority
        assert result.residuals[:2].max() <= 0.5e-3, priority
        (z_min, _), (z_max, _) = FindComHeightLimits(plant, com_xy=result.com[:2])
        oracle = z_max if limit == "max" else z_min
        assert abs(result.com[2] - oracle) < 1e-3, priority


def test_priority_com_beyond_reach_in_x(plant, q_stand, centre):
    """COM target 5 cm beyond the furthest reachable x (0.08 m at this height) for 100 ticks.

    The target moves there over 50 ticks, then stays 50 more (per-tick defaults, multipliers
    carried across ticks as the PrioritizedIK block does). Multiplier mode keeps the feet within
    1 mm (measured 6e-13 m); weighted mode leaks the COM's pull into the feet (measured
    0.81 mm): reported here, asserted only to stay below 2 mm.
    """
    figures = {}
    for priority in ("weighted", "multiplier"):
        solver = _solver(plant, priority=priority)
        feet = solver.foot_poses_from_q(q_stand)
        start = solver.com_from_q(q_stand)
        goal = np.array([0.08 + 0.05, 0.0, 0.27])
        q, acc = q_stand, None
        for k in range(100):
            a = min(1.0, (k + 1) / 50)
            result = solver.solve(q, IkTargets(feet, (1 - a) * start + a * goal), multipliers=acc)
            q, acc = result.q, result.multipliers
        figures[priority] = result.residuals[:2].max()
    assert figures["multiplier"] <= 1e-3
    assert figures["weighted"] <= 2e-3
    assert figures["multiplier"] < figures["weighted"]


def _support_area(corners_xy: np.ndarray) -> float:
    """Area of the convex hull of 2-D points (monotone chain + shoelace)."""
    pts = sorted(map(tuple, corners_xy))
    if len(pts) < 3:
        return 0.0

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    hull = np.array(lower[:-1] + upper[:-1])
    x, y = hull[:, 0], hull[:, 1]
    return 0.5 * abs(np.dot(x, np.roll(y, 1)) - np.dot(y, np.roll(x, 1)))


def _corner_points(solver, q):
    """World positions (8 x 3) of the sole corners at q."""
    return np.vstack([
        (X.rotation().matrix() @ solver.tasks[i].p_SC + X.translation()[:, None]).T
        for i, X in enumerate(solver.foot_poses_from_q(q))
    ])


def test_corners_versus_attitude_at_an_unreachable_target(plant, q_stand):
    """Sole tilt and support area for a COM target beyond reach (x = 0.13 m, z = 0.30 m).

    The paper claims the corner task keeps the sole flat where the attitude task lets it rotate.
    The target moves there over 50 ticks and stays for 50 more (per-tick defaults). Measured,
    with the attitude rows weighted by the corners' second moment (equal stiffness):

    | mode | corners: tilt | attitude: tilt |
    |---|---|---|
    | multiplier | 1.7e-7 rad | 5.4e-8 rad |
    | weighted | 0.0124 rad | 0.0072 rad |

    The support polygon (corners within 1 mm of the floor) keeps its full area (0.01544 m^2)
    in all four cases. So the claim does not hold for this IK: in weighted mode the corner task
    tilts the soles more; in multiplier mode neither tilts. Asserted: what was measured.
    """
    corners_solver = _solver(plant, foot_task="corners")
    full_area = _support_area(_corner_points(corners_solver, q_stand)[:, :2])
    tilt, area = {}, {}
    for priority in ("weighted", "multiplier"):
        for foot_task in ("corners", "attitude"):
            solver = _solver(plant, priority=priority, foot_task=foot_task)
            feet = solver.foot_poses_from_q(q_stand)
            start = solver.com_from_q(q_stand)
            goal = np.array([0.13, 0.0, 0.30])
            q, acc = q_stand, None
            for k in range(100):
                a = min(1.0, (k + 1) / 50)
                result = solver.solve(q, IkTargets(feet, (1 - a) * start + a * goal),
                                      multipliers=acc, diagnostics=True)
                q, acc = result.q, result.multipliers
            points = _corner_points(corners_solver, q)
            loaded = points[np.abs(points[:, 2]) < 1e-3]
            area[priority, foot_task] = _support_area(loaded[:, :2])
            tilt[priority, foot_task] = result.sole_tilt.max()
    for key in area:
        assert area[key] == pytest.approx(full_area, rel=0.01), key
    for foot_task in ("corners", "attitude"):
        assert tilt["multiplier", foot_task] < 1e-5
    # Weighted: the paper's claim would be tilt(corners) < tilt(attitude); we measure the reverse.
    assert tilt["weighted", "corners"] > tilt["weighted", "attitude"] > 1e-3


def test_task_jacobians_match_finite_differences(plant, q_stand, centre):
    """Every task row's Jacobian against central differences of the task value (h = 1e-6).

    Position rows: d(value)/dv = J (value = -e + const). Attitude rows: the rotation vector of
    R(q + h dv) R(q - h dv)^T / 2h equals J dv. Tolerance 1e-6 (second-order FD error ~h^2).
    """
    rng = np.random.default_rng(7)
    for foot_task in ("corners", "attitude"):
        solver = _solver(plant, foot_task=foot_task)
        q = q_stand.copy()
        q[solver.leg_position_indices] += rng.uniform(-0.2, 0.2, 12)
        q = solver.sanitize(q)
        targets = _targets(solver, q_stand, [centre[0], 0.0, 0.27])
        rows = solver.task_rows()
        e0, J, _ = solver.evaluate(q, targets)
        # Rotation rows: torso always; feet in attitude mode.
        rot_rows = set()
        start = 0
        for task, n in rows:
            if task == "torso" or (task in ("left_foot", "right_foot") and foot_task == "attitude"):
                rot_rows |= set(range(start, start + 3))
            start += n
        h = 1e-6
        for _ in range(6):
            dv = rng.normal(size=solver.n_var)
            qp = solver.apply_step(q, h * dv)
            qm = solver.apply_step(q, -h * dv)
            if not (np.allclose(solver.leg_positions(qp) - solver.leg_positions(q), h * dv[6:])
                    and np.allclose(solver.leg_positions(q) - solver.leg_positions(qm), h * dv[6:])):
                continue  # a clipped joint: skip this direction
            ep, _, _ = solver.evaluate(qp, targets)
            em, _, _ = solver.evaluate(qm, targets)
            fd = -(ep - em) / (2 * h)
            lin = J @ dv
            pos = [i for i in range(len(e0)) if i not in rot_rows]
            assert np.allclose(fd[pos], lin[pos], atol=1e-6)
        # Attitude rows, checked through rotation matrices.
        plant_ctx = plant.CreateDefaultContext()
        frames = [plant.GetBodyByName("body")]
        if foot_task == "attitude":
            frames = [solver.tasks[0].body, solver.tasks[1].body] + frames
        for _ in range(3):
            dv = rng.normal(size=solver.n_var)
            qp, qm = solver.apply_step(q, h * dv), solver.apply_step(q, -h * dv)
            w_rows = []
            for body in frames:
                plant.SetPositions(plant_ctx, qp)
                Rp = plant.EvalBodyPoseInWorld(plant_ctx, body).rotation().matrix()
                plant.SetPositions(plant_ctx, qm)
                Rm = plant.EvalBodyPoseInWorld(plant_ctx, body).rotation().matrix()
                w_rows.append(rotation_error(Rp, Rm) / (2 * h))
            lin = J @ dv
            assert np.allclose(np.concatenate(w_rows), lin[sorted(rot_rows)], atol=1e-6)


def _sweep(solver, q_stand, centre, dt):
    """COM height target 0.27 -> 0.31 -> 0.27 m over 2 s, one warm-started solve per tick."""
    feet = solver.foot_poses_from_q(q_stand)
    t = np.arange(0.0, 2.0, dt)
    z = 0.27 + 0.04 * np.sin(np.pi * t / 2.0) ** 2
    q, acc = q_stand, None
    steps, feet_err, heights = [], [], []
    for zk in z:
        result = solver.solve(q, IkTargets(feet, [centre[0], 0.0, zk]), multipliers=acc)
        steps.append(np.abs(solver.leg_positions(result.q) - solver.leg_positions(q)).max())
        feet_err.append(result.residuals[:2].max())
        heights.append(result.com[2])
        q, acc = result.q, result.multipliers
    return z, np.array(steps), np.array(feet_err), np.array(heights)


def test_com_path_across_the_boundary_without_speed_bound(plant, q_stand, centre):
    """Unbounded joint speed, 200 Hz: what the singularity does by itself.

    Measured (both modes): the knee steps up to 0.064 rad per tick just before it straightens
    (dz/dq -> 0 at the stretched knee, so a COM rising at 6 cm/s needs a fast knee; the LM
    damping keeps it finite) and 0.045 rad in the one tick where the target becomes reachable
    again (leaving the singularity: q ~ sqrt(dz)). Asserted: every step <= 0.07 rad, feet kept
    (multiplier within twice its 1e-5 m per-tick stopping tolerance).
    """
    for priority, feet_bound in (("weighted", 0.5e-3), ("multiplier", 2e-5)):
        solver = _solver(plant, priority=priority)
        z, steps, feet_err, heights = _sweep(solver, q_stand, centre, 0.005)
        assert steps.max() <= 0.07, priority
        assert feet_err.max() <= feet_bound, priority
        assert heights.max() == pytest.approx(0.2923, abs=1e-3)


finite = st.floats(allow_nan=False, allow_infinity=False)


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(
    com=st.tuples(st.floats(-0.5, 0.5), st.floats(-0.5, 0.5), st.floats(-0.2, 0.8)),
    foot_offset=st.tuples(st.floats(-0.4, 0.4), st.floats(-0.3, 0.3), st.floats(-0.1, 0.4)),
    foot_rpy=st.tuples(st.floats(-3.0, 3.0), st.floats(-1.5, 1.5), st.floats(-3.0, 3.0)),
    warm=st.lists(st.floats(-4.0, 4.0), min_size=12, max_size=12),
    quat=st.tuples(st.floats(-1, 1), st.floats(-1, 1), st.floats(-1, 1), st.floats(-1, 1)),
    priority=st.sampled_from(["weighted", "multiplier"]),
    foot_task=st.sampled_from(["corners", "attitude"]),
)
def test_robust_to_random_targets_and_warm_starts(plant, q_stand, com, foot_offset, foot_rpy, warm, quat, priority,
                                                  foot_task):
    """Any targets (reachable or far out) and any warm start: finite output, limits respected,
    unit quaternion, no exception."""
    solver = _solver(plant, priority=priority, foot_task=foot_task)
    q0 = q_stand.copy()
    q0[solver.leg_position_indices] = warm  # may be outside the limits: the solver clips
    q0[:4] = quat  # may be zero or unnormalised
    left = RigidTransform(RollPitchYaw(foot_rpy), np.array([0.0, 0.042, 0.0]) + foot_offset)
    right = RigidTransform([0.0, -0.042, 0.0])
    result = solver.solve(q0, IkTargets((left, right), np.array(com)))
    assert np.all(np.isfinite(result.q)) and np.all(np.isfinite(result.com))
    assert np.all(np.isfinite(result.residuals))
    legs = solver.leg_positions(result.q)
    assert np.all(legs >= solver.lower - 1e-12) and np.all(legs <= solver.upper + 1e-12)
    assert np.linalg.norm(result.q[:4]) == pytest.approx(1.0, abs=1e-12)


def test_bad_weights_and_config_are_clear_errors(plant, q_stand):
    solver = _solver(plant)
    targets = _targets(solver, q_stand, [0, 0, 0.27])
    with pytest.raises(ValueError, match="task_weights=.* must be 5 finite numbers >= 0"):
        solver.solve(q_stand, targets, np.array([1, 1, -1, 0, 0]))
    with pytest.raises(ValueError, match="ik.priority='strict' is not one of"):
        IkConfig(priority="strict").validate()
    with pytest.raises(ValueError, match="ik.foot_task='pose' is not one of"):
        IkConfig(foot_task="pose").validate()


def test_the_spd_solve_matches_lu_and_falls_back_when_not_positive_definite():
    """The LM's Cholesky solve: on an SPD H it agrees with LU to round-off (1e-10 relative on a
    condition number ~30); on an indefinite H (dposv reports info > 0) it returns LU's answer."""
    rng = np.random.default_rng(5)
    A = rng.normal(size=(30, 18))
    H = A.T @ A + 1e-2 * np.eye(18)
    g = rng.normal(size=18)
    x = spd_solve(H, g)
    np.testing.assert_allclose(x, np.linalg.solve(H, g), rtol=1e-10, atol=1e-12)
    indefinite = H - 2.0 * np.linalg.eigvalsh(H).max() * np.diag(np.r_[np.ones(9), np.zeros(9)])
    np.testing.assert_allclose(spd_solve(indefinite, g), np.linalg.solve(indefinite, g), rtol=1e-12)


@pytest.mark.parametrize("priority", ["multiplier", "weighted"])
def test_the_compiled_step_gives_the_numpy_steps_solutions(plant, solve_across_the_limit, priority):
    """`ik.compiled_step` (the LM's linear algebra in numba kernels) against the numpy path on a
    warm-started sequence across the limit (the knees stretched at their bound, so the active
    set works): the same iterations, solutions within 1e-10 rad (round-off of a different
    summation order carried through the ticks; measured ~5e-14)."""
    out = {compiled: solve_across_the_limit(PrioritizedIkSolver(plant, IkConfig(
        priority=priority, compiled_step=compiled, com_horizontal_multiplier=True)))
        for compiled in (True, False)}
    assert [i for i, _ in out[True]] == [i for i, _ in out[False]]
    solver = PrioritizedIkSolver(plant)
    assert min(solver.leg_positions(q)[3] for _, q in out[True]) == 0.0  # the left knee's bound
    for (_, a), (_, b) in zip(out[True], out[False]):
        np.testing.assert_allclose(a, b, atol=1e-10)


def test_the_lm_step_kernel_matches_the_active_set_and_reports_a_failed_factorisation(plant):
    """`lm_step` on random normal equations with three leg joints at a bound: the step and the
    free set of its numpy reference (`lm_reference.lm_step`, the same signature; within 1e-12
    relative to the step), the clip to max_step; an indefinite H (a negative row weight) is
    reported, not solved."""
    solver = PrioritizedIkSolver(plant)
    rng = np.random.default_rng(2)
    n = solver.n_var
    J, w, e = rng.normal(size=(30, n)), rng.uniform(0.1, 1.0, 30), rng.normal(size=30)
    q = solver.default_positions()
    legs = q[solver.leg_position_indices]
    lower, upper = legs - 1.0, legs + 1.0
    lower[[0, 3]] = legs[[0, 3]]  # two at their lower bound, one at its upper
    upper[7] = legs[7]
    H, g, dv, free = np.zeros((n, n)), np.zeros(n), np.zeros(n), np.zeros(n, bool)
    L, y = np.zeros((n, n)), np.zeros(n)
    step, ok = lm_step(J, w, e, 1e-3, legs, lower, upper, 1e9, H, g, dv, free, L, y)
    H_ref, g_ref, dv_ref, free_ref = np.zeros((n, n)), np.zeros(n), np.zeros(n), np.zeros(n, bool)
    step_ref, _ = lm_reference.lm_step(J, w, e, 1e-3, legs, lower, upper, 1e9, H_ref, g_ref, dv_ref, free_ref, L, y)
    assert ok and not free_ref.all() and step_ref == pytest.approx(step, rel=1e-12)
    np.testing.assert_array_equal(free, free_ref)
    np.testing.assert_allclose(dv, dv_ref, atol=1e-12 * np.abs(dv_ref).max())
    assert step == pytest.approx(np.abs(dv_ref).max(), rel=1e-12)
    lm_step(J, w, e, 1e-3, legs, lower, upper, 0.5 * step, H, g, dv, free, L, y)
    assert np.abs(dv).max() == pytest.approx(0.5 * step, rel=1e-12)  # clipped to max_step
    w[0] = -1e6
    assert not lm_step(J, w, e, 1e-3, legs, lower, upper, 1e9, H, g, dv, free, L, y)[1]
