"""Every IK task object: its Jacobian against finite differences, rows, weights, residuals.

One helper (`check_task_jacobian`) checks any task: with the targets set to the configuration's
own poses (zero error), the error of a task changes by -J dv to first order, for position rows
and for attitude rows alike (log(R R(q + h dv)^T) = -w h + O(h^2)), so one central difference
checks every row. Tolerance 1e-6: central differences with h = 1e-6 on millimetre-to-metre
quantities leave ~1e-9 of truncation and round-off; a wrong column or sign is O(1).
"""

import numpy as np
import pytest
from pydrake.math import RollPitchYaw, RotationMatrix
from pydrake.multibody.tree import JacobianWrtVariable

from drake_limit_walk.ik.config import IkConfig, IkTargets
from drake_limit_walk.ik.posture import SolveStandingPosture
from drake_limit_walk.ik.solver import PrioritizedIkSolver
from drake_limit_walk.ik.tasks import ComTask, FootCornersTask, FootPoseTask, PostureTask, TorsoTask


@pytest.fixture(scope="module")
def q_bent(plant):
    """A standing posture, then every leg joint moved by a random amount (no symmetry)."""
    q = SolveStandingPosture(plant, 0.26)
    solver = PrioritizedIkSolver(plant)
    rng = np.random.default_rng(3)
    return solver.apply_step(q, np.concatenate([rng.normal(0, 0.05, 6), rng.uniform(-0.2, 0.2, 12)]))


def _self_targets(solver: PrioritizedIkSolver, q: np.ndarray) -> IkTargets:
    ctx = solver.plant.CreateDefaultContext()
    solver.plant.SetPositions(ctx, q)
    torso = solver.plant.EvalBodyPoseInWorld(ctx, solver.plant.GetBodyByName("body")).rotation()
    return IkTargets(solver.foot_poses_from_q(q), solver.com_from_q(q), torso)


def check_task_jacobian(solver: PrioritizedIkSolver, task, q: np.ndarray, *, h=1e-6, atol=1e-6):
    """Central differences of ``task``'s error at its zero-error target vs its Jacobian."""
    targets = _self_targets(solver, q)
    task.set_target(targets)
    task.kinematics.set_positions(q)
    task.compute_jacobian()
    J = task.jacobian.copy()
    rng = np.random.default_rng(11)
    for _ in range(6):
        dv = rng.normal(size=solver.n_var)
        errors = []
        for sign in (+1, -1):
            task.kinematics.set_positions(solver.apply_step(q, sign * h * dv, -np.inf * np.ones(12),
                                                            np.inf * np.ones(12)))
            task.compute_error()
            errors.append(task.error.copy())
        fd = -(errors[0] - errors[1]) / (2 * h)
        np.testing.assert_allclose(fd, J @ dv, atol=atol, err_msg=f"task {task.name!r}")


@pytest.mark.parametrize("kinematics", ["compiled", "drake"])
@pytest.mark.parametrize("foot_task", ["corners", "attitude"])
def test_every_task_jacobian_by_finite_differences(plant, q_bent, foot_task, kinematics):
    """Each of the five tasks (feet in the mode given, either kinematics backend) matches its
    finite differences."""
    solver = PrioritizedIkSolver(plant, IkConfig(foot_task=foot_task, com_horizontal_multiplier=True,
                                                 kinematics=kinematics))
    kinds = [type(t) for t in solver.tasks]
    foot = FootCornersTask if foot_task == "corners" else FootPoseTask
    assert kinds == [foot, foot, ComTask, TorsoTask, PostureTask]
    for task in solver.tasks:
        check_task_jacobian(solver, task, q_bent)


def test_rows_weights_and_multiplier_rows(plant):
    """Rows, per-row weights and accumulator rows as documented on each task."""
    corners = PrioritizedIkSolver(plant, IkConfig(com_vertical_weight_ratio=0.5,
                                                  com_horizontal_multiplier=True))
    assert corners.task_rows() == [("left_foot", 12), ("right_foot", 12), ("com", 3), ("torso", 3),
                                   ("posture", 12)]
    w = corners.row_weights(np.array([1.0, 0.3, 0.1, 0.2, 1e-8]))
    assert np.allclose(w[:12], 1.0) and np.allclose(w[12:24], 0.3)
    assert np.allclose(w[24:27], [0.1, 0.1, 0.05]) and np.allclose(w[27:30], 0.2)
    assert corners.num_multipliers == 26  # 24 corner rows + COM x, y
    com = corners.tasks[2]
    assert com.multiplier_rows.tolist() == [0, 1] and com.multiplier_limit == 0.005
    attitude = PrioritizedIkSolver(plant, IkConfig(foot_task="attitude"))
    p_SC = corners.tasks[0].p_SC
    w = attitude.row_weights(np.array([2.0, 2.0, 0.1, 0.1, 1e-8]))
    # Attitude rows weigh the corners' second moment, position rows the corner count.
    assert np.allclose(w[:3], 2.0 * np.sum(p_SC ** 2)) and np.allclose(w[3:6], 2.0 * 4)
    assert attitude.num_multipliers == 12


def test_residuals_per_task(plant, q_bent):
    """Feet: the largest corner distance (corners) or the position error (attitude); else norms."""
    for foot_task in ("corners", "attitude"):
        solver = PrioritizedIkSolver(plant, IkConfig(foot_task=foot_task))
        targets = _self_targets(solver, q_bent)
        moved = IkTargets(
            tuple(type(X)(RotationMatrix(RollPitchYaw(0.0, 0.0, 0.1)) @ X.rotation(),
                          X.translation() + [0.003, 0.0, 0.0]) for X in targets.foot_poses),
            targets.com + [0.0, 0.0, 0.004], targets.torso)
        e, _, _ = solver.evaluate(q_bent, moved)
        r = solver.residuals(e)
        left = e[:12] if foot_task == "corners" else e[:6]
        if foot_task == "corners":
            assert np.isclose(r[0], np.linalg.norm(left.reshape(4, 3), axis=1).max())
            assert r[0] > 0.003  # the yaw moves the corners further than the shift alone
        else:
            assert np.isclose(r[0], 0.003, atol=1e-9)  # the sole origin moved 3 mm
        assert np.isclose(r[2], 0.004, atol=1e-9)
        assert r[3] < 1e-9  # torso target = its own attitude


def test_bind_rejects_a_wrong_view(plant):
    """A task bound to a view of the wrong size says which task and what it needs."""
    solver = PrioritizedIkSolver(plant)
    with pytest.raises(ValueError, match=r"task 'com': views \(2,\), \(2, 18\) do not fit 3 rows x 18"):
        solver.tasks[2].bind(np.zeros(2), np.zeros((2, 18)))


def test_constant_jacobians_are_written_once_and_match_drake(plant, q_bent):
    """The torso's angular Jacobian is Drake's at any q (the quaternion floating base's first
    three velocities are its world angular velocity), so it is written at bind and skipped in
    the iteration; exact equality, since Drake's own Jacobian is the exact selector [I 0]."""
    for backend in ("compiled", "drake"):
        solver = PrioritizedIkSolver(plant, IkConfig(kinematics=backend))
        torso, posture = solver.tasks[3], solver.tasks[4]
        assert torso.constant_jacobian and posture.constant_jacobian
        assert torso not in solver.varying_jacobian_tasks and posture not in solver.varying_jacobian_tasks
        written = torso.jacobian.copy()
        context = plant.CreateDefaultContext()
        plant.SetPositions(context, q_bent)
        J = plant.CalcJacobianSpatialVelocity(context, JacobianWrtVariable.kV, torso.body.body_frame(),
                                              np.zeros(3), plant.world_frame(), plant.world_frame())
        np.testing.assert_array_equal(J[:3, torso.columns], written)
        assert np.array_equal(written[:, :3], np.eye(3)) and not written[:, 3:].any()
