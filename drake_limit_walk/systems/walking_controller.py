"""`WalkingController`: trajectory-free input design and stepping on the COM-ZMP model.

    walking_command ────────►┌───────────────────┐──► zmp, designed_zmp, vertical_force
    actual_com_position ────►│ WalkingController │──► desired_foot_poses, desired_torso_rpy
    actual_com_velocity ────►│ (input design +   │──► foot_contact_weights
    sole_corner_positions ──►│  stepping)        │──► support_bounds, zmp_outside_support
    sole_corner_contact ────►└───────────────────┘──► stepping_state

Desired velocity and referential height in, steps out: no footstep plan, no COM trajectory.
Every evaluation designs the vertical force and the ZMP from the actual COM state (paper eqs.
1-6 with the laws of `com_zmp`), projects the ZMP into the support region S (the convex hull of
the sole corners in contact, eq. 5) and clamps f_z >= 0 (eq. 6). The stepping follows the
lateral oscillation (design note §1.3): a foot lifts when the ZMP crosses the other foot's inner
edge moving outward, swings while the phase runs 0 -> 1, and lands at the capture point predicted
for touchdown, x* = x + x' t_rem + x' / zeta (§1.4). All four corners of the swing foot move
together (the sole stays flat), up to ``step_height``.

Frames: commands are in the heading frame H (world rotated by the heading psi, which integrates
the yaw-rate command). The lateral centre (the reference point c) is re-anchored to the middle of
the two soles at every touchdown; while walking it moves with the commanded velocity.

Sideward walking [choice]: the lateral centre drifts at v_y and the oscillator regulates y' - v_y;
each touchdown re-centres c between the feet. Turning [choice]: the swing foot lands with the yaw
the heading will have at touchdown; the torso follows the heading.

Re-anchoring [choice, ours]: the landed feet are stored as planned, where the IK holds them, but
on the physics robot the stance feet creep under the contact model (mostly in yaw while turning),
so the IK's world and the measured one drift apart: turning at |vx| 0.12 x |yaw| 0.3 the real
torso lagged the planned heading by 0.17 rad after 7 s, the COM sat 5 cm outside c in the planned
frame and the walk fell at 8-10 s. At each touchdown the controller takes the support foot's drift
(stored -> measured pose, when >= 3 of its corners touch) and moves the stored feet, the swing's
start and target, c and the heading by it, a fraction period / reanchor_time per tick. Measured
(physics, 10 s, the 11 commands of the direction grids that fell): 10 walk. Applied at once, or
to the feet without the heading, 7-11 of the 11 fell earlier: a step of a few mm in the feet
relative to the COM target asks the COM for tens of m/s^2, and holding the planned heading
against the drift turns the torso against the stance feet. The heading therefore follows the
measured feet: the yaw-rate tracking reads the real turn (0.89-1.04 of the command there).
On the kinematic robot the measured soles are the IK's, within its 1e-5 m residual.

Stopping: when the command returns to zero the sagittal law switches to q_x1 = 1 (regulate to c),
the oscillator to rho = 0 (a regulator); a swing in progress finishes, then c is the middle of the
soles, so the robot stops over its feet.

The outputs are direct feedthrough of the inputs and the stepping state (discrete state, updated
every period). Which COM is "actual" (the IK's achieved COM or the measured one) is the diagram's
choice; the integrator receives the same one (paper Fig. 2: one feedback loop).

Computation (implementation only): `design` (the input design: f_z and the ZMP, from the inputs
and the state), `targets` (the IK's foot poses, torso and weights, from the time and the state)
and `plan` (both, plus the stepping estimates the state update needs) are three cache entries,
so each reader computes only what it reads: the IK stage reads the targets, the integrator and
the loggers the design, the state update the plan.
"""


import dataclasses as dc
import math
from typing import NamedTuple

import numpy as np
from pydrake.common.containers import namedview
from pydrake.common.value import AbstractValue
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.framework import Context, DiscreteValues, LeafSystem, ValueProducer

from drake_limit_walk.math import com_zmp
from drake_limit_walk.robot.plant import SIDES, corner_frame_names, sole_frame_name

# The discrete state, by name (Drake's namedview: attribute access on the state vector).
SteppingState = namedview("SteppingState", [
    "support",  # +1: left foot supports (right swings); -1: right supports; 0: double support
    "swing",  # 1 while a foot swings
    "phase",  # swing phase of the last update
    "steps",  # completed swings
    "c_x", "c_y",  # reference point c (world): lateral centre and standing x reference [m]
    "heading",  # psi [rad]
    "walking",  # 1 while the command asks to walk
    "t_switch",  # time of the last lift-off or touchdown [s]
    "swing0_x", "swing0_y", "swing0_yaw",  # swing start of the swing foot, world [m, rad]
    # Landed foot targets (sole frames), world [m, rad].
    "left_x", "left_y", "left_z", "left_yaw", "right_x", "right_y", "right_z", "right_yaw",
    # Per foot: the weight at the last switch and the switch time [s] (contact ramps).
    "left_ramp_weight", "left_ramp_time", "right_ramp_weight", "right_ramp_time",
    "kick",  # 1: apply the lateral start-up kick on the next update
    "target_x", "target_y", "target_yaw",  # the swing foot's landing target, rate-limited
    "stopping",  # 1 from a stop command until the next touchdown
    "t_touchdown",  # time of the last touchdown [s] (the sideward placement's step time)
    # The re-anchoring still to apply (reanchor_time): a rigid motion of the stored poses about
    # (centre_x, centre_y) by yaw d, then a translation (shift_x, shift_y), world [m, rad].
    "reanchor_cx", "reanchor_cy", "reanchor_tx", "reanchor_ty", "reanchor_d",
])


def _fields(first: str, last: str) -> slice:
    names = SteppingState.get_fields()
    return slice(names.index(first), names.index(last) + 1)


_C = _fields("c_x", "c_y")
_SWING0 = _fields("swing0_x", "swing0_yaw")
_FEET = _fields("left_x", "right_yaw")
_FOOT = (_fields("left_x", "left_yaw"), _fields("right_x", "right_yaw"))
_RAMP_WEIGHT = ("left_ramp_weight", "right_ramp_weight")
_RAMP_TIME = ("left_ramp_time", "right_ramp_time")
_TARGET = _fields("target_x", "target_yaw")


@dc.dataclass
class WalkingControllerConfig:
    """Gains and stepping parameters (defaults: design note §1.5, for a 0.3 m COM robot)."""

    # Sagittal gains: q_x1 standing, q_x1 walking (0: velocity regulation only), q_x2 [-].
    q_x1_stand: float = 1.0
    q_x1_walk: float = 0.0
    q_x2: float = 1.0
    # Lateral gains q_y1, q_y2 and the morphing sharpness k_r [-].
    q_y1: float = 1.0
    q_y2: float = 1.0
    k_r: float = 1.0
    # Vertical gains q_z1, q_z2 [-].
    q_z1: float = 1.0
    q_z2: float = 1.0
    # Saturation of the vertical law's height error [m] (ours; 0: off, the law as is; the paper
    # preset sets 0). Below reach (refz 0.20, the legs hold the COM at 0.226-0.230 m) the law
    # kept asking f_z = 0.82-0.88 mg, so the model's zeta^2 = f_z / (m z) was 12-18 % low and the
    # horizontal ZMP saturated: backward 0.1 m/s and turning while walking fell (crouched sweep:
    # 6 of 24 commands walked). Saturated at 1 cm (f_z >= 0.95 mg at refz 0.20) all 24 walk,
    # the COM still at its lowest (0.222 m). Within 1 cm of refz (e.g. 0.292 m under 0.30) the
    # law is unchanged.
    max_height_error: float = 0.01
    # Lateral distance between the sole centres while walking [m] (the model's 0.084).
    foot_distance: float = 0.084
    # Swing apex height of all four corners [m].
    step_height: float = 0.015
    # Smallest lateral distance between the sole centres at landing, heading frame [m] (ours):
    # 0.080 = the soles' 0.076 m collision width (corner spheres at +-0.036 m, radius 2 mm) plus
    # 4 mm. Without it a sideward walk lands the trailing foot vy x (step time) closer than
    # foot_distance, through the other foot (measured: 15 mm interpenetration at vy 0.05).
    min_foot_separation: float = 0.080
    # Sideward stance [ours]: while vy != 0 the soles land min_foot_separation + gain |vy| T
    # apart around c (T = pi / omega, the nominal step time) [-]. The trailing foot lands
    # min_foot_separation away without the clip below when gain >= 1 + the leading/trailing step
    # time difference over T (measured 0.46 / 0.64 s at vy 0.05: gain >= 1.33).
    sideward_width_gain: float = 1.5
    # Sideward landing lead [ours]: the swing lands vy T / 2 ahead of where c will be (see
    # `_landing_target`); False: at c + vy t_rem only.
    sideward_landing_lead: bool = True
    # Yaw-aware separation [ours]: the landing keeps min_foot_separation plus half the sole's
    # length x |sin(yaw difference)| from the support sole; False: min_foot_separation only.
    yaw_aware_separation: bool = True
    # Longest step from the support foot, along the heading [m] (a sanity cap).
    max_step_length: float = 0.10
    # Foot-task weight factor of a swinging foot (stance = 1) [-].
    swing_foot_weight: float = 0.3
    # Raised-cosine ramp of the foot weights at lift-off and touchdown (False: switch at once).
    contact_ramp: bool = True
    # Ramp duration [s].
    contact_ramp_duration: float = 0.08
    # Lateral ZMP offset of the first walking tick, starting the oscillation [m].
    start_kick: float = 2e-3
    # Shortest swing and shortest double support [s] (debounce). The swing phase never runs
    # faster than 1 / min_swing_time, and only forward.
    min_swing_time: float = 0.15
    min_double_support_time: float = 0.02
    # Corner height below which a corner is in contact [m] (for S).
    contact_height: float = 1e-3
    # Fastest change of the landing target during a swing [m/s] (the capture point moves with
    # the COM state; this keeps the swing foot's path smooth).
    max_target_speed: float = 0.5
    # Fastest change of the landing target's yaw during a swing [rad/s] (ours). The yaw had the
    # 0.5 limit of max_target_speed before; at 0.3 rad/s the feet then landed 0.3 rad behind the
    # heading, the lag grew with each step and the IK jumped to a crouched posture at 2.5 s
    # (kinematic robot, measured).
    max_target_yaw_speed: float = 2.0
    # A foot target that jumps (ours, for the abrupt-change scenarios): swings that lift off at
    # or after landing_height_time [s] land at z = landing_height [m] instead of 0. On the flat
    # floor of the physics robot, -h is a floor h higher than planned (the foot meets it early
    # and the target stays h below it), +h a floor h lower (the foot stops h above it).
    landing_height: float = 0.0
    landing_height_time: float = 0.0
    # Re-anchoring to the measured feet [ours; 0: off, the paper preset]: at every touchdown the
    # rigid motion that takes the support foot's stored pose (where the IK holds it) to its
    # measured one (from the sole corners) is applied to the stored feet, the swing, c and the
    # heading, as a first-order approach with this time constant [s] (module docstring).
    reanchor_time: float = 0.5

    def validate(self) -> None:
        for f in dc.fields(self):
            v = getattr(self, f.name)
            if isinstance(v, bool):
                continue
            if not np.isfinite(v):
                raise ValueError(f"controller.{f.name}={v!r} must be finite")
        for name in ("q_x2", "q_y1", "q_y2", "q_z1", "q_z2", "foot_distance", "max_step_length",
                     "contact_height", "contact_ramp_duration", "max_target_speed",
                     "max_target_yaw_speed"):
            if not getattr(self, name) > 0:
                raise ValueError(f"controller.{name}={getattr(self, name)!r} must be positive")
        for name in ("q_x1_stand", "q_x1_walk", "k_r", "step_height", "start_kick", "sideward_width_gain",
                     "min_foot_separation",
                     "max_height_error", "reanchor_time",
                     "min_swing_time", "min_double_support_time"):
            if getattr(self, name) < 0:
                raise ValueError(f"controller.{name}={getattr(self, name)!r} must be >= 0")
        if not 0 <= self.swing_foot_weight <= 1:
            raise ValueError(f"controller.swing_foot_weight={self.swing_foot_weight!r} must be in [0, 1]")


@dc.dataclass
class InputDesign:
    """The input design at one instant (paper eqs. 1-6): the vertical force and the ZMP, designed
    on the COM-ZMP model and projected into S. What the integrator and the logs read; a function
    of the inputs and the stepping state only (not of time)."""

    fz: float = 0.0  # vertical force, clamped >= 0 [N]
    zeta: float = 0.0  # the COM-ZMP model's natural frequency [1/s]
    designed_H: np.ndarray = dc.field(default_factory=lambda: np.zeros(2))  # heading frame [m]
    designed_zmp: np.ndarray = dc.field(default_factory=lambda: np.zeros(3))  # before projection
    zmp: np.ndarray = dc.field(default_factory=lambda: np.zeros(3))  # projected into S [m]
    outside: bool = False  # the designed ZMP was outside S
    bounds: np.ndarray = dc.field(default_factory=lambda: np.zeros(4))  # S's x, y ranges [m]
    walking: bool = False  # walking laws on (commanded or stopping)
    commanded: bool = False  # a non-zero velocity command
    stopping: bool = False  # finishing the last step after a stop command
    eta: float = 0.0  # the lateral oscillator's morphing variable
    R: np.ndarray = dc.field(default_factory=lambda: np.eye(2))  # heading rotation (xy)
    p_H: np.ndarray = dc.field(default_factory=lambda: np.zeros(2))  # COM xy, heading frame
    v_H: np.ndarray = dc.field(default_factory=lambda: np.zeros(2))  # COM velocity xy, heading
    c_H: np.ndarray = dc.field(default_factory=lambda: np.zeros(2))  # reference point, heading
    command: np.ndarray = dc.field(default_factory=lambda: np.zeros(4))  # as applied
    corners: np.ndarray = dc.field(default_factory=lambda: np.zeros((8, 3)))  # measured [m]


@dc.dataclass
class ControllerPlan(InputDesign):
    """What the controller outputs at one instant, and what its state update needs: the input
    design's fields, the stepping estimates and the IK's targets."""

    # Per support side (+1 left, -1 right): (phase estimate, remaining phase) or None.
    phase_info: dict = dc.field(default_factory=dict)
    omega: float = 0.0  # the lateral oscillation frequency [1/s]
    # The swing foot's landing estimate (x, y, yaw), world; None when no foot swings.
    landing_estimate: np.ndarray | None = None
    phase: float = 0.0  # the swing phase in use
    feet: np.ndarray = dc.field(default_factory=lambda: np.zeros(12))  # foot pose targets
    torso: np.ndarray = dc.field(default_factory=lambda: np.zeros(3))  # torso rpy target
    weights: np.ndarray = dc.field(default_factory=lambda: np.ones(2))  # foot contact weights


class PlanTargets(NamedTuple):
    """The IK's targets at one instant: a function of the time and the stepping state only."""

    feet: np.ndarray  # [x y z roll pitch yaw] of the left and right sole frames [m, rad]
    torso: np.ndarray  # [0, 0, heading] [rad]
    weights: np.ndarray  # per-foot contact weight factors [-]


def _targets_model() -> PlanTargets:
    return PlanTargets(np.zeros(12), np.zeros(3), np.ones(2))


def _rot(psi: float) -> np.ndarray:
    c, s = math.cos(psi), math.sin(psi)
    return np.array([[c, -s], [s, c]])


def swing_profile(phase: float) -> tuple[float, float]:
    """(horizontal fraction, height fraction) of the swing at phase in [0, 1] (design note §1.3)."""
    phase = min(max(phase, 0.0), 1.0)
    return phase - math.sin(2 * math.pi * phase) / (2 * math.pi), (1 - math.cos(2 * math.pi * phase)) / 2


def ramp(w_from: float, w_to: float, elapsed: float, duration: float) -> float:
    """Raised-cosine ramp from w_from to w_to over duration."""
    s = min(max(elapsed / duration, 0.0), 1.0) if duration > 0 else 1.0
    return w_from + (w_to - w_from) * (1 - math.cos(math.pi * s)) / 2


def _mean_height(corners: np.ndarray, contact: np.ndarray) -> float:
    """Mean z of the corners in contact (0 if none) [m], on Python floats but summed in numpy's
    pairwise order (one by one below 8 values, the 8-way tree at 8), so that it equals
    ``corners[contact, 2].mean()`` to the bit without numpy's per-call cost."""
    zs = [c[2] for c, touching in zip(corners.tolist(), contact.tolist()) if touching]
    if not zs:
        return 0.0
    if len(zs) == 8:
        total = ((zs[0] + zs[1]) + (zs[2] + zs[3])) + ((zs[4] + zs[5]) + (zs[6] + zs[7]))
    else:
        total = 0.0
        for z in zs:
            total += z
    return total / len(zs)


class WalkingController(LeafSystem):
    """COM-ZMP input design and trajectory-free stepping (see the module docstring).

    Input ports:
        walking_command: [vx, vy, yaw_rate, refz] (heading frame) [m/s, m/s, rad/s, m].
        actual_com_position, actual_com_velocity: the COM state the laws feed back [m, m/s].
        sole_corner_positions: the robot's 8 sole corners (x, y, z), `corner_order()` [m].
        sole_corner_contact: 8 contact flags.
    Output ports:
        zmp: designed ZMP projected into S [m] (world; z = ground).
        designed_zmp: the ZMP of the laws before projection [m].
        vertical_force: f_z >= 0 [N].
        zmp_outside_support: 1 when the designed ZMP was outside S (saturation), else 0.
        support_bounds: [x_min, x_max, y_min, y_max] of S [m] (world).
        desired_foot_poses: [x y z roll pitch yaw] of the left and right sole frames [m, rad].
        desired_torso_rpy: [0, 0, heading] [rad].
        foot_contact_weights: per-foot weight factors (stance 1, swing ``swing_foot_weight``).
        stepping_state: [support side, swing, phase, steps, heading, c_x, c_y, walking].
    """

    def __init__(self, plant: MultibodyPlant, config: WalkingControllerConfig | None = None, *,
                 mass: float, period: float, initial_foot_poses: np.ndarray, offset: float = 0.0,
                 gravity: float = com_zmp.GRAVITY):
        super().__init__()
        self.config = config or WalkingControllerConfig()
        self.config.validate()
        if not period > 0:
            raise ValueError(f"controller period={period!r} must be positive")
        if not (math.isfinite(gravity) and gravity > 0):
            raise ValueError(f"gravity={gravity!r} must be a positive number [m/s^2]")
        self.mass, self.period, self.gravity = mass, period, gravity
        # The landing target's largest change per tick: x, y [m] and yaw [rad].
        self._target_step = np.array([self.config.max_target_speed, self.config.max_target_speed,
                                      self.config.max_target_yaw_speed]) * period
        # Sole geometry from the model: corner offsets in the sole frame, the sole centre, and
        # the half-width (inner edge offset from the centre, laterally).
        context = plant.CreateDefaultContext()
        corners = []
        for side in SIDES:
            sole = plant.GetFrameByName(sole_frame_name(side))
            corners.append(np.array([plant.GetFrameByName(n).CalcPose(context, sole).translation()
                                     for n in corner_frame_names(side)]))
        self._corner_offsets = corners
        self.sole_center = corners[0].mean(axis=0)[:2]  # in the sole frame (same for both)
        self.sole_half_width = float(np.ptp(corners[0][:, 1]) / 2)
        self.sole_half_length = float(np.ptp(corners[0][:, 0]) / 2)
        feet = np.asarray(initial_foot_poses, float).reshape(2, 6)
        x0 = SteppingState.Zero()
        for i in range(2):
            x0[_FOOT[i]] = [feet[i, 0], feet[i, 1], feet[i, 2], feet[i, 5]]
            setattr(x0, _RAMP_WEIGHT[i], 1.0)
        x0.t_switch = -1.0
        x0.t_touchdown = -1.0
        x0.heading = 0.5 * (feet[0, 5] + feet[1, 5])
        c = self._feet_centre(x0)
        x0.c_x, x0.c_y = c
        self._command = self.DeclareVectorInputPort("walking_command", 4)
        self._p = self.DeclareVectorInputPort("actual_com_position", 3)
        self._v = self.DeclareVectorInputPort("actual_com_velocity", 3)
        self._corners = self.DeclareVectorInputPort("sole_corner_positions", 24)
        self._contact = self.DeclareVectorInputPort("sole_corner_contact", 8)
        self._state = self.DeclareDiscreteState(x0[:])
        self.DeclarePeriodicDiscreteUpdateEvent(period, offset, self._update)
        # Three cache entries, each on what it reads, so that each stage computes only what it
        # uses (counted per tick on walk_forward: the plan was evaluated 3 times in physics
        # before the split, for every reader):
        # - the IK's targets (foot poses, torso, contact weights): the time (the contact ramps)
        #   and the stepping state. Read by the IK stage (t + STAGE_OFFSET, after the state
        #   update) and the loggers.
        # - the input design (f_z, the ZMP in S): the inputs and the stepping state, not the
        #   time. Read by the update and the integrator at the same instant (shared), and by
        #   the loggers' publish, which sees the plant state before its step (physics: a
        #   computation of its own; ideal robot: shared with the next update).
        # - the plan (the design plus the stepping estimates: phase, landing target): read by
        #   the state update only, once a tick.
        self._targets = self.DeclareCacheEntry(
            "targets", ValueProducer(allocate=lambda: AbstractValue.Make(_targets_model()),
                                     calc=self._calc_targets),
            {self.time_ticket(), self.all_state_ticket()})
        self._design = self.DeclareCacheEntry(
            "design", ValueProducer(allocate=lambda: AbstractValue.Make(InputDesign()),
                                    calc=self._calc_design),
            {self.all_input_ports_ticket(), self.all_state_ticket()})
        self._plan = self.DeclareCacheEntry(
            "plan", ValueProducer(allocate=lambda: AbstractValue.Make(ControllerPlan()),
                                  calc=self._calc_plan),
            {self._design.ticket(), self._targets.ticket(), self.time_ticket(),
             self.all_state_ticket()})
        t = {self._design.ticket()}
        tt = {self._targets.ticket()}
        self.DeclareVectorOutputPort("zmp", 3, lambda c, o: o.SetFromVector(self._design.Eval(c).zmp), t)
        self.DeclareVectorOutputPort(
            "designed_zmp", 3, lambda c, o: o.SetFromVector(self._design.Eval(c).designed_zmp), t)
        self.DeclareVectorOutputPort("vertical_force", 1,
                                     lambda c, o: o.SetFromVector([self._design.Eval(c).fz]), t)
        self.DeclareVectorOutputPort(
            "zmp_outside_support", 1,
            lambda c, o: o.SetFromVector([float(self._design.Eval(c).outside)]), t)
        self.DeclareVectorOutputPort("support_bounds", 4,
                                     lambda c, o: o.SetFromVector(self._design.Eval(c).bounds), t)
        self.DeclareVectorOutputPort("desired_foot_poses", 12,
                                     lambda c, o: o.SetFromVector(self._targets.Eval(c).feet), tt)
        self.DeclareVectorOutputPort("desired_torso_rpy", 3,
                                     lambda c, o: o.SetFromVector(self._targets.Eval(c).torso), tt)
        self.DeclareVectorOutputPort(
            "foot_contact_weights", 2, lambda c, o: o.SetFromVector(self._targets.Eval(c).weights), tt)
        self.DeclareVectorOutputPort(
            "stepping_state", 8, lambda c, o: o.SetFromVector(self.stepping_vector(
                c.get_discrete_state(self._state).value())),
            {self.discrete_state_ticket(self._state)})

    # ---------------------------------------------------------------------------------
    @staticmethod
    def stepping_vector(x: np.ndarray) -> np.ndarray:
        """[support side, swing, phase, steps, heading, c_x, c_y, walking] from the state."""
        x = SteppingState(x)
        return np.array([x.support, x.swing, x.phase, x.steps, x.heading,
                         x.c_x, x.c_y, x.walking])

    def measured_sole_pose(self, corners: np.ndarray, foot: int) -> tuple[float, float, float]:
        """The sole frame's (x, y, yaw) in the world that best fits a foot's 4 measured corners
        (least squares in the floor plane) [m, rad]."""
        o = self._corner_offsets[foot][:, :2]
        m = np.asarray(corners)[:, :2]
        do, dm = o - o.mean(axis=0), m - m.mean(axis=0)
        yaw = math.atan2(float(np.sum(do[:, 0] * dm[:, 1] - do[:, 1] * dm[:, 0])), float(np.sum(do * dm)))
        origin = m.mean(axis=0) - _rot(yaw) @ o.mean(axis=0)
        return float(origin[0]), float(origin[1]), yaw

    def _start_reanchor(self, x: np.ndarray, i_sup: int, corners: np.ndarray, contact: np.ndarray) -> None:
        """Set the pending rigid motion: support foot stored -> measured (>= 3 corners touching)."""
        if contact[4 * i_sup : 4 * i_sup + 4].sum() < 3:
            return
        mx, my, myaw = self.measured_sole_pose(corners[4 * i_sup : 4 * i_sup + 4], i_sup)
        sx, sy, _, syaw = x[_FOOT[i_sup]]
        x.reanchor_cx, x.reanchor_cy = sx, sy
        x.reanchor_tx, x.reanchor_ty = mx - sx, my - sy
        x.reanchor_d = math.remainder(myaw - syaw, 2 * math.pi)

    def _apply_reanchor(self, x: np.ndarray, alpha: float) -> None:
        """Apply the fraction alpha of the pending rigid motion to the stored poses."""
        d, t = alpha * x.reanchor_d, alpha * np.array([x.reanchor_tx, x.reanchor_ty])
        if d == 0.0 and not t.any():
            return
        centre = np.array([x.reanchor_cx, x.reanchor_cy])
        Rd = _rot(d)

        def move(p):
            return centre + Rd @ (np.asarray(p) - centre) + t

        for i in range(2):
            f = x[_FOOT[i]]
            x[_FOOT[i]] = [*move(f[:2]), f[2], f[3] + d]
        for sl in (_SWING0, _TARGET):
            f = x[sl]
            x[sl] = [*move(f[:2]), f[2] + d]
        x[_C] = move(x[_C])
        x.heading += d
        x.reanchor_cx, x.reanchor_cy = centre + t
        x.reanchor_d -= d
        x.reanchor_tx, x.reanchor_ty = (1 - alpha) * np.array([x.reanchor_tx, x.reanchor_ty])

    def _feet_centre(self, x: np.ndarray) -> np.ndarray:
        """Middle of the two sole centres (world xy) for the landed foot targets in x."""
        pts = []
        for i in range(2):
            fx, fy, _, yaw = x[_FOOT[i]]
            pts.append(np.array([fx, fy]) + _rot(yaw) @ self.sole_center)
        return 0.5 * (pts[0] + pts[1])

    def _calc_design(self, context: Context, value: AbstractValue) -> None:
        value.set_value(self.design(
            context.get_discrete_state(self._state).value(),
            np.array(self._command.Eval(context)),
            np.array(self._p.Eval(context)),
            np.array(self._v.Eval(context)),
            np.array(self._corners.Eval(context)).reshape(8, 3),
            np.array(self._contact.Eval(context)) > 0.5,
        ))

    def _calc_plan(self, context: Context, value: AbstractValue) -> None:
        value.set_value(self._plan_from(
            context.get_time(), context.get_discrete_state(self._state).value(),
            self._design.Eval(context), self._targets.Eval(context)))

    def _calc_targets(self, context: Context, value: AbstractValue) -> None:
        value.set_value(self.targets(context.get_time(), context.get_discrete_state(self._state).value()))

    def targets(self, t: float, x: np.ndarray) -> PlanTargets:
        """The foot poses, torso and contact weights at time t from the stepping state x: the
        landed feet, and the swing foot along its profile (phase and landing target of the
        state, advanced once per tick by `next_state`)."""
        cfg = self.config
        x = SteppingState(x)
        feet = x[_FEET].reshape(2, 4)
        support = int(x.support)
        swinging = x.swing > 0.5
        poses = np.zeros((2, 6))
        for i in range(2):
            poses[i] = [feet[i, 0], feet[i, 1], feet[i, 2], 0.0, 0.0, feet[i, 3]]
        if swinging:
            j = 0 if support == -1 else 1  # the swinging foot
            x0 = x[_SWING0]
            target = x[_TARGET]
            fh, fz_frac = swing_profile(x.phase)
            xy = x0[:2] + (target[:2] - x0[:2]) * fh
            yaw = x0[2] + (target[2] - x0[2]) * fh
            z = cfg.step_height * fz_frac  # over the floor at z = 0
            if cfg.landing_height != 0.0:
                # From the lift-off height (the stored pose) to the planned landing height.
                z0 = feet[j, 2]
                z += z0 + (self._landing_z(x.t_switch) - z0) * fh
            poses[j] = [xy[0], xy[1], z, 0.0, 0.0, yaw]
        weights = np.zeros(2)
        for i in range(2):
            stance = not (swinging and i == (0 if support == -1 else 1))
            target = 1.0 if stance else cfg.swing_foot_weight
            w_from, t_switch = getattr(x, _RAMP_WEIGHT[i]), getattr(x, _RAMP_TIME[i])
            duration = cfg.contact_ramp_duration if cfg.contact_ramp else 0.0
            weights[i] = ramp(w_from, target, t - t_switch, duration) if t_switch > -1e9 else target
        return PlanTargets(poses.reshape(-1), np.array([0.0, 0.0, x.heading]), weights)

    def plan(self, t: float, x: np.ndarray, command: np.ndarray, p: np.ndarray, v: np.ndarray,
             corners: np.ndarray, contact: np.ndarray) -> ControllerPlan:
        """Everything the controller outputs at time t, and what the state update needs: the
        input design, the stepping estimates and the IK's targets.

        Args:
            t: time [s]; x: the stepping state (`SteppingState` layout); command: walking_command;
            p, v: the actual COM state [m, m/s]; corners: 8 x 3 sole corners [m];
            contact: 8 flags.
        """
        return self._plan_from(t, x, self.design(x, command, p, v, corners, contact),
                               self.targets(t, x))

    def design(self, x: np.ndarray, command: np.ndarray, p: np.ndarray, v: np.ndarray,
               corners: np.ndarray, contact: np.ndarray) -> InputDesign:
        """The vertical force and the ZMP from the actual COM state (eqs. 1-6), the ZMP projected
        into S, the hull of the corners in contact (arguments as `plan`'s)."""
        cfg = self.config
        x = SteppingState(x)
        vx, vy, yaw_rate, refz = command
        if not (math.isfinite(vx) and math.isfinite(vy) and math.isfinite(yaw_rate)
                and math.isfinite(refz) and refz > 0):
            raise ValueError(f"walking_command={command.tolist()}: must be finite with refz > 0")
        commanded = abs(vx) > 1e-9 or abs(vy) > 1e-9 or abs(yaw_rate) > 1e-9
        stopping = not commanded and x.stopping > 0.5
        # Stopping keeps the walking laws with zero velocities until the next touchdown: the
        # ZMP sits at the capture point and the last step lands there, so the robot comes to
        # rest over its feet instead of braking against the toes.
        walking = commanded or stopping
        if stopping:
            vx = vy = yaw_rate = 0.0
        R = _rot(x.heading)
        p_H, v_H = R.T @ p[:2], R.T @ v[:2]
        c_H = R.T @ x[_C]
        # Ground height under the robot: the mean height of the corners in contact.
        z_ground = _mean_height(corners, contact)
        fz = com_zmp.vertical_force(self.mass, p[2], v[2], refz, cfg.q_z1, cfg.q_z2, g=self.gravity,
                                    max_error=cfg.max_height_error)
        zeta = math.sqrt(max(com_zmp.zeta_squared(self.mass, fz, p[2], z_ground), 1e-2))
        q_x1 = cfg.q_x1_walk if walking else cfg.q_x1_stand
        x_zmp = com_zmp.sagittal_zmp(p_H[0], v_H[0], c_H[0], vx if walking else 0.0, zeta, q_x1, cfg.q_x2)
        v_yd = vy if walking else 0.0
        rho = 1.0 if walking else 0.0
        y_zmp, eta = com_zmp.lateral_zmp(p_H[1], v_H[1], c_H[1], v_yd, zeta, cfg.q_y1, cfg.q_y2, rho,
                                         cfg.k_r, cfg.foot_distance)
        if walking and x.kick > 0.5:
            y_zmp -= cfg.start_kick
        designed_H = np.array([x_zmp, y_zmp])
        designed = np.array([*(R @ designed_H), z_ground])
        # Support region S: hull of the corners in contact; with none, of all corners.
        pts = corners[contact, :2] if contact.any() else corners[:, :2]
        hull = com_zmp.convex_hull(pts)
        zmp_xy = com_zmp.project_to_polygon(designed[:2], hull)
        dx, dy = float(zmp_xy[0] - designed[0]), float(zmp_xy[1] - designed[1])
        outside = math.sqrt(dx * dx + dy * dy) > 1e-9 or not contact.any()
        xs, ys = pts[:, 0].tolist(), pts[:, 1].tolist()
        bounds = np.array([min(xs), max(xs), min(ys), max(ys)])
        # Every field given (no default factories run: this is evaluated 1-2 times a tick).
        return InputDesign(
            fz=fz, zeta=zeta, designed_H=designed_H, designed_zmp=designed,
            zmp=np.array([*zmp_xy, z_ground]), outside=outside, bounds=bounds, walking=walking,
            commanded=commanded, stopping=stopping, eta=eta, R=R, p_H=p_H, v_H=v_H, c_H=c_H,
            command=np.array([vx, vy, yaw_rate, refz]), corners=corners)

    def _plan_from(self, t: float, x: np.ndarray, d: InputDesign, targets: PlanTargets) -> ControllerPlan:
        """The plan from the input design ``d`` and the targets at time t: adds the stepping
        estimates (the phase of single support, the landing target) the state update needs."""
        cfg = self.config
        x = SteppingState(x)
        R, c_H, v_H, zeta, walking = d.R, d.c_H, d.v_H, d.zeta, d.walking
        _, vy, yaw_rate, _ = d.command
        v_yd = vy if walking else 0.0
        # Stepping: the phase of single support from the lateral state (heading frame).
        omega = zeta * math.sqrt(cfg.q_y1 * cfg.q_y2)
        u = d.designed_H[1] - c_H[1]
        w = (1 + cfg.q_y1 * cfg.q_y2) * (v_H[1] - v_yd) / omega
        feet = x[_FEET].reshape(2, 4)
        feet_H_y = [(R.T @ (feet[i, :2] + _rot(feet[i, 3]) @ self.sole_center))[1] for i in range(2)]
        support = int(x.support)
        swinging = x.swing > 0.5
        phase_info = {}
        for i, side in enumerate((+1, -1)):
            # Offset of this foot's inner edge from the lateral centre, positive.
            u_in = side * (feet_H_y[i] - c_H[1]) - self.sole_half_width
            phase_info[side] = com_zmp.step_phase(u, w, max(u_in, 1e-4), side)
        # The swing uses the phase and the landing target of the state (advanced once per tick
        # by next_state); the estimates here feed that update.
        phase = x.phase
        landing_estimate = None
        if swinging:
            info = phase_info[support]
            t_rem = info[1] / omega if info is not None else 0.0
            landing_estimate = self._landing_target(
                x, support, d.p_H, v_H, c_H, zeta, t_rem, v_yd,
                yaw_rate if walking else 0.0, R, t)
        # Every field given (no default factories run): the design's, then the stepping's.
        return ControllerPlan(
            **vars(d), phase_info=phase_info, omega=omega, landing_estimate=landing_estimate,
            phase=phase, feet=targets.feet, torso=targets.torso, weights=targets.weights)

    def stance_width(self, vy: float, zeta: float) -> float:
        """Lateral distance between the sole centres the stepping aims at, for a sideward speed
        vy [m/s] (``foot_distance`` when vy = 0; see ``sideward_width_gain``) [m]."""
        cfg = self.config
        if vy == 0.0:
            return cfg.foot_distance
        nominal_step_time = math.pi / (zeta * math.sqrt(cfg.q_y1 * cfg.q_y2))
        return max(cfg.foot_distance,
                   cfg.min_foot_separation + cfg.sideward_width_gain * abs(vy) * nominal_step_time)

    def _landing_z(self, lift_off_time: float) -> float:
        """The planned landing height of a swing that lifted off at ``lift_off_time`` [m]."""
        cfg = self.config
        return cfg.landing_height if lift_off_time >= cfg.landing_height_time - 1e-9 else 0.0

    def _landing_target(self, x, support, p_H, v_H, c_H, zeta, t_rem, vy, yaw_rate, R, t) -> np.ndarray:
        """Where the swing foot's sole frame lands: (x, y, yaw), world (design note §1.4)."""
        cfg = self.config
        # Capture point at touchdown, along the heading.
        x_star = p_H[0] + v_H[0] * t_rem + v_H[0] / zeta
        i_sup = 0 if support == 1 else 1
        sup = x[_FOOT[i_sup]]
        sup_H = R.T @ (sup[:2] + _rot(sup[3]) @ self.sole_center)
        x_star = float(min(max(x_star, sup_H[0] - cfg.max_step_length), sup_H[0] + cfg.max_step_length))
        # Lateral: the swing foot lands on its side of the centre, where the centre will be, and
        # at least min_foot_separation from the support foot (side -support).
        # Sideward [choice, ours]: each touchdown re-centres c between the feet, and the support
        # foot landed one step time T earlier, when c was vy T behind; landing vy T / 2 ahead
        # puts the new middle of the feet where c is, so the re-centring takes nothing back
        # (without it c kept half its drift: measured 39-56 % of vy). T is this step's, from the
        # last touchdown to the predicted one. The stance widens with |vy| (stance_width) so the
        # trailing foot, which closes by vy T, still lands min_foot_separation away; one width
        # for both feet (a width from each step's own T made the feet's mean offset from c
        # differ and lost 14 %: trailing steps ~0.64 s, leading ~0.46 s at vy 0.05). With vy = 0
        # this is c + vy t_rem - support foot_distance / 2 to the bit.
        step_time = (t - x.t_touchdown) + t_rem if x.t_touchdown > -1.0 and cfg.sideward_landing_lead else 0.0
        y_star = c_H[1] + vy * (t_rem + step_time / 2) - support * self.stance_width(vy, zeta) / 2
        yaw = x.heading + yaw_rate * t_rem
        # A sole turned by d_yaw against the support sole swings its heel or toe in by
        # half-length x |sin d_yaw| (ours; measured without it: the soles 1-2 mm through each
        # other at 0.3 rad/s on the kinematic robot, where the feet differ by up to 0.24 rad).
        separation = cfg.min_foot_separation + (self.sole_half_length * abs(math.sin(yaw - sup[3]))
                                                if cfg.yaw_aware_separation else 0.0)
        if -support * (y_star - sup_H[1]) < separation:
            y_star = sup_H[1] - support * separation
        centre_W = R @ np.array([x_star, y_star])
        # Sole frame origin = sole centre minus the centre's offset (rotated by the foot yaw).
        origin = centre_W - _rot(yaw) @ self.sole_center
        return np.array([origin[0], origin[1], yaw])

    # ---------------------------------------------------------------------------------
    def _update(self, context: Context, discrete_state: DiscreteValues) -> None:
        x = context.get_discrete_state(self._state).value().copy()
        t = context.get_time()
        plan = self._plan.Eval(context)
        discrete_state.set_value(self._state, self.next_state(t, x, plan,
                                                              np.array(self._contact.Eval(context)) > 0.5))

    def next_state(self, t: float, x: np.ndarray, plan: ControllerPlan,
                   contact: np.ndarray) -> np.ndarray:
        """The stepping state after this tick (lift-off, touchdown, heading, centre)."""
        cfg = self.config
        x = SteppingState(np.array(x, dtype=float))
        vx, vy, yaw_rate, _ = plan.command
        walking = plan.walking
        was_walking = x.walking > 0.5
        x.kick = 1.0 if (walking and not was_walking) else 0.0
        x.walking = float(walking)
        if plan.commanded:
            x.stopping = 0.0
        elif was_walking and not plan.stopping:
            x.stopping = 1.0  # the command just stopped: one more touchdown, then stand
            walking = True
        R = plan.R
        if walking:
            x.heading += yaw_rate * self.period
            x[_C] += R @ np.array([vx, vy]) * self.period
        support = int(x.support)
        swinging = x.swing > 0.5
        since = t - x.t_switch
        if swinging:
            info = plan.phase_info[support]
            # Monotone, rate-limited phase: the estimate when single support goes on; once the
            # ZMP has left it, run out at the fastest rate so the foot still lands smoothly.
            rate = self.period / cfg.min_swing_time
            estimate = info[0] if info is not None else 1.0
            x.phase = min(max(estimate, x.phase), x.phase + rate, 1.0)
            # Landing target: towards the capture-point estimate at a bounded speed.
            step = self._target_step
            target = x[_TARGET]
            target += np.clip(plan.landing_estimate - target, -step, step)
            x[_TARGET] = target
            if x.phase >= 1.0 - 1e-9:
                j = 0 if support == -1 else 1
                x[_FOOT[j]] = [target[0], target[1], self._landing_z(x.t_switch), target[2]]
                x.swing, x.support, x.steps = 0.0, 0.0, x.steps + 1
                x.phase = 1.0
                self._switch_ramp(x, j, plan.weights[j], t)
                x.t_switch = x.t_touchdown = t
                if cfg.reanchor_time > 0:
                    self._start_reanchor(x, 0 if support == 1 else 1, plan.corners, contact)
                centre = self._feet_centre(x)
                # Re-anchor the lateral centre between the feet; the standing x too if stopped.
                c_H = R.T @ centre
                old_H = R.T @ x[_C]
                stop_now = x.stopping > 0.5
                x[_C] = R @ np.array([c_H[0] if stop_now else old_H[0], c_H[1]])
                if stop_now:
                    x.stopping = 0.0
                    x.walking = 0.0
        elif walking and since >= cfg.min_double_support_time:
            for side in (+1, -1):
                info = plan.phase_info[side]
                i_sup, j = (0, 1) if side == 1 else (1, 0)
                sup_contact = contact[4 * i_sup : 4 * i_sup + 4].any()
                if info is not None and info[0] < 0.5 and sup_contact:
                    x.swing, x.support, x.phase = 1.0, float(side), 0.0
                    foot = x[_FOOT[j]]
                    x[_SWING0] = [foot[0], foot[1], foot[3]]
                    # The landing target starts where the foot is and moves to the estimate.
                    x[_TARGET] = [foot[0], foot[1], foot[3]]
                    self._switch_ramp(x, j, plan.weights[j], t)
                    x.t_switch = t
                    break
        if cfg.reanchor_time > 0:
            self._apply_reanchor(x, min(1.0, self.period / cfg.reanchor_time))
        if x.walking < 0.5 and x.stopping < 0.5 and x.swing < 0.5:
            # Standing: regulate to the middle of the soles.
            x[_C] = self._feet_centre(x)
        return x[:]

    @staticmethod
    def _switch_ramp(x: np.ndarray, foot: int, current_weight: float, t: float) -> None:
        setattr(x, _RAMP_WEIGHT[foot], current_weight)
        setattr(x, _RAMP_TIME[foot], t)
