"""The IK's two kinematics backends: the compiled tree (ours) against Drake's own functions.

Tolerance 1e-12: both evaluate the same products of rotations and offsets of O(0.1-1) m in
double precision, in a different order, so they differ by round-off (measured ~1e-15); a wrong
frame, axis, sign or subtree is O(0.01-1).
"""

import numpy as np
import pytest
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import BodyIndex, PrismaticJoint, SpatialInertia

from drake_limit_walk.ik.config import IkConfig
from drake_limit_walk.ik.kinematics import DrakeKinematics, TreeKinematics, make_kinematics
from drake_limit_walk.ik.solver import PrioritizedIkSolver

ATOL = 1e-12


def _random_configurations(plant, count, seed=0):
    """Base anywhere and turned anyhow, every joint (arms too) anywhere in [-1.5, 1.5] rad."""
    rng = np.random.default_rng(seed)
    q_default = plant.GetPositions(plant.CreateDefaultContext())
    for _ in range(count):
        q = q_default.copy()
        quat = rng.normal(size=4)
        q[:4] = quat / np.linalg.norm(quat)
        q[4:7] = rng.normal(size=3)
        q[7:] = rng.uniform(-1.5, 1.5, len(q) - 7)
        yield q


@pytest.fixture(scope="module")
def backends(plant):
    columns = PrioritizedIkSolver(plant).tasks[0].columns
    return TreeKinematics(plant, columns), DrakeKinematics(plant, columns), columns


def test_every_body_pose_and_the_com_match_drake(plant, backends):
    """Forward kinematics of all 25 bodies (legs, arms, torso) and the whole-body COM."""
    tree, drake, _ = backends
    bodies = [plant.get_body(BodyIndex(i)) for i in range(1, plant.num_bodies())]
    for q in _random_configurations(plant, 8):
        tree.set_positions(q)
        drake.set_positions(q)
        for body in bodies:
            np.testing.assert_allclose(tree.pose(tree.body(body)), drake.pose(drake.body(body)),
                                       atol=ATOL, err_msg=body.name())
        np.testing.assert_allclose(tree.com(), drake.com(), atol=ATOL)
        np.testing.assert_array_equal(tree.positions(), q)


def test_every_jacobian_matches_drake(plant, backends):
    """Points on each foot, the origins of a foot, a hip, a hand and the torso (spatial), and the
    COM: every column of the IK's 18 (base angular, base translational, 12 leg joints), including
    the zero columns of joints that do not move the body."""
    tree, drake, columns = backends
    names = ["left_foot", "right_foot", "left_hip_abduction", "right_hand", "body"]
    rng = np.random.default_rng(4)
    points = rng.uniform(-0.1, 0.1, (3, 5))
    for q in _random_configurations(plant, 6, seed=1):
        tree.set_positions(q)
        drake.set_positions(q)
        for name in names:
            body = plant.GetBodyByName(name)
            a, b = np.zeros((15, len(columns))), np.zeros((15, len(columns)))
            tree.points_jacobian(tree.point_set(body, points), a)
            drake.points_jacobian(drake.point_set(body, points), b)
            np.testing.assert_allclose(a, b, atol=ATOL, err_msg=name)
            a, b = np.zeros((6, len(columns))), np.zeros((6, len(columns)))
            tree.origin_spatial_jacobian(tree.body(body), a)
            drake.origin_spatial_jacobian(drake.body(body), b)
            np.testing.assert_allclose(a, b, atol=ATOL, err_msg=name)
        a, b = np.zeros((3, len(columns))), np.zeros((3, len(columns)))
        tree.com_jacobian(a)
        drake.com_jacobian(b)
        np.testing.assert_allclose(a, b, atol=ATOL)
    # The hand's Jacobian has no leg columns: a wrong subtree would fill them.
    tree.origin_spatial_jacobian(tree.body(plant.GetBodyByName("right_hand")), a := np.zeros((6, 18)))
    assert not a[:, 6:].any()


def test_the_solver_gives_the_same_solutions_with_either_backend(plant, solve_across_the_limit):
    """A warm-started sequence across the kinematic limit: the same iteration counts and
    solutions within 1e-10 rad (round-off of the kinematics, carried through ~2-20 LM steps a
    tick)."""
    out = {backend: solve_across_the_limit(PrioritizedIkSolver(plant, IkConfig(
        kinematics=backend, com_horizontal_multiplier=True))) for backend in ("compiled", "drake")}
    iterations = [[i for i, _ in out[b]] for b in ("compiled", "drake")]
    assert iterations[0] == iterations[1] and max(iterations[0]) > 2
    for (_, a), (_, b) in zip(out["compiled"], out["drake"]):
        np.testing.assert_allclose(a, b, atol=1e-10)


def test_an_unsupported_joint_or_backend_is_a_clear_error():
    """The compiled tree handles weld, revolute and quaternion floating joints; anything else
    names the joint and the way out. An unknown backend names the choices."""
    plant = MultibodyPlant(0.0)
    slider = plant.AddRigidBody("slider", SpatialInertia.SolidBoxWithMass(1.0, 0.1, 0.1, 0.1))
    plant.AddJoint(PrismaticJoint("rail", plant.world_frame(), slider.body_frame(), [1.0, 0.0, 0.0]))
    plant.Finalize()
    with pytest.raises(ValueError, match=r"joint 'rail' is a prismatic joint; .*ik.kinematics=drake"):
        TreeKinematics(plant, np.array([0]))
    with pytest.raises(ValueError, match=r"kinematics='fast' must be one of \('compiled', 'drake'\)"):
        make_kinematics("fast", plant, np.array([0]))
    with pytest.raises(ValueError, match=r"ik.kinematics='fast' is not one of \('compiled', 'drake'\)"):
        IkConfig(kinematics="fast").validate()
