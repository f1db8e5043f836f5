"""`PrioritizedIK`: the robust prioritized IK of `ik_solver` as a discrete-time LeafSystem.

    desired_com_position ───►┌───────────────┐──► desired_joint_positions
    desired_foot_poses ─────►│ PrioritizedIK │──► ik_positions
    desired_torso_rpy ──────►│ (LM, warm     │──► achieved_com_position
    task_weights ───────────►│  started)     │──► task_residuals, ik_iterations
                             └───────────────┘

Every period the block solves the IK warm-started from its previous solution, which lives in the
Context as discrete state (so resets, several contexts and Monte Carlo work). All outputs read
the state only, so the block can sit in a feedback loop without an algebraic loop: an output
computed at tick k is visible from tick k on (Drake applies the update, then evaluates outputs).

At initialization (``DeclareInitializationDiscreteUpdateEvent``) the block solves once from the
initial positions with many iterations, so the outputs agree with the inputs from t = 0.

`achieved_com_position` is the COM of the solution, i.e. of the saturated configuration: it is
the "actual COM" of the paper's eq. 7 when the robot is read as IK + perfect servo.
"""

from __future__ import annotations

import time

import numpy as np
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.framework import BasicVector, Context, DiscreteValues, LeafSystem

from drake_limit_walk.ik.solver import TASKS, IkConfig, IkTargets, PrioritizedIkSolver

# Iterations of the initialization solve (cold start).
INITIAL_ITERATIONS = 200


class PrioritizedIK(LeafSystem):
    """Prioritized LM IK, warm-started every tick from the previous solution.

    Input ports:
        desired_com_position: COM target [m], world.
        desired_foot_poses: [x y z roll pitch yaw] of the left then right sole frame (12) [m, rad].
        desired_torso_rpy: torso attitude target (roll, pitch, yaw) [rad]; optional, default 0.
        task_weights: weights of (left_foot, right_foot, com, torso, posture); optional, default
            from the config. May change continuously (weight manipulation).
    Output ports:
        desired_joint_positions: joint targets in the actuator order of ``actuated_joint_names``
            [rad] (joints the IK does not solve, e.g. the arms, at their nominal angle).
        desired_joint_velocities: their change over the last period [rad/s] (servo feed-forward).
        ik_positions: the full plant positions of the solution (quaternion floating base).
        achieved_com_position: COM of the solution [m] (the kinematically saturated COM).
        achieved_com_velocity: its change over the last period [m/s].
        ik_solves: IK solves this tick (2 when the ``recompute`` baseline solved again).
        ik_wall_time: wall time of this tick's solves [s] (a diagnostic; not used in control).
        task_residuals: residual norm per task in `ik_solver.TASKS` order [m or rad].
        ik_iterations: LM iterations used by the last solve.
    """

    def __init__(
        self,
        plant: MultibodyPlant,
        config: IkConfig | None = None,
        *,
        period: float,
        initial_positions: np.ndarray,
        actuated_joint_names: list[str],
        offset: float = 0.0,
        recompute_body_speed: float = 0.0,
    ):
        """
        Args:
            plant: the kinematic plant; config: the IK's settings.
            period: the tick [s]; offset: of the periodic update [s].
            initial_positions: the warm start before the initialization solve.
            actuated_joint_names: the order of ``desired_joint_positions``.
            recompute_body_speed: the "recompute" baseline (the paper's Tanaka et al. [6]): if
                a tick's solution moves the torso faster than this [m/s], the COM target is
                pulled back towards the previous achieved COM and the IK is solved again
                (`VelocityMitigationConfig.recompute_body_speed`); 0 disables it.
        """
        super().__init__()
        if not np.isfinite(recompute_body_speed) or recompute_body_speed < 0:
            raise ValueError(f"recompute_body_speed={recompute_body_speed!r} must be >= 0 [m/s]")
        self._recompute_body_speed = recompute_body_speed
        if not np.isfinite(period) or period <= 0:
            raise ValueError(f"IK period={period!r} must be a positive number of seconds")
        self._period = period
        self._solver = PrioritizedIkSolver(plant, config)
        self._config = self._solver.config
        q0 = self._solver.sanitize(initial_positions)
        self._q_index = np.array(
            [plant.GetJointByName(n).position_start() for n in actuated_joint_names], dtype=int
        )
        n_act = len(actuated_joint_names)
        self._com = self.DeclareVectorInputPort("desired_com_position", 3)
        self._feet = self.DeclareVectorInputPort("desired_foot_poses", 12)
        self._torso = self.DeclareVectorInputPort("desired_torso_rpy", 3)
        self._weights = self.DeclareVectorInputPort("task_weights", len(TASKS))
        self._q_state = self.DeclareDiscreteState(q0)
        # The previous tick's solution, for the joint-velocity feed-forward.
        self._q_prev_state = self.DeclareDiscreteState(q0)
        # What the last solve gave, one discrete-state group each (read by the outputs).
        com0 = self._solver.com_from_q(q0)
        self._iterations_state = self.DeclareDiscreteState(1)
        self._residuals_state = self.DeclareDiscreteState(len(TASKS))
        self._com_state = self.DeclareDiscreteState(com0)  # achieved COM [m]
        self._com_prev_state = self.DeclareDiscreteState(com0)  # the previous tick's [m]
        self._solves_state = self.DeclareDiscreteState(1)
        self._wall_state = self.DeclareDiscreteState(1)  # [s]
        # Multiplier-mode accumulators of the foot rows (warm-started across ticks).
        self._multiplier_state = self.DeclareDiscreteState(np.zeros(self._solver.num_multipliers))
        self.DeclarePeriodicDiscreteUpdateEvent(period, offset, self._update)
        self.DeclareInitializationDiscreteUpdateEvent(self._initialize)
        self.DeclareVectorOutputPort(
            "desired_joint_positions", n_act, self._calc_joint_positions,
            prerequisites_of_calc={self.discrete_state_ticket(self._q_state)},
        )
        self.DeclareVectorOutputPort(
            "desired_joint_velocities", n_act, self._calc_joint_velocities,
            prerequisites_of_calc={self.discrete_state_ticket(self._q_state),
                                   self.discrete_state_ticket(self._q_prev_state)},
        )
        self.DeclareStateOutputPort("ik_positions", self._q_state)
        self.DeclareStateOutputPort("achieved_com_position", self._com_state)
        self.DeclareVectorOutputPort(
            "achieved_com_velocity", 3, self._calc_com_velocity,
            prerequisites_of_calc={self.discrete_state_ticket(self._com_state),
                                   self.discrete_state_ticket(self._com_prev_state)},
        )
        self.DeclareStateOutputPort("ik_solves", self._solves_state)
        self.DeclareStateOutputPort("ik_wall_time", self._wall_state)
        self.DeclareStateOutputPort("task_residuals", self._residuals_state)
        self.DeclareStateOutputPort("ik_iterations", self._iterations_state)

    @property
    def solver(self) -> PrioritizedIkSolver:
        return self._solver

    def _calc_com_velocity(self, context: Context, output: BasicVector) -> None:
        com = context.get_discrete_state(self._com_state).value()
        com_prev = context.get_discrete_state(self._com_prev_state).value()
        output.SetFromVector((com - com_prev) / self._period)

    def _targets(self, context: Context) -> tuple[IkTargets, np.ndarray]:
        com = self._com.Eval(context)
        feet = self._feet.Eval(context)
        torso = self._torso.Eval(context) if self._torso.HasValue(context) else np.zeros(3)
        weights = (
            self._weights.Eval(context)
            if self._weights.HasValue(context)
            else self._config.default_weights()
        )
        for name, value in (("desired_com_position", com), ("desired_foot_poses", feet),
                            ("desired_torso_rpy", torso), ("task_weights", weights)):
            if not np.all(np.isfinite(value)):
                raise ValueError(f"PrioritizedIK input {name}={np.asarray(value).tolist()} is not finite")
        if np.any(weights < 0):
            raise ValueError(f"PrioritizedIK input task_weights={weights.tolist()} must be >= 0 ({TASKS})")
        return IkTargets.from_vectors(feet, com, torso), weights

    def _solve(
        self, context: Context, discrete_state: DiscreteValues, iterations: int | None, dt: float | None
    ) -> None:
        targets, weights = self._targets(context)
        q_prev = context.get_discrete_state(self._q_state).value()
        com_prev = context.get_discrete_state(self._com_state).value()
        multipliers = None
        if self._config.warm_start_multipliers:
            multipliers = context.get_discrete_state(self._multiplier_state).value()
        start = time.perf_counter()
        result = self._solver.solve(
            q_prev, targets, weights, max_iterations=iterations, multipliers=multipliers)
        solves, iterations_used = 1, result.iterations
        limit = self._recompute_body_speed
        if dt is not None and limit > 0:
            # Tanaka et al.'s baseline: too fast a torso -> an intermediate COM target, solve again.
            solver = self._solver
            speed = np.linalg.norm(solver.base_position(result.q) - solver.base_position(q_prev)) / dt
            if speed > limit:
                s = limit / speed
                targets = IkTargets(targets.foot_poses, com_prev + s * (targets.com - com_prev),
                                    targets.torso)
                result = self._solver.solve(
                    q_prev, targets, weights, max_iterations=iterations, multipliers=multipliers)
                solves += 1
                iterations_used += result.iterations
        wall = time.perf_counter() - start
        discrete_state.set_value(self._q_prev_state, q_prev if dt is not None else result.q)
        discrete_state.set_value(self._q_state, result.q)
        if result.multipliers.size == self._solver.num_multipliers:
            discrete_state.set_value(self._multiplier_state, result.multipliers)
        discrete_state.set_value(self._com_prev_state, com_prev if dt is not None else result.com)
        discrete_state.set_value(self._com_state, result.com)
        discrete_state.set_value(self._iterations_state, [iterations_used])
        discrete_state.set_value(self._residuals_state, result.residuals)
        discrete_state.set_value(self._solves_state, [solves])
        discrete_state.set_value(self._wall_state, [wall])

    def _update(self, context: Context, discrete_state: DiscreteValues) -> None:
        self._solve(context, discrete_state, None, self._period)

    def _initialize(self, context: Context, discrete_state: DiscreteValues) -> None:
        discrete_state.set_value(self._multiplier_state, np.zeros(self._solver.num_multipliers))
        self._solve(context, discrete_state, INITIAL_ITERATIONS, None)

    def _calc_joint_velocities(self, context: Context, output: BasicVector) -> None:
        q = context.get_discrete_state(self._q_state).value()
        q_prev = context.get_discrete_state(self._q_prev_state).value()
        output.SetFromVector((q[self._q_index] - q_prev[self._q_index]) / self._period)

    def _calc_joint_positions(self, context: Context, output: BasicVector) -> None:
        q = context.get_discrete_state(self._q_state).value()
        output.SetFromVector(q[self._q_index])
