"""`MakeWalkingDiagram(scenario, meshcat=None)`: the paper's Fig. 2 as one Drake diagram.

    command_schedule ─► command_limiter ─► walking_controller ──zmp, f_z──► reference_com_integrator
                                             ▲   │ foot poses, torso,        │ dp (state)
                                             │   │ contact weights           ▼
                          actual COM state ──┘   │                      velocity_mitigation ─ dp* ─┐
                                                 ▼                                                 ▼
                                           task_weights ─────────────────────────────────► prioritized_ik
                                                                                              │ q_d (state)
                             achieved COM (the saturated p, v) ◄──────────────────────────────┤
                             ─► controller, integrator, mitigation, weights (actual_com: "ik") ▼
                                                            (physics) torso_stabilizer ─► robot
                                                                     robot: MakePhysicsRobot (servo + plant)
                                                                         or MakeIdealRobot (state = IK)
                             measured COM ◄─ robot (its com_state_estimator)   (actual_com: "measured")
                             sole corners ◄─ robot (its sole_corner_estimator) ─► walking_controller

Sequencing within one control tick k (period dt): the controller's stepping state and the
integrator update at t_k (offset 0), reading the previous tick's actual COM p[k-1], v[k-1]; the
mitigation and the IK update at t_k + STAGE_OFFSET, reading the integrator's new dp[k] and still
p[k-1] (the IK has not updated yet): eqs. 8-12 apply in the paper's order within one tick, with
no extra delay. The ideal robot copies the IK at t_k + 2 STAGE_OFFSET.

Every block is connected by port name; the diagram's Graphviz reads like Fig. 2. The robot is
a sub-diagram (`robot_diagrams`): the physics and the ideal robot export the same measured
ports, so the loop is wired once (`_ConnectControlLoop`); only the torso stabilizer, which
acts on the real robot's joint targets, is physics-only (`_AddTorsoStabilizer`). The command
limiter (ours: reach and rate limits, `walking.command_limits`) is left out when disabled (the
paper preset), so the schedule then feeds the controller directly.
"""

from __future__ import annotations

import dataclasses as dc
import logging

import numpy as np
from pydrake.geometry import Meshcat
from pydrake.math import RollPitchYaw
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.framework import Diagram, DiagramBuilder, OutputPort, System

from drake_limit_walk.built_diagram import AddLoggers, AddTickRecorder, BuiltDiagram, joint_positions_from_q
from drake_limit_walk.hold_diagram import ROBOT_LOGS
from drake_limit_walk.ik.posture import SolveStandingPosture
from drake_limit_walk.ik.solver import PrioritizedIkSolver
from drake_limit_walk.robot.plant import MakeRobotPlant, actuated_joint_names, foot_outlines
from drake_limit_walk.robot.terrain import TerrainMap
from drake_limit_walk.robot_diagrams import AddDisturbances, ConnectRobotInputs, MakeIdealRobot, MakePhysicsRobot
from drake_limit_walk.scenario import Scenario
from drake_limit_walk.systems.balance_feedback import BalanceFeedback
from drake_limit_walk.systems.command_limiter import CommandLimiter, reach_messages
from drake_limit_walk.systems.command_schedule import CommandSchedule
from drake_limit_walk.systems.prioritized_ik import PrioritizedIK
from drake_limit_walk.systems.reference_com_integrator import ReferenceComIntegrator
from drake_limit_walk.systems.task_weight_scheduler import TaskWeightScheduler
from drake_limit_walk.systems.torso_stabilizer import TorsoStabilizer
from drake_limit_walk.systems.velocity_mitigation import VelocityMitigation
from drake_limit_walk.systems.walking_controller import WalkingController

_LOG = logging.getLogger("drake_limit_walk")

# Offset of the mitigation + IK stage after the controller + integrator stage [s].
STAGE_OFFSET = 1e-4

# The control loop's logged ports: log name -> (system name, output port name).
CONTROL_LOGS = {
    "command": ("command_schedule", "walking_command"),
    "desired_com": ("reference_com_integrator", "desired_com_position"),
    "mitigated_com": ("velocity_mitigation", "mitigated_com_position"),
    "mitigation_active": ("velocity_mitigation", "mitigation_active"),
    "mitigation_target_lead": ("velocity_mitigation", "target_lead"),
    "achieved_com": ("prioritized_ik", "achieved_com_position"),
    "ik_positions": ("prioritized_ik", "ik_positions"),
    "zmp": ("walking_controller", "zmp"),
    "designed_zmp": ("walking_controller", "designed_zmp"),
    "vertical_force": ("walking_controller", "vertical_force"),
    "zmp_outside_support": ("walking_controller", "zmp_outside_support"),
    "support_bounds": ("walking_controller", "support_bounds"),
    "foot_targets": ("walking_controller", "desired_foot_poses"),
    "stepping_state": ("walking_controller", "stepping_state"),
    "balance_com": ("balance_feedback", "balance_com_position"),
    "task_weights": ("task_weights", "task_weights"),
    "ik_residuals": ("prioritized_ik", "task_residuals"),
    "ik_iterations": ("prioritized_ik", "ik_iterations"),
    "ik_solves": ("prioritized_ik", "ik_solves"),
    "ik_wall_time": ("prioritized_ik", "ik_wall_time"),
}

# The logs recorded at the IK stage (what the mitigation, the weights and the IK read there), held
# for the next tick's row beside the IK result they produced; every other log is read at the tick
# (`TickRecorder`).
IK_STAGE_LOGS = ("mitigated_com", "mitigation_active", "task_weights", "foot_targets")
# The logs read at the publish before the plant's step at the tick: the servo's saturation of the
# torque that step applies (the step's actuation reuses that evaluation: one cache entry).
PUBLISH_LOGS = ("servo_saturation",)


# The ports the loop connects on each Fig. 2 block, by name: (inputs, outputs). A block handed in
# through ``MakeWalkingDiagram(blocks=...)`` must have these; the loggers record the other outputs
# of `CONTROL_LOGS` where it has them. (The torso stabilizer's, and the controller's
# ``stepping_state`` it reads, apply to the physics robot only.)
LOOP_PORTS = {
    "command_schedule": ((), ("walking_command",)),
    "command_limiter": (("walking_command",), ("limited_command",)),
    "walking_controller": (
        ("walking_command", "actual_com_position", "actual_com_velocity", "sole_corner_positions",
         "sole_corner_contact"),
        ("zmp", "vertical_force", "foot_contact_weights", "desired_foot_poses", "desired_torso_rpy")),
    "balance_feedback": (("achieved_com_position", "achieved_com_velocity", "measured_com_position",
                          "measured_com_velocity"), ("balance_com_position", "balance_com_velocity")),
    "reference_com_integrator": (("zmp", "vertical_force", "actual_com_position", "actual_com_velocity"),
                                 ("desired_com_position",)),
    "velocity_mitigation": (("desired_com_position", "actual_com_position"), ("mitigated_com_position",)),
    "task_weights": (("desired_com_position", "actual_com_position", "foot_contact_weights"), ("task_weights",)),
    "prioritized_ik": (("desired_com_position", "task_weights", "desired_foot_poses", "desired_torso_rpy"),
                       ("desired_joint_positions", "ik_positions", "achieved_com_position",
                        "achieved_com_velocity")),
    "torso_stabilizer": (("desired_joint_positions", "ik_positions", "measured_state", "stepping_state"),
                         ("stabilized_joint_positions",)),
}


@dc.dataclass(frozen=True)
class BlockInputs:
    """What a block factory handed to ``MakeWalkingDiagram(blocks=...)`` is called with: the
    scenario and the loop's initial conditions, as our blocks get them."""

    scenario: Scenario
    kin_plant: MultibodyPlant  # the kinematic model (the IK's and the controller's)
    q0: np.ndarray  # the standing posture
    mass: float  # [kg]
    com0: np.ndarray  # the initial COM, world [m]
    feet0: np.ndarray  # the initial sole poses, [x y z roll pitch yaw] x 2 [m, rad]
    period: float  # the control period [s]
    offset: float  # the block's update offset within a tick [s] (its stage: 0 or STAGE_OFFSET)


def _CheckBlocks(blocks: dict) -> None:
    unknown = sorted(set(blocks) - set(LOOP_PORTS))
    if unknown:
        raise ValueError(f"blocks: unknown block name(s) {unknown}; the replaceable blocks are "
                         f"{sorted(LOOP_PORTS)}")


def _AddBlock(builder: DiagramBuilder, name: str, ours, blocks: dict, inputs: BlockInputs):
    """Adds the caller's block ``name`` if ``blocks`` has one (a System, or a factory called with
    ``inputs``), else ours (``ours()``); checks that a replacement has the ports of `LOOP_PORTS`."""
    if name not in blocks:
        return builder.AddNamedSystem(name, ours())
    system = blocks[name]
    if not isinstance(system, System):
        system = system(inputs)
        if not isinstance(system, System):
            raise TypeError(f"blocks[{name!r}]: the factory returned {type(system).__name__}, not a Drake System")
    ins, outs = LOOP_PORTS[name]
    if name == "walking_controller" and inputs.scenario.walking.robot == "physics":
        outs = (*outs, "stepping_state")
    missing = [f"input {p!r}" for p in ins if not system.HasInputPort(p)]
    missing += [f"output {p!r}" for p in outs if not system.HasOutputPort(p)]
    if missing:
        raise ValueError(f"blocks[{name!r}] ({type(system).__name__}) lacks the {', '.join(missing)} the loop "
                         f"connects; a {name} block needs the inputs {list(ins)} and the outputs {list(outs)}")
    system.set_name(name)
    return builder.AddSystem(system)


def _InitialConditions(kin_plant: MultibodyPlant, scenario: Scenario):
    """The standing posture q0, the robot's mass, its COM and the sole poses (x y z r p y)."""
    q0 = SolveStandingPosture(kin_plant, scenario.initial_com_height)
    context = kin_plant.CreateDefaultContext()
    kin_plant.SetPositions(context, q0)
    com0 = kin_plant.CalcCenterOfMassPositionInWorld(context)
    mass = kin_plant.CalcTotalMass(context)
    feet0 = []
    for X in PrioritizedIkSolver(kin_plant, scenario.walking.ik).foot_poses_from_q(q0):
        feet0.extend([*X.translation(), *RollPitchYaw(X.rotation()).vector()])
    return q0, mass, com0, np.array(feet0)


def _AddControlBlocks(builder: DiagramBuilder, scenario: Scenario, kin_plant: MultibodyPlant,
                      q0, mass, com0, feet0, joint_names: list[str], blocks: dict) -> None:
    """The Fig. 2 blocks, each from its own config or the caller's (wired by `_ConnectControlLoop`)."""
    w = scenario.walking
    dt = w.period
    at = {stage: BlockInputs(scenario, kin_plant, q0, mass, com0, feet0, dt, stage) for stage in (0.0, STAGE_OFFSET)}

    def add(name, ours, stage=0.0):
        _AddBlock(builder, name, ours, blocks, at[stage])

    refz_range = tuple(scenario.robot.robot_description().com_height_bounds.refz)
    add("command_schedule", lambda: CommandSchedule(w.schedule, refz_range=refz_range))
    if w.command_limits.enabled:
        add("command_limiter", lambda: CommandLimiter(w.command_limits, period=dt, offset=0.0))
        for message in reach_messages(w.schedule, w.command_limits):
            _LOG.warning(message)
    add("walking_controller", lambda: WalkingController(
        kin_plant, w.controller, mass=mass, period=dt, initial_foot_poses=feet0, offset=0.0,
        gravity=w.gravity, terrain=TerrainMap(scenario.terrain) if scenario.terrain.known else None,
        foot_outline=foot_outlines(scenario.robot) if scenario.terrain.known else ()))
    # (With ``actual_com: measured`` the laws read the robot already: no recovery offset.)
    if w.robot == "physics" and (w.balance.enabled or (w.controller.recovery_step_on() and w.actual_com == "ik")):
        add("balance_feedback", lambda: BalanceFeedback(w.balance, period=dt, offset=0.0))
    add("reference_com_integrator", lambda: ReferenceComIntegrator(
        w.integrator, mass=mass, period=dt, initial_com=com0, offset=0.0, gravity=w.gravity))
    add("velocity_mitigation", lambda: VelocityMitigation(
        w.mitigation, period=dt, offset=STAGE_OFFSET, initial_com=com0), STAGE_OFFSET)
    add("task_weights", lambda: TaskWeightScheduler(w.task_weights, base_weights=w.ik.default_weights()))
    recompute = w.mitigation.recompute_body_speed if w.mitigation.mode == "recompute" else 0.0
    add("prioritized_ik", lambda: PrioritizedIK(
        kin_plant, w.ik, period=dt, initial_positions=q0, actuated_joint_names=joint_names,
        offset=STAGE_OFFSET, recompute_body_speed=recompute), STAGE_OFFSET)


def _ActualCom(builder: DiagramBuilder, scenario: Scenario, robot: Diagram) -> tuple[OutputPort, OutputPort]:
    """The "actual" COM position and velocity ports: the IK's achieved COM (``actual_com: ik``,
    the kinematic saturation) or the robot's measured one (``measured``)."""
    if scenario.walking.actual_com == "ik":
        source, prefix = builder.GetSubsystemByName("prioritized_ik"), "achieved"
    else:
        source, prefix = robot, "measured"
    return (source.GetOutputPort(f"{prefix}_com_position"),
            source.GetOutputPort(f"{prefix}_com_velocity"))


def _ConnectControlLoop(builder: DiagramBuilder, scenario: Scenario, robot: Diagram) -> None:
    """Fig. 2's arrows, by port name. The "actual COM" is the IK's achieved one or the robot's
    measured one (``walking.actual_com``); the integrator, the mitigation, the weights and the
    controller all read the same one (one feedback loop). With the balance block (ours) the
    controller's laws read its balance COM instead (``walking.balance.enabled``), and its
    recovery step reads it in any case."""
    s = builder.GetSubsystemByName
    ik, controller = s("prioritized_ik"), s("walking_controller")
    integrator, mitigation, weights = (s("reference_com_integrator"), s("velocity_mitigation"),
                                       s("task_weights"))
    actual_p, actual_v = _ActualCom(builder, scenario, robot)
    c = builder.Connect
    command = s("command_schedule").GetOutputPort("walking_command")
    if builder.HasSubsystemNamed("command_limiter"):
        c(command, s("command_limiter").GetInputPort("walking_command"))
        command = s("command_limiter").GetOutputPort("limited_command")
    c(command, controller.GetInputPort("walking_command"))
    c(actual_p, integrator.GetInputPort("actual_com_position"))
    c(actual_v, integrator.GetInputPort("actual_com_velocity"))
    balance_p, balance_v = actual_p, actual_v
    if builder.HasSubsystemNamed("balance_feedback"):  # the laws see the robot (ours)
        balance = s("balance_feedback")
        for name, port in (("achieved_com_position", actual_p), ("achieved_com_velocity", actual_v)):
            c(port, balance.GetInputPort(name))
        for name in ("measured_com_position", "measured_com_velocity"):
            c(robot.GetOutputPort(name), balance.GetInputPort(name))
        balance_p, balance_v = (balance.GetOutputPort(f"balance_com_{k}") for k in ("position", "velocity"))
        if controller.HasInputPort("recovery_com_position"):  # the recovery step's (optional) inputs
            c(balance_p, controller.GetInputPort("recovery_com_position"))
            c(balance_v, controller.GetInputPort("recovery_com_velocity"))
        if not scenario.walking.balance.enabled:  # only the recovery step reads it
            balance_p, balance_v = actual_p, actual_v
    c(balance_p, controller.GetInputPort("actual_com_position"))
    c(balance_v, controller.GetInputPort("actual_com_velocity"))
    for name in ("sole_corner_positions", "sole_corner_contact"):
        c(robot.GetOutputPort(name), controller.GetInputPort(name))
    for name in ("zmp", "vertical_force"):
        c(controller.GetOutputPort(name), integrator.GetInputPort(name))
    c(integrator.GetOutputPort("desired_com_position"), mitigation.GetInputPort("desired_com_position"))
    c(actual_p, mitigation.GetInputPort("actual_com_position"))
    c(mitigation.GetOutputPort("mitigated_com_position"), ik.GetInputPort("desired_com_position"))
    c(mitigation.GetOutputPort("mitigated_com_position"), weights.GetInputPort("desired_com_position"))
    c(actual_p, weights.GetInputPort("actual_com_position"))
    c(controller.GetOutputPort("foot_contact_weights"), weights.GetInputPort("foot_contact_weights"))
    c(weights.GetOutputPort("task_weights"), ik.GetInputPort("task_weights"))
    c(controller.GetOutputPort("desired_foot_poses"), ik.GetInputPort("desired_foot_poses"))
    c(controller.GetOutputPort("desired_torso_rpy"), ik.GetInputPort("desired_torso_rpy"))


def _AddTorsoStabilizer(builder: DiagramBuilder, scenario: Scenario, plant: MultibodyPlant,
                        kin_plant: MultibodyPlant, q0, robot: Diagram, blocks: dict,
                        inputs: BlockInputs) -> OutputPort:
    """The ankle strategy between the IK and the physics robot (ours, beyond the paper);
    returns its joint-target output."""
    s = builder.GetSubsystemByName
    ik, controller = s("prioritized_ik"), s("walking_controller")
    stabilizer = _AddBlock(builder, "torso_stabilizer", lambda: TorsoStabilizer(
        plant, kin_plant, scenario.walking.stabilizer, period=scenario.walking.period,
        offset=2 * STAGE_OFFSET, initial_joint_positions=joint_positions_from_q(plant, q0)), blocks, inputs)
    c = builder.Connect
    for name in ("desired_joint_positions", "ik_positions"):
        c(ik.GetOutputPort(name), stabilizer.GetInputPort(name))
    c(robot.GetOutputPort("state"), stabilizer.GetInputPort("measured_state"))
    c(controller.GetOutputPort("stepping_state"), stabilizer.GetInputPort("stepping_state"))
    return stabilizer.GetOutputPort("stabilized_joint_positions")


def _LoggedPorts(builder: DiagramBuilder, scenario: Scenario, robot: Diagram) -> dict[str, OutputPort]:
    """Every control tick: the robot's measured signals and the controller's (`CONTROL_LOGS`)."""
    ports = {k: robot.GetOutputPort(v) for k, v in ROBOT_LOGS.items() if robot.HasOutputPort(v)}
    ports["corner_contact"] = robot.GetOutputPort("sole_corner_contact")
    for key, (system, port) in CONTROL_LOGS.items():
        if not builder.HasSubsystemNamed(system):  # (a block the scenario leaves out)
            continue
        block = builder.GetSubsystemByName(system)
        if block.HasOutputPort(port):  # (a caller's block may not have our extra outputs)
            ports[key] = block.GetOutputPort(port)
    ports["actual_com"] = _ActualCom(builder, scenario, robot)[0]
    if builder.HasSubsystemNamed("command_limiter"):
        limiter = builder.GetSubsystemByName("command_limiter")
        ports["applied_command"] = limiter.GetOutputPort("limited_command")
        ports["command_limit_reason"] = limiter.GetOutputPort("limit_reason")
    return ports


def MakeWalkingDiagram(scenario: Scenario, meshcat: Meshcat | None = None, *,
                       log: bool = True, blocks: dict | None = None) -> BuiltDiagram:
    """The whole loop of Fig. 2 for ``scenario`` (``walking.robot``: physics or ideal).

    Args:
        scenario: a validated scenario with ``controller: walking``.
        meshcat: optional Meshcat for live drawing (physics robot only; localhost by the caller).
        log: add the loggers (False: the control loop alone, e.g. to draw the diagram).
        blocks: the caller's own blocks, by Fig. 2 name (`LOOP_PORTS`): a Drake System with the
            ports the loop connects, or a factory called with a `BlockInputs`, e.g.
            ``{"velocity_mitigation": MyMitigation()}``. A System is added as it is (its update
            offset is its own: the mitigation and the IK stage run at STAGE_OFFSET).
    """
    blocks = dict(blocks or {})
    _CheckBlocks(blocks)
    w = scenario.walking
    builder = DiagramBuilder()
    kin_plant = MakeRobotPlant(scenario.robot)  # kinematics for the IK and the controller
    q0, mass, com0, feet0 = _InitialConditions(kin_plant, scenario)
    if w.robot == "physics":
        robot = builder.AddSystem(MakePhysicsRobot(
            scenario.robot, scenario.servo, q0, meshcat=meshcat,
            visualizer_publish_period=1.0 / scenario.record.replay_fps, terrain=scenario.terrain))
        plant = robot.GetSubsystemByName("plant")
    else:
        plant = kin_plant
        robot = builder.AddSystem(MakeIdealRobot(
            kin_plant, q0, period=w.period, offset=2 * STAGE_OFFSET, contact_height=scenario.robot.contact_height))
    _AddControlBlocks(builder, scenario, kin_plant, q0, mass, com0, feet0,
                      actuated_joint_names(plant), blocks)
    _ConnectControlLoop(builder, scenario, robot)
    ik = builder.GetSubsystemByName("prioritized_ik")
    joint_targets = ik.GetOutputPort("desired_joint_positions")
    if w.robot == "physics":
        joint_targets = _AddTorsoStabilizer(builder, scenario, plant, kin_plant, q0, robot, blocks, BlockInputs(
            scenario, kin_plant, q0, mass, com0, feet0, w.period, 2 * STAGE_OFFSET))
    sources = {"desired_joint_positions": joint_targets, "ik_positions": ik.GetOutputPort("ik_positions")}
    if scenario.servo.velocity_feedforward:
        sources["desired_joint_velocities"] = ik.GetOutputPort("desired_joint_velocities")
    ConnectRobotInputs(builder, robot, sources)
    push_force = AddDisturbances(builder, robot, scenario.disturbances)
    record, loggers = None, {}
    if log:
        logged = _LoggedPorts(builder, scenario, robot)
        if push_force is not None:
            logged["push_force"] = push_force
        ik_stage = {k: logged.pop(k) for k in IK_STAGE_LOGS if k in logged}
        at_publish = {k: logged.pop(k) for k in PUBLISH_LOGS if k in logged}
        record = AddTickRecorder(builder, logged, ik_stage, period=record_period(scenario),
                                 control_period=w.period, stage_offset=STAGE_OFFSET)
        loggers = AddLoggers(builder, at_publish, record_period(scenario))
    diagram = builder.Build()
    diagram.set_name("walking_at_the_kinematic_limit")
    return BuiltDiagram(diagram, plant, loggers, q0, scenario.robot, record)


def record_period(scenario: Scenario) -> float:
    """The walking loop's row period [s]: ``record.log_period`` in whole control ticks (at least
    one; `Scenario.validate` checks that a longer one is a whole multiple)."""
    period = scenario.walking.period
    return period * max(1, round(scenario.record.log_period / period))
