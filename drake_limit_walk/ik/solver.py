"""Robust prioritized inverse kinematics (Levenberg-Marquardt), the numerics core.

This module has no Drake *systems*: tests and benchmarks call `PrioritizedIkSolver.solve`
directly; `drake_limit_walk.systems.prioritized_ik.PrioritizedIK` wraps it as a LeafSystem. The
solver stacks its tasks' rows into arrays allocated once; each task writes its own rows.

Variables: the floating base (6 velocities: angular then translational, world frame) and the 12
leg joints. Other joints (the arms) stay at their nominal posture.

Tasks (one object each in `drake_limit_walk.ik.tasks`; errors e = x_d - x(q), attitude errors
as rotation vectors log(R_d R^T), world frame):

| task | rows | what |
|---|---|---|
| feet, ``corners`` mode | 4 x 3 per foot | world positions of the four sole corners |
| feet, ``attitude`` mode | 3 + 3 per foot | sole-frame origin position and sole attitude |
| com | 3 | whole-body COM position |
| torso | 3 | torso ("body") attitude |
| posture | 12 | leg joints towards the nominal (zero) posture: a light regulariser |

Iteration (Sugihara's solvability-unconcerned LM, see docs/ik.md):

    E  = 1/2 e^T W e
    dv = (J^T W J + (E + w_bar) I)^-1 J^T W e

The damping never vanishes while the target is unreachable (E > 0), so steps stay bounded at the
stretched-knee singularity and the iteration settles at the weighted nearest configuration.

Priority modes:

- ``weighted``: W block-diagonal, feet weight >> COM weight. Soft: at the fixed point
  J_H^T W_H e_H = -J_L^T W_L e_L, so an unreachable COM target leaks into the feet.
- ``multiplier``: each high-priority (foot) task row keeps an accumulator a; e + a replaces e
  for those rows (gradient and E), and after each step a <- clip(a + g e_new, +-a_max) with
  g = 0.5. Like an integral term, it drives the foot residual to zero whenever the feet are
  reachable, whatever the COM asks, with one linear solve per iteration. RoKi resets a every
  solve; here the accumulators are carried from tick to tick (``warm_start_multipliers``), which
  cuts a tick from ~15 to ~3 iterations, and clamped (anti-windup for a foot target beyond the
  workspace).

Joint limits: an active set, then projection. A joint at a limit whose step points outward is
removed from the linear solve (its column dropped), then every joint is clipped into its range.
Dropping the column lets the other joints use the step the clamped joint cannot take, which is
what makes the knee settle exactly at 0 deg under a too-high COM target.

The floating base is updated on the manifold: R <- Exp(dw) R (world-frame angular step), so the
quaternion stays unit-norm by construction (and is renormalised against round-off).

Speed (ours, docs/speed.md): the kinematics come from `drake_limit_walk.ik.kinematics` (by
default the plant's tree in numba kernels, the same numbers as Drake's to round-off), the
iteration's linear algebra runs in the compiled kernels of `drake_limit_walk.ik.lm_step`
(``IkConfig.compiled_step``; `drake_limit_walk.ik.lm_reference`, the same steps in numpy with
the same signatures, is the reference and the fallback: the loop picks one of the two once), and
constant Jacobian rows (torso, posture) are written once at bind.
"""


import dataclasses as dc
import math

import numpy as np
from pydrake.math import RigidTransform
from pydrake.multibody.plant import MultibodyPlant

from drake_limit_walk.ik import lm_reference
from drake_limit_walk.ik import lm_step as lm_kernels
from drake_limit_walk.ik.config import (
    FOOT_TASK_MODES,
    PRIORITY_MODES,
    TASKS,
    IkConfig,
    IkTargets,
)
from drake_limit_walk.ik.kinematics import make_kinematics
from drake_limit_walk.ik.posture import stretched_knee_angles
from drake_limit_walk.ik.tasks import (
    ComTask,
    FootCornersTask,
    FootPoseTask,
    PostureTask,
    Task,
    TorsoTask,
)
from drake_limit_walk.math.rotation import quat_exp, quat_multiply, rotation_error
from drake_limit_walk.robot.description import SIDES, robot_description

__all__ = [
    "FOOT_TASK_MODES",
    "PRIORITY_MODES",
    "TASKS",
    "IkConfig",
    "IkResult",
    "IkTargets",
    "PrioritizedIkSolver",
    "rotation_error",
]


@dc.dataclass
class IkResult:
    # Full plant positions of the solution.
    q: np.ndarray
    iterations: int
    # Per-task residual norms in `TASKS` order: feet = largest corner (or position) error [m],
    # com [m], torso [rad], posture [rad].
    residuals: np.ndarray
    # COM of the solution (its forward kinematics) [m]: the "achieved" (saturated) COM.
    com: np.ndarray
    # Final weighted energy E.
    energy: float
    # Attitude error of each sole [rad] (informative in both foot modes); None unless the solve
    # was asked for diagnostics.
    sole_tilt: np.ndarray | None
    # Multiplier mode: the accumulators after the solve [m] (zeros otherwise).
    multipliers: np.ndarray = dc.field(default_factory=lambda: np.zeros(0))




class PrioritizedIkSolver:
    """LM prioritized IK on a described robot's plant (see the module docstring).

    The solver keeps one kinematics object (``kinematics``: the compiled tree or Drake's
    functions on a scratch context, `IkConfig.kinematics`); every evaluation overwrites all of
    its positions first, so no state carries over between calls (the warm start is the caller's
    ``q0``).

    Attributes:
        tasks: the task objects in stacking order (feet, COM, torso, posture).
    """

    def __init__(self, plant: MultibodyPlant, config: IkConfig | None = None):
        self.config = config or IkConfig()
        self.config.validate()
        cfg = self.config
        self.plant = plant
        self._context = plant.CreateDefaultContext()
        self.nq, self.nv = plant.num_positions(), plant.num_velocities()
        robot = robot_description(plant)
        body = plant.GetBodyByName(robot.root_body)
        if not body.is_floating_base_body():
            raise ValueError("the IK needs a floating torso (robot.welded_base_height must be null)")
        self._qb = body.floating_positions_start()  # quaternion wxyz then position
        vb = body.floating_velocities_start_in_v()  # angular then translational
        leg_joints = [plant.GetJointByName(n) for s in SIDES for n in robot.leg_joint_names(s)]
        self.leg_joint_names = [j.name() for j in leg_joints]
        self._leg_q = np.array([j.position_start() for j in leg_joints])
        leg_v = np.array([j.velocity_start() for j in leg_joints])
        # Columns of the full Jacobian the IK uses: base (6) then legs (12).
        cols = np.concatenate([np.arange(vb, vb + 6), leg_v])
        self.n_var = len(cols)
        self.lower = np.array([j.position_lower_limits()[0] for j in leg_joints])
        self.upper = np.array([j.position_upper_limits()[0] for j in leg_joints])
        if cfg.knee_bound == "straight_leg":  # (a straight leg beyond the joint limit leaves it)
            knees = [self.leg_joint_names.index(robot.knee_joint_name(s)) for s in SIDES]
            self.lower[knees] = stretched_knee_angles(plant, cfg.knee_straight_margin)
        self.q_nominal_legs = np.clip(np.zeros(12), self.lower, self.upper)
        # The kinematics the tasks read (Drake's or the compiled tree: IkConfig.kinematics).
        self.kinematics = ctx = make_kinematics(cfg.kinematics, plant, cols)
        if cfg.foot_task == "corners":
            feet = [FootCornersTask(plant, ctx, cols, s, foot_index=i) for i, s in enumerate(SIDES)]
        else:
            feet = [FootPoseTask(plant, ctx, cols, s, foot_index=i,
                                 attitude_weight_scale=cfg.attitude_weight_scale)
                    for i, s in enumerate(SIDES)]
        com_multiplier = cfg.priority == "multiplier" and cfg.com_horizontal_multiplier
        self._com_task = ComTask(plant, ctx, cols, vertical_weight_ratio=cfg.com_vertical_weight_ratio,
                                 horizontal_multiplier=com_multiplier,
                                 multiplier_limit=cfg.com_multiplier_limit)
        self.tasks: list[Task] = [
            *feet, self._com_task, TorsoTask(plant, ctx, cols),
            PostureTask(plant, ctx, cols, leg_position_indices=self._leg_q,
                        q_nominal=self.q_nominal_legs),
        ]
        for task in feet:
            task.multiplier_limit = cfg.multiplier_limit
        self._foot_tasks = feet
        # The stacked arrays, allocated once; each task writes into its own rows.
        self._n_rows = sum(t.rows for t in self.tasks)
        self._e = np.zeros(self._n_rows)
        self._J = np.zeros((self._n_rows, self.n_var))
        self._slices = []
        r = 0
        for task in self.tasks:
            task.bind(self._e[r : r + task.rows], self._J[r : r + task.rows])
            self._slices.append(slice(r, r + task.rows))
            r += task.rows
        self._n_high = sum(t.rows for t in self.tasks if t.high_priority)
        # Multiplier mode: rows with an accumulator (stacked indices), their limits, and the
        # foot each belongs to (-1: not a foot), in task order (feet, then the COM's x, y).
        acc_rows, limits, foot_of = [], [], []
        if cfg.priority == "multiplier":
            for task, sl in zip(self.tasks, self._slices):
                acc_rows.extend(sl.start + task.multiplier_rows)
                limits.extend([task.multiplier_limit] * len(task.multiplier_rows))
                foot = feet.index(task) if task in feet else -1
                foot_of.extend([foot] * len(task.multiplier_rows))
        # The accumulator rows are the stack's first rows by construction (the feet, then the
        # COM's x, y, which follow the feet): both step implementations' `accumulate` rely on it.
        if acc_rows != list(range(len(acc_rows))):
            raise AssertionError(f"accumulator rows {acc_rows} are not the stack's first rows")
        self._acc_limit = np.array(limits, float)
        self._acc_foot = np.array(foot_of, dtype=int)
        self._row_weight_cache = None
        # The tasks whose Jacobian depends on q (the others wrote theirs at bind).
        self.varying_jacobian_tasks = [t for t in self.tasks if not t.constant_jacobian]
        # The compiled step's work arrays, allocated once.
        n = self.n_var
        self._H, self._g, self._dv, self._dv_next = (np.zeros((n, n)), np.zeros(n), np.zeros(n),
                                                     np.zeros(n))
        self._free = np.ones(n, dtype=bool)
        self._L, self._y = np.zeros((n, n)), np.zeros(n)
        self._e_eff = np.zeros(self._n_rows)

    # ----------------------------------------------------------------------------------
    def default_positions(self) -> np.ndarray:
        """The plant's default positions (arms and legs at zero, torso at the origin)."""
        return self.plant.GetPositions(self.plant.CreateDefaultContext())

    @property
    def num_multipliers(self) -> int:
        """Accumulators in multiplier mode: every foot-task row, then COM x and y if enabled.

        (Counted as for the multiplier mode whatever ``priority`` is, so a block's state has
        the same size in both modes.)
        """
        feet = sum(t.rows for t in self._foot_tasks)
        return feet + (2 if self.config.com_horizontal_multiplier else 0)

    def task_rows(self) -> list[tuple[str, int]]:
        """(task, row count) in stacking order."""
        return [(t.name, t.rows) for t in self.tasks]

    def _set_targets(self, targets: IkTargets) -> None:
        for task in self.tasks:
            task.set_target(targets)

    def _errors(self, q: np.ndarray) -> np.ndarray:
        """Sets the kinematics to q; every task writes its error rows (the stacked e)."""
        self.kinematics.set_positions(q)
        for task in self.tasks:
            task.compute_error()
        return self._e

    def _jacobian(self) -> np.ndarray:
        """The stacked Jacobian (rows x 18) at the configuration last passed to `_errors`.

        The constant rows (posture, torso) were written at bind. The buffer is reused: callers
        consume it before the next call.
        """
        for task in self.varying_jacobian_tasks:
            task.compute_jacobian()
        return self._J

    def _sole_tilts(self) -> np.ndarray:
        return np.array([t.tilt() for t in self._foot_tasks])

    def evaluate(self, q: np.ndarray, targets: IkTargets) -> tuple[np.ndarray, np.ndarray, dict]:
        """Task errors e (stacked, `task_rows` order), Jacobian J (rows x 18) and extras at q.

        For position rows, J = d x / d v (so e changes by -J dv); for attitude rows, J is the
        angular-velocity Jacobian (world frame).
        """
        self._set_targets(targets)
        e = self._errors(q).copy()
        return e, self._jacobian().copy(), {"com": self._com_task.com.copy(),
                                            "sole_tilt": self._sole_tilts()}

    def row_weights(self, task_weights: np.ndarray) -> np.ndarray:
        """Per-row weights from the five task weights (cached for the last weights seen)."""
        key = tuple(np.asarray(task_weights, float).tolist())
        if self._row_weight_cache is not None and self._row_weight_cache[0] == key:
            return self._row_weight_cache[1]
        out = np.concatenate([t.row_weights(task_weights[t.weight_index]) for t in self.tasks])
        self._row_weight_cache = (key, out)
        return out

    def residuals(self, e: np.ndarray | None = None) -> np.ndarray:
        """Per-task residuals in `TASKS` order (see IkResult.residuals) of the last errors.

        Args:
            e: stacked errors to summarise instead of the last computed ones.
        """
        if e is not None:
            self._e[:] = e
        out = np.zeros(len(TASKS))
        for task in self.tasks:
            out[task.weight_index] = task.residual()
        return out

    # ----------------------------------------------------------------------------------
    def apply_step(
        self, q: np.ndarray, dv: np.ndarray, lower: np.ndarray | None = None, upper: np.ndarray | None = None
    ) -> np.ndarray:
        """q (+) dv: base on the manifold, legs clipped into [lower, upper] (default: limits)."""
        lower = self.lower if lower is None else lower
        upper = self.upper if upper is None else upper
        q = q.copy()
        qb = self._qb
        step = dv[:6].tolist()  # base: angular then translational (Python floats: ~3x faster)
        qw, qx, qy, qz = quat_multiply(quat_exp(step[:3]), q[qb : qb + 4].tolist()).tolist()
        n = math.sqrt(qw * qw + qx * qx + qy * qy + qz * qz)
        q[qb : qb + 4] = (qw / n, qx / n, qy / n, qz / n)
        q[qb + 4 : qb + 7] += step[3:]
        q[self._leg_q] = np.minimum(np.maximum(q[self._leg_q] + dv[6:], lower), upper)
        return q

    def sanitize(self, q0: np.ndarray) -> np.ndarray:
        """A valid warm start: unit quaternion, legs within limits, finite."""
        q = np.array(q0, dtype=float)
        if q.shape != (self.nq,):
            raise ValueError(f"warm start has {q.shape} entries; the plant has {self.nq} positions")
        if not math.isfinite(q.sum()):
            q = np.where(np.isfinite(q), q, self.default_positions())
        quat = q[self._qb : self._qb + 4]
        n = math.sqrt(quat @ quat)
        q[self._qb : self._qb + 4] = quat / n if n > 1e-9 else [1.0, 0.0, 0.0, 0.0]
        legs = q[self._leg_q]
        q[self._leg_q] = np.minimum(np.maximum(legs, self.lower), self.upper)
        return q

    def solve(
        self,
        q0: np.ndarray,
        targets: IkTargets,
        task_weights: np.ndarray | None = None,
        *,
        max_iterations: int | None = None,
        multipliers: np.ndarray | None = None,
        diagnostics: bool = False,
    ) -> IkResult:
        """Runs the LM iteration from the warm start ``q0``.

        Args:
            q0: full plant positions to start from (sanitised: quaternion normalised, legs clipped).
            targets: foot poses, COM and torso targets.
            task_weights: five weights in `TASKS` order (default: the config's); >= 0, finite.
            max_iterations: override of the config's iteration cap.
            multipliers: multiplier mode: the foot-row accumulators to start from (the previous
                tick's `IkResult.multipliers`); None starts from zero (RoKi's reset per solve).
            diagnostics: also compute `IkResult.sole_tilt` (else None; it costs ~25 us).
        """
        cfg = self.config
        weights = cfg.default_weights() if task_weights is None else np.asarray(task_weights, float)
        if weights.shape != (5,) or not all(math.isfinite(x) and x >= 0 for x in weights.tolist()):
            raise ValueError(f"task_weights={weights!r} must be 5 finite numbers >= 0 ({TASKS})")
        n_iter = cfg.max_iterations if max_iterations is None else max_iterations
        q = self.sanitize(q0)
        lower, upper = self.lower, self.upper
        w = self.row_weights(weights)
        multiplier = cfg.priority == "multiplier"
        n_high = self._n_high
        limit = self._acc_limit
        n_acc = len(limit)
        # A foot whose weight is below its full weight (a swinging foot) is a trajectory to
        # follow, not a contact: its rows get no accumulator (and any left over decays), so an
        # unreachable swing target yields instead of dragging the base with it.
        gains = np.full(n_acc, cfg.multiplier_gain)
        if multiplier:
            foot_w = weights[:2]
            full = foot_w.max()
            for i in range(2):
                if full > 0 and foot_w[i] < cfg.multiplier_weight_fraction * full:
                    gains[self._acc_foot == i] = 0.0
        if multipliers is None:
            acc = np.zeros(n_acc)
        else:
            acc = np.array(multipliers, float)  # a copy: the compiled step updates it in place
            if acc.shape != (n_acc,) or not math.isfinite(acc.sum()):
                acc = np.zeros(n_acc)
        self._set_targets(targets)
        # One step implementation for the solve: the compiled kernels (default) or their numpy
        # reference, with the same signatures; the kernels hand over to the reference if a
        # factorisation fails (only non-finite inputs can cause it).
        steps = lm_kernels if cfg.compiled_step else lm_reference
        H, g, dv, free, L, y, e_eff = self._H, self._g, self._dv, self._free, self._L, self._y, self._e_eff
        e = self._errors(q)
        E, _ = steps.accumulate(e, acc, gains, limit, w, e_eff, n_high, multiplier, False)
        iterations = 0
        for iterations in range(1, n_iter + 1):
            if E < cfg.energy_tolerance:
                iterations -= 1
                break
            J = self._jacobian()
            step, ok = steps.lm_step(J, w, e_eff, E + cfg.damping, q[self._leg_q], lower, upper,
                                     cfg.max_step, H, g, dv, free, L, y)
            if not ok:
                steps = lm_reference
                E, _ = steps.accumulate(e, acc, gains, limit, w, e_eff, n_high, multiplier, False)
                step, ok = steps.lm_step(J, w, e_eff, E + cfg.damping, q[self._leg_q], lower, upper,
                                         cfg.max_step, H, g, dv, free, L, y)
            q = self.apply_step(q, dv, lower, upper)
            e = self._errors(q)
            # The accumulators integrate what the step left of the feet error: at a fixed point
            # the feet error is zero and acc balances the low-priority pull.
            E_new, feet_error = steps.accumulate(e, acc, gains, limit, w, e_eff, n_high, multiplier, True)
            # Converged: the step became negligible and (multiplier) the feet are met.
            if not multiplier or feet_error <= cfg.foot_tolerance:
                if step <= cfg.step_tolerance:
                    break
                if cfg.predict_convergence:
                    # The next step with this iteration's Jacobian (it changes little over a
                    # step this small): if it is negligible too, stop without a new Jacobian.
                    next_step = steps.predict_step(J, w, e_eff, E_new - E, H, g, free, self._dv_next, L, y)
                    if 0.0 <= next_step <= cfg.step_tolerance:
                        break
            E = E_new
        E_final = 0.5 * float(e @ (w * e))
        return IkResult(
            q=q,
            iterations=iterations,
            residuals=self.residuals(),
            com=self._com_task.com.copy(),
            energy=E_final,
            sole_tilt=self._sole_tilts() if diagnostics else None,
            multipliers=acc,
        )

    # ----------------------------------------------------------------------------------
    def foot_poses_from_q(self, q: np.ndarray) -> tuple[RigidTransform, RigidTransform]:
        """Sole poses at q (for building targets from a configuration)."""
        self.plant.SetPositions(self._context, q)
        return tuple(self.plant.EvalBodyPoseInWorld(self._context, t.body) for t in self._foot_tasks)

    def com_from_q(self, q: np.ndarray) -> np.ndarray:
        self.plant.SetPositions(self._context, q)
        return self.plant.CalcCenterOfMassPositionInWorld(self._context)

    def base_position(self, q: np.ndarray) -> np.ndarray:
        """Torso (floating base) position in q [m]."""
        return np.asarray(q)[self._qb + 4 : self._qb + 7]

    @property
    def leg_position_indices(self) -> np.ndarray:
        """The 12 leg joints' indices in q (left then right, hip to ankle)."""
        return self._leg_q

    def leg_positions(self, q: np.ndarray) -> np.ndarray:
        return np.asarray(q)[self._leg_q]
