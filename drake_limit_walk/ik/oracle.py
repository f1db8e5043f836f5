"""The same IK problems posed as nonlinear programs for Drake's `InverseKinematics` (SNOPT).

Independent oracles for the tests and the baseline of ``benchmarks/ik_benchmark.py``:

- `SolveNearestFeasibleCom`: the configuration whose COM is nearest to a target, with the feet
  exact (three corners per sole) and the torso upright (1e-4 rad): what the prioritized IK should
  converge to when its posture term is negligible.
- `SolveIkNlp`: the prioritized IK's objective as an NLP: feet exact (hard constraints), COM,
  torso and posture as the same weighted quadratic costs.
"""

from __future__ import annotations

import time

import numpy as np
from pydrake.math import RotationMatrix
from pydrake.multibody.inverse_kinematics import InverseKinematics
from pydrake.multibody.plant import MultibodyPlant
from pydrake.solvers import Solve

from drake_limit_walk.ik.posture import AddFeetArmsAndCom
from drake_limit_walk.ik.solver import IkTargets
from drake_limit_walk.robot.description import SIDES, robot_description


def _base_problem(plant: MultibodyPlant, targets: IkTargets, q_fixed: np.ndarray):
    ik = InverseKinematics(plant, with_joint_limits=True)
    soles = dict(zip(SIDES, targets.foot_poses))
    q, com = AddFeetArmsAndCom(ik, plant, soles, q_fixed)
    return ik, ik.get_mutable_prog(), q, com


def SolveNearestFeasibleCom(
    plant: MultibodyPlant,
    targets: IkTargets,
    q0: np.ndarray,
    *,
    torso_tolerance: float = 1e-4,
    knee_guesses: tuple[float, ...] = (0.3, 1.0, 1.6),
) -> tuple[np.ndarray, np.ndarray]:
    """(q, COM) minimising |COM - target|^2 with the feet exact and the torso at its target.

    The NLP is non-convex (SNOPT can stop in a folded-hip local minimum), so it is solved from
    ``q0`` and from symmetric bent-knee guesses (knee angles ``knee_guesses`` [rad], hip and
    ankle pitch half of it); the best feasible solution is returned.

    Raises:
        RuntimeError: SNOPT found no feasible point from any guess.
    """
    from drake_limit_walk.ik.posture import _initial_guess

    best = None
    guesses = [np.asarray(q0, float)]
    for knee in knee_guesses:
        g = _initial_guess(plant, knee=knee, base_height=0.30)
        guesses.append(g)
    context = plant.CreateDefaultContext()
    for guess in guesses:
        ik, prog, q, com = _base_problem(plant, targets, q0)
        body = plant.GetBodyByName(robot_description(plant).root_body).body_frame()
        ik.AddOrientationConstraint(
            plant.world_frame(), targets.torso, body, RotationMatrix(), torso_tolerance
        )
        prog.AddQuadraticErrorCost(np.eye(3), targets.com, com)
        prog.SetInitialGuess(q, guess)
        plant.SetPositions(context, guess)
        prog.SetInitialGuess(com, plant.CalcCenterOfMassPositionInWorld(context))
        result = Solve(prog)
        if not result.is_success():
            continue
        c = result.GetSolution(com)
        d = float(np.linalg.norm(c - targets.com))
        if best is None or d < best[0]:
            best = (d, result.GetSolution(q), c)
    if best is None:
        raise RuntimeError("nearest-feasible-COM NLP failed from every initial guess")
    return best[1], best[2]


def SolveIkNlp(
    plant: MultibodyPlant,
    targets: IkTargets,
    q0: np.ndarray,
    *,
    com_weight: float,
    torso_weight: float,
    posture_weight: float,
    q_nominal_legs: np.ndarray | None = None,
    cost_scale: float = 1e4,
) -> tuple[np.ndarray, float, bool]:
    """Solves the prioritized IK objective as one NLP from the warm start ``q0``.

    Cost: com_weight/2 |COM - c_d|^2 + torso_weight/2 |theta|^2 (Drake's orientation cost, which
    uses 1 - cos(theta), equal to theta^2/2 to second order) + posture_weight/2 |q_leg - q_nom|^2,
    all multiplied by ``cost_scale``: the minimiser is the same, but SNOPT's optimality test is
    relative to the objective's size, and at ~1e-6 it accepts almost any feasible point.

    Returns:
        (q, wall time [s], success).
    """
    ik, prog, q, com = _base_problem(plant, targets, q0)
    robot = robot_description(plant)
    body = plant.GetBodyByName(robot.root_body).body_frame()
    ik.AddOrientationCost(
        plant.world_frame(), targets.torso, body, RotationMatrix(), cost_scale * torso_weight
    )
    prog.AddQuadraticErrorCost(cost_scale * com_weight * np.eye(3), targets.com, com)
    leg_index = [plant.GetJointByName(n).position_start() for s in SIDES for n in robot.leg_joint_names(s)]
    nominal = np.zeros(12) if q_nominal_legs is None else q_nominal_legs
    prog.AddQuadraticErrorCost(cost_scale * posture_weight * np.eye(12), nominal, q[leg_index])
    prog.SetInitialGuess(q, q0)
    context = plant.CreateDefaultContext()
    plant.SetPositions(context, q0)
    prog.SetInitialGuess(com, plant.CalcCenterOfMassPositionInWorld(context))
    start = time.perf_counter()
    result = Solve(prog)
    wall = time.perf_counter() - start
    return result.GetSolution(q), wall, bool(result.is_success())
