"""Standing postures and the COM-height workspace of a robot, by Drake's `InverseKinematics`.

These are *offline* helpers (a nonlinear program per call, solved by SNOPT from the wheel): the
initial state of a simulation, and the oracle the tests compare the package's own IK against.

The standing geometry used everywhere: sole frames flat on z = 0 at x = 0 and y = ±d/2
(d: the model's foot spacing, `foot_spacing`; mighty's 0.084 m), the torso (the description's
root body) upright, the arms at the nominal posture (zero). The solvers start from the
description's ``standing_seed``.
"""

from __future__ import annotations

import dataclasses as dc

import numpy as np
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.inverse_kinematics import ComPositionConstraint, InverseKinematics
from pydrake.multibody.plant import MultibodyPlant
from pydrake.solvers import Solve
from pydrake.systems.framework import Context

from drake_limit_walk.robot.description import SIDES, robot_description

# mighty's foot spacing [m] (`foot_spacing` of its plant), `default_sole_poses`' default.
FOOT_SPACING = 0.084


def foot_spacing(plant: MultibodyPlant) -> float:
    """The lateral distance between the two sole frames in the model's zero posture [m], to the
    nanometre (the model files' precision; the frames' float sum is off in the last bits)."""
    robot = robot_description(plant)
    context = plant.CreateDefaultContext()
    left, right = (plant.GetFrameByName(robot.sole_frame_name(s)).CalcPoseInWorld(context).translation()[1]
                   for s in SIDES)
    return round(float(left - right), 9)


def straight_knee_angles(plant: MultibodyPlant) -> np.ndarray:
    """Each knee's angle at which its leg is straight [rad], left then right: where the hip point
    (the hip pitch joint's origin) and the ankle point (the ankle pitch joint's origin) lie on
    opposite sides of the knee axis, the hip-ankle distance at its largest, the other joints at
    zero.

    mighty's is -2.53 deg, beyond its 0 deg knee limit, so the paper's robot stretches its leg
    against the limit and never reaches the straight line. A model whose thigh and shank are
    offset from the knee axis can have it inside the knee's range (JVRC-1: 9.34 deg), and the knee
    then folds the other way below it: two IK branches of the same leg length.
    """
    robot = robot_description(plant)
    context = plant.CreateDefaultContext()
    out = []
    for side in SIDES:
        leg = robot.side(side).leg
        knee = plant.GetJointByName(leg.knee)
        f = knee.frame_on_parent()
        u = np.asarray(knee.revolute_axis(), float)
        u = u / np.linalg.norm(u)
        hip = plant.GetJointByName(leg.hip_pitch).frame_on_child()
        ankle = plant.GetJointByName(leg.ankle_pitch).frame_on_parent()
        h = plant.CalcRelativeTransform(context, f, hip).translation()
        a = plant.CalcRelativeTransform(context, f, ankle).translation()
        q0 = knee.GetOnePosition(context)  # the zero posture's knee angle (0 by the model's convention)
        h, a = h - (h @ u) * u, a - (a @ u) * u  # across the axis
        # The rotation about u that takes a to the direction of -h, from the zero posture's angle.
        out.append(q0 + float(np.arctan2(u @ np.cross(a, -h), a @ -h)))
    return np.array(out)


def stretched_knee_angles(plant: MultibodyPlant, margin: float = 0.0) -> np.ndarray:
    """Each knee's most stretched angle with the leg not folded backward [rad], left then right:
    the larger of its joint limit and `straight_knee_angles` plus ``margin`` [rad] (mighty: its
    0 deg limit; JVRC-1: its straight leg, 9.34 deg, plus the margin). The IK's knee bound
    (``ik.knee_bound: straight_leg``, with ``ik.knee_straight_margin``)."""
    robot = robot_description(plant)
    lower = np.array([plant.GetJointByName(robot.knee_joint_name(s)).position_lower_limits()[0] for s in SIDES])
    return np.maximum(lower, straight_knee_angles(plant) + margin)


def standing_sole_poses(plant: MultibodyPlant) -> dict[str, RigidTransform]:
    """`default_sole_poses` at the plant's own foot spacing."""
    return default_sole_poses(foot_spacing(plant))


def default_sole_poses(foot_spacing: float = FOOT_SPACING) -> dict[str, RigidTransform]:
    """World poses of the two sole frames when standing: flat, at x = 0, y = ±d/2."""
    return {
        "left": RigidTransform([0.0, foot_spacing / 2, 0.0]),
        "right": RigidTransform([0.0, -foot_spacing / 2, 0.0]),
    }


def sole_corner_points(plant: MultibodyPlant, sole_poses: dict[str, RigidTransform]) -> np.ndarray:
    """World positions (8, 3) of the sole corners for the given sole poses [m]."""
    context = plant.CreateDefaultContext()
    robot = robot_description(plant)
    points = []
    for side in SIDES:
        sole = plant.GetFrameByName(robot.sole_frame_name(side))
        for name in robot.corner_frame_names(side):
            X_SC = plant.GetFrameByName(name).CalcPose(context, sole)
            points.append(sole_poses[side].multiply(X_SC.translation()))
    return np.array(points)


def support_center(plant: MultibodyPlant, sole_poses: dict[str, RigidTransform]) -> np.ndarray:
    """Centre of the sole corners of both feet in the world for the given sole poses [m]."""
    return sole_corner_points(plant, sole_poses).mean(axis=0)


def _support_box(plant: MultibodyPlant, sole_poses: dict[str, RigidTransform]):
    points = sole_corner_points(plant, sole_poses)
    return points.min(axis=0), points.max(axis=0)


def AddFeetArmsAndCom(ik: InverseKinematics, plant: MultibodyPlant,
                      sole_poses: dict[str, RigidTransform], non_leg_positions: np.ndarray | None):
    """The common part of this project's IK programs; returns (q, com) decision variables.

    - each sole exactly at its pose, through three corner points (an orientation constraint with
      a zero bound has a zero gradient at its solution, which SNOPT reports as infeasible);
    - every joint that is not a leg joint (the arms) fixed: at ``non_leg_positions`` (full q) or
      at its nominal (zero, clipped into its limits);
    - a COM variable with ComPositionConstraint.
    """
    world = plant.world_frame()
    context = plant.CreateDefaultContext()
    robot = robot_description(plant)
    for side in SIDES:
        X = sole_poses[side]
        sole = plant.GetFrameByName(robot.sole_frame_name(side))
        for name in robot.corner_frame_names(side)[:3]:
            p_SC = plant.GetFrameByName(name).CalcPose(context, sole).translation()
            p_WC = X.multiply(p_SC)
            ik.AddPositionConstraint(sole, p_SC, world, p_WC, p_WC)
    q = ik.q()
    prog = ik.get_mutable_prog()
    leg = {n for s in SIDES for n in robot.leg_joint_names(s)}
    for j in plant.GetJointIndices():
        joint = plant.get_joint(j)
        if joint.num_positions() == 1 and joint.name() not in leg:
            i = joint.position_start()
            if non_leg_positions is None:
                lo, hi = joint.position_lower_limits()[0], joint.position_upper_limits()[0]
                value = float(np.clip(0.0, lo, hi))
            else:
                value = float(non_leg_positions[i])
            prog.AddBoundingBoxConstraint(value, value, q[i])
    com = prog.NewContinuousVariables(3, "p_WCcm")
    prog.AddConstraint(ComPositionConstraint(plant, None, world, ik.context()), np.concatenate([q, com]))
    return q, com


@dc.dataclass
class _Problem:
    ik: InverseKinematics
    q: object
    com: object


def _standing_problem(
    plant: MultibodyPlant, sole_poses: dict[str, RigidTransform], torso_tolerance: float
) -> _Problem:
    ik = InverseKinematics(plant, with_joint_limits=True)
    q, com = AddFeetArmsAndCom(ik, plant, sole_poses, None)
    body = plant.GetBodyByName(robot_description(plant).root_body).body_frame()
    ik.AddOrientationConstraint(
        plant.world_frame(), RotationMatrix(), body, RotationMatrix(), max(torso_tolerance, 1e-4)
    )
    return _Problem(ik, q, com)


def _initial_guess(plant: MultibodyPlant, knee: float, base_height: float) -> np.ndarray:
    """A bent-knee guess, the description's ``standing_seed`` (mighty: hip and ankle pitch each
    half the knee angle), torso upright at ``base_height``."""
    context = plant.CreateDefaultContext()
    robot = robot_description(plant)
    seed = robot.standing_seed
    for side in SIDES:
        leg = robot.side(side).leg
        plant.GetJointByName(leg.hip_pitch).set_angle(context, seed.hip_pitch * knee)
        plant.GetJointByName(leg.knee).set_angle(context, seed.knee * knee)
        plant.GetJointByName(leg.ankle_pitch).set_angle(context, seed.ankle_pitch * knee)
    plant.SetFreeBodyPose(context, plant.GetBodyByName(robot.root_body), RigidTransform([0, 0, base_height]))
    return plant.GetPositions(context)


def SolveStandingPosture(
    plant: MultibodyPlant,
    com_height: float,
    *,
    com_xy: np.ndarray | None = None,
    sole_poses: dict[str, RigidTransform] | None = None,
) -> np.ndarray:
    """Joint positions (full plant q) standing with soles flat and the COM at ``com_height``.

    Args:
        plant: a finalized plant of a described robot (`robot.description`).
        com_height: COM height above the soles [m].
        com_xy: COM x, y in the world [m]; default the centre of the support polygon.
        sole_poses: world poses of the sole frames; default `standing_sole_poses(plant)`.

    Raises:
        ValueError: the height cannot be reached with the soles flat and the torso upright.
    """
    if not np.isfinite(com_height) or com_height <= 0:
        raise ValueError(f"com_height={com_height!r} must be a positive height in metres")
    sole_poses = sole_poses or standing_sole_poses(plant)
    if com_xy is None:
        com_xy = support_center(plant, sole_poses)[:2]
    problem = _standing_problem(plant, sole_poses, torso_tolerance=1e-4)
    prog = problem.ik.get_mutable_prog()
    target = np.array([com_xy[0], com_xy[1], com_height])
    prog.AddBoundingBoxConstraint(target, target, problem.com)
    seed = robot_description(plant).standing_seed
    guess = _initial_guess(plant, knee=0.8, base_height=com_height + seed.base_above_com)
    prog.AddQuadraticErrorCost(1e-3 * np.eye(len(guess)), guess, problem.q)
    prog.SetInitialGuess(problem.q, guess)
    prog.SetInitialGuess(problem.com, target)
    result = Solve(prog)
    if not result.is_success():
        raise ValueError(
            f"com_height={com_height!r} m with COM xy {np.round(com_xy, 4).tolist()} is not "
            "reachable with the soles flat and the torso upright"
        )
    return result.GetSolution(problem.q)


def FindComHeightLimits(
    plant: MultibodyPlant,
    *,
    sole_poses: dict[str, RigidTransform] | None = None,
    torso_tolerance: float = 1e-4,
    com_over_support: bool = True,
    com_xy: np.ndarray | None = None,
) -> tuple[tuple[float, np.ndarray], tuple[float, np.ndarray]]:
    """Lowest and highest COM height with the soles flat and the torso upright.

    With ``com_over_support`` (default) the COM's ground projection must lie in the support
    rectangle spanned by the sole corners (static balance: a posture the robot can stand in);
    With ``com_xy`` the COM's x, y are fixed there instead. Otherwise x and y are free (then the
    lowest "posture" folds the hips to 90 degrees with the COM far behind the heels: reachable
    kinematically, not standable). Solved as two nonlinear programs (minimise / maximise z_Cm)
    from a few initial guesses; the best feasible solution of each is returned.

    Returns:
        ((z_min, q_at_min), (z_max, q_at_max)) [m], full plant positions.
    """
    sole_poses = sole_poses or standing_sole_poses(plant)
    seed = robot_description(plant).standing_seed
    out = []
    for sign in (+1.0, -1.0):  # +1: minimise z, -1: maximise z
        best: tuple[float, np.ndarray] | None = None
        for knee in (0.2, 0.8, 1.2, 1.5, 1.7):  # non-convex: several starts, keep the best
            problem = _standing_problem(plant, sole_poses, torso_tolerance)
            prog = problem.ik.get_mutable_prog()
            prog.AddLinearCost([0.0, 0.0, sign], 0.0, problem.com)
            if com_xy is not None:
                prog.AddBoundingBoxConstraint(
                    [com_xy[0], com_xy[1], -np.inf], [com_xy[0], com_xy[1], np.inf], problem.com
                )
            elif com_over_support:
                lo, hi = _support_box(plant, sole_poses)
                prog.AddBoundingBoxConstraint(
                    [lo[0], lo[1], -np.inf], [hi[0], hi[1], np.inf], problem.com
                )
            guess = _initial_guess(plant, knee=knee, base_height=seed.base_height)
            prog.SetInitialGuess(problem.q, guess)
            prog.SetInitialGuess(
                problem.com, [seed.com_x, 0.0, seed.com_height] if com_xy is None
                else [com_xy[0], com_xy[1], seed.com_height]
            )
            result = Solve(prog)
            if not result.is_success():
                continue
            z = float(result.GetSolution(problem.com)[2])
            if best is None or sign * z < sign * best[0]:
                best = (z, result.GetSolution(problem.q))
        if best is None:
            raise RuntimeError("no feasible standing posture found (check the model)")
        out.append(best)
    return out[0], out[1]


def SetStandingState(plant: MultibodyPlant, plant_context: Context, com_height: float, **kwargs) -> np.ndarray:
    """Sets ``plant_context`` to a standing posture at ``com_height`` with zero velocity.

    Keyword arguments go to `SolveStandingPosture`. Returns the positions set.
    """
    q = SolveStandingPosture(plant, com_height, **kwargs)
    plant.SetPositions(plant_context, q)
    plant.SetVelocities(plant_context, np.zeros(plant.num_velocities()))
    return q
