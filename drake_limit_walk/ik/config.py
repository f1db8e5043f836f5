"""`IkConfig` (the IK's settings, loaded from a scenario) and `IkTargets` (what one solve is asked for).

Numbers in ``IkConfig`` that the paper does not give are ours; docs/ik.md says why each default
is what it is.
"""

import dataclasses as dc

import numpy as np
from pydrake.math import RigidTransform, RollPitchYaw, RotationMatrix

PRIORITY_MODES = ("weighted", "multiplier")
# The kinematics backends (drake_limit_walk.ik.kinematics).
KINEMATICS_BACKENDS = ("compiled", "drake")
FOOT_TASK_MODES = ("corners", "attitude")
# The knees' lower bound in the IK (``knee_bound``).
KNEE_BOUNDS = ("straight_leg", "joint")
# Order of the task weights (and of the per-task residuals).
TASKS = ("left_foot", "right_foot", "com", "torso", "posture")


@dc.dataclass
class IkConfig:
    """Settings of the prioritized IK."""

    # "weighted" | "multiplier" (see the module docstring).
    priority: str = "multiplier"
    # "corners" (four sole-corner points per foot) | "attitude" (sole position + attitude).
    foot_task: str = "corners"
    # Where the iteration's poses, COM and Jacobians come from: "compiled" (ours: the plant's
    # tree read once and evaluated in numba kernels, ~2.5x faster an iteration) | "drake" (the
    # plant's own functions on a scratch context). Same numbers to round-off (1e-12, tested).
    kinematics: str = "compiled"
    # The iteration's linear algebra (normal equations, Cholesky solve with the joint-limit
    # active set, predicted step, accumulators) in compiled kernels (ours, `ik.lm_step`); false:
    # the same steps in numpy (the reference). Same numbers to round-off (tested).
    compiled_step: bool = True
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
    # Stop when the next step, predicted with this iteration's Jacobian, is below
    # step_tolerance (and the feet are met), instead of computing a new Jacobian for a step
    # that small (ours: saves the last iteration of most ticks).
    predict_convergence: bool = True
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
    # The knees' lower bound [ours: "straight_leg"; the paper preset: "joint"]: "joint", the
    # model's joint limit; "straight_leg", the larger of it and the angle at which the leg is
    # straight (`ik.posture.straight_knee_angles`). The same for mighty, whose straight leg lies
    # beyond its 0 deg limit (-2.5 deg); JVRC-1's is inside its range (9.34 deg), and below it
    # the knee folds the other way: the same leg length on two branches, between which the LM
    # iteration jumped at the reach (docs/robots.md).
    knee_bound: str = "straight_leg"
    # How far the "straight_leg" bound stays bent from the straight leg [rad] (ours): at the
    # straight leg itself the foot's motion along the leg has no first-order term in the knee,
    # so the LM step cannot bend the knee out of it (measured on JVRC-1: the IK at its cap, the
    # stance foot 2.2 mm off, when the stretched trailing foot lifts). 2.5 deg, about as far as
    # mighty's 0 deg limit is from its straight leg (-2.53 deg), which this bound leaves as is.
    knee_straight_margin: float = 0.0436

    def validate(self) -> None:
        if self.priority not in PRIORITY_MODES:
            raise ValueError(f"ik.priority={self.priority!r} is not one of {PRIORITY_MODES}")
        if self.foot_task not in FOOT_TASK_MODES:
            raise ValueError(f"ik.foot_task={self.foot_task!r} is not one of {FOOT_TASK_MODES}")
        if self.knee_bound not in KNEE_BOUNDS:
            raise ValueError(f"ik.knee_bound={self.knee_bound!r} is not one of {KNEE_BOUNDS}")
        if self.kinematics not in KINEMATICS_BACKENDS:
            raise ValueError(f"ik.kinematics={self.kinematics!r} is not one of {KINEMATICS_BACKENDS}")
        if not isinstance(self.max_iterations, int) or self.max_iterations < 1:
            raise ValueError(f"ik.max_iterations={self.max_iterations!r} must be an integer >= 1")
        for name in ("energy_tolerance", "step_tolerance", "posture_weight", "torso_weight",
                     "attitude_weight_scale", "knee_straight_margin"):
            v = getattr(self, name)
            if not np.isfinite(v) or v < 0:
                raise ValueError(f"ik.{name}={v!r} must be a finite number >= 0")
        for name in ("com_vertical_weight_ratio", "multiplier_gain", "multiplier_limit",
                     "com_multiplier_limit", "foot_tolerance", "damping", "foot_weight",
                     "com_weight", "max_step"):
            v = getattr(self, name)
            if not np.isfinite(v) or v <= 0:
                raise ValueError(f"ik.{name}={v!r} must be a positive number")

    def default_weights(self) -> np.ndarray:
        """Task weights in `TASKS` order."""
        return np.array([self.foot_weight, self.foot_weight, self.com_weight, self.torso_weight,
                         self.posture_weight])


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


