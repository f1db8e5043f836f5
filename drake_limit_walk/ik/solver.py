"""Robust prioritized inverse kinematics (Levenberg-Marquardt), the numerics core.

This module has no Drake *systems*: tests and benchmarks call `PrioritizedIkSolver.solve`
directly; `prioritized_ik.PrioritizedIK` wraps it as a LeafSystem.

Variables: the floating base (6 velocities: angular then translational, world frame) and the 12
leg joints. Other joints (the arms) stay at their nominal posture.

Tasks (errors e = x_d - x(q), attitude errors as rotation vectors log(R_d R^T), world frame):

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
"""


import dataclasses as dc
import math

import numpy as np
from pydrake.math import RigidTransform, RollPitchYaw, RotationMatrix
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import JacobianWrtVariable

from drake_limit_walk.robot.plant import ROOT_BODY, SIDES, corner_frame_names, leg_joint_names, sole_frame_name

PRIORITY_MODES = ("weighted", "multiplier")
FOOT_TASK_MODES = ("corners", "attitude")
# Order of the task weights (and of the per-task residuals).
TASKS = ("left_foot", "right_foot", "com", "torso", "posture")


@dc.dataclass
class IkConfig:
    """Settings of the prioritized IK."""

    # "weighted" | "multiplier" (see the module docstring).
    priority: str = "multiplier"
    # "corners" (four sole-corner points per foot) | "attitude" (sole position + attitude).
    foot_task: str = "corners"
    # Iterations per solve (per control tick when warm-started).
    max_iterations: int = 20
    # Stop when E < this [weighted m^2] ...
    energy_tolerance: float = 1e-14
    # ... or when the largest step of an iteration is below this [rad or m] (converged, at a
    # reachable or an unreachable target alike) ...
    step_tolerance: float = 1e-4
    # Multiplier mode: accumulator gain per iteration (1 = RoKi's a <- a + e) [-].
    multiplier_gain: float = 0.5
    # ... and, in multiplier mode, every foot-task row is within this [m].
    foot_tolerance: float = 1e-5
    # Multiplier mode: carry the accumulators from one tick to the next (the PrioritizedIK block
    # keeps them in its state). False resets them every solve (RoKi's forced cells); then a
    # tick needs ~15 iterations instead of ~3 to bring the feet back within foot_tolerance.
    warm_start_multipliers: bool = True
    # Multiplier mode: a foot whose weight is below this fraction of the larger foot weight
    # (the swing foot, see the contact weights of the walking controller) has no accumulator.
    multiplier_weight_fraction: float = 0.99
    # Multiplier mode: also give the COM's horizontal rows an accumulator (clamped at
    # com_multiplier_limit): a three-level order feet > COM x, y > COM z. The COM's height then
    # cannot buy itself a horizontal error: at the stretched knee (or the knee limit, crouched) a
    # height out of reach would otherwise pull the COM forward or sideways, tick after tick, and
    # the bounded integrator would adopt the drift. Off here (the classic two levels); the walking
    # loop turns it on (`WalkingConfig.ik`).
    com_horizontal_multiplier: bool = False
    com_multiplier_limit: float = 0.005
    # Multiplier mode: each accumulator is clamped to +- this [m]. Anti-windup of the IK's own
    # integrator: a foot target beyond the workspace cannot wind the accumulators up.
    multiplier_limit: float = 0.02
    # Constant part of the LM damping, w_bar [weighted m^2].
    damping: float = 1e-7
    # Default task weights (per row; the input port can change them at run time).
    foot_weight: float = 1.0
    com_weight: float = 0.1
    torso_weight: float = 0.1
    posture_weight: float = 1e-8
    # Weight of the COM's vertical row relative to its horizontal rows [-]. Below 1, a COM
    # height out of reach pulls less on the COM's horizontal position, which the walking
    # dynamics need (at the stretched knee the height can only be gained by moving the COM
    # sideways or forwards).
    com_vertical_weight_ratio: float = 1.0
    # Attitude rows' weight relative to the foot weight in "attitude" mode [m^2/rad^2]. The
    # default makes small rotations cost what they cost in "corners" mode (sum of the squared
    # corner distances from the sole origin), so the two modes compare at equal stiffness.
    attitude_weight_scale: float = 0.0
    # Largest joint or base step per iteration [rad or m]: a safety net, rarely active.
    max_step: float = 0.5
    # Joint-speed bound of a warm-started solve [rad/s]: with a tick dt, each leg joint moves at
    # most max_joint_speed * dt from the warm start (handled like a joint limit, so the feet
    # stay exact and the COM lags). Near the stretched knee dz/dq -> 0, so without it the knee
    # would leave or reach 0 deg at any speed; 6 rad/s is just below the knee motor's no-load
    # speed (6.6 rad/s). 0 (default) disables it: in the walking loop a bound makes the achieved
    # COM lag the model's at the stretched knee, and the bounded integrator then feeds that lag
    # back (measured: the ideal robot walks at refz 0.30 without it and falls into an irregular
    # gait with 6 rad/s).
    max_joint_speed: float = 0.0
    # The baseline of the paper's Tanaka et al. [6] ("recompute" mitigation, used by the
    # PrioritizedIK block): if a tick's solution moves the torso faster than this [m/s], the COM
    # target is pulled back towards the previous achieved COM and the IK is solved again.
    # 0 disables it.
    recompute_body_speed: float = 0.0

    def validate(self) -> None:
        if self.priority not in PRIORITY_MODES:
            raise ValueError(f"ik.priority={self.priority!r} is not one of {PRIORITY_MODES}")
        if self.foot_task not in FOOT_TASK_MODES:
            raise ValueError(f"ik.foot_task={self.foot_task!r} is not one of {FOOT_TASK_MODES}")
        if not isinstance(self.max_iterations, int) or self.max_iterations < 1:
            raise ValueError(f"ik.max_iterations={self.max_iterations!r} must be an integer >= 1")
        for name in ("energy_tolerance", "step_tolerance", "posture_weight",
                     "attitude_weight_scale", "max_joint_speed", "recompute_body_speed"):
            v = getattr(self, name)
            if not np.isfinite(v) or v < 0:
                raise ValueError(f"ik.{name}={v!r} must be a finite number >= 0")
        for name in ("com_vertical_weight_ratio", "multiplier_gain", "multiplier_limit", "foot_tolerance", "damping", "foot_weight", "com_weight", "torso_weight", "max_step"):
            v = getattr(self, name)
            if not np.isfinite(v) or v <= 0:
                raise ValueError(f"ik.{name}={v!r} must be a positive number")

    def default_weights(self) -> np.ndarray:
        """Task weights in `TASKS` order."""
        return np.array(
            [self.foot_weight, self.foot_weight, self.com_weight, self.torso_weight, self.posture_weight]
        )


@dc.dataclass
class IkTargets:
    """What the IK is asked for, world frame."""

    # Sole-frame poses of the left and right foot.
    foot_poses: tuple[RigidTransform, RigidTransform]
    # COM position [m].
    com: np.ndarray
    # Torso attitude.
    torso: RotationMatrix = dc.field(default_factory=RotationMatrix)

    @staticmethod
    def from_vectors(foot_pose_vector: np.ndarray, com: np.ndarray, torso_rpy=(0.0, 0.0, 0.0)):
        """From [x y z roll pitch yaw] per foot (left then right, 12 numbers), COM, torso rpy."""
        f = np.asarray(foot_pose_vector, float).reshape(2, 6)
        poses = tuple(RigidTransform(RollPitchYaw(v[3:]), v[:3]) for v in f)
        return IkTargets(poses, np.asarray(com, float), RotationMatrix(RollPitchYaw(torso_rpy)))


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
    # Multiplier mode: the foot-row accumulators after the solve [m] (zeros otherwise).
    multipliers: np.ndarray = dc.field(default_factory=lambda: np.zeros(0))


def _quat_exp(w: np.ndarray) -> tuple[float, float, float, float]:
    """Unit quaternion (w, x, y, z) of the rotation vector w."""
    x, y, z = float(w[0]), float(w[1]), float(w[2])
    theta = math.sqrt(x * x + y * y + z * z)
    if theta < 1e-12:
        return (1.0, 0.5 * x, 0.5 * y, 0.5 * z)
    s = math.sin(0.5 * theta) / theta
    return (math.cos(0.5 * theta), s * x, s * y, s * z)


def _quat_multiply(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Hamilton product a b of (w, x, y, z) quaternions: rotation b, then a (world frame)."""
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return np.array([
        aw * bw - ax * bx - ay * by - az * bz,
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
    ])


def rotation_error(R_desired: np.ndarray, R: np.ndarray) -> np.ndarray:
    """Rotation vector of R_d R^T (world frame) [rad]: the attitude error."""
    R_err = R_desired @ R.T
    v = np.array([R_err[2, 1] - R_err[1, 2], R_err[0, 2] - R_err[2, 0], R_err[1, 0] - R_err[0, 1]])
    cos = min(1.0, max(-1.0, 0.5 * (R_err[0, 0] + R_err[1, 1] + R_err[2, 2] - 1.0)))
    theta = math.acos(cos)
    if theta < 1e-6:
        return 0.5 * v
    if math.pi - theta < 1e-6:
        # Near a half turn v vanishes: take the axis from the symmetric part.
        M = 0.5 * (R_err + np.eye(3))
        i = int(np.argmax(np.diag(M)))
        axis = M[:, i] / math.sqrt(max(M[i, i], 1e-300))
        return theta * axis / np.linalg.norm(axis)
    return (theta / (2.0 * math.sin(theta))) * v


class PrioritizedIkSolver:
    """LM prioritized IK on a mighty plant (see the module docstring).

    The solver keeps one scratch plant context; every evaluation overwrites all of its positions
    first, so no state carries over between calls (the warm start is the caller's ``q0``).
    """

    def __init__(self, plant: MultibodyPlant, config: IkConfig | None = None):
        self.config = config or IkConfig()
        self.config.validate()
        self.plant = plant
        self._context = plant.CreateDefaultContext()
        self.nq, self.nv = plant.num_positions(), plant.num_velocities()
        body = plant.GetBodyByName(ROOT_BODY)
        if not body.is_floating_base_body():
            raise ValueError("the IK needs a floating torso (robot.welded_base_height must be null)")
        self._body = body
        self._qb = body.floating_positions_start()  # quaternion wxyz then position
        self._vb = body.floating_velocities_start_in_v()  # angular then translational
        leg_joints = [plant.GetJointByName(n) for s in SIDES for n in leg_joint_names(s)]
        self.leg_joint_names = [j.name() for j in leg_joints]
        self._leg_q = np.array([j.position_start() for j in leg_joints])
        self._leg_v = np.array([j.velocity_start() for j in leg_joints])
        # Columns of the full Jacobian the IK uses: base (6) then legs (12).
        self._cols = np.concatenate([np.arange(self._vb, self._vb + 6), self._leg_v])
        self.n_var = len(self._cols)
        self.lower = np.array([j.position_lower_limits()[0] for j in leg_joints])
        self.upper = np.array([j.position_upper_limits()[0] for j in leg_joints])
        self.q_nominal_legs = np.clip(np.zeros(12), self.lower, self.upper)
        self._soles = [plant.GetFrameByName(sole_frame_name(s)) for s in SIDES]
        self._sole_bodies = [f.body() for f in self._soles]
        # Corner positions in each sole frame, 3 x 4.
        ctx = self._context
        self._p_SC = []
        for s, sole in zip(SIDES, self._soles):
            pts = [plant.GetFrameByName(n).CalcPose(ctx, sole).translation() for n in corner_frame_names(s)]
            self._p_SC.append(np.array(pts).T)
        self._world = plant.world_frame()
        self._zero3 = np.zeros(3)
        self._corners = self.config.foot_task == "corners"
        self._n_rows = sum(rows for _, rows in self.task_rows())
        self._J_buffer = np.zeros((self._n_rows, self.n_var))
        self._row_weight_cache = None
        self._J_buffer[self._n_rows - 12 :, 6:] = np.eye(12)
        for sole, body in zip(self._soles, self._sole_bodies):
            X_BS = sole.GetFixedPoseInBodyFrame()
            if not X_BS.IsExactlyIdentity():
                raise ValueError(f"frame {sole.name()!r} must coincide with its body's frame")
        scale = self.config.attitude_weight_scale
        if scale == 0.0:
            scale = float(np.sum(self._p_SC[0] ** 2))
        # Attitude-mode weights per row relative to the foot weight: position rows weigh
        # 4 (the corner count), attitude rows the corners' second moment.
        self._attitude_row_scale = np.concatenate([np.full(3, scale), np.full(3, 4.0)])

    # ----------------------------------------------------------------------------------
    def default_positions(self) -> np.ndarray:
        """The plant's default positions (arms and legs at zero, torso at the origin)."""
        return self.plant.GetPositions(self.plant.CreateDefaultContext())

    @property
    def num_multipliers(self) -> int:
        """Accumulators in multiplier mode: every foot-task row, then COM x and y if enabled."""
        feet = 24 if self.config.foot_task == "corners" else 12
        return feet + (2 if self.config.com_horizontal_multiplier else 0)

    def task_rows(self) -> list[tuple[str, int]]:
        """(task, row count) in stacking order."""
        feet = 12 if self.config.foot_task == "corners" else 6
        return [("left_foot", feet), ("right_foot", feet), ("com", 3), ("torso", 3), ("posture", 12)]

    def _prepare(self, targets: IkTargets) -> dict:
        """Target quantities that do not change during one solve."""
        R_feet = [X.rotation().matrix() for X in targets.foot_poses]
        p_feet = [X.translation() for X in targets.foot_poses]
        prep = {"R_feet": R_feet, "p_feet": p_feet, "com": np.asarray(targets.com, float),
                "R_torso": targets.torso.matrix()}
        if self.config.foot_task == "corners":
            prep["corners"] = [
                (R @ self._p_SC[i] + p[:, None]).T.reshape(-1)
                for i, (R, p) in enumerate(zip(R_feet, p_feet))
            ]
        return prep

    def _sole_tilts(self, prep: dict) -> np.ndarray:
        """Attitude error of each sole [rad] at the configuration last passed to `_errors`."""
        return np.array([
            np.linalg.norm(rotation_error(
                prep["R_feet"][i],
                self.plant.EvalBodyPoseInWorld(self._context, self._sole_bodies[i]).rotation().matrix(),
            ))
            for i in range(2)
        ])

    def _errors(self, q: np.ndarray, prep: dict) -> tuple[np.ndarray, np.ndarray, None]:
        """Sets the scratch context to q; returns (e, achieved COM, None)."""
        plant, ctx = self.plant, self._context
        plant.SetPositions(ctx, q)
        e = np.empty(self._n_rows)
        r = 0
        for i in range(2):
            X = plant.EvalBodyPoseInWorld(ctx, self._sole_bodies[i])
            R, p = X.rotation().matrix(), X.translation()
            if self._corners:
                e[r : r + 12] = prep["corners"][i] - (R @ self._p_SC[i] + p[:, None]).T.reshape(-1)
                r += 12
            else:
                e[r : r + 3] = rotation_error(prep["R_feet"][i], R)
                e[r + 3 : r + 6] = prep["p_feet"][i] - p
                r += 6
        com = plant.CalcCenterOfMassPositionInWorld(ctx)
        e[r : r + 3] = prep["com"] - com
        R_body = plant.EvalBodyPoseInWorld(ctx, self._body).rotation().matrix()
        e[r + 3 : r + 6] = rotation_error(prep["R_torso"], R_body)
        e[r + 6 :] = self.q_nominal_legs - q[self._leg_q]
        return e, com, None

    def _jacobian(self) -> np.ndarray:
        """Task Jacobian (rows x 18) at the configuration last passed to `_errors`."""
        plant, ctx, W = self.plant, self._context, self._world
        J = self._J_buffer
        r = 0
        for i in range(2):
            if self._corners:
                Ji = plant.CalcJacobianTranslationalVelocity(
                    ctx, JacobianWrtVariable.kV, self._soles[i], self._p_SC[i], W, W
                )
                # Rows are point by point (x, y, z of corner 0, then corner 1, ...), as e.
                J[r : r + 12] = Ji[:, self._cols]
                r += 12
            else:
                Ji = plant.CalcJacobianSpatialVelocity(
                    ctx, JacobianWrtVariable.kV, self._soles[i], self._zero3, W, W
                )
                J[r : r + 6] = Ji[:, self._cols]
                r += 6
        J[r : r + 3] = plant.CalcJacobianCenterOfMassTranslationalVelocity(
            ctx, JacobianWrtVariable.kV, W, W
        )[:, self._cols]
        J[r + 3 : r + 6] = plant.CalcJacobianSpatialVelocity(
            ctx, JacobianWrtVariable.kV, self._body.body_frame(), self._zero3, W, W
        )[:3, self._cols]
        # Posture rows are constant (identity on the leg columns), set once in __init__.
        # The buffer is reused: callers consume it before the next call.
        return J

    def evaluate(self, q: np.ndarray, targets: IkTargets) -> tuple[np.ndarray, np.ndarray, dict]:
        """Task errors e (stacked, `task_rows` order), Jacobian J (rows x 18) and extras at q.

        For position rows, J = d x / d v (so e changes by -J dv); for attitude rows, J is the
        angular-velocity Jacobian (world frame).
        """
        prep = self._prepare(targets)
        e, com, _ = self._errors(q, prep)
        return e, self._jacobian().copy(), {"com": com, "sole_tilt": self._sole_tilts(prep)}

    def row_weights(self, task_weights: np.ndarray) -> np.ndarray:
        """Per-row weights from the five task weights (cached for the last weights seen)."""
        key = tuple(float(x) for x in task_weights)
        if self._row_weight_cache is not None and self._row_weight_cache[0] == key:
            return self._row_weight_cache[1]
        w = []
        for (task, rows), tw in zip(self.task_rows(), task_weights):
            if task in ("left_foot", "right_foot") and self.config.foot_task == "attitude":
                w.append(tw * self._attitude_row_scale)
            elif task == "com":
                w.append(tw * np.array([1.0, 1.0, self.config.com_vertical_weight_ratio]))
            else:
                w.append(np.full(rows, tw))
        out = np.concatenate(w)
        self._row_weight_cache = (key, out)
        return out

    def residuals(self, e: np.ndarray) -> np.ndarray:
        """Per-task residual norms (see IkResult.residuals)."""
        n = self._n_rows
        if self._corners:
            corner = np.sqrt(np.einsum("ij,ij->i", e[:24].reshape(8, 3), e[:24].reshape(8, 3)))
            feet = [corner[:4].max(), corner[4:].max()]
            r = 24
        else:
            feet = [math.sqrt(e[3:6] @ e[3:6]), math.sqrt(e[9:12] @ e[9:12])]
            r = 12
        com, torso, posture = e[r : r + 3], e[r + 3 : r + 6], e[r + 6 : n]
        return np.array(
            feet + [math.sqrt(com @ com), math.sqrt(torso @ torso), math.sqrt(posture @ posture)]
        )

    # ----------------------------------------------------------------------------------
    def apply_step(
        self, q: np.ndarray, dv: np.ndarray, lower: np.ndarray | None = None, upper: np.ndarray | None = None
    ) -> np.ndarray:
        """q (+) dv: base on the manifold, legs clipped into [lower, upper] (default: limits)."""
        lower = self.lower if lower is None else lower
        upper = self.upper if upper is None else upper
        q = q.copy()
        qb, vb = self._qb, 0
        w, v = dv[vb : vb + 3], dv[vb + 3 : vb + 6]
        q_new = _quat_multiply(_quat_exp(w), q[qb : qb + 4])
        q[qb : qb + 4] = q_new / math.sqrt(q_new @ q_new)
        q[qb + 4 : qb + 7] += v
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
        dt: float | None = None,
        multipliers: np.ndarray | None = None,
        diagnostics: bool = False,
    ) -> IkResult:
        """Runs the LM iteration from the warm start ``q0``.

        Args:
            q0: full plant positions to start from (sanitised: quaternion normalised, legs clipped).
            targets: foot poses, COM and torso targets.
            task_weights: five weights in `TASKS` order (default: the config's); >= 0, finite.
            max_iterations: override of the config's iteration cap.
            dt: the tick [s]; with ``config.max_joint_speed`` > 0 it bounds each leg joint's
                change from ``q0`` (None: no bound, e.g. a cold start).
            multipliers: multiplier mode: the foot-row accumulators to start from (the previous
                tick's `IkResult.multipliers`); None starts from zero (RoKi's reset per solve).
            diagnostics: also compute `IkResult.sole_tilt` (else None; it costs ~25 us).
        """
        cfg = self.config
        weights = cfg.default_weights() if task_weights is None else np.asarray(task_weights, float)
        if weights.shape != (5,) or not np.all(np.isfinite(weights)) or np.any(weights < 0):
            raise ValueError(f"task_weights={weights!r} must be 5 finite numbers >= 0 ({TASKS})")
        n_iter = cfg.max_iterations if max_iterations is None else max_iterations
        q = self.sanitize(q0)
        lower, upper = self.lower, self.upper
        if dt is not None and cfg.max_joint_speed > 0:
            bound = cfg.max_joint_speed * dt
            q_leg0 = q[self._leg_q]
            lower = np.maximum(lower, q_leg0 - bound)
            upper = np.minimum(upper, q_leg0 + bound)
        w = self.row_weights(weights)
        rows = self.task_rows()
        n_high = rows[0][1] + rows[1][1]
        multiplier = cfg.priority == "multiplier"
        # Rows with an accumulator: the feet, then (optionally) the COM's x and y rows.
        acc_rows = np.arange(n_high)
        limit = np.full(n_high, cfg.multiplier_limit)
        if multiplier and cfg.com_horizontal_multiplier:
            acc_rows = np.concatenate([acc_rows, [n_high, n_high + 1]])
            limit = np.concatenate([limit, [cfg.com_multiplier_limit] * 2])
        # A foot whose weight is below its full weight (a swinging foot) is a trajectory to
        # follow, not a contact: its rows get no accumulator (and any left over decays), so an
        # unreachable swing target yields instead of dragging the base with it.
        gains = np.full(len(acc_rows), cfg.multiplier_gain)
        if multiplier:
            foot_w = weights[:2]
            full = foot_w.max()
            per_foot = rows[0][1]
            for i in range(2):
                if full > 0 and foot_w[i] < cfg.multiplier_weight_fraction * full:
                    gains[i * per_foot : (i + 1) * per_foot] = 0.0
        if multipliers is None:
            acc = np.zeros(len(acc_rows))
        else:
            acc = np.asarray(multipliers, float)
            if acc.shape != (len(acc_rows),) or not np.all(np.isfinite(acc)):
                acc = np.zeros(len(acc_rows))
        prep = self._prepare(targets)
        e, com, tilt = self._errors(q, prep)
        iterations = 0
        eye = np.eye(self.n_var)
        for iterations in range(1, n_iter + 1):
            e_eff = e
            if multiplier:
                e_eff = e.copy()
                e_eff[acc_rows] += acc
            E = 0.5 * float(e_eff @ (w * e_eff))
            if E < cfg.energy_tolerance:
                iterations -= 1
                break
            J = self._jacobian()
            JtW = J.T * w
            H = JtW @ J + (E + cfg.damping) * eye
            g = JtW @ e_eff
            dv = self._solve_with_limits(H, g, q, lower, upper)
            step = np.abs(dv).max()
            if step > cfg.max_step:
                dv *= cfg.max_step / step
            q = self.apply_step(q, dv, lower, upper)
            e, com, tilt = self._errors(q, prep)
            if multiplier:
                # The accumulator integrates what the step left of the feet error: at a fixed
                # point the feet error is zero and acc balances the low-priority pull.
                acc = np.where(gains > 0, acc + gains * e[acc_rows], 0.5 * acc)
                acc = np.clip(acc, -limit, limit)
            # Converged: the step became negligible and (multiplier) the feet are met.
            if step <= cfg.step_tolerance and (
                not multiplier or np.abs(e[:n_high]).max() <= cfg.foot_tolerance
            ):
                break
        E_final = 0.5 * float(e @ (w * e))
        return IkResult(
            q=q,
            iterations=iterations,
            residuals=self.residuals(e),
            com=com,
            energy=E_final,
            sole_tilt=self._sole_tilts(prep) if diagnostics else None,
            multipliers=acc,
        )

    def _solve_with_limits(
        self, H: np.ndarray, g: np.ndarray, q: np.ndarray, lower: np.ndarray, upper: np.ndarray
    ) -> np.ndarray:
        """Solves H dv = g with leg joints at a bound, stepping outward, held fixed."""
        dv = np.linalg.solve(H, g)
        q_leg = q[self._leg_q]
        at_lower = q_leg <= lower + 1e-12
        at_upper = q_leg >= upper - 1e-12
        if not (at_lower.any() or at_upper.any()):
            return dv
        free = np.ones(self.n_var, dtype=bool)
        for _ in range(3):
            blocked = (at_lower & (dv[6:] < 0)) | (at_upper & (dv[6:] > 0))
            new_free = free.copy()
            new_free[6:] &= ~blocked
            if np.array_equal(new_free, free):
                break
            free = new_free
            dv = np.zeros(self.n_var)
            idx = np.flatnonzero(free)
            dv[idx] = np.linalg.solve(H[np.ix_(idx, idx)], g[idx])
        return dv

    # ----------------------------------------------------------------------------------
    def foot_poses_from_q(self, q: np.ndarray) -> tuple[RigidTransform, RigidTransform]:
        """Sole poses at q (for building targets from a configuration)."""
        self.plant.SetPositions(self._context, q)
        return tuple(
            self.plant.EvalBodyPoseInWorld(self._context, b) for b in self._sole_bodies
        )

    def com_from_q(self, q: np.ndarray) -> np.ndarray:
        self.plant.SetPositions(self._context, q)
        return self.plant.CalcCenterOfMassPositionInWorld(self._context)

    def base_position(self, q: np.ndarray) -> np.ndarray:
        """Torso (floating base) position in q [m]."""
        return np.asarray(q)[self._qb + 4 : self._qb + 7]

    def leg_positions(self, q: np.ndarray) -> np.ndarray:
        return np.asarray(q)[self._leg_q]
