"""`WalkingController`: trajectory-free input design and stepping on the COM-ZMP model.

    walking_command ────────►┌───────────────────┐──► zmp, designed_zmp, vertical_force
    actual_com_position ────►│ WalkingController │──► desired_foot_poses, desired_torso_rpy
    actual_com_velocity ────►│ (input design +   │──► foot_contact_weights
    sole_corner_positions ──►│  stepping)        │──► support_bounds, zmp_outside_support
    sole_corner_contact ────►└───────────────────┘──► stepping_state

The laws are Drake-free, in `drake_limit_walk.walking`: the input design (paper eqs. 1-6,
`walking.input_design`), the stepping state machine and the landing target
(`walking.stepping`), the re-anchoring to the measured feet (`walking.reanchoring`, ours). This
block holds the ports, the stepping state (discrete state, updated every period) and three cache
entries (``targets_cache``, ``design_cache``, ``plan_cache``), so that each reader computes only
what it reads:

- ``targets`` (foot poses, torso, contact weights): from the time (the contact ramps) and the
  state; read by the IK stage (after the state update) and the loggers;
- ``design`` (f_z, the ZMP in S): from the inputs and the state, not the time; read by the
  update and the integrator at the same instant, and by the loggers' publish;
- ``plan`` (the design plus the stepping estimates: phase, landing target): read by the state
  update only, once a tick.

The outputs are direct feedthrough of the inputs and the stepping state. Which COM is "actual"
(the IK's achieved COM or the measured one) is the diagram's choice; the integrator receives the
same one (paper Fig. 2: one feedback loop).
"""

import math

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.framework import Context, DiscreteValues, LeafSystem, ValueProducer

from drake_limit_walk.math import com_zmp
from drake_limit_walk.robot.description import SIDES, robot_description
from drake_limit_walk.walking import input_design
from drake_limit_walk.walking.balance import capture_point_offset
from drake_limit_walk.walking.config import WalkingControllerConfig
from drake_limit_walk.walking.input_design import InputDesign
from drake_limit_walk.walking.legs import LegGeometry
from drake_limit_walk.walking.soles import SoleGeometry, measured_sole_pose
from drake_limit_walk.walking.state import SteppingOutput, SteppingState, stepping_vector
from drake_limit_walk.walking.stepping import (
    ControllerPlan,
    PlanTargets,
    Stepping,
    initial_state,
    swing_profile,
)

__all__ = ["ControllerPlan", "InputDesign", "PlanTargets", "SteppingOutput", "SteppingState", "WalkingController",
           "WalkingControllerConfig", "leg_geometry", "sole_geometry", "swing_profile"]


def sole_geometry(plant: MultibodyPlant, outline=()) -> SoleGeometry:
    """Each foot's corner offsets in its sole frame, read from the robot model; ``outline``: each
    foot's collision-box vertices (`robot.plant.foot_outlines`), or none."""
    context = plant.CreateDefaultContext()
    robot = robot_description(plant)
    offsets = []
    for side in SIDES:
        sole = plant.GetFrameByName(robot.sole_frame_name(side))
        offsets.append(np.array([plant.GetFrameByName(n).CalcPose(context, sole).translation()
                                 for n in robot.corner_frame_names(side)]))
    return SoleGeometry.from_corner_offsets(offsets, outline)


def leg_geometry(plant: MultibodyPlant) -> LegGeometry:
    """The legs' straight hip-to-ankle length, the ankle pitch axis's height above the sole and
    the COM's height above the hip pitch axes, read from the robot model at its zero posture
    (the left leg's lengths; the hips' mean height)."""
    context = plant.CreateDefaultContext()
    robot = robot_description(plant)

    def joint(name):
        return plant.GetJointByName(name).frame_on_child().CalcPoseInWorld(context).translation()

    hip_pitch, _, _, knee, ankle_pitch, _ = robot.leg_joint_names(SIDES[0])
    hip, kn, ankle = joint(hip_pitch), joint(knee), joint(ankle_pitch)
    sole = plant.GetFrameByName(robot.sole_frame_name(SIDES[0])).CalcPoseInWorld(context).translation()
    hips_z = np.mean([joint(robot.leg_joint_names(side)[0])[2] for side in SIDES])
    com = plant.CalcCenterOfMassPositionInWorld(context)
    return LegGeometry(length=float(np.linalg.norm(kn - hip) + np.linalg.norm(ankle - kn)),
                       ankle_height=float(ankle[2] - sole[2]), com_above_hip=float(com[2] - hips_z))


class WalkingController(LeafSystem):
    """COM-ZMP input design and trajectory-free stepping (see the module docstring).

    Input ports:
        walking_command: [vx, vy, yaw_rate, refz] (heading frame) [m/s, m/s, rad/s, m].
        actual_com_position, actual_com_velocity: the COM state the laws feed back [m, m/s].
        sole_corner_positions: the robot's 8 sole corners (x, y, z), `corner_order(plant)` [m].
        sole_corner_contact: 8 contact flags.
        recovery_com_position, recovery_com_velocity (optional): the robot's COM state the
            recovery step reads (the balance block's) [m, m/s]; unconnected, or both recovery
            gains 0: no recovery offset.
    Output ports:
        zmp: designed ZMP projected into S [m] (world; z = ground).
        designed_zmp: the ZMP of the laws before projection [m].
        vertical_force: f_z >= 0 [N].
        zmp_outside_support: 1 when the designed ZMP was outside S (saturation), else 0.
        support_bounds: [x_min, x_max, y_min, y_max] of S [m] (world).
        desired_foot_poses: [x y z roll pitch yaw] of the left and right sole frames [m, rad].
        desired_torso_rpy: [0, 0, heading] [rad].
        foot_contact_weights: per-foot weight factors (stance 1, swing ``swing_foot_weight``).
        stepping_state: `SteppingOutput`: [support side, swing, phase, steps, heading, c_x, c_y,
            walking, crossing].

    ``terrain``: a height map (an object with ``heights_at(xy)``, the heights at k x 2 points,
    e.g. `robot.terrain.TerrainMap`) when the controller is told the
    ground (the scenario's ``terrain.known``); None (default): it finds the ground with its feet.
    ``foot_outline``: with a terrain, each foot's collision-box vertices in its sole frame
    (`robot.plant.foot_outlines`), which its footholds keep clear.
    """

    def __init__(self, plant: MultibodyPlant, config: WalkingControllerConfig | None = None, *,
                 mass: float, period: float, initial_foot_poses: np.ndarray, offset: float = 0.0,
                 gravity: float = com_zmp.GRAVITY, terrain=None, foot_outline=()):
        super().__init__()
        self.config = config or WalkingControllerConfig()
        self.config.validate()
        if not period > 0:
            raise ValueError(f"controller period={period!r} must be positive")
        if not (math.isfinite(gravity) and gravity > 0):
            raise ValueError(f"gravity={gravity!r} must be a positive number [m/s^2]")
        self.mass, self.period, self.gravity = mass, period, gravity
        self.soles = sole_geometry(plant, foot_outline)
        self.legs = leg_geometry(plant)
        self.stepping = Stepping(self.config, period, self.soles, terrain, self.legs)
        self._recovery = self.config.recovery_step_on()
        x0 = initial_state(initial_foot_poses, self.soles)
        self._command = self.DeclareVectorInputPort("walking_command", 4)
        self._p = self.DeclareVectorInputPort("actual_com_position", 3)
        self._v = self.DeclareVectorInputPort("actual_com_velocity", 3)
        self._corners = self.DeclareVectorInputPort("sole_corner_positions", 24)
        self._contact = self.DeclareVectorInputPort("sole_corner_contact", 8)
        self._p_rec = self.DeclareVectorInputPort("recovery_com_position", 3)
        self._v_rec = self.DeclareVectorInputPort("recovery_com_velocity", 3)
        self._state = self.DeclareDiscreteState(x0[:])
        self.DeclarePeriodicDiscreteUpdateEvent(period, offset, self._update)
        self.targets_cache = self.DeclareCacheEntry(
            "targets", ValueProducer(allocate=lambda: AbstractValue.Make(
                PlanTargets(np.zeros(12), np.zeros(3), np.ones(2))), calc=self._calc_targets),
            {self.time_ticket(), self.all_state_ticket()})
        self.design_cache = self.DeclareCacheEntry(
            "design", ValueProducer(allocate=lambda: AbstractValue.Make(InputDesign()), calc=self._calc_design),
            {self.all_input_ports_ticket(), self.all_state_ticket()})
        self.plan_cache = self.DeclareCacheEntry(
            "plan", ValueProducer(allocate=lambda: AbstractValue.Make(ControllerPlan()), calc=self._calc_plan),
            {self.design_cache.ticket(), self.targets_cache.ticket(), self.time_ticket(), self.all_state_ticket(),
             self._p_rec.ticket(), self._v_rec.ticket()})

        def output(name, size, entry, field):
            def calc(context, out):
                value = getattr(entry.Eval(context), field)
                out.SetFromVector(value if isinstance(value, np.ndarray) else [float(value)])
            self.DeclareVectorOutputPort(name, size, calc, {entry.ticket()})

        for name, size, field in (("zmp", 3, "zmp"), ("designed_zmp", 3, "designed_zmp"),
                                  ("vertical_force", 1, "fz"), ("zmp_outside_support", 1, "outside"),
                                  ("support_bounds", 4, "bounds")):
            output(name, size, self.design_cache, field)
        for name, size, field in (("desired_foot_poses", 12, "feet"), ("desired_torso_rpy", 3, "torso"),
                                  ("foot_contact_weights", 2, "weights")):
            output(name, size, self.targets_cache, field)
        self.DeclareVectorOutputPort(
            "stepping_state", len(SteppingOutput), lambda c, o: o.SetFromVector(stepping_vector(
                c.get_discrete_state(self._state).value())),
            {self.discrete_state_ticket(self._state)})

    # The laws at given arguments (Drake-free; `walking`), for tests and notebooks. -------------
    def design(self, x: np.ndarray, command: np.ndarray, p: np.ndarray, v: np.ndarray,
               corners: np.ndarray, contact: np.ndarray) -> InputDesign:
        """`walking.input_design.design` with this block's config, mass and gravity."""
        return input_design.design(self.config, self.mass, self.gravity, x, command, p, v, corners, contact)

    def targets(self, t: float, x: np.ndarray) -> PlanTargets:
        """`walking.stepping.Stepping.targets`: the IK's targets at time t from the state x."""
        return self.stepping.targets(t, x)

    def plan(self, t: float, x: np.ndarray, command: np.ndarray, p: np.ndarray, v: np.ndarray,
             corners: np.ndarray, contact: np.ndarray) -> ControllerPlan:
        """Everything the block outputs at time t, and what its state update needs (arguments as
        `design`'s: x the stepping state, command the walking_command, p, v the actual COM state,
        corners 8 x 3 [m], contact 8 flags)."""
        return self.stepping.plan_from(t, x, self.design(x, command, p, v, corners, contact), self.targets(t, x))

    def next_state(self, t: float, x: np.ndarray, plan: ControllerPlan, contact: np.ndarray) -> np.ndarray:
        """`walking.stepping.Stepping.next_state`: the stepping state after this tick."""
        return self.stepping.next_state(t, x, plan, contact)

    def measured_sole_pose(self, corners: np.ndarray, foot: int) -> tuple[float, float, float]:
        """`walking.soles.measured_sole_pose` for this robot's soles."""
        return measured_sole_pose(self.soles, corners, foot)

    # Ports and events. ---------------------------------------------------------------------
    def _calc_design(self, context: Context, value: AbstractValue) -> None:
        value.set_value(self.design(
            context.get_discrete_state(self._state).value(),
            np.array(self._command.Eval(context)),
            np.array(self._p.Eval(context)),
            np.array(self._v.Eval(context)),
            np.array(self._corners.Eval(context)).reshape(8, 3),
            np.array(self._contact.Eval(context)) > 0.5,
        ))

    def _calc_targets(self, context: Context, value: AbstractValue) -> None:
        value.set_value(self.stepping.targets(context.get_time(), context.get_discrete_state(self._state).value()))

    def _calc_plan(self, context: Context, value: AbstractValue) -> None:
        d = self.design_cache.Eval(context)
        offset = capture_point = None
        if self._recovery and self._p_rec.HasValue(context):
            p_rec, v_rec = np.asarray(self._p_rec.Eval(context)), np.asarray(self._v_rec.Eval(context))
            offset = capture_point_offset(p_rec, v_rec, self._p.Eval(context), self._v.Eval(context), d.zeta, d.R)
            capture_point = d.R.T @ (p_rec[:2] + v_rec[:2] / d.zeta)
        value.set_value(self.stepping.plan_from(
            context.get_time(), context.get_discrete_state(self._state).value(),
            d, self.targets_cache.Eval(context), offset, capture_point))

    def _update(self, context: Context, discrete_state: DiscreteValues) -> None:
        x = context.get_discrete_state(self._state).value().copy()
        plan = self.plan_cache.Eval(context)
        discrete_state.set_value(self._state, self.stepping.next_state(
            context.get_time(), x, plan, np.array(self._contact.Eval(context)) > 0.5))
